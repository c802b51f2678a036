"""littledog: the LittleDog point-foot quadruped, its whole-body inverse kinematics, its
rapier3d simulation and its Gymnasium environments.

``import littledog`` registers ``littledog/Crawl-v1``, ``littledog/CrawlBrisk-v1``,
``littledog/CrawlRough-v1``, ``littledog/JointCrawl-v1``, ``littledog/JointCrawlBrisk-v1`` and
``littledog/JointCrawlRough-v1`` (and version 0's
``Crawl-v0`` and ``JointCrawl-v0``) with Gymnasium
(``gymnasium.make("littledog:littledog/Crawl-v1")`` imports it for you).
:mod:`littledog.config` has the environments' configuration groups, :mod:`littledog.gaits`
the gait presets.

Conventions: SI units; world z up; body frame x forward, y left, z up; joints leg-major in
the order FL, FR, HL, HR, each (hip_roll, hip_pitch, knee); quaternions (w, x, y, z).
"""

from littledog import config, gaits
from littledog._core import Controller, InvalidArgument, Robot, __version__, whole_body_jacobians
from littledog._registration import register_envs

register_envs()

__all__ = [
    "Controller",
    "InvalidArgument",
    "Robot",
    "__version__",
    "config",
    "gaits",
    "whole_body_jacobians",
]
