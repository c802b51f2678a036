//! Hierarchical task solve with nullspace projection, eqs. (6), (7) and (18):
//!
//! q̇₁ = J_low⁺ ẋ_low + (I − J_low⁺ J_low) q̇_ref,
//! q̇  = J_high⁺ ẋ_high + (I − J_high⁺ J_high) q̇₁,
//!
//! with α = 1 as in eq. (18). The projector is applied as v − J⁺(J v), never formed as a 12×12
//! matrix. With J_high of full row rank the high task is met exactly (J_high q̇ = ẋ_high), and q̇
//! is the rate closest to q̇₁ (Euclidean norm) that meets it, so the low task is met exactly
//! whenever q̇₁ already meets the high one.

use nalgebra::Vector3;

use crate::com::Matrix3x12;
use crate::model::JointVector;
use crate::pinv::{damped_solve, PinvOptions};

/// One task: its Jacobian and commanded velocity.
#[derive(Clone, Copy, Debug)]
pub struct Task<'a> {
    /// Task Jacobian (3×12).
    pub jacobian: &'a Matrix3x12,
    /// Commanded task velocity.
    pub velocity: Vector3<f64>,
}

/// q̇ = J⁺ẋ + (I − J⁺J) q̇_suggested: eq. (6) with α = 1.
pub fn project(task: &Task, suggested: &JointVector, pinv: &PinvOptions) -> JointVector {
    let residual = task.velocity - task.jacobian * suggested;
    damped_solve(task.jacobian, &residual, pinv).0 + suggested
}

/// Eq. (18): `high` (the COM) first, then `low` (the swing foot, if any), then `reference`.
pub fn nested_solve(
    high: &Task,
    low: Option<&Task>,
    reference: &JointVector,
    pinv: &PinvOptions,
) -> JointVector {
    let q1 = match low {
        Some(t) => project(t, reference, pinv),
        None => *reference,
    };
    project(high, &q1, pinv)
}
