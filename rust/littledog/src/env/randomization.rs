//! Domain randomisation (opt-in, `EnvOptions::randomization`): per episode, the ground's
//! friction, the body's mass and centre of mass, and the servos' gains are drawn from their
//! ranges; per step, the action may arrive one control step late, the observation gets
//! uniform noise, and the body gets random pushes. These are the real robot's troubles the
//! paper describes (feet slipping, feedback latency) and what a policy meets on hardware.
//!
//! Every draw comes from the episode's seed (its own random stream, so the reset noise and
//! the board are those of the same seed without randomisation), in a fixed order: the same
//! seed and actions give the same episode, bit for bit. Without randomisation (the default)
//! nothing is drawn and the environment is unchanged.
//!
//! Each range's default is a project choice (the paper and the model give none), stated on
//! its field.

use nalgebra::Vector3;
use rand::Rng;
use rand_chacha::ChaCha8Rng;

use super::observation::OBS_DIM;
use crate::error::Error;
use crate::sim::PhysicsVariation;

/// The random stream of the randomisation draws (the reset noise is stream 0, the terrain
/// board stream 1).
pub const RANDOMIZATION_STREAM: u64 = 2;

/// What is randomised, and over which range. `None` (or 0, or false) turns a part off; the
/// default is nothing, [`RandomizationOptions::full`] every part at the ranges stated below.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RandomizationOptions {
    /// Foot-ground friction coefficient, uniform in [lo, hi]. Full set: (0.5, 1.25): from a
    /// slippery board to a grippy one around the model's 1.0.
    pub friction: Option<(f64, f64)>,
    /// Factor on the body's mass and inertia, uniform. Full set: (0.9, 1.1): a payload or a
    /// battery of ±10 % of the trunk.
    pub body_mass_scale: Option<(f64, f64)>,
    /// Largest offset of the body's centre of mass along x and along y, m (each uniform in
    /// ±this). Full set: 0.01 (1 cm, a tenth of the distance from the COM to a support edge).
    pub body_com_offset: f64,
    /// Factors on the servos' kp and on their kd, each uniform (drawn once per episode for all
    /// joints). Full set: (0.8, 1.2).
    pub servo_gain_scale: Option<(f64, f64)>,
    /// The action takes effect one control step late (the previous step's action is applied;
    /// zeros on the first step). Full set: true: the paper's robot closed its loop over a
    /// network link.
    pub action_latency: bool,
    /// Factor on [`observation_noise_scale`]: each observation entry gets uniform noise of
    /// ±factor × its scale, drawn every step. Full set: 1.
    pub observation_noise: f64,
    /// Largest horizontal push, N·s (uniform magnitude, uniform direction). Full set: 0.3 (a
    /// velocity change of up to 11 cm/s of the 2.75 kg robot, about its walking speed).
    pub push_impulse: f64,
    /// Time between pushes, s, uniform in [lo, hi]. (2, 5) in the full set and by default.
    pub push_interval: (f64, f64),
}

impl Default for RandomizationOptions {
    fn default() -> Self {
        RandomizationOptions::off()
    }
}

impl RandomizationOptions {
    /// Every part, at the ranges each field states (what `domain_randomization=True` gives).
    pub fn full() -> RandomizationOptions {
        RandomizationOptions {
            friction: Some((0.5, 1.25)),
            body_mass_scale: Some((0.9, 1.1)),
            body_com_offset: 0.01,
            servo_gain_scale: Some((0.8, 1.2)),
            action_latency: true,
            observation_noise: 1.0,
            push_impulse: 0.3,
            push_interval: (2.0, 5.0),
        }
    }
}

/// Fails unless [lo, hi] is a finite range within [min, max].
fn check_range(name: &str, r: Option<(f64, f64)>, min: f64, max: f64) -> Result<(), Error> {
    match r {
        Some((lo, hi))
            if !(lo.is_finite() && hi.is_finite() && min <= lo && lo <= hi && hi <= max) =>
        {
            Err(Error::invalid(
                name,
                format!("must be a range lo <= hi within [{min}, {max}], got ({lo}, {hi})"),
            ))
        }
        _ => Ok(()),
    }
}

/// Fails unless `x` is finite and in [0, max].
fn check_amount(name: &str, x: f64, max: f64) -> Result<(), Error> {
    if x.is_finite() && (0.0..=max).contains(&x) {
        Ok(())
    } else {
        Err(Error::invalid(
            name,
            format!("must be in [0, {max}], got {x}"),
        ))
    }
}

