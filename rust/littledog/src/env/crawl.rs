//! One crawl environment: the simulation, the gait scheduler, the controller (for the 6-D task
//! action) or direct joint targets (for the 12-D joint action), the observation, the reward and
//! the episode end. Deterministic: the same seed and actions give the same trajectory, bit for
//! bit.
//!
//! Task action, every control step Δt: the COM velocity command is a[0..3] scaled and rotated
//! from the body's heading frame to the world; the desired COM integrates it (and may lead the
//! measured COM by at most `target_lead`); during a swing the swing foot's desired position and
//! velocity are built the same way from a[3..6], during four-foot phases that part of the action
//! is ignored. The controller turns the command into q̇, integrated into the servo targets.

use std::time::Instant;

use nalgebra::{UnitQuaternion, Vector2, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::gait::{GaitScheduler, SwingEnd};
use super::observation::{write_observation, OBS_DIM};
use super::options::{ActionMode, EnvOptions};
use crate::controller::{Controller, MeasuredState, SwingTarget, TaskCommand};
use crate::error::Error;
use crate::model::{JointVector, Model, NUM_JOINTS};
use crate::sim::{SimState, Simulation};
use crate::support::{convex_hull, stability_margin};

/// Largest speed of the body before a step counts as a numerical blow-up, m/s.
const DIVERGENCE_SPEED: f64 = 50.0;
/// Largest distance of the body from the origin before a step counts as a numerical blow-up,
/// m (an episode of 20 s at 50 m/s). rapier can absorb an absurd impulse into a finite state
/// thrown kilometres away with small velocities, which the speed bound alone misses.
const DIVERGENCE_DISTANCE: f64 = 1000.0;

/// The reward of one step, term by term; `total()` is the reward.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RewardTerms {
    /// Forward progress: w · min(Δx_COM / Δt, cap).
    pub forward: f64,
    /// Alive bonus (0 on the terminating step).
    pub alive: f64,
    /// Control effort: −w · mean(a²).
    pub control: f64,
    /// Tilt: −w · tilt².
    pub tilt: f64,
    /// Stability: w · clip(margin, ±0.05 m).
    pub stability: f64,
}

impl RewardTerms {
    /// The reward: the sum of the terms, in this fixed order.
    pub fn total(&self) -> f64 {
        self.forward + self.alive + self.control + self.tilt + self.stability
    }
}

/// What one step returns besides the observation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepOutcome {
    /// The reward terms.
    pub terms: RewardTerms,
    /// The robot fell (or the simulation diverged): the episode ends.
    pub terminated: bool,
    /// The simulation or the IK blew up (non-finite or absurd values, or an IK step that could
    /// not be solved); implies `terminated`.
    pub diverged: bool,
    /// A swing ended this step, and how.
    pub swing_end: Option<SwingEnd>,
    /// Joints held by the limit task this step.
    pub limit_activations: usize,
}

/// Wall time spent in each part of [`CrawlEnv::step`], accumulated since the last reset of
/// the timings (for `littledog bench`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepTimings {
    /// Steps timed.
    pub steps: u64,
    /// In the physics engine (`Simulation::step`), s.
    pub physics: f64,
    /// In the controller (kinematics, whole-body Jacobians, pseudo-inverses), s.
    pub controller: f64,
    /// The whole step, s.
    pub total: f64,
}

/// One LittleDog crawl environment.
pub struct CrawlEnv {
    options: EnvOptions,
    model: Model,
    sim: Simulation,
    controller: Option<Box<dyn Controller + Send + Sync>>,
    gait: GaitScheduler,
    rng: ChaCha8Rng,
    q_cmd: JointVector,
    com_target: Vector3<f64>,
    swing_target: Vector3<f64>,
    yaw0: f64,
    steps: u64,
    done: bool,
    last_margin: f64,
    last_outcome: Option<StepOutcome>,
    episode_seed: u64,
    history: Vec<f64>,
    timings: StepTimings,
}

