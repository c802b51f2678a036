//! Leg Jacobians and the COM Jacobian against central finite differences of the forward
//! kinematics; single-leg IK against forward kinematics.

mod common;

use common::*;
use littledog::kinematics::{leg_angles, Kinematics};
use littledog::leg::foot_position;
use littledog::leg_ik::leg_ik;
use littledog::model::{JointVector, Leg, Model, NUM_JOINTS};
use littledog::Error;
use nalgebra::Vector3;

const H: f64 = 1e-6;

#[test]
fn leg_jacobians_match_finite_differences() {
    let model = Model::littledog();
    let mut rng = rng(1);
    let mut worst: f64 = 0.0;
    for _ in 0..1000 {
        let q = random_pose(&model, &mut rng, 0.4);
        let kin = Kinematics::new(&model, &q);
        for leg in Leg::ALL {
            let p = model.leg(leg);
            let a = leg_angles(&q, leg);
            for k in 0..3 {
                let (mut plus, mut minus) = (a, a);
                plus[k] += H;
                minus[k] -= H;
                let fd = (foot_position(p, plus) - foot_position(p, minus)) / (2.0 * H);
                let col = kin.leg_jacobians[leg.index()].column(k).into_owned();
                worst = worst.max(rel_err(col.as_slice(), fd.as_slice(), 1e-3));
            }
        }
    }
    assert!(worst < 1e-7, "worst relative error {worst:e}");
}

/// The COM computed the slow way: every link's world COM summed by mass.
fn com_by_links(model: &Model, q: &JointVector) -> Vector3<f64> {
    let kin = Kinematics::new(model, q);
    let mut moment = model.body.mass * model.body.com;
    for leg in Leg::ALL {
        let p = model.leg(leg);
        let c = kin.chains[leg.index()].link_coms(p);
        moment += p.hip.mass * c[0] + p.upper.mass * c[1] + p.lower.mass * c[2];
    }
    moment / model.total_mass()
}

#[test]
fn com_jacobian_matches_finite_differences() {
    let model = Model::littledog();
    let mut rng = rng(2);
    let mut worst: f64 = 0.0;
    for _ in 0..1000 {
        let q = random_pose(&model, &mut rng, 0.4);
        let kin = Kinematics::new(&model, &q);
        assert!((kin.com - com_by_links(&model, &q)).norm() < 1e-15);
        for j in 0..NUM_JOINTS {
            let (mut plus, mut minus) = (q, q);
            plus[j] += H;
            minus[j] -= H;
            let fd = (com_by_links(&model, &plus) - com_by_links(&model, &minus)) / (2.0 * H);
            let col = kin.com_jacobian.column(j).into_owned();
            worst = worst.max(rel_err(col.as_slice(), fd.as_slice(), 1e-4));
        }
    }
    assert!(worst < 1e-6, "worst relative error {worst:e}");
}

#[test]
fn home_com_is_below_the_body_origin_and_centred() {
    let model = Model::littledog();
    let kin = Kinematics::new(&model, &model.home_pose());
    // Symmetric legs: x and y cancel; the legs' mass hangs below the hips.
    assert!(kin.com.x.abs() < 1e-12 && kin.com.y.abs() < 1e-12);
    assert!(kin.com.z < -0.003 && kin.com.z > -0.01, "{}", kin.com.z);
}

#[test]
fn leg_ik_inverts_forward_kinematics() {
    let model = Model::littledog();
    let mut rng = rng(3);
    for _ in 0..2000 {
        let q = random_pose(&model, &mut rng, 0.4);
        for leg in Leg::ALL {
            let p = model.leg(leg);
            let a = leg_angles(&q, leg);
            let target = foot_position(p, a);
            let sol = leg_ik(p, &target, Some(a)).unwrap();
            assert!((foot_position(p, sol) - target).norm() < 1e-9);
            for k in 0..3 {
                assert!((sol[k] - a[k]).abs() < 1e-7, "{leg:?} {a:?} -> {sol:?}");
            }
        }
    }
}

#[test]
fn leg_ik_errors_name_the_leg_and_reason() {
    let model = Model::littledog();
    let p = model.leg(Leg::HR);
    // Beyond the fully stretched leg.
    let far = p.hip_position + Vector3::new(0.0, -0.0236, -0.3);
    match leg_ik(p, &far, None) {
        Err(Error::OutOfReach { leg, reason }) => {
            assert_eq!(leg, "HR");
            assert!(reason.contains("reaches"), "{reason}");
        }
        other => panic!("expected OutOfReach, got {other:?}"),
    }
    // Inside the hip offset cylinder.
    let inside = p.hip_position + Vector3::new(0.02, 0.0, 0.0);
    assert!(matches!(
        leg_ik(p, &inside, None),
        Err(Error::OutOfReach { .. })
    ));
}