impl RandomizationOptions {
    /// Nothing randomised.
    pub fn off() -> RandomizationOptions {
        RandomizationOptions {
            friction: None,
            body_mass_scale: None,
            body_com_offset: 0.0,
            servo_gain_scale: None,
            action_latency: false,
            observation_noise: 0.0,
            push_impulse: 0.0,
            push_interval: (2.0, 5.0),
        }
    }

    /// Whether anything is randomised.
    pub fn any(&self) -> bool {
        *self
            != RandomizationOptions {
                push_interval: self.push_interval,
                ..RandomizationOptions::off()
            }
    }

    /// Fails on a range or an amount out of its domain (names as the Python keys, prefixed
    /// `domain_randomization.`).
    pub fn validate(&self) -> Result<(), Error> {
        let n = |k: &str| format!("domain_randomization.{k}");
        check_range(&n("friction"), self.friction, 0.0, 10.0)?;
        check_range(&n("body_mass_scale"), self.body_mass_scale, 0.1, 10.0)?;
        check_amount(&n("body_com_offset"), self.body_com_offset, 0.03)?;
        check_range(&n("servo_gain_scale"), self.servo_gain_scale, 0.1, 10.0)?;
        check_amount(&n("observation_noise"), self.observation_noise, 10.0)?;
        check_amount(&n("push_impulse"), self.push_impulse, 10.0)?;
        check_range(&n("push_interval"), Some(self.push_interval), 0.01, 1000.0)?;
        Ok(())
    }

    /// The episode's physical variation, drawn from `rng`.
    pub fn draw_physics(&self, rng: &mut ChaCha8Rng) -> PhysicsVariation {
        let mut uniform =
            |r: Option<(f64, f64)>| r.map(|(lo, hi)| lo + (hi - lo) * rng.random::<f64>());
        let friction = uniform(self.friction);
        let body_mass_scale = uniform(self.body_mass_scale).unwrap_or(1.0);
        let gains = self.servo_gain_scale;
        let kp_scale = uniform(gains).unwrap_or(1.0);
        let kd_scale = uniform(gains).unwrap_or(1.0);
        let d = self.body_com_offset;
        let body_com_offset = if d > 0.0 {
            Vector3::new(rng.random_range(-d..=d), rng.random_range(-d..=d), 0.0)
        } else {
            Vector3::zeros()
        };
        PhysicsVariation {
            friction,
            body_mass_scale,
            body_com_offset,
            kp_scale,
            kd_scale,
        }
    }

    /// Seconds until the next push, drawn from `rng`.
    pub fn draw_push_delay(&self, rng: &mut ChaCha8Rng) -> f64 {
        let (lo, hi) = self.push_interval;
        lo + (hi - lo) * rng.random::<f64>()
    }

    /// A horizontal push, N·s, drawn from `rng`.
    pub fn draw_push(&self, rng: &mut ChaCha8Rng) -> Vector3<f64> {
        let magnitude = self.push_impulse * rng.random::<f64>();
        let angle = std::f64::consts::TAU * rng.random::<f64>();
        Vector3::new(magnitude * angle.cos(), magnitude * angle.sin(), 0.0)
    }
}

/// The unit noise amplitude of blind observation entry `i` (see `super::observation`'s table);
/// perception entries (beyond [`OBS_DIM`]) get 0.01 m. Project choices: about a tenth of
/// each quantity's range in a crawl; none on the contact flags and the gait scheduler's own
/// state, which the robot's software knows exactly.
pub fn observation_noise_scale(i: usize) -> f64 {
    match i {
        0 => 0.005,                // body height, m
        1..=4 => 0.01,             // orientation quaternion
        5..=7 => 0.05,             // linear velocity, m/s
        8..=10 => 0.1,             // angular velocity, rad/s
        11..=22 => 0.01,           // joint angles, rad
        23..=34 => 0.3,            // joint rates, rad/s
        35..=46 => 0.005,          // feet relative to the COM, m
        47..=56 => 0.0,            // contact flags, gait leg, phase, progress
        57..=59 => 0.005,          // COM relative to the stance centroid, margin, m
        _ if i >= OBS_DIM => 0.01, // terrain heights, m
        _ => 0.0,
    }
}
