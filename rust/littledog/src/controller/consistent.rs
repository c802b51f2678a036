//! The whole-body hierarchy solved over the joint motions that keep the stance feet where they
//! are (issue 39's first suspect; off by default, [`super::ControllerOptions::consistent_motions`]).
//!
//! The Jacobians of eqs. (8)–(16) are exact only for such motions: with three stance legs, 9
//! stance joint rates carry 6 body degrees of freedom, and a 3-dimensional remainder moves the
//! stance feet against each other, which eq. (18)'s minimum-norm corrections over all 12 joints
//! do not exclude. Here the motions are parameterised by ξ = (v_B, ω_B, q̇_swing) (body
//! velocity and angular velocity, world frame, and the swing leg's rates), mapped to q̇ by the
//! stance legs' own inverse, as the single-leg IK of eqs. (2)–(3) does: a stance foot at
//! P_G = X_B + R_B P_L stays put when R_B J_leg q̇_leg = −(v_B + ω_B × R_B P_L), so
//!
//! q̇_leg = −J_leg⁻¹ R_Bᵀ (v_B − [R_B P_L]× ω_B)
//!
//! ([`consistent_basis`], a 12×9 matrix M, q̇ = M ξ). The tasks of eq. (18) are solved in ξ, in
//! the same nested order (the limit task's locked joints first, then the COM, then the swing
//! foot, then the reference, [`ξ_ref`](consistent_solve) the least-squares ξ of the reference
//! q̇), each J replaced by J M; q̇ = M ξ then keeps every stance foot in place to first order.

use nalgebra::{DMatrix, DVector, Matrix3, SMatrix, SVector, Vector3};

use super::hierarchy::Task;
use super::joint_limits::LockedJoints;
use crate::com::Matrix3x12;
use crate::error::Error;
use crate::kinematics::Kinematics;
use crate::model::{JointVector, Leg, JOINTS_PER_LEG, NUM_JOINTS};
use crate::pinv::{damped_solve, PinvOptions};
use crate::stance::StanceSet;

/// The reduced coordinates' size: body twist (6) and the swing leg's rates (3).
pub const XI_DIM: usize = 9;

/// The consistent motions of one control step: M, 12×ξ, the joint rates of a motion
/// ξ = (v_B, ω_B, q̇_swing) that keeps the stance feet in place (module doc), and its
/// pseudo-inverse (the least-squares ξ of a joint rate), both on the stack and made once per
/// step for the limit task's re-solves.
#[derive(Clone, Copy, Debug)]
pub struct ConsistentBasis {
    /// M; the swing leg's block is the identity on ξ's last three entries, which are zero
    /// columns with four stance feet.
    pub m: SMatrix<f64, NUM_JOINTS, XI_DIM>,
    /// M⁺.
    pub m_pinv: SMatrix<f64, XI_DIM, NUM_JOINTS>,
}

/// The consistent motions of the `stance` feet at `kin` with the body at `r_b`. Fails where a
/// stance leg's Jacobian is singular.
pub fn consistent_basis(
    kin: &Kinematics,
    r_b: &Matrix3<f64>,
    stance: StanceSet,
) -> Result<ConsistentBasis, Error> {
    let mut m = SMatrix::<f64, NUM_JOINTS, XI_DIM>::zeros();
    for leg in Leg::ALL {
        let row = JOINTS_PER_LEG * leg.index();
        if !stance.contains(leg) {
            m.fixed_view_mut::<3, 3>(row, 6)
                .copy_from(&Matrix3::identity());
            continue;
        }
        let inv = kin.leg_jacobians[leg.index()]
            .try_inverse()
            .ok_or_else(|| Error::invalid("kinematics", "a stance leg is singular"))?;
        let foot = r_b * kin.feet[leg.index()];
        let a = -inv * r_b.transpose();
        m.fixed_view_mut::<3, 3>(row, 0).copy_from(&a);
        m.fixed_view_mut::<3, 3>(row, 3)
            .copy_from(&(-a * foot.cross_matrix()));
    }
    let m_pinv = m
        .pseudo_inverse(1e-12)
        .map_err(|_| Error::invalid("kinematics", "the consistent motions are degenerate"))?;
    Ok(ConsistentBasis { m, m_pinv })
}

