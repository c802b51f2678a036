//! The two conditions the case table is run in: the paper's (stiff, near-ideal joint servos
//! and its protocol) and LittleDog's hardware servo gains (the robustness table).

use super::plan::CaseParameters;
use super::run::RunOptions;
use crate::model::Model;

/// How much stiffer (kp, kd) and stronger (torque limit) than LittleDog's the paper's
/// near-ideal servos are. Project choice: the paper's SDFast simulation had near-ideal joint
/// control. At 40× the hardware gains (kp 300 N·m/rad at the hips) the servos' static error
/// under the same load is 40× smaller, so the robot's standing sag of about 3 mm becomes under
/// 0.1 mm, and rapier's implicit motors stay stable at the 1 ms
/// substep (`littledog cases --servo-scale 10` and `40` ran every case without a solver
/// failure). The torque limit is raised with the gains so that the servo saturates at the
/// same angle error as the hardware's.
pub const PAPER_SERVO_SCALE: f64 = 40.0;

/// The conditions of a case table.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Conditions {
    /// LittleDog's hardware servo gains and the robustness protocol
    /// ([`CaseParameters::robustness`]). The default.
    #[default]
    Hardware,
    /// Near-ideal servos ([`PAPER_SERVO_SCALE`]) and the paper's protocol
    /// ([`CaseParameters::paper`]).
    Paper,
}

impl Conditions {
    /// Both, the default first.
    pub const ALL: [Conditions; 2] = [Conditions::Hardware, Conditions::Paper];

    /// Public name: `hardware` or `paper` (what [`str::parse`] takes).
    pub fn name(self) -> &'static str {
        match self {
            Conditions::Hardware => "hardware",
            Conditions::Paper => "paper",
        }
    }

    /// `model` with these conditions' servos, and `opts` with their protocol.
    pub fn apply(self, model: &Model, opts: &RunOptions) -> (Model, RunOptions) {
        let mut model = model.clone();
        let mut opts = *opts;
        match self {
            Conditions::Hardware => opts.params = CaseParameters::robustness(),
            Conditions::Paper => {
                for k in 0..model.servo.kp.len() {
                    model.servo.kp[k] *= PAPER_SERVO_SCALE;
                    model.servo.kd[k] *= PAPER_SERVO_SCALE;
                }
                model.servo.torque_limit *= PAPER_SERVO_SCALE;
                opts.params = CaseParameters::paper();
            }
        }
        (model, opts)
    }
}

crate::names::public_names!(Conditions, "conditions");
