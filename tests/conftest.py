"""Shared fixtures: the robot and seeded random poses as docs/DESIGN.md §2 specifies them."""

import importlib.util

import numpy as np
import pytest

import littledog

#: The distributed tests need Ray; they run in .venv-ray (``make test-distributed``), where it is
#: installed with its gymnasium pin, and are not collected elsewhere.
collect_ignore = [] if importlib.util.find_spec("ray") else ["distributed"]


@pytest.fixture(scope="session")
def robot() -> littledog.Robot:
    return littledog.Robot()


def random_pose(robot: littledog.Robot, rng: np.random.Generator, spread: float = 0.4):
    """Joints within ±spread rad of the home pose, clipped to the limits."""
    lim = robot.joint_limits()
    q = robot.home_pose() + rng.uniform(-spread, spread, 12)
    return np.clip(q, lim["lower"], lim["upper"])


def random_quaternion_wxyz(rng: np.random.Generator, spread: float = 0.3):
    """Roll, pitch, yaw each within ±spread rad, as a (w, x, y, z) quaternion."""
    r, p, y = rng.uniform(-spread, spread, 3)
    cr, sr = np.cos(r / 2), np.sin(r / 2)
    cp, sp = np.cos(p / 2), np.sin(p / 2)
    cy, sy = np.cos(y / 2), np.sin(y / 2)
    return np.array(
        [
            cr * cp * cy + sr * sp * sy,
            sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
        ]
    )


def rotation_matrix(qwxyz):
    w, x, y, z = qwxyz
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )
