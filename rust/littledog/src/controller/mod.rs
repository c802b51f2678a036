//! The paper's three inverse-kinematics controllers behind one trait (§III, §IV-E, §V-A):
//!
//! 1. [`SingleLegController`]: each leg solved alone, eqs. (1)–(3), with the body's velocity
//!    and orientation commanded (zero roll and pitch, a given yaw).
//! 2. [`WholeBodyController`] with [`Redundancy::WorkspaceCentering`]: eq. (18) with
//!    q̇_ref = −k(q − q₀) (static redundancy resolution).
//! 3. [`WholeBodyController`] with [`Redundancy::Hybrid`]: eq. (18) with q̇_ref the
//!    single-leg solution for the COB command, eq. (17) (dynamic redundancy resolution).
//!
//! All three take the same [`TaskCommand`] and [`MeasuredState`] and return 12 joint rates.
//! Task commands get feedback on the quantity each controller controls, ẋ_cmd = ẋ_des +
//! K(x_des − x_measured) ([`gains`]): the COB for the single-leg IK, the COM and the swing
//! foot for the whole-body controllers. The joint position limits are a top-priority velocity
//! damper and the joint speed limits scale the whole q̇ ([`joint_limits`]); the pseudo-inverses
//! are damped only as much as the speed limit needs ([`crate::pinv`]). The caller integrates q_cmd ← q_cmd + q̇ Δt
//! and the servos track q_cmd.

pub mod consistent;
pub mod gains;
pub mod hierarchy;
pub mod joint_limits;
pub mod single_leg;
pub mod stance_descent;
pub mod whole_body;

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

pub use gains::Gains;
pub use joint_limits::JointLimitOptions;
pub use single_leg::SingleLegController;
pub use whole_body::{Redundancy, WholeBodyController};

use crate::error::{ensure_finite, Error};
use crate::kinematics::Kinematics;
use crate::model::{JointVector, Leg, Model, NUM_JOINTS, NUM_LEGS};
use crate::pinv::PinvOptions;
use crate::stance::StanceSet;

/// The measured state the controllers run on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeasuredState {
    /// Joint angles, rad.
    pub q: JointVector,
    /// Body (COB) position in the world, m.
    pub base_position: Vector3<f64>,
    /// Body orientation, world from body.
    pub base_orientation: UnitQuaternion<f64>,
}

/// Desired swing-foot position and velocity, world frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SwingTarget {
    /// Desired foot-centre position, m.
    pub position: Vector3<f64>,
    /// Desired foot-centre velocity (feed-forward), m/s.
    pub velocity: Vector3<f64>,
}

/// What the controller is asked to do in one control step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TaskCommand {
    /// Feet on the ground; three or four.
    pub stance: StanceSet,
    /// Desired whole-robot COM position, world, m.
    pub com_position: Vector3<f64>,
    /// Desired COM velocity (feed-forward), world, m/s.
    pub com_velocity: Vector3<f64>,
    /// The swing foot's target; required exactly when `stance` has three feet (the fourth foot
    /// swings), absent with four.
    pub swing: Option<SwingTarget>,
    /// Desired body yaw, rad. Used where the body orientation is commanded: by the single-leg
    /// controller and by the hybrid controller's single-leg reference (roll and pitch are
    /// commanded to zero, as in the paper's §V-A).
    pub body_yaw: f64,
    /// Downward speed, m/s (world), at which each stance foot (FL, FR, HL, HR) is moved, on
    /// top of the tasks ([`stance_descent`]); zero holds it where it is, the paper's
    /// assumption. Finite and non-negative; entries of feet not in `stance` are ignored.
    pub stance_descent: [f64; NUM_LEGS],
}

