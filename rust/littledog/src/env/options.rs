//! Options of the crawl environments, each with its documented default; `validate` rejects any
//! value out of its domain with an error naming it.

use super::randomization::RandomizationOptions;
use crate::cases::FallCriteria;
use crate::controller::{ControllerKind, ControllerOptions};
use crate::error::Error;
use crate::gait::GaitOptions;
use crate::sim::SimOptions;
use crate::terrain::TerrainOptions;

/// How actions drive the robot.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ActionMode {
    /// `Crawl-v0`: 6-D (COM velocity, swing-foot velocity) mapped to the joints by one of the
    /// paper's controllers.
    Task(ControllerKind),
    /// `JointCrawl-v0`: 12-D joint position targets around the home pose.
    Joint,
}

impl ActionMode {
    /// Action dimension: 6 or 12.
    pub fn dim(self) -> usize {
        match self {
            ActionMode::Task(_) => 6,
            ActionMode::Joint => 12,
        }
    }
}

/// Scales from the [-1, 1] action box to physical commands.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ActionScale {
    /// COM velocity at |a| = 1 along (forward, left, up) of the body's heading, m/s. Default
    /// (0.15, 0.10, 0.05): above the real robot's best crawl average (11.2 cm/s).
    pub com_velocity: [f64; 3],
    /// Swing-foot velocity at |a| = 1 along (forward, left, up), m/s. Default (1.0, 0.3, 0.5):
    /// a 9 cm step in about 0.2 s, within the hip speed limit (7 rad/s × 0.15 m ≈ 1 m/s).
    pub swing_velocity: [f64; 3],
    /// Joint-target offset from the home pose at |a| = 1 (`JointCrawl-v0`), rad. Default 0.6.
    pub joint_offset: f64,
    /// How far the integrated COM and swing targets may run ahead of the measured positions,
    /// m. Default 0.02 (keeps the task feedback from winding up while the robot lags).
    pub target_lead: f64,
}

impl Default for ActionScale {
    fn default() -> Self {
        ActionScale {
            com_velocity: [0.15, 0.10, 0.05],
            swing_velocity: [1.0, 0.3, 0.5],
            joint_offset: 0.6,
            target_lead: 0.02,
        }
    }
}

/// Weights of the reward terms; the reward is their sum (see `RewardTerms`). Named as
/// Gymnasium's MuJoCo environments name theirs (`forward_reward_weight`, `healthy_reward`,
/// `ctrl_cost_weight`), the same names as the Python arguments.
///
/// Project choices (the paper trains nothing). The first weights (forward 10 uncapped, alive
/// 0.1, stability 2) taught PPO to dive forward: falling earned more forward reward in its
/// few steps than standing earned in an episode. Capping the rewarded speed, a larger alive
/// bonus and a larger stability term make a steady crawl the best return (README, training).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RewardWeights {
    /// Per m/s of COM velocity along the world +x, per step. Default 10 (so walking at
    /// 10 cm/s earns 1 per step, twice the alive bonus).
    pub forward_reward_weight: f64,
    /// The forward velocity rewarded is at most this, m/s. Default 0.15: above the real
    /// robot's best crawl average (11.2 cm/s), below the speed of a body falling forward.
    pub forward_speed_cap: f64,
    /// Per control step alive (not terminated). Default 0.5.
    pub healthy_reward: f64,
    /// Per unit mean squared action. Default 0.02.
    pub ctrl_cost_weight: f64,
    /// Per rad² of body tilt. Default 2.
    pub tilt_cost_weight: f64,
    /// Per metre of static stability margin, clipped to ±5 cm. Default 5 (at most 0.25 per
    /// step: shifting the COM into the coming support triangle pays before it is needed).
    pub stability_reward_weight: f64,
    /// Per m/s of horizontal foot speed, summed over the feet on the ground at both ends of
    /// a control step (Isaac Lab's `feet_slide` term). Default 0 (off, the reward as it
    /// was). Project choice for rough ground: the flat policy's stance feet slide about 0.4 m
    /// each per 2.3 m of travel, harmless on flat ground, and a sliding foot catches on the
    /// edge of a rock.
    pub slip_cost_weight: f64,
    /// Per control step in which the swing foot touches the ground during its swing (the
    /// step of the touch-down that ends it excluded). Default 0 (off). Project choice for
    /// rough ground: the flat policy keeps its swing foot on the ground in half of its swing
    /// steps, 1 mm above it on average, leaning on it as a fourth support; a foot dragged
    /// over rocks trips.
    pub swing_contact_cost_weight: f64,
    /// Per mean squared change of the action from the step before (legged_gym's
    /// `action_rate`; the step before an episode's first is taken as zero). Default 0 (off).
    /// Project choice for rough ground: the policies' actions jump by a sixth to a quarter of
    /// their range (±1) from one step to the next (`training/evaluate.py`'s
    /// `mean_action_change`: 0.49 for the flat policy, 0.33 for the rough-ground one), shaking
    /// the body on its soft servos until a stance foot unloads.
    pub action_rate_cost_weight: f64,
    /// Per metre by which the swing foot's lowest point is below [`Self::clearance_target`]
    /// above the ground, in each step a foot swings (MuJoCo Playground's `feet_clearance`,
    /// without its weighting by the foot's speed). Default 0 (off). Project choice for the
    /// learned crawl (issue 40): residual policies lower the reference swing to 1.7 cm of
    /// mean clearance, where LittleDog's crawls lift their feet by centimetres.
    pub clearance_cost_weight: f64,
    /// The swing clearance the clearance cost asks for, m. Default 0.03 (project choice: the
    /// reference swing's 5 cm lift-off passes it, its 1.5 cm apex over the ground between
    /// does not).
    pub clearance_target: f64,
    /// Per foot of the gait's stance (all four in a four-foot phase, the three others in a
    /// swing) without ground contact after a step. Default 0 (off). Project choice for the
    /// learned crawl (issue 40): fast residual policies tip onto a diagonal pair in half their
    /// hind swings, a trot's support rather than a crawl's.
    pub stance_off_cost_weight: f64,
    /// Per foot that touches down or lifts off in a step. Default 0 (off). Project choice for
    /// the comparison on crawls (issue 40): the joint-space policy won by skittering, 23
    /// contact changes per foot per second where a crawl makes about 2.
    pub contact_change_cost_weight: f64,
}

