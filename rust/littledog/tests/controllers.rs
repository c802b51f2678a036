//! The controllers: the hierarchy of eq. (18) against an independent KKT solve, top-task
//! exactness, lower-task tracking where the nullspace allows, the joint-limit task, speed
//! scaling, and input errors.

mod common;

use common::*;
use littledog::controller::hierarchy::{nested_solve, Task};
use littledog::controller::{
    Controller, ControllerKind, ControllerOptions, MeasuredState, SingleLegController, SwingTarget,
    TaskCommand,
};
use littledog::kinematics::Kinematics;
use littledog::model::{JointVector, Leg, Model, NUM_JOINTS};
use littledog::pinv::PinvOptions;
use littledog::{whole_body_jacobians, Error, StanceSet};
use nalgebra::{DMatrix, DVector, UnitQuaternion, Vector3};

/// argmin ‖q̇ − q̇₁‖² subject to J q̇ = ẋ, from the KKT system solved by LU.
fn kkt_closest(j: &littledog::com::Matrix3x12, x: &Vector3<f64>, q1: &JointVector) -> JointVector {
    let n = NUM_JOINTS;
    let mut k = DMatrix::zeros(n + 3, n + 3);
    let mut rhs = DVector::zeros(n + 3);
    for a in 0..n {
        k[(a, a)] = 1.0;
        rhs[a] = q1[a];
    }
    for r in 0..3 {
        for c in 0..n {
            k[(n + r, c)] = j[(r, c)];
            k[(c, n + r)] = j[(r, c)];
        }
        rhs[n + r] = x[r];
    }
    let sol = k.lu().solve(&rhs).unwrap();
    JointVector::from_fn(|a, _| sol[a])
}

fn standing_state(
    _model: &Model,
    q: JointVector,
    orientation: UnitQuaternion<f64>,
) -> MeasuredState {
    MeasuredState {
        q,
        base_position: Vector3::new(0.0, 0.0, 0.15),
        base_orientation: orientation,
    }
}

#[test]
fn hierarchy_meets_top_task_exactly_and_stays_closest_to_the_lower_solution() {
    let model = Model::littledog();
    let mut rng = rng(20);
    let pinv = PinvOptions::default();
    for trial in 0..500 {
        let q = random_pose(&model, &mut rng, 0.3);
        let r_b = *random_orientation(&mut rng, 0.2)
            .to_rotation_matrix()
            .matrix();
        let kin = Kinematics::new(&model, &q);
        let swing_leg = Leg::ALL[trial % 4];
        let jac = whole_body_jacobians(&kin, &r_b, StanceSet::without(swing_leg)).unwrap();
        let j_sw = &jac.swing.as_ref().unwrap().1;
        let x_com = random_vector(&mut rng, 0.05);
        let x_sw = random_vector(&mut rng, 0.2);
        let reference = random_rates(&mut rng, 0.5);
        let com = Task {
            jacobian: &jac.com,
            velocity: x_com,
        };
        let swing = Task {
            jacobian: j_sw,
            velocity: x_sw,
        };
        let qdot = nested_solve(&com, Some(&swing), &reference, &pinv);
        // Top task exact.
        assert!(rel_err((jac.com * qdot).as_slice(), x_com.as_slice(), 1e-3) < 1e-9);
        // The first stage solved the swing task exactly while closest to the reference …
        let q1 = kkt_closest(j_sw, &x_sw, &reference);
        // … and the final rates are the closest to it that meet the COM task.
        let expected = kkt_closest(&jac.com, &x_com, &q1);
        assert!(
            rel_err(qdot.as_slice(), expected.as_slice(), 1e-3) < 1e-8,
            "trial {trial}"
        );
    }
}