impl CrawlEnv {
    /// A new environment (call [`CrawlEnv::reset`] before stepping).
    pub fn new(options: EnvOptions) -> Result<CrawlEnv, Error> {
        options.validate()?;
        let model = Model::littledog();
        let sim = Simulation::new(&model, options.sim)?;
        let controller = match options.mode {
            ActionMode::Task(kind) => Some(kind.build(&model, options.controller)?),
            ActionMode::Joint => None,
        };
        let mut env = CrawlEnv {
            gait: GaitScheduler::new(options.gait)?,
            options,
            q_cmd: model.home_pose(),
            model,
            sim,
            controller,
            rng: ChaCha8Rng::seed_from_u64(0),
            com_target: Vector3::zeros(),
            swing_target: Vector3::zeros(),
            yaw0: 0.0,
            steps: 0,
            done: true,
            last_margin: 0.0,
            last_outcome: None,
            episode_seed: 0,
            history: Vec::new(),
            timings: StepTimings::default(),
        };
        env.reset(Some(0))?;
        env.done = true;
        Ok(env)
    }

    /// The options.
    pub fn options(&self) -> &EnvOptions {
        &self.options
    }

    /// The model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Action dimension (6 or 12).
    pub fn action_dim(&self) -> usize {
        self.options.mode.dim()
    }

    /// The simulation state.
    pub fn state(&self) -> &SimState {
        self.sim.state()
    }

    /// The gait scheduler.
    pub fn gait(&self) -> &GaitScheduler {
        &self.gait
    }

    /// Control steps since reset.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Whether the episode has ended (a step is then refused until reset).
    pub fn done(&self) -> bool {
        self.done
    }

    /// The last step's outcome (None right after reset).
    pub fn last_outcome(&self) -> Option<&StepOutcome> {
        self.last_outcome.as_ref()
    }

    /// Static stability margin of the COM over the scheduled stance feet after the last step.
    pub fn stability_margin(&self) -> f64 {
        self.last_margin
    }

    /// Starts an episode. Every episode has a seed: `seed`, or without one the next number of
    /// the generator seeded by the previous episode's seed, so a sequence of resets is
    /// reproducible from the first seed. The robot stands at the home pose plus uniform joint
    /// noise of ±`reset_noise`, level, facing +x at the origin.
    pub fn reset(&mut self, seed: Option<u64>) -> Result<(), Error> {
        let s = seed.unwrap_or_else(|| self.rng.random());
        self.rng = ChaCha8Rng::seed_from_u64(s);
        self.episode_seed = s;
        self.history.clear();
        let (lo, hi) = (self.model.lower_limits(), self.model.upper_limits());
        let noise = self.options.reset_noise;
        let home = self.model.home_pose();
        let mut q = home;
        for j in 0..q.len() {
            let d: f64 = if noise > 0.0 {
                self.rng.random_range(-noise..=noise)
            } else {
                0.0
            };
            q[j] = (home[j] + d).clamp(lo[j], hi[j]);
        }
        self.sim.reset(&q, 0.0, 0.0, 0.0)?;
        // Let the servos take the weight before the first action (not part of the episode).
        let zero = JointVector::zeros();
        for _ in 0..5 {
            self.sim.step(&q, &zero)?;
        }
        self.q_cmd = q;
        self.gait = GaitScheduler::new(self.options.gait)?;
        let s = self.sim.state();
        self.com_target = s.com;
        self.swing_target = s.feet[self.gait.leg().index()];
        self.yaw0 = 0.0;
        self.steps = 0;
        self.done = false;
        self.last_margin = self.margin();
        self.last_outcome = None;
        Ok(())
    }

    fn heading(&self) -> UnitQuaternion<f64> {
        UnitQuaternion::from_euler_angles(
            0.0,
            0.0,
            self.sim.state().base_orientation.euler_angles().2,
        )
    }

    fn margin(&self) -> f64 {
        let s = self.sim.state();
        let pts: Vec<Vector2<f64>> = self
            .gait
            .stance()
            .legs()
            .map(|l| s.feet[l.index()].xy())
            .collect();
        stability_margin(&convex_hull(&pts), &s.com.xy())
    }

    /// Moves `target` by `velocity`·Δt and keeps it within `lead` of `measured`.
    fn advance(
        target: &mut Vector3<f64>,
        velocity: &Vector3<f64>,
        measured: &Vector3<f64>,
        dt: f64,
        lead: f64,
    ) {
        *target += velocity * dt;
        let d = *target - measured;
        if d.norm() > lead {
            *target = measured + d * (lead / d.norm());
        }
    }

