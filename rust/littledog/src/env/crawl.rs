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

use nalgebra::{UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::info::StepInfo;
use super::observation::{write_observation, OBS_BOUND};
use super::options::{ActionMode, EnvOptions};
#[cfg(feature = "profile")]
use super::profile::StepTimings;
use super::profile::{Phase, Stopwatch};
use super::randomization::{observation_noise_scale, RANDOMIZATION_STREAM};
use super::reward::{RewardTerms, StepFacts};
use crate::cases::FallCause;
use crate::controller::{Controller, MeasuredState, SwingTarget, TaskCommand};
use crate::error::Error;
use crate::gait::{GaitScheduler, ReferenceCrawl, Situation, SwingEnd};
use crate::model::{JointVector, Model, NUM_JOINTS, NUM_LEGS};
use crate::sim::{JointCommand, PhysicsVariation, SimState, Simulation};
use crate::stance::StanceSet;
use crate::support::stance_margin;

/// Largest speed of the body before a step counts as a numerical blow-up, m/s.
const DIVERGENCE_SPEED: f64 = 50.0;
/// Largest distance of the body from the origin before a step counts as a numerical blow-up,
/// m (an episode of 20 s at 50 m/s). rapier can absorb an absurd impulse into a finite state
/// thrown kilometres away with small velocities, which the speed bound alone misses.
const DIVERGENCE_DISTANCE: f64 = 1000.0;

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
    /// Why the episode ended, when it did (`terminated`).
    pub fall: Option<FallCause>,
    /// A swing ended this step, and how.
    pub swing_end: Option<SwingEnd>,
    /// Joints held by the limit task this step.
    pub limit_activations: usize,
}

/// What the reward compares the state after a step with.
struct Before {
    com: Vector3<f64>,
    contacts: [bool; NUM_LEGS],
}

impl Before {
    fn of(s: &SimState) -> Before {
        Before {
            com: s.com,
            contacts: s.contacts,
        }
    }
}

/// What the action did before the physics step: how many joints the limit task held, and
/// whether the IK could not be solved (the targets are then held and the episode ends).
#[derive(Clone, Copy, Debug, Default)]
struct Actuation {
    limit_activations: usize,
    ik_failed: bool,
}

/// One LittleDog crawl environment.
pub struct CrawlEnv {
    options: EnvOptions,
    model: Model,
    sim: Simulation,
    controller: Option<Box<dyn Controller + Send + Sync>>,
    gait: GaitScheduler,
    rng: ChaCha8Rng,
    command: JointCommand,
    com_target: Vector3<f64>,
    swing_target: Vector3<f64>,
    yaw0: f64,
    steps: u64,
    done: bool,
    last_margin: f64,
    /// The reference crawl the task action adds to, and its state.
    reference: ReferenceCrawl,
    last_outcome: Option<StepOutcome>,
    episode_seed: u64,
    /// The terrain difficulty this episode's board was made with.
    episode_difficulty: f64,
    history: Vec<f64>,
    /// Domain randomisation's draws ([`super::randomization`]): its random stream, the
    /// action waiting one step (latency), the time of the next push, and the noise on the
    /// current observation.
    randomization: RandomizationState,
    #[cfg(feature = "profile")]
    timings: StepTimings,
}

