//! Runs one case with one controller in the simulation and measures it.
//!
//! Loop, every control period Δt: read the simulated state, ask the controller for q̇ given the
//! plan's reference, integrate it into the servo command ([`JointCommand`]: q_cmd ← q_cmd + q̇ Δt,
//! within the joint limits and the servos' saturation lead), and step the simulation with the servos tracking q_cmd (q̇ as
//! their velocity reference). The controllers
//! see only the measured state.
//!
//! A fall ([`FallCriteria`]) ends the run. Metrics cover the measured window (or the part of it
//! run before a fall).
//!
//! [`replay_case`] runs the paper's second experiment: the servo commands a run recorded,
//! played back feed-forward (no controller, no feedback) from the same settled start, measured
//! against the same plan.

use nalgebra::{UnitQuaternion, Vector2, Vector3};

use super::plan::{Case, CaseParameters, Plan, Reference};
use crate::controller::{
    ControllerKind, ControllerOptions, MeasuredState, SwingTarget, TaskCommand,
};
use crate::error::Error;
use crate::model::{JointVector, Model, NUM_LEGS};
use crate::sim::{JointCommand, SimOptions, SimState, Simulation};
use crate::support::stance_margin;

/// When the robot counts as fallen: the same definition as the environment's termination.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FallCriteria {
    /// Body tilt (angle between body z and world z) above which it fell, rad. Default 0.7
    /// (40°; project choice: far beyond anything a controlled crawl needs).
    pub max_tilt: f64,
    /// Body origin height above the local ground ([`SimState::body_height`]) below which it
    /// fell, m. Default 0.07 (half the standing height).
    pub min_height: f64,
}

impl Default for FallCriteria {
    fn default() -> Self {
        FallCriteria {
            max_tilt: 0.7,
            min_height: 0.07,
        }
    }
}

/// Why an episode (or a case run) ended in a fall.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FallCause {
    /// The body box or a knee touched the ground.
    Contact,
    /// The body tilted beyond [`FallCriteria::max_tilt`].
    Tilt,
    /// The body sank below [`FallCriteria::min_height`] above the local ground.
    Height,
    /// The inverse kinematics could not be solved (a degenerate stance, singular Jacobians).
    Ik,
    /// The simulation blew up (non-finite or absurd values).
    Diverged,
}

impl FallCause {
    /// Public name (the Python `info["fall_cause"]`).
    pub fn name(self) -> &'static str {
        match self {
            FallCause::Contact => "contact",
            FallCause::Tilt => "tilt",
            FallCause::Height => "height",
            FallCause::Ik => "ik",
            FallCause::Diverged => "diverged",
        }
    }
}

impl FallCriteria {
    /// Whether `state` is a fall: too tilted, too low, or a non-foot part touching the ground.
    pub fn fell(&self, state: &SimState) -> bool {
        self.cause(state).is_some()
    }

    /// Which of the criteria `state` fails, if any; a contact first, then the tilt, then the
    /// height (a toppling body usually fails all three, in that order).
    pub fn cause(&self, state: &SimState) -> Option<FallCause> {
        if state.non_foot_contact {
            Some(FallCause::Contact)
        } else if state.tilt() > self.max_tilt {
            Some(FallCause::Tilt)
        } else if state.body_height() < self.min_height {
            Some(FallCause::Height)
        } else {
            None
        }
    }
}

/// Everything a case run needs besides the case and the controller.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RunOptions {
    /// Physics settings.
    pub sim: SimOptions,
    /// Controller gains and limits (the same for every controller).
    pub controller: ControllerOptions,
    /// Case sizes and durations.
    pub params: CaseParameters,
    /// Fall definition.
    pub fall: FallCriteria,
}

