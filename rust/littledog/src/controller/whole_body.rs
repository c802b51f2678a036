//! The whole-body controllers, eq. (18): the COM task first, then the swing foot, then a
//! joint-space reference q̇_ref chosen by the redundancy resolution:
//!
//! - [`Redundancy::WorkspaceCentering`]: q̇_ref = −k (q − q₀), the gradient of ‖q − q₀‖²/2
//!   towards the home pose q₀ (static redundancy resolution, paper §IV-E);
//! - [`Redundancy::Hybrid`]: q̇_ref = the single-leg IK solution, eq. (17) (dynamic redundancy
//!   resolution, the paper's proposal).
//!
//! The joint-limit task sits above eq. (18) ([`super::joint_limits`]): locked joints' columns
//! are removed from J_XMG and J_SW and their prescribed motion is subtracted from the task
//! velocities before solving.

use super::hierarchy::{nested_solve, Task};
use super::joint_limits::solve_with_limits;
use super::single_leg::SingleLegController;
use super::{
    Controller, ControllerKind, ControllerOptions, MeasuredState, Solution, StepContext,
    TaskCommand,
};
use crate::com::Matrix3x12;
use crate::error::Error;
use crate::kinematics::Kinematics;
use crate::model::{JointVector, Model, NUM_JOINTS};
use crate::whole_body::whole_body_jacobians;

/// How the whole-body controller resolves its redundancy.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Redundancy {
    /// Towards the home pose q₀.
    WorkspaceCentering,
    /// Towards the single-leg IK solution.
    Hybrid,
}

/// A whole-body RMRC controller, eq. (18).
#[derive(Clone, Debug)]
pub struct WholeBodyController {
    model: Model,
    home: JointVector,
    redundancy: Redundancy,
    single_leg: SingleLegController,
}

fn without_columns(j: &Matrix3x12, mask: &[bool; NUM_JOINTS]) -> Matrix3x12 {
    let mut out = *j;
    for (c, &m) in mask.iter().enumerate() {
        if m {
            out.column_mut(c).fill(0.0);
        }
    }
    out
}

impl WholeBodyController {
    /// A controller for `model`; fails on invalid options or model.
    pub fn new(
        model: &Model,
        options: ControllerOptions,
        redundancy: Redundancy,
    ) -> Result<Self, Error> {
        Ok(WholeBodyController {
            model: model.clone(),
            home: model.home_pose(),
            redundancy,
            single_leg: SingleLegController::new(model, options)?,
        })
    }

    /// The redundancy resolution in use.
    pub fn redundancy(&self) -> Redundancy {
        self.redundancy
    }
}

impl Controller for WholeBodyController {
    fn kind(&self) -> ControllerKind {
        match self.redundancy {
            Redundancy::WorkspaceCentering => ControllerKind::WorkspaceCentering,
            Redundancy::Hybrid => ControllerKind::Hybrid,
        }
    }

    fn options(&self) -> &ControllerOptions {
        self.single_leg.options()
    }

    fn model(&self) -> &Model {
        &self.model
    }

    fn solve_at(
        &self,
        cmd: &TaskCommand,
        state: &MeasuredState,
        kin: &Kinematics,
    ) -> Result<Solution, Error> {
        let opts = *self.options();
        let ctx = StepContext::new(&opts.gains, cmd, state, kin)?;
        let jac = whole_body_jacobians(ctx.kin, &ctx.r_b, cmd.stance)?;
        let reference = match self.redundancy {
            Redundancy::WorkspaceCentering => -opts.gains.centering * (state.q - self.home),
            Redundancy::Hybrid => self.single_leg.reference(&ctx, cmd, state),
        };
        let (qdot, limited) = solve_with_limits(&self.model, &opts.limits, &state.q, |locked| {
            let free = locked.free();
            let j_com = without_columns(&jac.com, &locked.mask);
            let com = Task {
                jacobian: &j_com,
                velocity: ctx.com_velocity - jac.com * locked.rates,
            };
            let j_swing = jac
                .swing
                .as_ref()
                .map(|(_, j)| (without_columns(j, &locked.mask), j));
            let swing = j_swing.as_ref().map(|(jf, j)| Task {
                jacobian: jf,
                velocity: ctx.swing_velocity - *j * locked.rates,
            });
            nested_solve(
                &com,
                swing.as_ref(),
                &reference.component_mul(&free),
                &opts.pinv,
            ) + locked.rates
        });
        Ok(ctx.solution(&self.model, &opts.limits, qdot, limited))
    }
}