impl Default for RewardWeights {
    fn default() -> Self {
        RewardWeights {
            forward_reward_weight: 10.0,
            forward_speed_cap: 0.15,
            healthy_reward: 0.5,
            ctrl_cost_weight: 0.02,
            tilt_cost_weight: 2.0,
            stability_reward_weight: 5.0,
            slip_cost_weight: 0.0,
            swing_contact_cost_weight: 0.0,
            action_rate_cost_weight: 0.0,
            clearance_cost_weight: 0.0,
            clearance_target: 0.03,
            stance_off_cost_weight: 0.0,
            contact_change_cost_weight: 0.0,
        }
    }
}

/// Everything that configures a crawl environment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvOptions {
    /// Action mode (and, for `Task`, the controller). Default the hybrid controller.
    pub mode: ActionMode,
    /// Physics. Default [`SimOptions::default`] (5 ms physics steps of 1 ms substeps, 100 Hz
    /// control).
    pub sim: SimOptions,
    /// Controller gains and limits. Default [`ControllerOptions::default`].
    pub controller: ControllerOptions,
    /// Gait phase durations.
    pub gait: GaitOptions,
    /// Action scaling.
    pub scale: ActionScale,
    /// Reward weights.
    pub reward: RewardWeights,
    /// Fall definition (the case table's).
    pub fall: FallCriteria,
    /// Uniform noise added to every home-pose joint angle at reset, rad (Gymnasium's
    /// `reset_noise_scale`). Default 0.02.
    pub reset_noise_scale: f64,
    /// The ground: flat (the default) or a seeded board per episode.
    pub terrain: TerrainOptions,
    /// Terrain heights around the feet and ahead appended to the observation
    /// ([`super::perception`]). Default false (the blind observation).
    pub perception: bool,
    /// Domain randomisation ([`super::randomization`]). Default none.
    pub randomization: RandomizationOptions,
}

impl Default for EnvOptions {
    fn default() -> Self {
        EnvOptions {
            mode: ActionMode::Task(ControllerKind::Hybrid),
            sim: SimOptions::default(),
            controller: ControllerOptions::default(),
            gait: GaitOptions::default(),
            scale: ActionScale::default(),
            reward: RewardWeights::default(),
            fall: FallCriteria::default(),
            reset_noise_scale: 0.02,
            terrain: TerrainOptions::default(),
            perception: false,
            randomization: RandomizationOptions::default(),
        }
    }
}