#[test]
fn lower_task_is_tracked_when_the_nullspace_allows() {
    let model = Model::littledog();
    let mut rng = rng(21);
    let pinv = PinvOptions::default();
    for _ in 0..200 {
        let q = random_pose(&model, &mut rng, 0.3);
        let r_b = *random_orientation(&mut rng, 0.2)
            .to_rotation_matrix()
            .matrix();
        let kin = Kinematics::new(&model, &q);
        let jac = whole_body_jacobians(&kin, &r_b, StanceSet::without(Leg::FR)).unwrap();
        let j_sw = &jac.swing.as_ref().unwrap().1;
        // Any swing command and reference; the swing stage's solution q̇₁ (computed here by
        // an independent KKT solve) meets the swing task. When the COM command is one that q̇₁
        // also meets, the COM projection must leave the swing task exactly tracked.
        let x_sw = random_vector(&mut rng, 0.2);
        let reference = random_rates(&mut rng, 0.5);
        let q1 = kkt_closest(j_sw, &x_sw, &reference);
        let x_com = jac.com * q1;
        let qdot = nested_solve(
            &Task {
                jacobian: &jac.com,
                velocity: x_com,
            },
            Some(&Task {
                jacobian: j_sw,
                velocity: x_sw,
            }),
            &reference,
            &pinv,
        );
        assert!(rel_err((jac.com * qdot).as_slice(), x_com.as_slice(), 1e-3) < 1e-9);
        assert!(rel_err((j_sw * qdot).as_slice(), x_sw.as_slice(), 1e-3) < 1e-9);
        // Otherwise the swing error is exactly what the minimal COM correction costs.
        let x_com = x_com + random_vector(&mut rng, 0.02);
        let qdot = nested_solve(
            &Task {
                jacobian: &jac.com,
                velocity: x_com,
            },
            Some(&Task {
                jacobian: j_sw,
                velocity: x_sw,
            }),
            &reference,
            &pinv,
        );
        let correction = kkt_closest(&jac.com, &x_com, &q1) - q1;
        let expected_error = j_sw * correction;
        assert!(
            rel_err(
                (j_sw * qdot - x_sw).as_slice(),
                expected_error.as_slice(),
                1e-4
            ) < 1e-7
        );
    }
}

#[test]
fn whole_body_controllers_track_the_commanded_com_velocity() {
    let model = Model::littledog();
    let mut rng = rng(22);
    for kind in [ControllerKind::WorkspaceCentering, ControllerKind::Hybrid] {
        let ctrl = kind.build(&model, ControllerOptions::default()).unwrap();
        let mut checked = 0;
        for trial in 0..200 {
            let q = random_pose(&model, &mut rng, 0.25);
            let state = standing_state(&model, q, random_orientation(&mut rng, 0.1));
            let kin = Kinematics::new(&model, &q);
            let r_b = *state.base_orientation.to_rotation_matrix().matrix();
            let com = state.base_position + r_b * kin.com;
            let swing_leg = (trial % 2 == 0).then(|| Leg::ALL[trial / 2 % 4]);
            let stance = swing_leg.map_or(StanceSet::ALL, StanceSet::without);
            let swing = swing_leg.map(|leg| SwingTarget {
                position: state.base_position
                    + r_b * kin.feet[leg.index()]
                    + random_vector(&mut rng, 0.005),
                velocity: random_vector(&mut rng, 0.05),
            });
            let cmd = TaskCommand {
                stance,
                com_position: com + random_vector(&mut rng, 0.005),
                com_velocity: random_vector(&mut rng, 0.03),
                swing,
                body_yaw: 0.0,
                stance_descent: [0.0; 4],
            };
            let sol = ctrl.solve(&cmd, &state).unwrap();
            if sol.limit_activations() > 0 || sol.speed_scale < 1.0 {
                continue;
            }
            let jac = whole_body_jacobians(&kin, &r_b, stance).unwrap();
            let achieved = jac.com * sol.qdot;
            assert!(
                rel_err(achieved.as_slice(), sol.com_velocity.as_slice(), 1e-3) < 1e-9,
                "{kind:?} trial {trial}"
            );
            // The feedback is what the gains say.
            let expected = cmd.com_velocity
                + ControllerOptions::default().gains.com * (cmd.com_position - com);
            assert!((sol.com_velocity - expected).norm() < 1e-12);
            checked += 1;
        }
        assert!(
            checked > 150,
            "{kind:?}: only {checked} unconstrained trials"
        );
    }
}