/// ξ moved by `task` (J = the task's Jacobian times M): eq. (6) with α = 1 in ξ.
fn project_xi(
    task: &Task,
    m: &SMatrix<f64, NUM_JOINTS, XI_DIM>,
    xi: &SVector<f64, XI_DIM>,
    pinv: &PinvOptions,
) -> SVector<f64, XI_DIM> {
    let j: SMatrix<f64, 3, XI_DIM> = task.jacobian * m;
    let residual = task.velocity - j * xi;
    damped_solve(&j, &residual, pinv).0 + xi
}

/// The nested solve of eq. (18) over the consistent motions: the swing foot's task (if any),
/// then the COM's, then the locked joints' prescribed rates, each projected on the one before,
/// starting from the reference's least-squares ξ. The COM and swing tasks carry the full
/// Jacobians (no columns removed) and their full commanded velocities; the locked joints'
/// rates are set exactly in the returned q̇.
pub fn consistent_solve(
    basis: &ConsistentBasis,
    com: (&Matrix3x12, Vector3<f64>),
    swing: Option<(&Matrix3x12, Vector3<f64>)>,
    reference: &JointVector,
    locked: &LockedJoints,
    pinv: &PinvOptions,
) -> JointVector {
    let m = &basis.m;
    let mut xi = basis.m_pinv * reference;
    if let Some((j, v)) = swing {
        let task = Task {
            jacobian: j,
            velocity: v,
        };
        xi = project_xi(&task, m, &xi, pinv);
    }
    let task = Task {
        jacobian: com.0,
        velocity: com.1,
    };
    xi = project_xi(&task, m, &xi, pinv);
    let rows: Vec<usize> = (0..NUM_JOINTS).filter(|&j| locked.mask[j]).collect();
    if !rows.is_empty() {
        // The locked joints' rates, the limit task's, on top: the least change of ξ that
        // gives them.
        let jl = DMatrix::from_fn(rows.len(), XI_DIM, |r, c| m[(rows[r], c)]);
        let want = DVector::from_fn(rows.len(), |r, _| locked.rates[rows[r]]);
        let xd = DVector::from_column_slice(xi.as_slice());
        let change = jl
            .clone()
            .pseudo_inverse(1e-12)
            .expect("the pseudo-inverse of a finite matrix")
            * (want - &jl * &xd);
        xi += SVector::<f64, XI_DIM>::from_column_slice(change.as_slice());
    }
    let mut qdot = m * xi;
    for j in 0..NUM_JOINTS {
        if locked.mask[j] {
            qdot[j] = locked.rates[j];
        }
    }
    qdot
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Model;
    use nalgebra::{Rotation3, Vector6};

    /// (v_B, ω_B) that best explains the stance feet's motion under `qdot` (least squares),
    /// and the largest foot speed left over: zero for a motion that keeps them in place.
    fn stance_residual(
        kin: &Kinematics,
        r_b: &Matrix3<f64>,
        stance: StanceSet,
        qdot: &JointVector,
    ) -> f64 {
        // Each stance foot's world velocity is v + ω × (R P_L) + R J q̇_leg; solve for (v, ω)
        // making them zero, independently of the basis.
        let legs: Vec<Leg> = stance.legs().collect();
        let a = DMatrix::from_fn(3 * legs.len(), 6, |r, c| {
            let foot = r_b * kin.feet[legs[r / 3].index()];
            let block = if c < 3 {
                Matrix3::identity()
            } else {
                -foot.cross_matrix()
            };
            block[(r % 3, c % 3)]
        });
        let b = DVector::from_fn(3 * legs.len(), |r, _| {
            let l = legs[r / 3];
            let q = qdot.fixed_rows::<3>(3 * l.index()).into_owned();
            -(r_b * kin.leg_jacobians[l.index()] * q)[r % 3]
        });
        let twist = a.clone().pseudo_inverse(1e-12).unwrap() * &b;
        (a * twist - b).amax()
    }

    fn setup() -> (Model, Kinematics, Matrix3<f64>) {
        let model = Model::littledog();
        let mut q = model.home_pose();
        for (j, x) in q.iter_mut().enumerate() {
            *x += 0.05 * ((j as f64) * 1.3).sin();
        }
        let kin = Kinematics::new(&model, &q);
        let r_b = *Rotation3::from_euler_angles(0.03, -0.05, 0.2).matrix();
        (model, kin, r_b)
    }

    #[test]
    fn the_basis_keeps_the_stance_feet_in_place_and_the_whole_body_com_jacobian_is_exact_on_it() {
        let (model, kin, r_b) = setup();
        let stance = StanceSet::without(Leg::FL);
        let m = consistent_basis(&kin, &r_b, stance).unwrap().m;
        let jac = crate::whole_body::whole_body_jacobians(&kin, &r_b, stance).unwrap();
        let xi = SVector::<f64, XI_DIM>::from_column_slice(&[
            0.02, -0.01, 0.005, 0.1, -0.2, 0.05, 0.3, -0.4, 0.2,
        ]);
        let qdot = m * xi;
        let residual = stance_residual(&kin, &r_b, stance, &qdot);
        assert!(residual < 1e-10, "{residual}");
        // The COM's world velocity under the motion, from the body twist and the body-frame
        // COM's own Jacobian: v + ω × R c + R J_c q̇.
        let twist = Vector6::from_column_slice(&xi.as_slice()[..6]);
        let (v, w) = (twist.fixed_rows::<3>(0), twist.fixed_rows::<3>(3));
        let c = r_b * kin.com;
        let truth = v + w.cross(&c) + r_b * kin.com_jacobian * qdot;
        let error = (jac.com * qdot - truth).norm();
        assert!(error < 1e-9, "{error} of {}", truth.norm());
        let _ = model;
    }

    #[test]
    fn the_consistent_solve_meets_the_com_task_and_keeps_the_stance_feet_where_the_plain_one_slides(
    ) {
        let (_, kin, r_b) = setup();
        let stance = StanceSet::without(Leg::FL);
        let m = consistent_basis(&kin, &r_b, stance).unwrap();
        let jac = crate::whole_body::whole_body_jacobians(&kin, &r_b, stance).unwrap();
        let (_, j_sw) = jac.swing.unwrap();
        let v_com = Vector3::new(0.05, 0.01, 0.0);
        let v_sw = Vector3::new(0.3, 0.0, 0.2);
        let pinv = PinvOptions::default();
        let reference = JointVector::from_fn(|j, _| 0.3 * ((j as f64) * 0.7).cos());
        let locked = LockedJoints::none();
        let qdot = consistent_solve(
            &m,
            (&jac.com, v_com),
            Some((&j_sw, v_sw)),
            &reference,
            &locked,
            &pinv,
        );
        assert!(stance_residual(&kin, &r_b, stance, &qdot) < 1e-9);
        assert!((jac.com * qdot - v_com).norm() < 1e-9);
        let plain = super::super::hierarchy::nested_solve(
            &Task {
                jacobian: &jac.com,
                velocity: v_com,
            },
            Some(&Task {
                jacobian: &j_sw,
                velocity: v_sw,
            }),
            &reference,
            &pinv,
        );
        assert!(stance_residual(&kin, &r_b, stance, &plain) > 1e-3);
        // A locked joint keeps its prescribed rate exactly.
        let mut locked = LockedJoints::none();
        locked.mask[4] = true;
        locked.rates[4] = -0.1;
        let held = consistent_solve(&m, (&jac.com, v_com), None, &reference, &locked, &pinv);
        assert_eq!(held[4], -0.1);
    }
}
