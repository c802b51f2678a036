//! The whole-body Jacobians against the property of docs/DESIGN.md §2 and against a second,
//! literal evaluation of the paper's eqs. (8)–(16) with dense matrices and SVD
//! pseudo-inverses.
//!
//! Property: pick a body twist (v, ω) and swing-leg joint rates; give each stance leg the rates
//! that keep its foot fixed, q̇_i = J_leg,i⁻¹ R_Bᵀ(−v − ω × R_B P_L,i). Then J_XB q̇ = v,
//! Σ_j J_RB,j q̇_j = [ω]× R_B, and J_XMG q̇, J_SW q̇ equal central finite differences of the
//! actual motion X_B + v t, exp([ω]× t) R_B, q + q̇ t.

mod common;

use common::*;
use littledog::kinematics::Kinematics;
use littledog::model::{JointVector, Leg, Model, NUM_JOINTS};
use littledog::{whole_body_jacobians, Error, StanceSet};
use nalgebra::{DMatrix, Matrix3, UnitQuaternion, Vector3};

const POSES: usize = 1000;
const H: f64 = 1e-5;

fn stance_sets() -> Vec<StanceSet> {
    let mut sets = vec![StanceSet::ALL];
    sets.extend(Leg::ALL.map(StanceSet::without));
    sets
}

fn skew(w: &Vector3<f64>) -> Matrix3<f64> {
    w.cross_matrix()
}

/// A consistent motion: joint rates with the body twist they produce.
struct Motion<'a> {
    model: &'a Model,
    q: JointVector,
    qdot: JointVector,
    x_b: Vector3<f64>,
    r_b: UnitQuaternion<f64>,
    v: Vector3<f64>,
    w: Vector3<f64>,
}

impl Motion<'_> {
    /// World COM and feet at time t: X_B + v t, exp([ω]× t) R_B, q + q̇ t.
    fn at(&self, t: f64) -> (Vector3<f64>, [Vector3<f64>; 4]) {
        let kin = Kinematics::new(self.model, &(self.q + self.qdot * t));
        let r = UnitQuaternion::from_scaled_axis(self.w * t) * self.r_b;
        let x = self.x_b + self.v * t;
        (x + r * kin.com, kin.feet.map(|p| x + r * p))
    }
}

#[test]
fn consistent_motions_are_predicted_to_rounding() {
    let model = Model::littledog();
    let mut rng = rng(10);
    let mut worst = [0.0f64; 5];
    for stance in stance_sets() {
        for _ in 0..POSES {
            let q = random_pose(&model, &mut rng, 0.4);
            let orientation = random_orientation(&mut rng, 0.3);
            let r_b = *orientation.to_rotation_matrix().matrix();
            let x_b = Vector3::new(0.0, 0.0, 0.15) + random_vector(&mut rng, 0.5);
            let kin = Kinematics::new(&model, &q);
            let jac = whole_body_jacobians(&kin, &r_b, stance).unwrap();

            let v = random_vector(&mut rng, 0.1);
            let w = random_vector(&mut rng, 0.5);
            let mut qdot = random_rates(&mut rng, 1.0); // swing leg keeps these
            for leg in stance.legs() {
                let i = leg.index();
                let foot_rate = r_b.transpose() * (-v - w.cross(&(r_b * kin.feet[i])));
                let rates = kin.leg_jacobians[i].try_inverse().unwrap() * foot_rate;
                qdot.fixed_rows_mut::<3>(leg.first_joint())
                    .copy_from(&rates);
            }

            // COB, eq. (10).
            worst[0] = worst[0].max(rel_err((jac.cob * qdot).as_slice(), v.as_slice(), 1e-3));
            // Rotation, eq. (12): the product is [ω]× R_B, and skew after multiplying by R_Bᵀ.
            let rdot: Matrix3<f64> = (0..NUM_JOINTS).map(|j| jac.rotation[j] * qdot[j]).sum();
            let expected = skew(&w) * r_b;
            worst[1] = worst[1].max(rel_err(rdot.as_slice(), expected.as_slice(), 1e-3));
            let s = rdot * r_b.transpose();
            worst[2] = worst[2].max((s + s.transpose()).norm() / s.norm().max(1e-3));

            // COM and swing foot, eqs. (14) and (16), against finite differences.
            let motion = Motion {
                model: &model,
                q,
                qdot,
                x_b,
                r_b: orientation,
                v,
                w,
            };
            let (com_p, feet_p) = motion.at(H);
            let (com_m, feet_m) = motion.at(-H);
            let com_fd = (com_p - com_m) / (2.0 * H);
            worst[3] = worst[3].max(rel_err(
                (jac.com * qdot).as_slice(),
                com_fd.as_slice(),
                1e-3,
            ));
            for leg in stance.legs() {
                // The test's motion really keeps the stance feet fixed.
                let i = leg.index();
                assert!(((feet_p[i] - feet_m[i]) / (2.0 * H)).norm() < 1e-8);
            }
            match (stance.swing_leg(), &jac.swing) {
                (Some(sw), Some((leg, jsw))) => {
                    assert_eq!(sw, *leg);
                    let i = sw.index();
                    let fd = (feet_p[i] - feet_m[i]) / (2.0 * H);
                    worst[4] = worst[4].max(rel_err((jsw * qdot).as_slice(), fd.as_slice(), 1e-3));
                }
                (None, None) => {}
                other => panic!("swing Jacobian mismatch: {other:?}"),
            }
        }
    }
    let names = ["cob", "rotation", "rotation skewness", "com", "swing"];
    for (n, e) in names.iter().zip(worst) {
        eprintln!("{n}: worst relative error {e:e} over {POSES} poses x 5 stance sets");
        assert!(e < 1e-6, "{n}: worst relative error {e:e}");
    }
}