#[test]
fn single_leg_solution_is_a_consistent_body_motion() {
    // The single-leg IK keeps the stance feet fixed while moving the body (the COB, not the
    // COM) at the commanded velocity, so the whole-body COB Jacobian (built independently) must
    // predict that velocity. The COM target is the measured COB plus the home pose's COM
    // offset, which is where the partial IK puts the COB target: no feedback term.
    let model = Model::littledog();
    let ctrl = SingleLegController::new(&model, ControllerOptions::default()).unwrap();
    let mut rng = rng(23);
    let mut checked = 0;
    for _ in 0..200 {
        let q = random_pose(&model, &mut rng, 0.25);
        let yaw = rng_yaw(&mut rng);
        let state = standing_state(&model, q, UnitQuaternion::from_euler_angles(0.0, 0.0, yaw));
        let kin = Kinematics::new(&model, &q);
        let r_b = *state.base_orientation.to_rotation_matrix().matrix();
        let v = random_vector(&mut rng, 0.03);
        let home_com = Kinematics::new(&model, &model.home_pose()).com;
        let cmd = TaskCommand {
            stance: StanceSet::ALL,
            com_position: state.base_position + r_b * home_com,
            com_velocity: v,
            swing: None,
            body_yaw: yaw,
            stance_descent: [0.0; 4],
        };
        let sol = ctrl.solve(&cmd, &state).unwrap();
        if sol.limit_activations() > 0 || sol.speed_scale < 1.0 {
            continue;
        }
        let jac = whole_body_jacobians(&kin, &r_b, StanceSet::ALL).unwrap();
        assert!(rel_err((jac.cob * sol.qdot).as_slice(), v.as_slice(), 1e-3) < 1e-9);
        let rdot: nalgebra::Matrix3<f64> =
            (0..NUM_JOINTS).map(|j| jac.rotation[j] * sol.qdot[j]).sum();
        assert!(
            rdot.norm() < 1e-9,
            "orientation already at its target: no rotation"
        );
        checked += 1;
    }
    assert!(checked > 150, "only {checked} unconstrained trials");
}

fn rng_yaw(rng: &mut impl rand::Rng) -> f64 {
    rng.random_range(-1.0..1.0)
}

#[test]
fn joint_limit_task_stops_a_joint_at_its_limit_and_keeps_the_com_task() {
    let model = Model::littledog();
    let ctrl = ControllerKind::Hybrid
        .build(&model, ControllerOptions::default())
        .unwrap();
    // Each joint in turn 0.02 rad above its lower limit; for every COM push that would drive
    // it further down if unconstrained, the limit task must hold it and push it back out.
    let lo = model.lower_limits();
    let mut found = 0;
    for j in 0..NUM_JOINTS {
        let mut q = model.home_pose();
        q[j] = lo[j] + 0.02;
        let state = standing_state(&model, q, UnitQuaternion::identity());
        let kin = Kinematics::new(&model, &q);
        let com = state.base_position + kin.com;
        for dir in [
            Vector3::x(),
            -Vector3::x(),
            Vector3::y(),
            -Vector3::y(),
            Vector3::z(),
            -Vector3::z(),
        ] {
            let cmd = TaskCommand {
                stance: StanceSet::ALL,
                com_position: com,
                com_velocity: 0.05 * dir,
                swing: None,
                body_yaw: 0.0,
                stance_descent: [0.0; 4],
            };
            let mut free_opts = ControllerOptions::default();
            free_opts.limits.position_limits = false;
            let free = ControllerKind::Hybrid.build(&model, free_opts).unwrap();
            let unconstrained = free.solve(&cmd, &state).unwrap();
            if unconstrained.qdot[j] >= 0.0 {
                continue;
            }
            let sol = ctrl.solve(&cmd, &state).unwrap();
            assert!(sol.limited[j], "joint {j} should be limited");
            // Pushed back out towards the security distance at gain·(margin − 0.02).
            let l = ControllerOptions::default().limits;
            let push = l.gain * (l.margin - 0.02);
            assert!(
                (sol.qdot[j] - push * sol.speed_scale).abs() < 1e-9,
                "{}",
                sol.qdot[j]
            );
            let jac =
                whole_body_jacobians(&kin, &nalgebra::Matrix3::identity(), StanceSet::ALL).unwrap();
            let achieved = jac.com * sol.qdot;
            assert!(
                rel_err(
                    achieved.as_slice(),
                    (sol.com_velocity * sol.speed_scale).as_slice(),
                    1e-3
                ) < 1e-9
            );
            found += 1;
        }
    }
    assert!(found >= 12, "only {found} limit cases exercised");
}

#[test]
fn speed_limits_scale_the_whole_rate_vector() {
    let model = Model::littledog();
    // Pseudo-inverses allowed rates far above the speed limits, so that the scaling acts.
    let mut opts = ControllerOptions::default();
    opts.pinv.max_joint_rate = 1e3;
    let ctrl = ControllerKind::Hybrid.build(&model, opts).unwrap();
    let mut free_opts = opts;
    free_opts.limits.speed_limits = false;
    let free = ControllerKind::Hybrid.build(&model, free_opts).unwrap();
    let q = model.home_pose();
    let state = standing_state(&model, q, UnitQuaternion::identity());
    let com = state.base_position + Kinematics::new(&model, &q).com;
    let cmd = TaskCommand {
        stance: StanceSet::ALL,
        com_position: com,
        com_velocity: Vector3::new(3.0, 1.0, 0.5),
        swing: None,
        body_yaw: 0.0,
        stance_descent: [0.0; 4],
    };
    let fast = free.solve(&cmd, &state).unwrap();
    let sol = ctrl.solve(&cmd, &state).unwrap();
    assert!(sol.speed_scale < 1.0);
    let limits = model.speed_limit_vector();
    let peak = (0..NUM_JOINTS)
        .map(|j| sol.qdot[j].abs() / limits[j])
        .fold(0.0, f64::max);
    assert!((peak - 1.0).abs() < 1e-12, "{peak}");
    assert!((sol.qdot - fast.qdot * sol.speed_scale).norm() < 1e-12);
}