impl EnvOptions {
    /// Length of the observation (blind, or with perception).
    pub fn obs_dim(&self) -> usize {
        super::observation::obs_dim(self.perception)
    }

    /// Fails on any value out of its domain, naming it by its path (`gait.swing.stride`,
    /// `reward.healthy_reward`; the simulation's by their bare names).
    pub fn validate(&self) -> Result<(), Error> {
        self.sim.validate()?;
        self.terrain.validate()?;
        self.randomization.validate()?;
        self.controller.validate()?;
        self.gait.validate()?;
        self.scale.validate()?;
        self.reward.validate()?;
        let f = &self.fall;
        if !(f.max_tilt.is_finite() && f.max_tilt > 0.0 && f.max_tilt <= std::f64::consts::PI) {
            return Err(Error::invalid("fall.max_tilt", "must be in (0, π] rad"));
        }
        if !(f.min_height.is_finite() && (0.0..0.2).contains(&f.min_height)) {
            return Err(Error::invalid("fall.min_height", "must be in [0, 0.2) m"));
        }
        let noise = self.reset_noise_scale;
        if !(noise.is_finite() && (0.0..=0.2).contains(&noise)) {
            return Err(Error::invalid(
                "reset_noise_scale",
                format!("must be in [0, 0.2] rad, got {noise}"),
            ));
        }
        Ok(())
    }
}

impl ActionScale {
    /// Fails on a scale out of its domain.
    pub fn validate(&self) -> Result<(), Error> {
        for (name, v) in [
            ("action_scale.com_velocity", &self.com_velocity),
            ("action_scale.swing_velocity", &self.swing_velocity),
        ] {
            if v.iter()
                .any(|x| !(x.is_finite() && *x >= 0.0 && *x <= 10.0))
            {
                return Err(Error::invalid(name, "entries must be in [0, 10] m/s"));
            }
        }
        let j = self.joint_offset;
        if !(j.is_finite() && j > 0.0 && j <= 3.5) {
            return Err(Error::invalid(
                "action_scale.joint_offset",
                "must be in (0, 3.5] rad",
            ));
        }
        let lead = self.target_lead;
        if !(lead.is_finite() && lead > 0.0 && lead <= 1.0) {
            return Err(Error::invalid(
                "action_scale.target_lead",
                "must be in (0, 1] m",
            ));
        }
        Ok(())
    }
}

impl RewardWeights {
    /// Fails on a weight that is not finite or beyond ±1e6, or a speed cap that is not
    /// positive.
    pub fn validate(&self) -> Result<(), Error> {
        for (name, x) in [
            ("reward.forward_reward_weight", self.forward_reward_weight),
            ("reward.healthy_reward", self.healthy_reward),
            ("reward.ctrl_cost_weight", self.ctrl_cost_weight),
            ("reward.tilt_cost_weight", self.tilt_cost_weight),
            (
                "reward.stability_reward_weight",
                self.stability_reward_weight,
            ),
            ("reward.slip_cost_weight", self.slip_cost_weight),
            (
                "reward.swing_contact_cost_weight",
                self.swing_contact_cost_weight,
            ),
            (
                "reward.action_rate_cost_weight",
                self.action_rate_cost_weight,
            ),
            ("reward.clearance_cost_weight", self.clearance_cost_weight),
            ("reward.stance_off_cost_weight", self.stance_off_cost_weight),
            (
                "reward.contact_change_cost_weight",
                self.contact_change_cost_weight,
            ),
            ("reward.forward_speed_cap", self.forward_speed_cap),
        ] {
            if !x.is_finite() || x.abs() > 1e6 {
                return Err(Error::invalid(
                    name,
                    format!("must be finite (|w| <= 1e6), got {x}"),
                ));
            }
        }
        if !(0.0..=0.2).contains(&self.clearance_target) {
            return Err(Error::invalid(
                "reward.clearance_target",
                format!("must be within [0, 0.2] m, got {}", self.clearance_target),
            ));
        }
        if self.forward_speed_cap <= 0.0 {
            return Err(Error::invalid(
                "reward.forward_speed_cap",
                format!("must be positive, got {}", self.forward_speed_cap),
            ));
        }
        Ok(())
    }
}