/// Options shared by every controller. Defaults are documented on each field's type.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ControllerOptions {
    /// Task feedback gains.
    pub gains: Gains,
    /// Singularity-robust pseudo-inverse.
    pub pinv: PinvOptions,
    /// Joint position and speed limits.
    pub limits: JointLimitOptions,
    /// Workspace centering's favoured posture q₀, rad. Default `None`: the model's home pose
    /// (the servo home target).
    pub posture: Option<JointVector>,
    /// The whole-body controllers solve eq. (18) over the joint motions that keep the stance
    /// feet in place ([`consistent`]) instead of over all twelve joint rates. Default false
    /// (the paper's formulation, the case tables' and the committed policies'). Project
    /// option for issue 39's first suspect: eq. (18)'s minimum-norm corrections over all
    /// joints include motions the fixed feet cannot follow.
    pub consistent_motions: bool,
}

impl ControllerOptions {
    /// Fails if any option is out of its domain.
    pub fn validate(&self) -> Result<(), Error> {
        self.gains.validate()?;
        self.limits.validate()?;
        if let Some(q0) = &self.posture {
            ensure_finite("posture", q0.iter())?;
        }
        self.pinv.validate()
    }
}

/// One control step's result.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solution {
    /// Joint rates to integrate into the position command, rad/s.
    pub qdot: JointVector,
    /// Commanded COM velocity after feedback, world, m/s.
    pub com_velocity: Vector3<f64>,
    /// Commanded swing-foot velocity after feedback, world, m/s (zero without a swing foot).
    pub swing_velocity: Vector3<f64>,
    /// Joints whose position-limit task was active this step.
    pub limited: [bool; NUM_JOINTS],
    /// Factor (≤ 1) by which q̇ was scaled to respect the joint speed limits.
    pub speed_scale: f64,
}

impl Solution {
    /// Number of joints whose position-limit task was active.
    pub fn limit_activations(&self) -> usize {
        self.limited.iter().filter(|&&b| b).count()
    }
}

/// Which of the paper's three controllers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ControllerKind {
    /// Single-leg (partial) IK.
    SingleLeg,
    /// Whole-body with workspace centering.
    WorkspaceCentering,
    /// Whole-body hybrid (dynamic redundancy resolution).
    Hybrid,
}

impl ControllerKind {
    /// All three, in the paper's order.
    pub const ALL: [ControllerKind; 3] = [
        ControllerKind::SingleLeg,
        ControllerKind::WorkspaceCentering,
        ControllerKind::Hybrid,
    ];

    /// Public name: `single_leg`, `workspace_centering`, `hybrid` (what [`str::parse`] takes).
    pub fn name(self) -> &'static str {
        match self {
            ControllerKind::SingleLeg => "single_leg",
            ControllerKind::WorkspaceCentering => "workspace_centering",
            ControllerKind::Hybrid => "hybrid",
        }
    }

    /// Builds the controller for `model` with `options`.
    pub fn build(
        self,
        model: &Model,
        options: ControllerOptions,
    ) -> Result<Box<dyn Controller + Send + Sync>, Error> {
        Ok(match self {
            ControllerKind::SingleLeg => Box::new(SingleLegController::new(model, options)?),
            ControllerKind::WorkspaceCentering => Box::new(WholeBodyController::new(
                model,
                options,
                Redundancy::WorkspaceCentering,
            )?),
            ControllerKind::Hybrid => Box::new(WholeBodyController::new(
                model,
                options,
                Redundancy::Hybrid,
            )?),
        })
    }
}

/// A controller maps a task command and the measured state to 12 joint rates.
pub trait Controller {
    /// Which controller this is.
    fn kind(&self) -> ControllerKind;
    /// Its options.
    fn options(&self) -> &ControllerOptions;
    /// The robot it controls.
    fn model(&self) -> &Model;
    /// One control step with the body-frame kinematics `kin` already evaluated at `state.q`
    /// (the simulation computes them once per step: [`crate::sim::SimState::kinematics`]).
    /// Fails on non-finite input, kinematics evaluated at another `q`, a stance of fewer than
    /// three feet, a swing target that does not match the stance, or a degenerate stance.
    fn solve_at(
        &self,
        cmd: &TaskCommand,
        state: &MeasuredState,
        kin: &Kinematics,
    ) -> Result<Solution, Error>;
    /// One control step, evaluating the kinematics at `state.q`; fails as
    /// [`Controller::solve_at`].
    fn solve(&self, cmd: &TaskCommand, state: &MeasuredState) -> Result<Solution, Error> {
        ensure_finite("q", state.q.iter())?;
        self.solve_at(cmd, state, &Kinematics::new(self.model(), &state.q))
    }
}