#[test]
fn bad_input_is_a_clear_error() {
    let model = Model::littledog();
    let q = model.home_pose();
    let state = standing_state(&model, q, UnitQuaternion::identity());
    let base = TaskCommand {
        stance: StanceSet::ALL,
        com_position: Vector3::new(0.0, 0.0, 0.14),
        com_velocity: Vector3::zeros(),
        swing: None,
        body_yaw: 0.0,
        stance_descent: [0.0; 4],
    };
    for kind in ControllerKind::ALL {
        let ctrl = kind.build(&model, ControllerOptions::default()).unwrap();
        let mut bad = state;
        bad.q[4] = f64::NAN;
        assert!(matches!(ctrl.solve(&base, &bad), Err(Error::Invalid { what, .. }) if what == "q"));
        let two = TaskCommand {
            stance: StanceSet::from_flags([true, true, false, false]),
            ..base
        };
        assert!(matches!(ctrl.solve(&two, &state), Err(Error::Stance(_))));
        let missing_swing = TaskCommand {
            stance: StanceSet::without(Leg::HL),
            ..base
        };
        assert!(
            matches!(ctrl.solve(&missing_swing, &state), Err(Error::Invalid { what, .. }) if what == "swing")
        );
        let inf = TaskCommand {
            com_velocity: Vector3::new(f64::INFINITY, 0.0, 0.0),
            ..base
        };
        assert!(
            matches!(ctrl.solve(&inf, &state), Err(Error::Invalid { what, .. }) if what == "com_velocity")
        );
        for v in [-0.1, f64::NAN] {
            let descent = TaskCommand {
                stance_descent: [0.0, v, 0.0, 0.0],
                ..base
            };
            assert!(
                matches!(ctrl.solve(&descent, &state), Err(Error::Invalid { what, .. }) if what == "stance_descent")
            );
        }
    }
    let mut opts = ControllerOptions::default();
    opts.gains.com = -1.0;
    assert!(ControllerKind::Hybrid.build(&model, opts).is_err());
    assert!("centering".parse::<ControllerKind>().is_err());
    for kind in ControllerKind::ALL {
        assert_eq!(kind.to_string().parse::<ControllerKind>().unwrap(), kind);
    }
}

#[test]
fn kinematics_handed_in_must_be_those_of_the_measured_q() {
    let model = Model::littledog();
    let mut rng = rng(31);
    let base = TaskCommand {
        stance: StanceSet::ALL,
        com_position: Vector3::new(0.01, 0.0, 0.14),
        com_velocity: Vector3::new(0.03, 0.0, 0.0),
        swing: None,
        body_yaw: 0.0,
        stance_descent: [0.0; 4],
    };
    for kind in ControllerKind::ALL {
        let ctrl = kind.build(&model, ControllerOptions::default()).unwrap();
        for _ in 0..20 {
            let q = random_pose(&model, &mut rng, 0.2);
            let state = standing_state(&model, q, UnitQuaternion::identity());
            let kin = Kinematics::new(&model, &q);
            // Handed the kinematics of q, the controller gives what it computes on its own.
            let own = ctrl.solve(&base, &state).unwrap();
            assert_eq!(ctrl.solve_at(&base, &state, &kin).unwrap(), own);
            // Kinematics of another configuration are refused, not silently used.
            let mut other = q;
            other[7] += 1e-9;
            let stale = Kinematics::new(&model, &other);
            assert!(matches!(
                ctrl.solve_at(&base, &state, &stale),
                Err(Error::Invalid { what, .. }) if what == "kinematics"
            ));
        }
    }
}