/// One control step of a run, for the time series.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Record {
    /// Time since the controller started, s.
    pub t: f64,
    /// In the measured window.
    pub measuring: bool,
    /// Desired and actual COM.
    pub com_desired: Vector3<f64>,
    /// Actual COM.
    pub com: Vector3<f64>,
    /// Desired swing foot (NaN without one).
    pub swing_desired: Vector3<f64>,
    /// Actual swing foot (the FR foot).
    pub swing: Vector3<f64>,
    /// ZMP (NaN when no foot pushes).
    pub zmp: Vector2<f64>,
    /// Static stability margin of the COM over the commanded stance feet, m.
    pub margin: f64,
    /// Body roll, pitch, yaw, rad.
    pub rpy: Vector3<f64>,
    /// Feet touching the ground.
    pub contacts: [bool; NUM_LEGS],
    /// Foot centres.
    pub feet: [Vector3<f64>; NUM_LEGS],
    /// Joints held by the limit task this step.
    pub limited: usize,
    /// Whether the speed limits scaled this step's rates down.
    pub speed_limited: bool,
    /// The servo command of this step: position targets, rad.
    pub q_command: JointVector,
    /// The servo command of this step: velocity reference, rad/s.
    pub qdot_command: JointVector,
}

/// The metrics of one run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Metrics {
    /// RMS error of the commanded task (COM in cases 1–2, swing foot in 3–4), m.
    pub rms_error: f64,
    /// RMS error of the COM, m.
    pub com_rms_error: f64,
    /// Whether the robot fell.
    pub fell: bool,
    /// Time of the fall since the controller started, s (NaN if none).
    pub fall_time: f64,
    /// Largest distance from the ZMP to the COM's ground projection, m.
    pub max_zmp_com_distance: f64,
    /// Smallest static stability margin, m (negative: the COM left the support polygon).
    pub min_stability_margin: f64,
    /// Largest horizontal slip of a stance foot since the controller started, m.
    pub max_slip: f64,
    /// RMS of the body's rotation away from its settled orientation, rad.
    pub body_rotation_rms: f64,
    /// Joint-limit activations: joints held by the limit task, summed over control steps.
    pub limit_activations: usize,
    /// Control steps whose rates were scaled down by the speed limits.
    pub speed_limited_steps: usize,
    /// Seconds measured (the window, or its part before a fall).
    pub measured_s: f64,
}

/// A finished run.
#[derive(Clone, Debug)]
pub struct RunResult {
    /// The case.
    pub case: Case,
    /// The controller (whose recorded commands were played back, if `replayed`).
    pub controller: ControllerKind,
    /// Whether the run played back recorded commands feed-forward instead of running the
    /// controller.
    pub replayed: bool,
    /// Its metrics.
    pub metrics: Metrics,
    /// One record per control step after the controller started.
    pub series: Vec<Record>,
}

fn task(reference: &Reference, yaw: f64) -> TaskCommand {
    TaskCommand {
        stance: reference.stance,
        com_position: reference.com.position,
        com_velocity: reference.com.velocity,
        swing: reference.swing.map(|s| SwingTarget {
            position: s.position,
            velocity: s.velocity,
        }),
        body_yaw: yaw,
        stance_descent: [0.0; 4],
    }
}

impl RunResult {
    /// The run's name in tables: the controller's, with `_replay` for a played-back run.
    pub fn label(&self) -> String {
        if self.replayed {
            format!("{}_replay", self.controller.name())
        } else {
            self.controller.name().to_string()
        }
    }
}

/// What drives a run's servos at each control step.
enum Driver<'a> {
    /// A controller, with its feedback.
    Feedback(Box<dyn crate::controller::Controller + Send + Sync>),
    /// Recorded servo commands, played back in order (the last one held after they end).
    Replay(&'a [Record]),
}

/// Runs `case` with `controller` and measures it.
pub fn run_case(
    model: &Model,
    case: Case,
    controller: ControllerKind,
    opts: &RunOptions,
) -> Result<RunResult, Error> {
    run(model, case, controller, None, opts)
}

/// Plays the servo commands of `recorded` (a run of the same case) back feed-forward in the
/// simulation of `model` and `opts`, from the same settled start, and measures the result
/// against the case's plan.
pub fn replay_case(
    model: &Model,
    recorded: &RunResult,
    opts: &RunOptions,
) -> Result<RunResult, Error> {
    run(
        model,
        recorded.case,
        recorded.controller,
        Some(&recorded.series),
        opts,
    )
}