    /// One control step with `action` (length `action_dim()`, finite; clipped to [-1, 1]).
    /// On error (wrong length, non-finite values, episode over) nothing changes.
    pub fn step(&mut self, action: &[f64]) -> Result<StepOutcome, Error> {
        if self.done {
            return Err(Error::invalid(
                "step",
                "the episode has ended: call reset() first",
            ));
        }
        if action.len() != self.action_dim() {
            return Err(Error::invalid(
                "action",
                format!(
                    "expected {} values, got {}",
                    self.action_dim(),
                    action.len()
                ),
            ));
        }
        crate::error::ensure_finite("action", action.iter())?;
        let started = Instant::now();
        let mut physics = 0.0;
        let mut control = 0.0;
        // The clipped action, on the stack (no allocation per step).
        let mut clipped = [0.0; NUM_JOINTS];
        let a = &mut clipped[..action.len()];
        for (c, x) in a.iter_mut().zip(action) {
            *c = x.clamp(-1.0, 1.0);
        }
        let dt = self.options.sim.control_dt;
        let before = self.sim.state().clone();
        let mut limit_activations = 0;
        let mut diverged = false;
        let mut ik_failed = false;
        match self.options.mode {
            ActionMode::Joint => {
                let home = self.model.home_pose();
                let (lo, hi) = (self.model.lower_limits(), self.model.upper_limits());
                let scale = self.options.scale.joint_offset;
                let target =
                    JointVector::from_fn(|j, _| (home[j] + a[j] * scale).clamp(lo[j], hi[j]));
                self.q_cmd = target;
                let t = Instant::now();
                self.sim.step(&target, &JointVector::zeros())?;
                physics += t.elapsed().as_secs_f64();
            }
            ActionMode::Task(_) => {
                let sc = self.options.scale;
                let heading = self.heading();
                let v_com = heading
                    * Vector3::new(
                        a[0] * sc.com_velocity[0],
                        a[1] * sc.com_velocity[1],
                        a[2] * sc.com_velocity[2],
                    );
                Self::advance(
                    &mut self.com_target,
                    &v_com,
                    &before.com,
                    dt,
                    sc.target_lead,
                );
                let swing = if self.gait.swinging() {
                    let v = heading
                        * Vector3::new(
                            a[3] * sc.swing_velocity[0],
                            a[4] * sc.swing_velocity[1],
                            a[5] * sc.swing_velocity[2],
                        );
                    let measured = before.feet[self.gait.leg().index()];
                    Self::advance(&mut self.swing_target, &v, &measured, dt, sc.target_lead);
                    Some(SwingTarget {
                        position: self.swing_target,
                        velocity: v,
                    })
                } else {
                    None
                };
                let cmd = TaskCommand {
                    stance: self.gait.stance(),
                    com_position: self.com_target,
                    com_velocity: v_com,
                    swing,
                    body_yaw: self.yaw0,
                };
                let measured = MeasuredState {
                    q: before.q,
                    base_position: before.base_position,
                    base_orientation: before.base_orientation,
                };
                let controller = self
                    .controller
                    .as_ref()
                    .expect("task mode has a controller");
                let t = Instant::now();
                let solved = controller.solve(&cmd, &measured);
                control += t.elapsed().as_secs_f64();
                let t = Instant::now();
                match solved {
                    Ok(sol) => {
                        limit_activations = sol.limit_activations();
                        let (lo, hi) = (self.model.lower_limits(), self.model.upper_limits());
                        self.q_cmd = (self.q_cmd + sol.qdot * dt)
                            .zip_map(&lo, f64::max)
                            .zip_map(&hi, f64::min);
                        self.sim.step(&self.q_cmd, &sol.qdot)?;
                    }
                    Err(_) => {
                        // Only a degenerate stance (robot on its side) or singular IK fails:
                        // hold the targets, and end the episode below.
                        ik_failed = true;
                        self.sim.step(&self.q_cmd, &JointVector::zeros())?;
                    }
                }
                physics += t.elapsed().as_secs_f64();
            }
        }
        let after = self.sim.state().clone();
        // A blow-up: non-finite or absurd state, or IK that could not be solved (degenerate
        // stance or singular Jacobians).
        if after.diverged || !state_is_sane(&after) || ik_failed {
            diverged = true;
        }
        let prev_leg = self.gait.leg();
        let swing_end = self.gait.update(dt, after.contacts);
        if !self.gait.swinging() || self.gait.leg() != prev_leg || swing_end.is_some() {
            // Anchor the next swing's target at its foot.
            self.swing_target = after.feet[self.gait.leg().index()];
        }
        let fell = self.options.fall.fell(&after) || ik_failed;
        let terminated = fell || diverged;
        self.last_margin = if diverged { 0.0 } else { self.margin() };
        let w = &self.options.reward;
        let terms = if diverged {
            RewardTerms::default()
        } else {
            RewardTerms {
                forward: w.forward * ((after.com.x - before.com.x) / dt).min(w.forward_cap),
                alive: if terminated { 0.0 } else { w.alive },
                control: -w.control * a.iter().map(|x| x * x).sum::<f64>() / a.len() as f64,
                tilt: -w.tilt * after.tilt().powi(2),
                stability: w.stability * self.last_margin.clamp(-0.05, 0.05),
            }
        };
        self.steps += 1;
        self.done = terminated;
        self.history.extend_from_slice(action);
        let outcome = StepOutcome {
            terms,
            terminated,
            diverged,
            swing_end,
            limit_activations,
        };
        self.last_outcome = Some(outcome);
        self.timings.steps += 1;
        self.timings.physics += physics;
        self.timings.controller += control;
        self.timings.total += started.elapsed().as_secs_f64();
        Ok(outcome)
    }

