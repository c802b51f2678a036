//! The whole-body controllers, eq. (18): the COM task first, then the swing foot, then a
//! joint-space reference q̇_ref chosen by the redundancy resolution:
//!
//! - [`Redundancy::WorkspaceCentering`]: q̇_ref = −k (q − q₀), down the gradient of the
//!   potential ‖q − q₀‖ towards a favoured posture q₀ (static redundancy resolution, paper
//!   §IV-E). Reading: the gradient of ½k‖q − q₀‖², which has the same minimum; the norm's own
//!   gradient has unit length everywhere and no value at q₀, so a rate along it would chatter
//!   about the posture. q₀ is [`super::ControllerOptions::posture`] (default the servo home
//!   target; the case runs pass the posture the robot settled in, which on its servos is not
//!   the home target, so that a robot at rest is not driven against its fixed feet);
//! - [`Redundancy::Hybrid`]: q̇_ref = the single-leg IK solution for the COB command, eq. (17)
//!   (dynamic redundancy resolution, the paper's proposal): the partial IK moving the body at
//!   the COM stage's command ẋ_cmd = ẋ_des + K_M (x_des − x_M), so that the reference moves the
//!   body as the COM is to move and eq. (18)'s COM stage corrects only the difference between
//!   the COB's motion and the COM's. Two other readings were tried (`littledog cases`, the
//!   default physics) and not kept: the partial IK's own COB feedback (the COM target less the
//!   home pose's COM offset: with a foot lifted that is not where the COB must be for the COM
//!   to be on target, so the reference keeps asking for a body velocity the COM stage must
//!   cancel, and the hybrid fell in case 2 at 5.3 s), and the feed-forward ẋ_des alone (the
//!   feedback then comes only through the COM stage's minimum-norm correction, which does not
//!   keep the stance feet in place: 16 mm of slip in case 1 and a fall in case 2 at 8.5 s).
//!
//! With [`super::ControllerOptions::consistent_motions`] the same tasks are solved over the
//! joint motions that keep the stance feet in place ([`super::consistent`]).
//!
//! The joint-limit task sits above eq. (18) ([`super::joint_limits`]): locked joints' columns
//! are removed from J_XMG and J_SW and their prescribed motion is subtracted from the task
//! velocities before solving. The reference is computed under the same locks (the hybrid's is
//! the partial IK with the locked joints' rates given, so that each leg's other joints still
//! keep its stance foot in place), and its locked entries are the locked rates, which the
//! nested solve leaves unchanged.

use super::consistent::{consistent_basis, consistent_solve};
use super::hierarchy::{nested_solve, Task};
use super::joint_limits::{solve_with_limits, LockedJoints};
use super::single_leg::SingleLegController;
use super::stance_descent::add_stance_descent;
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
    /// Towards the favoured posture q₀.
    WorkspaceCentering,
    /// Towards the single-leg IK solution.
    Hybrid,
}

/// A whole-body RMRC controller, eq. (18).
#[derive(Clone, Debug)]
pub struct WholeBodyController {
    model: Model,
    /// q₀, workspace centering's favoured posture.
    posture: JointVector,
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
            posture: options.posture.unwrap_or_else(|| model.home_pose()),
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
        let foot_rates = match self.redundancy {
            Redundancy::Hybrid => {
                Some(
                    self.single_leg
                        .foot_rates(&ctx, cmd, state, &ctx.com_velocity),
                )
            }
            Redundancy::WorkspaceCentering => None,
        };
        let centering = -opts.gains.centering * (state.q - self.posture);
        let reference = |locked: &LockedJoints| match &foot_rates {
            Some(pdot) => SingleLegController::leg_rates(&ctx, pdot, locked, &opts),
            None => JointVector::from_fn(|j, _| {
                if locked.mask[j] {
                    locked.rates[j]
                } else {
                    centering[j]
                }
            }),
        };
        let basis = opts
            .consistent_motions
            .then(|| consistent_basis(ctx.kin, &ctx.r_b, cmd.stance))
            .transpose()?;
        let (qdot, limited) = solve_with_limits(&self.model, &opts.limits, &state.q, |locked| {
            if let Some(m) = &basis {
                // Over the motions that keep the stance feet in place (module doc of
                // `consistent`), the locked joints' rates set on top.
                let swing = jac.swing.as_ref().map(|(_, j)| (j, ctx.swing_velocity));
                let com = (&jac.com, ctx.com_velocity);
                return consistent_solve(m, com, swing, &reference(locked), locked, &opts.pinv);
            }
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
            // The locked columns are zero, so the solve leaves the reference's locked entries
            // (the locked rates) as they are.
            nested_solve(&com, swing.as_ref(), &reference(locked), &opts.pinv)
        });
        let qdot = add_stance_descent(&ctx, cmd, qdot, &opts.pinv);
        Ok(ctx.solution(&self.model, &opts.limits, qdot, limited))
    }
}