/// Eqs. (8)–(16) literally: dense ∂L/∂X_B (n×3), ∂L/∂P_L (n×12), ∂P_L/∂q (12×12), SVD
/// pseudo-inverses.
/// (J_XB, [J_RB,j], J_XMG, J_SW) as dense matrices.
type Dense = (
    DMatrix<f64>,
    Vec<DMatrix<f64>>,
    DMatrix<f64>,
    Option<DMatrix<f64>>,
);

fn literal(kin: &Kinematics, r_b: &Matrix3<f64>, stance: StanceSet) -> Dense {
    let legs: Vec<Leg> = stance.legs().collect();
    let n = legs.len();
    let mut dl_dxb = DMatrix::zeros(n, 3);
    let mut dl_dpl = DMatrix::zeros(n, 12);
    let mut dpl_dq = DMatrix::zeros(12, 12);
    let mut pl = DMatrix::zeros(3, n);
    for leg in Leg::ALL {
        let i = leg.index();
        dpl_dq
            .view_mut((3 * i, 3 * i), (3, 3))
            .copy_from(&kin.leg_jacobians[i]);
    }
    let x_b = Vector3::new(0.3, -0.2, 0.17); // arbitrary: the result must not depend on it
    for (row, leg) in legs.iter().enumerate() {
        let i = leg.index();
        let p_l = kin.feet[i];
        let p_g = x_b + r_b * p_l;
        let d = x_b - p_g;
        dl_dxb.row_mut(row).copy_from(&(d / d.norm()).transpose());
        dl_dpl
            .view_mut((row, 3 * i), (1, 3))
            .copy_from(&(p_l / p_l.norm()).transpose());
        pl.column_mut(row).copy_from(&p_l);
    }
    let cob = dl_dxb.pseudo_inverse(1e-14).unwrap() * &dl_dpl * &dpl_dq;
    let pl_pinv = pl.clone().pseudo_inverse(1e-14).unwrap();
    let r = DMatrix::from_column_slice(3, 3, r_b.as_slice());
    let mut rotation = Vec::new();
    for j in 0..NUM_JOINTS {
        let dxbn = DMatrix::from_fn(3, n, |a, _| cob[(a, j)]);
        let mut dpl_dqj = DMatrix::zeros(3, n);
        for (col, leg) in legs.iter().enumerate() {
            for a in 0..3 {
                dpl_dqj[(a, col)] = dpl_dq[(3 * leg.index() + a, j)];
            }
        }
        rotation.push(-(dxbn + &r * dpl_dqj) * &pl_pinv);
    }
    let column = |j: usize, local: &DMatrix<f64>, point: &Vector3<f64>| {
        let pt = DMatrix::from_column_slice(3, 1, point.as_slice());
        cob.column(j) + &r * local.column(j) + &rotation[j] * pt
    };
    let dcom = DMatrix::from_column_slice(3, 12, kin.com_jacobian.as_slice());
    let com = DMatrix::from_fn(3, 12, |a, j| column(j, &dcom, &kin.com)[a]);
    let swing = stance.swing_leg().map(|sw| {
        let i = sw.index();
        let mut dsw = DMatrix::zeros(3, 12);
        dsw.view_mut((0, 3 * i), (3, 3))
            .copy_from(&kin.leg_jacobians[i]);
        DMatrix::from_fn(3, 12, |a, j| column(j, &dsw, &kin.feet[i])[a])
    });
    (cob, rotation, com, swing)
}

