"""The Python bindings: values, conversions and the errors of bad input."""

import math

import numpy as np
import pytest

import littledog
from conftest import random_pose

BASE = [0.0, 0.0, 0.15]
IDENTITY = [1.0, 0.0, 0.0, 0.0]


def test_model_facts(robot):
    names = robot.joint_names()
    assert len(names) == 12 and names[0] == "FL_hip_roll" and names[-1] == "HR_knee"
    home = robot.home_pose()
    assert home.dtype == np.float64 and home.shape == (12,)
    assert home[:3].tolist() == [0.1, 1.0, -1.55]
    assert home[9:].tolist() == [-0.1, -1.0, 1.55]
    lim = robot.joint_limits()
    assert set(lim) == {"lower", "upper", "velocity", "effort"}
    assert np.all(lim["lower"] < home) and np.all(home < lim["upper"])
    feet = robot.foot_positions(home)
    assert feet.shape == (4, 3)
    # The model file: feet at about (±0.0667, ±0.0735, −0.1354) at home.
    np.testing.assert_allclose(np.abs(feet), [[0.0667, 0.0735, 0.1354]] * 4, atol=6e-4)
    urdf = robot.urdf()
    assert urdf.startswith("<?xml") and all(f'name="{n}"' in urdf for n in names)


def test_leg_jacobians_match_finite_differences(robot):
    rng = np.random.default_rng(1)
    h = 1e-6
    for _ in range(20):
        q = random_pose(robot, rng)
        jac = robot.leg_jacobians(q)
        cj = robot.com_jacobian(q)
        for j in range(12):
            dq = np.zeros(12)
            dq[j] = h
            fd = (robot.foot_positions(q + dq) - robot.foot_positions(q - dq)) / (2 * h)
            np.testing.assert_allclose(fd[j // 3], jac[j // 3][:, j % 3], atol=1e-9)
            fd_com = (robot.com(q + dq) - robot.com(q - dq)) / (2 * h)
            np.testing.assert_allclose(fd_com, cj[:, j], atol=1e-10)


def test_leg_ik_round_trip_and_errors(robot):
    q = robot.home_pose()
    feet = robot.foot_positions(q)
    for i, leg in enumerate(["FL", "FR", "HL", "HR"]):
        np.testing.assert_allclose(robot.leg_ik(leg, feet[i]), q[3 * i : 3 * i + 3], atol=1e-9)
        np.testing.assert_allclose(robot.leg_ik(i, list(feet[i])), q[3 * i : 3 * i + 3], atol=1e-9)
    with pytest.raises(ValueError, match="out of reach for leg FL"):
        robot.leg_ik("FL", [0.1, 0.06, -0.5])
    with pytest.raises(ValueError, match="leg"):
        robot.leg_ik("XX", feet[0])
    with pytest.raises(ValueError, match="foot_position"):
        robot.leg_ik("FL", [0.1, 0.0])


def test_array_likes_are_accepted_and_results_are_fresh(robot):
    q = robot.home_pose()
    a = robot.com(q)
    b = robot.com(list(q))
    c = robot.com(q.astype(np.float32))
    np.testing.assert_allclose(a, b)
    np.testing.assert_allclose(a, c, atol=1e-6)
    assert not np.shares_memory(a, b)
    quat32 = np.array(IDENTITY, np.float32)
    jac = littledog.whole_body_jacobians(tuple(q), BASE, quat32, [np.True_] * 4)
    assert jac["cob"].shape == (3, 12) and jac["rotation"].shape == (12, 3, 3)
    assert "swing" not in jac
    stance = np.array([True, False, True, True])
    jac3 = littledog.whole_body_jacobians(q, BASE, IDENTITY, stance)
    assert jac3["swing"].shape == (3, 12)
    # The COB Jacobian does not depend on the base position.
    other = littledog.whole_body_jacobians(q, [5.0, -2.0, 1.0], IDENTITY, stance)
    np.testing.assert_array_equal(jac3["cob"], other["cob"])


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"q": np.zeros(11)}, r"q must have shape \[12\]"),
        ({"q": np.zeros((12, 1))}, r"q must have shape \[12\]"),
        ({"q": [math.nan] + [0.0] * 11}, "q contains NaN"),
        ({"q": ["a"] * 12}, "q must be a real-valued array"),
        ({"q": np.zeros(12, complex)}, "q must be real-valued"),
        ({"base_position": [0, 0]}, "base_position must have shape"),
        ({"base_position": [0, math.inf, 0]}, "base_position contains NaN or infinite"),
        ({"base_quaternion_wxyz": [1, 0, 0]}, "base_quaternion_wxyz must have shape"),
        ({"base_quaternion_wxyz": [2, 0, 0, 0]}, "base_quaternion_wxyz must be a unit quaternion"),
        ({"base_quaternion_wxyz": [math.nan, 0, 0, 0]}, "base_quaternion_wxyz contains NaN"),
        ({"stance": [True, True, False, False]}, "invalid stance: 2 stance feet"),
        ({"stance": [True, True, True]}, "stance must have 4 entries"),
        ({"stance": [1, 1, 1, 1]}, "stance must be a sequence of 4 bools"),
        ({"stance": "TTTT"}, "stance must be a sequence of 4 bools"),
        ({"stance": 3}, "stance must be a sequence of 4 bools"),
    ],
)
def test_whole_body_jacobians_bad_input(robot, kwargs, match):
    args = {
        "q": robot.home_pose(),
        "base_position": BASE,
        "base_quaternion_wxyz": IDENTITY,
        "stance": [True] * 4,
    }
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        littledog.whole_body_jacobians(**args)