/// Everything a controller derives from one command and state before solving.
#[derive(Clone, Debug)]
pub(crate) struct StepContext<'a> {
    pub kin: &'a Kinematics,
    pub r_b: Matrix3<f64>,
    pub swing_leg: Option<Leg>,
    /// Feedback COM velocity command, world.
    pub com_velocity: Vector3<f64>,
    /// Feedback swing velocity command, world (zero without swing).
    pub swing_velocity: Vector3<f64>,
}

impl<'a> StepContext<'a> {
    /// Validates the inputs (`kin` must be evaluated at `state.q`) and applies the task
    /// feedback.
    pub fn new(
        gains: &Gains,
        cmd: &TaskCommand,
        state: &MeasuredState,
        kin: &'a Kinematics,
    ) -> Result<StepContext<'a>, Error> {
        ensure_finite("q", state.q.iter())?;
        if kin.q != state.q {
            return Err(Error::invalid(
                "kinematics",
                "evaluated at another joint configuration than the measured q",
            ));
        }
        ensure_finite("base_position", state.base_position.iter())?;
        ensure_finite("base_orientation", state.base_orientation.coords.iter())?;
        ensure_finite("com_position", cmd.com_position.iter())?;
        ensure_finite("com_velocity", cmd.com_velocity.iter())?;
        ensure_finite("body_yaw", [cmd.body_yaw].iter())?;
        ensure_finite("stance_descent", cmd.stance_descent.iter())?;
        if cmd.stance_descent.iter().any(|&v| v < 0.0) {
            return Err(Error::invalid("stance_descent", "must be >= 0 m/s"));
        }
        cmd.stance.require_support()?;
        let swing_leg = cmd.stance.swing_leg();
        match (swing_leg, &cmd.swing) {
            (Some(_), None) => {
                return Err(Error::invalid(
                    "swing",
                    "a three-foot stance needs a swing target",
                ));
            }
            (None, Some(_)) => {
                return Err(Error::invalid(
                    "swing",
                    "a four-foot stance has no swing foot to target",
                ));
            }
            (_, Some(s)) => {
                ensure_finite("swing.position", s.position.iter())?;
                ensure_finite("swing.velocity", s.velocity.iter())?;
            }
            (None, None) => {}
        }
        let r_b = *state.base_orientation.to_rotation_matrix().matrix();
        let com_measured = state.base_position + r_b * kin.com;
        let com_velocity = cmd.com_velocity + gains.com * (cmd.com_position - com_measured);
        let swing_velocity = match (swing_leg, &cmd.swing) {
            (Some(leg), Some(s)) => {
                let measured = state.base_position + r_b * kin.feet[leg.index()];
                s.velocity + gains.swing * (s.position - measured)
            }
            _ => Vector3::zeros(),
        };
        Ok(StepContext {
            kin,
            r_b,
            swing_leg,
            com_velocity,
            swing_velocity,
        })
    }
}

impl StepContext<'_> {
    /// The step's solution from the joint rates `qdot` the task hierarchy gave (with the
    /// joints the limit task held): q̇ scaled down uniformly to the joint speed limits when
    /// they are on ([`joint_limits::speed_scale`]).
    pub fn solution(
        &self,
        model: &Model,
        limits: &JointLimitOptions,
        qdot: JointVector,
        limited: [bool; NUM_JOINTS],
    ) -> Solution {
        let scale = if limits.speed_limits {
            joint_limits::speed_scale(model, &qdot)
        } else {
            1.0
        };
        Solution {
            qdot: qdot * scale,
            com_velocity: self.com_velocity,
            swing_velocity: self.swing_velocity,
            limited,
            speed_scale: scale,
        }
    }
}

crate::names::public_names!(ControllerKind, "controller");