#[test]
fn the_joint_limit_task_engages_without_a_jump() {
    // A COM push down drives joints towards their lower limits. With the joint swept from
    // 0.1 rad outside the security distance to 0.02 rad inside it, the damper engages on the
    // way. At the angle where it engages, the joint's rate is the one it had (its bound), so
    // the rates change little between two neighbouring angles: what changes is the hybrid's
    // reference, the partial IK of that leg re-solved with the joint's rate given. A task that
    // locked the joint to a rate pointing away from the limit jumped by the joint's whole rate.
    let model = Model::littledog();
    let opts = ControllerOptions::default();
    let ctrl = ControllerKind::Hybrid.build(&model, opts).unwrap();
    let lo = model.lower_limits();
    let mut engaged_somewhere = 0;
    for j in 0..NUM_JOINTS {
        let (mut jump, mut peak): (f64, f64) = (0.0, 0.0);
        let mut previous: Option<JointVector> = None;
        let mut engaged = (false, false);
        let n = 4000;
        for k in 0..=n {
            let mut q = model.home_pose();
            q[j] = lo[j] + opts.limits.margin + 0.1 - 0.12 * k as f64 / n as f64;
            let state = standing_state(&model, q, UnitQuaternion::identity());
            let kin = Kinematics::new(&model, &q);
            let cmd = TaskCommand {
                stance: StanceSet::ALL,
                com_position: state.base_position + kin.com,
                com_velocity: -0.05 * Vector3::z(),
                swing: None,
                body_yaw: 0.0,
                stance_descent: [0.0; 4],
            };
            let sol = ctrl.solve(&cmd, &state).unwrap();
            if sol.limited[j] {
                engaged.1 = true;
            } else {
                engaged.0 = true;
            }
            if let Some(p) = previous {
                jump = jump.max((sol.qdot - p).amax());
            }
            peak = peak.max(sol.qdot.amax());
            previous = Some(sol.qdot);
        }
        if engaged.0 && engaged.1 {
            engaged_somewhere += 1;
            assert!(
                jump < 0.05 * peak,
                "joint {j}: rates jump by {jump:.3} rad/s (largest rate {peak:.3})"
            );
        }
    }
    assert!(
        engaged_somewhere >= 4,
        "the damper engaged on {engaged_somewhere} joints"
    );
}

/// `stance_descent` moves that stance foot straight down in the world at its speed: the
/// extra rates (with − without), stepped through the forward kinematics of the model (not
/// its Jacobians), move the foot by R_Bᵀ(0, 0, −v)·h in the body frame, and leave the other
/// legs' rates as they were; a foot outside the stance set is ignored. Every controller, on a
/// tilted body with three feet down and the fourth swinging.
#[test]
fn stance_descent_moves_that_stance_foot_straight_down() {
    let model = Model::littledog();
    let mut rng = rng(77);
    let h = 1e-6;
    for kind in ControllerKind::ALL {
        let ctrl = kind.build(&model, ControllerOptions::default()).unwrap();
        for _ in 0..20 {
            let q = random_pose(&model, &mut rng, 0.2);
            let orientation = random_orientation(&mut rng, 0.15);
            let state = standing_state(&model, q, orientation);
            let kin = Kinematics::new(&model, &q);
            let swing_foot = state.base_position + orientation * kin.feet[Leg::HR.index()];
            let base = TaskCommand {
                stance: StanceSet::without(Leg::HR),
                com_position: state.base_position + orientation * kin.com,
                com_velocity: Vector3::new(0.02, -0.01, 0.0),
                swing: Some(SwingTarget {
                    position: swing_foot,
                    velocity: Vector3::new(0.1, 0.0, 0.05),
                }),
                body_yaw: 0.0,
                stance_descent: [0.0; 4],
            };
            let v = 0.05;
            let pressed = TaskCommand {
                stance_descent: [0.0, v, 0.0, 0.3],
                ..base
            };
            let mut free = ControllerOptions::default();
            free.limits.position_limits = false;
            free.limits.speed_limits = false;
            let ctrl_free = kind.build(&model, free).unwrap();
            let extra = ctrl_free.solve(&pressed, &state).unwrap().qdot
                - ctrl_free.solve(&base, &state).unwrap().qdot;
            let moved = Kinematics::new(&model, &(q + extra * h)).feet[Leg::FR.index()];
            let foot_rate = (moved - kin.feet[Leg::FR.index()]) / h;
            let want = orientation.inverse() * Vector3::new(0.0, 0.0, -v);
            assert!(
                (foot_rate - want).norm() < 1e-4 * v.max(want.norm()) + 1e-6,
                "{kind}: {foot_rate} against {want}"
            );
            for leg in [Leg::FL, Leg::HL, Leg::HR] {
                let j0 = leg.first_joint();
                for k in 0..3 {
                    assert!(extra[j0 + k].abs() < 1e-12, "{kind}: {leg:?} moved");
                }
            }
            // With the limits on it solves too.
            assert!(ctrl.solve(&pressed, &state).is_ok());
        }
    }
}
