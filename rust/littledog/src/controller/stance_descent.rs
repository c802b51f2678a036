//! Stance feet put back on the ground: the joint rates that move a stance foot straight down
//! at [`super::TaskCommand::stance_descent`], added to a controller's solution.
//!
//! The paper's Jacobians assume that stance feet do not move (§IV), so the controllers hold a
//! stance foot where it is, on the ground or not: a foot the body's roll lifted stays up, and
//! the body can tip over the two feet left. A foot with a descent speed v gets, on top of the
//! solution, its leg's rates for the body-frame foot velocity R_Bᵀ(0, 0, −v), eq. (3) with
//! the damped inverse of [`crate::pinv`]: with the body still, the foot goes down at v in the
//! world. Added after the task hierarchy rather than as one of its tasks because the
//! hierarchy's COM Jacobian J_XMG (eq. 14) reads a stance leg's extension as the body rising
//! on that foot and its projection cancelled most of a descent put in the reference
//! (`docs/presets.md`). A foot without a contact bears no weight, so its leg's
//! extra rates move that foot and nothing else until it lands.

use nalgebra::Vector3;

use super::{StepContext, TaskCommand};
use crate::model::{JointVector, Leg, JOINTS_PER_LEG};
use crate::pinv::{damped_solve, PinvOptions};

/// `qdot` plus the rates that move each stance foot of `cmd` with a positive descent speed
/// straight down at that speed (module doc).
pub(crate) fn add_stance_descent(
    ctx: &StepContext,
    cmd: &TaskCommand,
    mut qdot: JointVector,
    pinv: &PinvOptions,
) -> JointVector {
    for leg in Leg::ALL {
        let i = leg.index();
        let v = cmd.stance_descent[i];
        if v > 0.0 && cmd.stance.contains(leg) {
            let pdot = ctx.r_b.transpose() * Vector3::new(0.0, 0.0, -v);
            let (rates, _) = damped_solve(&ctx.kin.leg_jacobians[i], &pdot, pinv);
            let j0 = leg.first_joint();
            for k in 0..JOINTS_PER_LEG {
                qdot[j0 + k] += rates[k];
            }
        }
    }
    qdot
}
