"""littledog: the LittleDog point-foot quadruped, its whole-body inverse kinematics, its
rapier3d simulation and its Gymnasium environments.

``import littledog`` registers ``littledog/Crawl-v0`` and ``littledog/JointCrawl-v0`` with
Gymnasium (``gymnasium.make("littledog:littledog/Crawl-v0")`` imports it for you).

Conventions: SI units; world z up; body frame x forward, y left, z up; joints leg-major in
the order FL, FR, HL, HR, each (hip_roll, hip_pitch, knee); quaternions (w, x, y, z).
"""

from littledog._core import Controller, InvalidArgument, Robot, __version__, whole_body_jacobians
from littledog._registration import register_envs

register_envs()

__all__ = ["Controller", "InvalidArgument", "Robot", "__version__", "whole_body_jacobians"]