    /// Time spent in each part of `step` since the last [`CrawlEnv::reset_timings`].
    pub fn timings(&self) -> StepTimings {
        self.timings
    }

    /// Zeroes the step timings.
    pub fn reset_timings(&mut self) {
        self.timings = StepTimings::default();
    }

    /// Pushes the body with a linear impulse (N·s, world frame) before the next step; see
    /// [`Simulation::push`]. Pushes are not recorded for pickling.
    pub fn push(&mut self, impulse: &Vector3<f64>) -> Result<(), Error> {
        if self.done {
            return Err(Error::invalid(
                "push",
                "the episode has ended: call reset() first",
            ));
        }
        self.sim.push(impulse)
    }

    /// This episode's seed and the actions taken since its reset (flattened, as given): with
    /// them [`CrawlEnv::replay`] rebuilds the exact state (used to pickle an environment).
    pub fn episode(&self) -> (u64, &[f64]) {
        (self.episode_seed, &self.history)
    }

    /// Resets with `seed` and steps through `actions` (flattened rows of `action_dim()`),
    /// reproducing bit for bit the state that [`CrawlEnv::episode`] described.
    pub fn replay(&mut self, seed: u64, actions: &[f64]) -> Result<(), Error> {
        let dim = self.action_dim();
        if actions.len() % dim != 0 {
            return Err(Error::invalid(
                "actions",
                format!("length must be a multiple of {dim}"),
            ));
        }
        self.reset(Some(seed))?;
        for row in actions.chunks(dim) {
            self.step(row)?;
        }
        Ok(())
    }

    /// Writes the observation (see [`super::observation`]) into `out` (length [`OBS_DIM`]).
    pub fn observe(&self, out: &mut [f32]) {
        assert_eq!(out.len(), OBS_DIM, "observation buffer length");
        write_observation(self.sim.state(), &self.gait, self.last_margin, out);
    }
}

/// False when the state holds a non-finite value or an absurd speed (a numerical blow-up).
fn state_is_sane(s: &SimState) -> bool {
    let finite = s.base_position.iter().all(|x| x.is_finite())
        && s.base_orientation.coords.iter().all(|x| x.is_finite())
        && s.q.iter().all(|x| x.is_finite())
        && s.qdot.iter().all(|x| x.is_finite())
        && s.base_linear_velocity.iter().all(|x| x.is_finite())
        && s.base_angular_velocity.iter().all(|x| x.is_finite());
    finite
        && s.base_position.norm() < DIVERGENCE_DISTANCE
        && s.base_linear_velocity.norm() < DIVERGENCE_SPEED
        && s.base_angular_velocity.norm() < 20.0 * DIVERGENCE_SPEED
}