#[test]
fn closed_form_matches_literal_dense_equations() {
    let model = Model::littledog();
    let mut rng = rng(11);
    let mut worst: f64 = 0.0;
    for stance in stance_sets() {
        for _ in 0..200 {
            let q = random_pose(&model, &mut rng, 0.4);
            let r_b = *random_orientation(&mut rng, 0.3)
                .to_rotation_matrix()
                .matrix();
            let kin = Kinematics::new(&model, &q);
            let jac = whole_body_jacobians(&kin, &r_b, stance).unwrap();
            let (cob, rotation, com, swing) = literal(&kin, &r_b, stance);
            worst = worst.max(rel_err(jac.cob.as_slice(), cob.as_slice(), 1e-3));
            for j in 0..NUM_JOINTS {
                worst = worst.max(rel_err(
                    jac.rotation[j].as_slice(),
                    rotation[j].as_slice(),
                    1e-3,
                ));
            }
            worst = worst.max(rel_err(jac.com.as_slice(), com.as_slice(), 1e-3));
            if let (Some((_, a)), Some(b)) = (&jac.swing, &swing) {
                worst = worst.max(rel_err(a.as_slice(), b.as_slice(), 1e-3));
            }
        }
    }
    eprintln!("closed form vs literal: worst relative difference {worst:e}");
    assert!(worst < 1e-8, "worst relative difference {worst:e}");
}

#[test]
fn swing_leg_joints_do_not_move_the_body() {
    let model = Model::littledog();
    let kin = Kinematics::new(&model, &model.home_pose());
    let jac =
        whole_body_jacobians(&kin, &Matrix3::identity(), StanceSet::without(Leg::FR)).unwrap();
    for j in 3..6 {
        assert_eq!(jac.cob.column(j).norm(), 0.0);
        assert_eq!(jac.rotation[j].norm(), 0.0);
    }
}

#[test]
fn fewer_than_three_feet_or_degenerate_stance_is_an_error() {
    let model = Model::littledog();
    let kin = Kinematics::new(&model, &model.home_pose());
    let two = StanceSet::from_flags([true, false, false, true]);
    match whole_body_jacobians(&kin, &Matrix3::identity(), two) {
        Err(Error::Stance(msg)) => assert!(msg.contains("at least 3"), "{msg}"),
        other => panic!("{other:?}"),
    }
    // Feet in the body's own plane (z = 0): the foot vectors do not span 3-D.
    let mut flat = kin.clone();
    for f in flat.feet.iter_mut() {
        f.z = 0.0;
    }
    assert!(matches!(
        whole_body_jacobians(&flat, &Matrix3::identity(), StanceSet::ALL),
        Err(Error::Stance(_))
    ));
    // Three feet on one line through the body: the COB is undetermined.
    let mut line = kin.clone();
    line.feet[0] = Vector3::new(0.1, 0.0, -0.1);
    line.feet[1] = Vector3::new(-0.1, 0.0, 0.1);
    line.feet[2] = Vector3::new(0.2, 0.0, -0.2);
    assert!(matches!(
        whole_body_jacobians(&line, &Matrix3::identity(), StanceSet::without(Leg::HR)),
        Err(Error::Stance(_))
    ));
}
