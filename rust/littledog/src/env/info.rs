//! What a step reports besides the observation and the reward (the Python environments'
//! `info`): the gait's phase and the body's whereabouts, read from the environment's current
//! state. The single environment and the batch report the same [`StepInfo`].

use nalgebra::{Vector2, Vector3};

use crate::cases::FallCause;
use crate::model::{Leg, NUM_LEGS};

/// Gait and body facts of an environment's current state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepInfo {
    /// The swing foot, or the next one during a four-foot phase.
    pub swing_leg: Leg,
    /// A foot is in the air (not a four-foot phase).
    pub swinging: bool,
    /// Progress of the current phase in [0, 1].
    pub phase_progress: f64,
    /// Swings completed this episode.
    pub steps_taken: u64,
    /// Static stability margin of the COM over the scheduled stance feet, m.
    pub stability_margin: f64,
    /// Whole-robot COM, world frame, m.
    pub com_position: Vector3<f64>,
    /// Foot contact flags, FL FR HL HR.
    pub contacts: [bool; NUM_LEGS],
    /// Simulated time since reset, s.
    pub time: f64,
    /// Sum over the 12 joints of |torque × joint rate|, W.
    pub mechanical_power: f64,
    /// Foot centres, world frame, m.
    pub feet: [Vector3<f64>; NUM_LEGS],
    /// How far each foot slipped in the last step at its ground contact (horizontally, the
    /// ball's rolling left out: [`crate::sim::SimState::foot_slip`]), m; meaningful for a foot
    /// on the ground before and after the step, 0 after a reset.
    pub foot_slip: [f64; NUM_LEGS],
    /// Joints held by the limit task in the last step (0 after a reset).
    pub limit_activations: usize,
    /// The last step blew up (false after a reset).
    pub diverged: bool,
    /// Why the last step ended the episode (`None` while it goes on, and after a reset).
    pub fall_cause: Option<FallCause>,
    /// The ground spot (world x, y, m) the swing foot aims at, chosen by the foothold search
    /// (`ReferenceSwing::foothold_search`, on a terrain) at the swing's first command, the step
    /// after the one whose gait update lifted the foot; `None` without a search, in a
    /// four-foot phase, on that first step, and from the step the swing ends.
    pub swing_foothold: Option<Vector2<f64>>,
}

impl Default for StepInfo {
    fn default() -> Self {
        StepInfo {
            swing_leg: Leg::FL,
            swinging: false,
            phase_progress: 0.0,
            steps_taken: 0,
            stability_margin: 0.0,
            com_position: Vector3::zeros(),
            contacts: [false; NUM_LEGS],
            time: 0.0,
            mechanical_power: 0.0,
            feet: [Vector3::zeros(); NUM_LEGS],
            foot_slip: [0.0; NUM_LEGS],
            limit_activations: 0,
            diverged: false,
            fall_cause: None,
            swing_foothold: None,
        }
    }
}

impl StepInfo {
    /// The keys of the Python `info` dict these fields fill (`com_position`'s x is also given
    /// as `x_position`, as Gymnasium's MuJoCo environments do; `swing_foothold` as its x, y,
    /// zeros for `None`, and whether it is `Some` as `swing_foothold_chosen`: an info value
    /// must equal itself, for Gymnasium's determinism check, which NaN does not).
    pub const NAMES: [&'static str; 17] = [
        "swing_leg",
        "swinging",
        "phase_progress",
        "steps_taken",
        "stability_margin",
        "com_position",
        "x_position",
        "contacts",
        "time",
        "mechanical_power",
        "feet",
        "foot_slip",
        "limit_activations",
        "diverged",
        "fall_cause",
        "swing_foothold",
        "swing_foothold_chosen",
    ];
}
