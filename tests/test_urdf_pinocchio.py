"""The exported URDF loaded into another rigid-body library (pinocchio): same masses, frames
and limits, and the whole-body Jacobians pass docs/DESIGN.md §2's consistent-motion property with
the motion computed entirely by pinocchio."""

import numpy as np
import pinocchio as pin
import pytest

import littledog
from conftest import random_pose, random_quaternion_wxyz, rotation_matrix

LEGS = ["FL", "FR", "HL", "HR"]


@pytest.fixture(scope="module")
def pin_fixed(robot):
    model = pin.buildModelFromXML(robot.urdf())
    return model, model.createData()


@pytest.fixture(scope="module")
def pin_floating(robot):
    model = pin.buildModelFromXML(robot.urdf(), pin.JointModelFreeFlyer())
    return model, model.createData()


def joint_index_map(model, robot, offset=0):
    """Positions in pinocchio's q (and v) of littledog's 12 joints, in littledog's order."""
    names = robot.joint_names()
    iq = [model.joints[model.getJointId(n)].idx_q for n in names]
    iv = [model.joints[model.getJointId(n)].idx_v for n in names]
    return np.array(iq), np.array(iv)


def test_masses_names_and_limits(robot, pin_fixed):
    model, _ = pin_fixed
    assert sum(i.mass for i in model.inertias) == pytest.approx(robot.total_mass, abs=1e-12)
    assert robot.total_mass == pytest.approx(2.7464, abs=1e-9)
    iq, iv = joint_index_map(model, robot)
    lim = robot.joint_limits()
    np.testing.assert_allclose(model.lowerPositionLimit[iq], lim["lower"])
    np.testing.assert_allclose(model.upperPositionLimit[iq], lim["upper"])
    np.testing.assert_allclose(model.velocityLimit[iv], lim["velocity"])
    np.testing.assert_allclose(model.effortLimit[iv], lim["effort"])
    assert lim["velocity"][:3].tolist() == [7.0, 7.0, 10.0]


def test_feet_com_and_com_jacobian_match(robot, pin_floating):
    # Floating base at the origin, identity orientation: world = body frame, and the body's
    # mass counts in the COM (a fixed-base model leaves the root link out of it).
    model, data = pin_floating
    iq, iv = joint_index_map(model, robot)
    feet = [model.getFrameId(f"{leg}_foot") for leg in LEGS]
    rng = np.random.default_rng(0)
    for _ in range(200):
        q = random_pose(robot, rng)
        qp = pin.neutral(model)
        qp[iq] = q
        pin.framesForwardKinematics(model, data, qp)
        ours = robot.foot_positions(q)
        theirs = np.array([data.oMf[f].translation for f in feet])
        np.testing.assert_allclose(ours, theirs, atol=1e-14)
        com = pin.centerOfMass(model, data, qp)
        np.testing.assert_allclose(robot.com(q), com, atol=1e-14)
        jcom = pin.jacobianCenterOfMass(model, data, qp)
        np.testing.assert_allclose(robot.com_jacobian(q), jcom[:, iv], atol=1e-13)
        # Leg Jacobians: pinocchio's foot-frame Jacobian, world-aligned, leg columns.
        legj = robot.leg_jacobians(q)
        for i, f in enumerate(feet):
            j = pin.computeFrameJacobian(model, data, qp, f, pin.LOCAL_WORLD_ALIGNED)[:3]
            np.testing.assert_allclose(legj[i], j[:, iv[3 * i : 3 * i + 3]], atol=1e-13)


@pytest.mark.parametrize("swing", [None, 0, 1, 2, 3])
def test_whole_body_jacobians_predict_pinocchio_motion(robot, pin_floating, swing):
    """Consistent motions built and differentiated by pinocchio alone."""
    model, data = pin_floating
    iq, iv = joint_index_map(model, robot)
    feet = [model.getFrameId(f"{leg}_foot") for leg in LEGS]
    stance = [i != swing for i in range(4)]
    rng = np.random.default_rng(10 + (swing or 0))
    worst = 0.0
    for _ in range(200):
        q = random_pose(robot, rng)
        quat = random_quaternion_wxyz(rng)
        rot = rotation_matrix(quat)
        x_b = rng.uniform(-0.5, 0.5, 3) + [0, 0, 0.15]
        qp = np.zeros(model.nq)
        qp[:3] = x_b
        qp[3:7] = [quat[1], quat[2], quat[3], quat[0]]  # pinocchio: (x, y, z, w)
        qp[iq] = q
        v = rng.uniform(-0.1, 0.1, 3)
        w = rng.uniform(-0.5, 0.5, 3)
        vp = np.zeros(model.nv)
        vp[:3] = rot.T @ v  # free-flyer velocity is in the body frame
        vp[3:6] = rot.T @ w
        qdot = rng.uniform(-1, 1, 12)  # swing leg keeps these
        pin.computeJointJacobians(model, data, qp)
        pin.framesForwardKinematics(model, data, qp)
        for i in range(4):
            if not stance[i]:
                continue
            jf = pin.getFrameJacobian(model, data, feet[i], pin.LOCAL_WORLD_ALIGNED)[:3]
            cols = iv[3 * i : 3 * i + 3]
            # Foot fixed: J_base v_base + J_leg q̇_leg = 0.
            qdot[3 * i : 3 * i + 3] = np.linalg.solve(jf[:, cols], -(jf[:, :6] @ vp[:6]))
        vp[iv] = qdot
        pin.forwardKinematics(model, data, qp, vp)
        pin.updateFramePlacements(model, data)
        for i in range(4):
            if stance[i]:
                fv = pin.getFrameVelocity(model, data, feet[i], pin.LOCAL_WORLD_ALIGNED).linear
                assert np.linalg.norm(fv) < 1e-12
        pin.centerOfMass(model, data, qp, vp)
        vcom = data.vcom[0].copy()

        jac = littledog.whole_body_jacobians(q, x_b, quat, stance)

        def rel(a, b):
            return np.linalg.norm(a - b) / max(np.linalg.norm(b), 1e-3)

        worst = max(worst, rel(jac["cob"] @ qdot, v))
        rdot = np.einsum("jab,j->ab", jac["rotation"], qdot)
        skew_w = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
        worst = max(worst, rel(rdot, skew_w @ rot))
        worst = max(worst, rel(jac["com"] @ qdot, vcom))
        if swing is not None:
            fv = pin.getFrameVelocity(model, data, feet[swing], pin.LOCAL_WORLD_ALIGNED).linear
            worst = max(worst, rel(jac["swing"] @ qdot, fv))
        else:
            assert "swing" not in jac
    assert worst < 1e-6, worst