/// What domain randomisation keeps between steps.
struct RandomizationState {
    rng: ChaCha8Rng,
    delayed_action: [f64; NUM_JOINTS],
    next_push: f64,
    noise: Vec<f32>,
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
        let reference = ReferenceCrawl::new(&model, options.gait);
        let mut env = CrawlEnv {
            gait: GaitScheduler::new(options.gait)?,
            options,
            command: JointCommand::hold(&model, &model.home_pose())?,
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
            reference,
            last_outcome: None,
            episode_seed: 0,
            episode_difficulty: options.terrain.difficulty,
            history: Vec::new(),
            randomization: RandomizationState {
                rng: ChaCha8Rng::seed_from_u64(0),
                delayed_action: [0.0; NUM_JOINTS],
                next_push: f64::INFINITY,
                noise: Vec::new(),
            },
            #[cfg(feature = "profile")]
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

    /// Observation length ([`EnvOptions::obs_dim`]).
    pub fn obs_dim(&self) -> usize {
        self.options.obs_dim()
    }

    /// The ground's height at (x, y), m (0 on the flat ground).
    pub fn ground_height(&self, x: f64, y: f64) -> f64 {
        self.sim.ground_height(x, y)
    }

    /// This episode's terrain (`None` on the flat ground).
    pub fn terrain(&self) -> Option<&crate::terrain::HeightMap> {
        self.sim.terrain()
    }

    /// The terrain difficulty of this episode's board (the options' may have changed since its
    /// reset: [`CrawlEnv::set_terrain_difficulty`]).
    pub fn episode_terrain_difficulty(&self) -> f64 {
        self.episode_difficulty
    }

    /// Sets the terrain's difficulty from the next reset on (a curriculum's level); fails,
    /// changing nothing, outside [0, 1].
    pub fn set_terrain_difficulty(&mut self, difficulty: f64) -> Result<(), Error> {
        crate::terrain::boards::validate_difficulty(difficulty)?;
        self.options.terrain.difficulty = difficulty;
        Ok(())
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

    /// The gait and body facts of the current state (the Python `info`).
    pub fn info(&self) -> StepInfo {
        let s = self.sim.state();
        let last = self.last_outcome.as_ref();
        StepInfo {
            swing_leg: self.gait.leg(),
            swinging: self.gait.swinging(),
            phase_progress: self.gait.progress(),
            steps_taken: self.gait.steps_taken(),
            stability_margin: self.last_margin,
            com_position: s.com,
            contacts: s.contacts,
            time: s.time,
            mechanical_power: s
                .torques
                .iter()
                .zip(s.qdot.iter())
                .map(|(t, w)| (t * w).abs())
                .sum(),
            feet: s.feet,
            foot_slip: s.foot_slip,
            limit_activations: last.map_or(0, |o| o.limit_activations),
            diverged: last.is_some_and(|o| o.diverged),
            fall_cause: last.and_then(|o| o.fall),
            swing_foothold: self.reference.swing_foothold(),
        }
    }

    /// Starts an episode. Every episode has a seed: `seed`, or without one the next number of
    /// the generator seeded by the previous episode's seed, so a sequence of resets is
    /// reproducible from the first seed. The robot stands at the home pose plus uniform joint
    /// noise of ±`reset_noise_scale`, level, facing +x at the origin; on a terrain, on the
    /// flat start pad of the episode's board, generated from the same seed.
    pub fn reset(&mut self, seed: Option<u64>) -> Result<(), Error> {
        let s = seed.unwrap_or_else(|| self.rng.random());
        let board = self.options.terrain.board(s)?;
        self.sim.set_terrain(board.map(std::sync::Arc::new));
        self.episode_difficulty = self.options.terrain.difficulty;
        let dr = self.options.randomization;
        if dr.any() {
            let r = &mut self.randomization;
            r.rng = ChaCha8Rng::seed_from_u64(s);
            r.rng.set_stream(RANDOMIZATION_STREAM);
            self.sim.set_variation(dr.draw_physics(&mut r.rng))?;
            r.delayed_action = [0.0; NUM_JOINTS];
            r.next_push = if dr.push_impulse > 0.0 {
                dr.draw_push_delay(&mut r.rng)
            } else {
                f64::INFINITY
            };
        } else {
            self.sim.set_variation(PhysicsVariation::default())?;
        }
        self.rng = ChaCha8Rng::seed_from_u64(s);
        self.episode_seed = s;
        self.history.clear();
        let (lo, hi) = (self.model.lower_limits(), self.model.upper_limits());
        let noise = self.options.reset_noise_scale;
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
        self.command = JointCommand::hold(&self.model, &q)?;
        for _ in 0..5 {
            self.sim.step(&self.command)?;
        }
        self.gait = GaitScheduler::new(self.options.gait)?;
        let s = self.sim.state();
        self.com_target = s.com;
        self.swing_target = s.feet[self.gait.leg().index()];
        self.reference.reset();
        self.yaw0 = 0.0;
        self.steps = 0;
        self.done = false;
        self.last_margin = self.margin();
        self.last_outcome = None;
        self.draw_observation_noise();
        Ok(())
    }

    /// Draws the noise on the observation about to be read (domain randomisation).
    fn draw_observation_noise(&mut self) {
        let amount = self.options.randomization.observation_noise;
        let r = &mut self.randomization;
        r.noise.clear();
        if amount > 0.0 {
            let n = self.options.obs_dim();
            r.noise.extend((0..n).map(|i| {
                let u: f64 = r.rng.random_range(-1.0..=1.0);
                (u * amount * observation_noise_scale(i)) as f32
            }));
        }
    }

    /// The physical variation of this episode (none without domain randomisation).
    pub fn physics_variation(&self) -> &PhysicsVariation {
        self.sim.variation()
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
        stance_margin(self.gait.stance(), &s.feet, &s.com)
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
    ///
    /// The data flow: action → task command ([`CrawlEnv::task_command`]) → controller → joint
    /// command ([`CrawlEnv::actuate`]) → physics → gait ([`CrawlEnv::advance_gait`]) →
    /// episode end and reward ([`CrawlEnv::reward`]); the observation is read on demand
    /// ([`CrawlEnv::observe`]).
    pub fn step(&mut self, action: &[f64]) -> Result<StepOutcome, Error> {
        self.check_action(action)?;
        let mut watch = Stopwatch::start();
        // The clipped action, on the stack (no allocation per step).
        let mut clipped = [0.0; NUM_JOINTS];
        for (c, x) in clipped.iter_mut().zip(action) {
            *c = x.clamp(-1.0, 1.0);
        }
        let a = &clipped[..action.len()];
        let before = Before::of(self.sim.state());
        let dr = self.options.randomization;
        let applied = if dr.action_latency {
            // The previous step's action acts now; this one waits a step.
            std::mem::replace(&mut self.randomization.delayed_action, clipped)
        } else {
            clipped
        };
        let actuation = self.actuate(&applied[..action.len()], &mut watch)?;
        self.random_push()?;
        watch.begin();
        self.sim.step(&self.command)?;
        watch.end(Phase::Physics);
        let com_velocity = (self.sim.state().com - before.com) / self.options.sim.control_dt;
        self.reference.set_com_velocity(com_velocity);
        let swing_end = self.advance_gait();
        let (diverged, fall) = self.episode_end(&actuation);
        let terminated = fall.is_some();
        self.last_margin = if diverged { 0.0 } else { self.margin() };
        let terms = if diverged {
            RewardTerms::default()
        } else {
            self.reward(a, &before, terminated)
        };
        self.steps += 1;
        self.done = terminated;
        self.history.extend_from_slice(action);
        let outcome = StepOutcome {
            terms,
            terminated,
            diverged,
            fall,
            swing_end,
            limit_activations: actuation.limit_activations,
        };
        self.last_outcome = Some(outcome);
        self.draw_observation_noise();
        #[cfg(feature = "profile")]
        watch.finish(&mut self.timings);
        Ok(outcome)
    }

    /// Domain randomisation's push, when one is due.
    fn random_push(&mut self) -> Result<(), Error> {
        let dr = self.options.randomization;
        if self.sim.state().time >= self.randomization.next_push {
            let impulse = dr.draw_push(&mut self.randomization.rng);
            self.sim.push(&impulse)?;
            self.randomization.next_push += dr.draw_push_delay(&mut self.randomization.rng);
        }
        Ok(())
    }

    /// Whether the step diverged, and why the episode ends if it does: a blow-up (non-finite
    /// or absurd state), an IK that could not be solved (degenerate stance or singular
    /// Jacobians), or a fall.
    fn episode_end(&self, actuation: &Actuation) -> (bool, Option<FallCause>) {
        let after = self.sim.state();
        let blew_up = after.diverged || !state_is_sane(after);
        let fall = if blew_up {
            Some(FallCause::Diverged)
        } else if actuation.ik_failed {
            Some(FallCause::Ik)
        } else {
            self.options.fall.cause(after)
        };
        (blew_up || actuation.ik_failed, fall)
    }

    /// Refuses a step after the episode ended, or an action of the wrong length or with a NaN
    /// or infinite value.
    fn check_action(&self, action: &[f64]) -> Result<(), Error> {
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
        crate::error::ensure_finite("action", action.iter())
    }

    /// Turns the clipped action `a` into the joint command the servos track this step: the
    /// controller's q̇ for the task command (task action; on an IK failure the targets are
    /// held), or for the joint action the rate that moves the targets towards home + a·scale
    /// at no more than the joint speed limits; either is integrated into the command the same
    /// way ([`JointCommand::integrate`]). So both action spaces drive the same servos within
    /// the same limits: the controllers' pseudo-inverse keeps their rates within 7 rad/s,
    /// and joint targets that jumped 0.6 rad in a step asked the servos for up to 17 rad/s
    /// (the speed limits are 7, 7 and 10 rad/s, `Model::speed_limits`).
    fn actuate(&mut self, a: &[f64], watch: &mut Stopwatch) -> Result<Actuation, Error> {
        let ActionMode::Task(_) = self.options.mode else {
            let home = self.model.home_pose();
            let scale = self.options.scale.joint_offset;
            let dt = self.options.sim.control_dt;
            let limits = self.model.speed_limit_vector();
            let current = self.command.position();
            let qdot = JointVector::from_fn(|j, _| {
                ((home[j] + a[j] * scale - current[j]) / dt).clamp(-limits[j], limits[j])
            });
            self.command.integrate(&qdot, dt, &self.sim.state().q)?;
            return Ok(Actuation::default());
        };
        let cmd = self.task_command(a);
        let s = self.sim.state();
        let measured = MeasuredState {
            q: s.q,
            base_position: s.base_position,
            base_orientation: s.base_orientation,
        };
        let controller = self
            .controller
            .as_ref()
            .expect("task mode has a controller");
        watch.begin();
        let solved = controller.solve_at(&cmd, &measured, &s.kinematics);
        watch.end(Phase::Controller);
        match solved {
            Ok(sol) => {
                self.command
                    .integrate(&sol.qdot, self.options.sim.control_dt, &s.q)?;
                if let Some(offsets) = self.reference.load_offsets(&self.model, s, cmd.stance) {
                    self.command.set_offset(&offsets)?;
                }
                Ok(Actuation {
                    limit_activations: sol.limit_activations(),
                    ik_failed: false,
                })
            }
            Err(_) => {
                // Only a degenerate stance (robot on its side) or singular IK fails: hold the
                // targets, and end the episode.
                self.command.stop();
                Ok(Actuation {
                    limit_activations: 0,
                    ik_failed: true,
                })
            }
        }
    }

    /// Decodes the task action `a` (module doc): the COM velocity command and, during a
    /// swing, the swing foot's, both scaled and turned from the body's heading frame to the
    /// world, with the reference crawl's added ([`ReferenceCrawl`]) and the desired positions
    /// advanced by them. A foot the lift-off gate puts back down takes the swing task's place.
    fn task_command(&mut self, a: &[f64]) -> TaskCommand {
        let sc = self.options.scale;
        let dt = self.options.sim.control_dt;
        let s = self.sim.state();
        let sit = Situation {
            state: s,
            gait: &self.gait,
            terrain: self.sim.terrain(),
            heading: self.heading(),
            model: &self.model,
        };
        let scaled = |v: &[f64], k: &[f64; 3]| Vector3::new(v[0] * k[0], v[1] * k[1], v[2] * k[2]);
        let placing = self.reference.placing(&sit);
        let commanded = sit.heading * scaled(&a[0..3], &sc.com_velocity);
        let (v_com, guard) = self
            .reference
            .com_velocity(&sit, commanded, placing.map(|p| p.0));
        Self::advance(&mut self.com_target, &v_com, &s.com, dt, sc.target_lead);
        ReferenceCrawl::clamp_com_target(guard.as_ref(), &mut self.com_target);
        let swing = self.gait.swinging().then(|| {
            let commanded = sit.heading * scaled(&a[3..6], &sc.swing_velocity);
            let mut v = self.reference.swing_velocity(&sit, commanded);
            let measured = s.feet[self.gait.leg().index()];
            Self::advance(&mut self.swing_target, &v, &measured, dt, sc.target_lead);
            self.reference
                .clamp_swing(&sit, &mut self.swing_target, &mut v);
            SwingTarget {
                position: self.swing_target,
                velocity: v,
            }
        });
        let (stance, swing) = match placing {
            Some((foot, down)) => {
                let v = Vector3::new(0.0, 0.0, -down);
                let target = SwingTarget {
                    position: s.feet[foot.index()] + v * dt,
                    velocity: v,
                };
                (StanceSet::without(foot), Some(target))
            }
            None => (self.gait.stance(), swing),
        };
        TaskCommand {
            stance,
            com_position: self.com_target,
            com_velocity: v_com,
            swing,
            body_yaw: self.yaw0,
            stance_descent: self.reference.stance_descent(&sit, stance),
        }
    }

    /// Advances the gait scheduler on the new contacts; when a swing ends or the next one
    /// starts, anchors the swing target at that foot.
    fn advance_gait(&mut self) -> Option<SwingEnd> {
        let s = self.sim.state();
        let point = self.reference.stability_point(s, self.model.gravity);
        let prev_leg = self.gait.leg();
        let contacts = self
            .gait
            .touchdown_contacts(s.contacts, s.foot_forces.map(|f| f.z));
        let swing_end = self
            .gait
            .update(self.options.sim.control_dt, contacts, |next| {
                stance_margin(StanceSet::without(next), &s.feet, &point)
            });
        if !self.gait.swinging() || self.gait.leg() != prev_leg || swing_end.is_some() {
            self.swing_target = s.feet[self.gait.leg().index()];
            self.reference.swing_restarted();
        }
        swing_end
    }

    /// The reward terms of a step that did not diverge (`last_margin` already updated; the
    /// gait advanced).
    fn reward(&self, a: &[f64], before: &Before, terminated: bool) -> RewardTerms {
        let s = self.sim.state();
        let n = a.len();
        // The previous step's action, clipped as this one was.
        let previous = self
            .history
            .len()
            .checked_sub(n)
            .map(|k| &self.history[k..]);
        let mut clipped = [0.0; NUM_JOINTS];
        if let Some(p) = previous {
            for (c, x) in clipped.iter_mut().zip(p) {
                *c = x.clamp(-1.0, 1.0);
            }
        }
        let swing = self.gait.swinging().then(|| {
            let i = self.gait.leg().index();
            let f = s.feet[i];
            (
                i,
                f.z - self.sim.model().foot_radius - self.sim.ground_height(f.x, f.y),
            )
        });
        self.options.reward.terms(&StepFacts {
            dt: self.options.sim.control_dt,
            forward_travel: s.com.x - before.com.x,
            terminated,
            action: a,
            previous_action: previous.map(|_| &clipped[..n]),
            tilt: s.tilt(),
            margin: self.last_margin,
            contacts_before: before.contacts,
            contacts: s.contacts,
            foot_slip: s.foot_slip,
            stance: self.gait.stance().flags(),
            swing,
        })
    }

    /// Time spent in each part of `step` since the last [`CrawlEnv::reset_timings`] (crate
    /// feature `profile`).
    #[cfg(feature = "profile")]
    pub fn timings(&self) -> StepTimings {
        self.timings
    }

    /// Zeroes the step timings (crate feature `profile`).
    #[cfg(feature = "profile")]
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

    /// Writes the observation (see [`super::observation`]) into `out` (length
    /// [`CrawlEnv::obs_dim`]).
    pub fn observe(&self, out: &mut [f32]) {
        assert_eq!(out.len(), self.obs_dim(), "observation buffer length");
        let ground = |x: f64, y: f64| self.sim.ground_height(x, y);
        let terrain: Option<&dyn Fn(f64, f64) -> f64> = if self.options.perception {
            Some(&ground)
        } else {
            None
        };
        write_observation(self.sim.state(), &self.gait, self.last_margin, terrain, out);
        for (o, n) in out.iter_mut().zip(&self.randomization.noise) {
            *o = (*o + n).clamp(-OBS_BOUND, OBS_BOUND);
        }
    }
}

/// False when the body is absurdly far or fast (a numerical blow-up the engine absorbed into a
/// finite state). A non-finite readout never reaches here: the simulation keeps the last finite
/// one and sets [`SimState::diverged`] instead.
fn state_is_sane(s: &SimState) -> bool {
    s.base_position.norm() < DIVERGENCE_DISTANCE
        && s.base_linear_velocity.norm() < DIVERGENCE_SPEED
        && s.base_angular_velocity.norm() < 20.0 * DIVERGENCE_SPEED
}
