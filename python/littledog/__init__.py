"""littledog: the LittleDog point-foot quadruped, its whole-body inverse kinematics and
(in later releases) its simulation and Gymnasium environments.

The compiled core (:mod:`littledog._core`) does the work; this package re-exports it.

Conventions: SI units; world z up; body frame x forward, y left, z up; joints leg-major in
the order FL, FR, HL, HR, each (hip_roll, hip_pitch, knee); quaternions (w, x, y, z).
"""

from littledog._core import Controller, Robot, __version__, whole_body_jacobians

__all__ = ["Controller", "Robot", "__version__", "whole_body_jacobians"]