fn run(
    model: &Model,
    case: Case,
    controller: ControllerKind,
    replay: Option<&[Record]>,
    opts: &RunOptions,
) -> Result<RunResult, Error> {
    let mut sim = Simulation::new(model, opts.sim)?;
    let home = model.home_pose();
    let mut command = JointCommand::hold(model, &home)?;
    while sim.state().time < opts.params.settle_s - 1e-9 {
        sim.step(&command)?;
    }
    let settled = sim.state().clone();
    let plan = Plan::new(case, &opts.params, &settled.com, &settled.feet);
    let driver = match replay {
        Some(records) => Driver::Replay(records),
        None => {
            // Workspace centering's favoured posture: the one the robot settled in on its
            // servos.
            let ctrl_options = ControllerOptions {
                posture: Some(settled.q),
                ..opts.controller
            };
            Driver::Feedback(controller.build(model, ctrl_options)?)
        }
    };
    let yaw0 = settled.base_orientation.euler_angles().2;
    let dt = opts.sim.control_dt;
    let steps = (plan.duration() / dt).round() as usize;
    let swing_index = super::plan::SWING_LEG.index();

    let mut series = Vec::with_capacity(steps);
    let mut fall_time = f64::NAN;
    for k in 0..steps {
        let t = k as f64 * dt;
        let reference = plan.at(t);
        let state = sim.state();
        let (limited, speed_limited) = match &driver {
            Driver::Feedback(ctrl) => {
                let measured = MeasuredState {
                    q: state.q,
                    base_position: state.base_position,
                    base_orientation: state.base_orientation,
                };
                let Ok(solution) =
                    ctrl.solve_at(&task(&reference, yaw0), &measured, &state.kinematics)
                else {
                    // Inputs are finite and the stance has three feet, so only a stance the
                    // Jacobians cannot use fails, and that arises only once the robot is
                    // falling over.
                    fall_time = t;
                    break;
                };
                command.integrate(&solution.qdot, dt, &state.q)?;
                (solution.limit_activations(), solution.speed_scale < 1.0)
            }
            Driver::Replay(records) => {
                if let Some(r) = records.get(k) {
                    command.set(&r.q_command, &r.qdot_command)?;
                } else {
                    command.stop();
                }
                (0, false)
            }
        };
        sim.step(&command)?;
        let state = sim.state();
        let next = plan.at(t + dt);
        let limits = (limited, speed_limited);
        series.push(record(t + dt, &next, state, swing_index, limits, &command));
        if opts.fall.fell(state) {
            fall_time = t + dt;
            break;
        }
    }
    let metrics = measure(&plan, &series, &settled, fall_time, dt);
    Ok(RunResult {
        case,
        controller,
        replayed: replay.is_some(),
        metrics,
        series,
    })
}

/// The record of the step that ended at `t`: the reference `next` there, the measured `state`,
/// the swing foot (`swing_index`), the limit tasks' activity (`limits`: joints position-limited,
/// whether the speed limit scaled the solution) and the servo command.
fn record(
    t: f64,
    next: &Reference,
    state: &SimState,
    swing_index: usize,
    limits: (usize, bool),
    command: &JointCommand,
) -> Record {
    let (roll, pitch, yaw) = state.base_orientation.euler_angles();
    Record {
        t,
        measuring: next.measuring,
        com_desired: next.com.position,
        com: state.com,
        swing_desired: next.swing.map_or(Vector3::repeat(f64::NAN), |s| s.position),
        swing: state.feet[swing_index],
        zmp: state.zmp.unwrap_or(Vector2::repeat(f64::NAN)),
        margin: stance_margin(next.stance, &state.feet, &state.com),
        rpy: Vector3::new(roll, pitch, yaw),
        contacts: state.contacts,
        feet: state.feet,
        limited: limits.0,
        speed_limited: limits.1,
        q_command: *command.position(),
        qdot_command: *command.velocity(),
    }
}