@pytest.mark.parametrize("kind", ["single_leg", "workspace_centering", "hybrid"])
def test_controller_tracks_com_command(robot, kind):
    ctrl = littledog.Controller(kind)
    assert ctrl.kind == kind
    q = robot.home_pose()
    com = np.array(BASE) + robot.com(q)
    out = ctrl.solve(q, BASE, IDENTITY, [True] * 4, com, [0.02, 0.0, 0.0])
    assert out["qdot"].shape == (12,) and out["speed_scale"] == 1.0
    jac = littledog.whole_body_jacobians(q, BASE, IDENTITY, [True] * 4)
    achieved = jac["com"] @ out["qdot"]
    if kind == "single_leg":
        # Commands the body (COB), not the COM: close but not exact.
        np.testing.assert_allclose(jac["cob"] @ out["qdot"], [0.02, 0, 0], atol=1e-12)
        np.testing.assert_allclose(achieved, [0.02, 0, 0], atol=2e-3)
    else:
        np.testing.assert_allclose(achieved, [0.02, 0, 0], atol=1e-12)


def test_controller_swing_and_errors(robot):
    ctrl = littledog.Controller("hybrid", com_gain=5.0)
    q = robot.home_pose()
    com = np.array(BASE) + robot.com(q)
    feet = np.array(BASE) + robot.foot_positions(q)
    stance = [True, False, True, True]
    out = ctrl.solve(q, BASE, IDENTITY, stance, com, [0, 0, 0], feet[1], [0, 0, 0.1])
    jac = littledog.whole_body_jacobians(q, BASE, IDENTITY, stance)
    np.testing.assert_allclose(jac["com"] @ out["qdot"], out["com_velocity"], atol=1e-12)
    np.testing.assert_allclose(out["swing_velocity"], [0, 0, 0.1], atol=1e-12)
    with pytest.raises(ValueError, match="swing"):
        ctrl.solve(q, BASE, IDENTITY, stance, com, [0, 0, 0])
    with pytest.raises(ValueError, match="together"):
        ctrl.solve(q, BASE, IDENTITY, stance, com, [0, 0, 0], swing_position=feet[1])
    with pytest.raises(ValueError, match="com_velocity contains NaN"):
        ctrl.solve(q, BASE, IDENTITY, [True] * 4, com, [math.nan, 0, 0])
    with pytest.raises(ValueError, match="unknown controller"):
        littledog.Controller("centering")
    with pytest.raises(ValueError, match="gains.com"):
        littledog.Controller("hybrid", com_gain=-1.0)
    for bad in (0.0, -3.0, math.inf, math.nan):
        with pytest.raises(ValueError, match="pinv.max_joint_rate"):
            littledog.Controller("hybrid", pinv_max_joint_rate=bad)
    with pytest.raises(TypeError):
        littledog.Controller("hybrid", pinv_threshold=1e-3)  # the constant damping's, removed
    with pytest.raises(TypeError):
        littledog.Controller("hybrid", bogus=1.0)


def test_robot_pickles(robot):
    import pickle

    r = pickle.loads(pickle.dumps(robot))
    np.testing.assert_array_equal(r.home_pose(), robot.home_pose())


def _stance_slide(robot, q, qdot, stance):
    """The largest stance-foot speed that no body twist explains: each stance foot moves at
    v + ω × P + J_leg q̇_leg (body level at the origin's orientation); least squares over
    (v, ω), independent of the controller."""
    feet, jacs = robot.foot_positions(q), robot.leg_jacobians(q)
    rows, rhs = [], []
    for i in np.flatnonzero(stance):
        p = feet[i]
        cross = np.array([[0, p[2], -p[1]], [-p[2], 0, p[0]], [p[1], -p[0], 0]])
        rows.append(np.hstack([np.eye(3), cross]))
        rhs.append(-jacs[i] @ qdot[3 * i : 3 * i + 3])
    a, b = np.vstack(rows), np.concatenate(rhs)
    twist = np.linalg.lstsq(a, b, rcond=None)[0]
    return np.abs(a @ twist - b).max()


@pytest.mark.parametrize("kind", ["workspace_centering", "hybrid"])
def test_consistent_motions_keep_the_stance_feet_in_place_and_meet_the_com_task(robot, kind):
    """``consistent_motions=True``: the joint rates move the stance feet by no more than a
    body twist does (measured from the leg Jacobians alone), where the default solve's
    minimum-norm correction over all joints slides them; the COM task is met exactly."""
    q = robot.home_pose() + 0.05 * np.sin(1.3 * np.arange(12))
    com = np.array(BASE) + robot.com(q)
    feet = np.array(BASE) + robot.foot_positions(q)
    stance = [True, False, True, True]
    args = (q, BASE, IDENTITY, stance, com, [0.04, 0.01, 0.0], feet[1], [0.2, 0.0, 0.1])
    jac = littledog.whole_body_jacobians(q, BASE, IDENTITY, stance)
    consistent = littledog.Controller(kind, consistent_motions=True).solve(*args)
    plain = littledog.Controller(kind).solve(*args)
    assert _stance_slide(robot, q, consistent["qdot"], stance) < 1e-9
    assert _stance_slide(robot, q, plain["qdot"], stance) > 1e-4
    np.testing.assert_allclose(
        jac["com"] @ consistent["qdot"], consistent["com_velocity"], atol=1e-9
    )