fn measure(plan: &Plan, series: &[Record], settled: &SimState, fall_time: f64, dt: f64) -> Metrics {
    let window: Vec<&Record> = series.iter().filter(|r| r.measuring).collect();
    let rms = |f: &dyn Fn(&Record) -> f64| {
        if window.is_empty() {
            f64::NAN
        } else {
            (window.iter().map(|r| f(r).powi(2)).sum::<f64>() / window.len() as f64).sqrt()
        }
    };
    let com_err = |r: &Record| (r.com - r.com_desired).norm();
    let swing_err = |r: &Record| (r.swing - r.swing_desired).norm();
    let rms_error = if plan.case().tracks_swing_foot() {
        rms(&swing_err)
    } else {
        rms(&com_err)
    };
    let r0_inv = settled.base_orientation.inverse();
    let rotation = |r: &Record| {
        (r0_inv * UnitQuaternion::from_euler_angles(r.rpy.x, r.rpy.y, r.rpy.z)).angle()
    };
    let max_over =
        |f: &dyn Fn(&Record) -> f64| window.iter().map(|r| f(r)).fold(f64::NAN, f64::max);
    let min_over =
        |f: &dyn Fn(&Record) -> f64| window.iter().map(|r| f(r)).fold(f64::NAN, f64::min);
    // Feet that stand throughout the measured window: all four in case 1, else all but the
    // swing foot. Slip counts from the controller's start, against the settled positions.
    let stance = plan.at(plan.measure_start()).stance;
    let max_slip = series
        .iter()
        .flat_map(|r| {
            stance
                .legs()
                .map(move |l| (r.feet[l.index()].xy() - settled.feet[l.index()].xy()).norm())
        })
        .fold(0.0, f64::max);
    Metrics {
        rms_error,
        com_rms_error: rms(&com_err),
        fell: !fall_time.is_nan(),
        fall_time,
        max_zmp_com_distance: max_over(&|r| (r.zmp - r.com.xy()).norm()),
        min_stability_margin: min_over(&|r| r.margin),
        max_slip,
        body_rotation_rms: rms(&rotation),
        limit_activations: window.iter().map(|r| r.limited).sum(),
        speed_limited_steps: window.iter().filter(|r| r.speed_limited).count(),
        measured_s: window.len() as f64 * dt,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fall_names_the_first_criterion_the_state_fails() {
        let f = FallCriteria::default();
        let standing = SimState {
            base_position: Vector3::new(0.0, 0.0, 0.14),
            ..SimState::default()
        };
        assert_eq!(f.cause(&standing), None);
        // 0.8 rad of roll (beyond 0.7), 5 cm up (below 7 cm), a knee down: each alone, then
        // together, where the contact comes first and the tilt before the height.
        let tilted = SimState {
            base_orientation: UnitQuaternion::from_euler_angles(0.8, 0.0, 0.0),
            ..standing.clone()
        };
        let low = SimState {
            base_position: Vector3::new(0.0, 0.0, 0.05),
            ..standing.clone()
        };
        let touching = SimState {
            non_foot_contact: true,
            ..standing.clone()
        };
        assert_eq!(f.cause(&tilted), Some(FallCause::Tilt));
        assert_eq!(f.cause(&low), Some(FallCause::Height));
        assert_eq!(f.cause(&touching), Some(FallCause::Contact));
        let all = SimState {
            non_foot_contact: true,
            ..SimState {
                base_position: low.base_position,
                ..tilted.clone()
            }
        };
        assert_eq!(f.cause(&all), Some(FallCause::Contact));
        let tilted_and_low = SimState {
            base_position: low.base_position,
            ..tilted
        };
        assert_eq!(f.cause(&tilted_and_low), Some(FallCause::Tilt));
        // The height is above the local ground: 5 cm above a 9 cm rock is 14 cm up in the world.
        let on_a_rock = SimState {
            base_position: Vector3::new(0.0, 0.0, 0.14),
            ground_height: 0.09,
            ..SimState::default()
        };
        assert_eq!(f.cause(&on_a_rock), Some(FallCause::Height));
        assert!(f.fell(&on_a_rock) && !f.fell(&standing));
    }
}
