//! The joint-limit task (paper §IV-E, last paragraph) and the joint speed limits, shared by all
//! three controllers.
//!
//! Position limits: a top-priority velocity damper (Faverjon & Tournassoud 1987; Kanoun et
//! al. 2011), the paper's limit task "activated only when joints are close to their limits"
//! made continuous. Each joint's rate is bounded by how far it is from its limits,
//! −g·(q − q_lo − m) ≤ q̇ ≤ g·(q_hi − m − q), with m a security distance and g a gain: a joint
//! approaches q_lo + m no faster than exponentially at the rate g (and is pushed back at g per
//! radian inside it). A joint whose solved rate breaks its bound is locked to the bound; the
//! controller then re-solves its tasks with the locked joints' columns removed and their
//! prescribed motion subtracted from the task velocities (the tasks are solved in the nullspace
//! of the limit task). The bound is the rate the joint had when it was locked, so the rates are
//! continuous in the state: the task does not switch on and off from step to step, as a
//! lock that pushed the joint away at once did. The active set only grows, so at most 12
//! re-solves; in practice 0 or 1.
//!
//! Speed limits (docs/DESIGN.md §3): hips 7 rad/s, knee 10 rad/s; if any joint exceeds its limit the
//! whole q̇ is scaled down uniformly, which keeps its direction (and so the task directions).

use crate::error::Error;
use crate::model::{JointVector, Model, NUM_JOINTS};

/// Options of the joint-limit task and speed limiting.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimitOptions {
    /// Enforce the position limits. Default true.
    pub position_limits: bool,
    /// Security distance m kept from each position limit, rad. Default 0.05 (project choice:
    /// about 3°, 1–4 % of each joint's range).
    pub margin: f64,
    /// Gain g of the velocity damper: the largest rate towards a limit per radian of distance
    /// to it (beyond the margin), 1/s. Default 20 (project choice: at the default 100 Hz
    /// control a joint closes at most a fifth of that distance per step, and g·Δt < 1, so the
    /// discrete loop does not overshoot, at any control rate above 20 Hz; at 10 /s the damper
    /// slowed the committed policy's swing legs 475 times in 20 episodes).
    pub gain: f64,
    /// Scale q̇ uniformly to respect the joint speed limits. Default true.
    pub speed_limits: bool,
}

impl Default for JointLimitOptions {
    fn default() -> Self {
        JointLimitOptions {
            position_limits: true,
            margin: 0.05,
            gain: 20.0,
            speed_limits: true,
        }
    }
}

impl JointLimitOptions {
    /// Fails unless margin and gain are finite and non-negative.
    pub fn validate(&self) -> Result<(), Error> {
        if !(self.margin.is_finite() && self.margin >= 0.0) {
            return Err(Error::invalid("limits.margin", "must be finite and >= 0"));
        }
        if !(self.gain.is_finite() && self.gain >= 0.0) {
            return Err(Error::invalid("limits.gain", "must be finite and >= 0"));
        }
        Ok(())
    }
}

/// Joints held by the limit task and the rates prescribed to them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LockedJoints {
    /// Which joints are locked.
    pub mask: [bool; NUM_JOINTS],
    /// Prescribed rates (zero for free joints), rad/s.
    pub rates: JointVector,
}

impl LockedJoints {
    /// No joint locked.
    pub fn none() -> LockedJoints {
        LockedJoints {
            mask: [false; NUM_JOINTS],
            rates: JointVector::zeros(),
        }
    }
}

/// Runs `solve` under the position-limit task: `solve(locked)` must return rates that equal
/// `locked.rates` on locked joints. Returns the rates and the locked mask.
pub fn solve_with_limits(
    model: &Model,
    opts: &JointLimitOptions,
    q: &JointVector,
    mut solve: impl FnMut(&LockedJoints) -> JointVector,
) -> (JointVector, [bool; NUM_JOINTS]) {
    let mut locked = LockedJoints::none();
    let mut qdot = solve(&locked);
    if !opts.position_limits {
        return (qdot, locked.mask);
    }
    let (lo, hi) = (model.lower_limits(), model.upper_limits());
    for _ in 0..NUM_JOINTS {
        let mut grew = false;
        for j in 0..NUM_JOINTS {
            if locked.mask[j] {
                continue;
            }
            let min_rate = -opts.gain * (q[j] - lo[j] - opts.margin);
            let max_rate = opts.gain * (hi[j] - opts.margin - q[j]);
            if qdot[j] < min_rate {
                locked.mask[j] = true;
                locked.rates[j] = min_rate;
                grew = true;
            } else if qdot[j] > max_rate {
                locked.mask[j] = true;
                locked.rates[j] = max_rate;
                grew = true;
            }
        }
        if !grew {
            break;
        }
        qdot = solve(&locked);
    }
    (qdot, locked.mask)
}

/// Factor s ≤ 1 such that s·q̇ respects every joint's speed limit.
pub fn speed_scale(model: &Model, qdot: &JointVector) -> f64 {
    let limits = model.speed_limit_vector();
    (0..NUM_JOINTS)
        .map(|j| {
            if qdot[j].abs() > limits[j] {
                limits[j] / qdot[j].abs()
            } else {
                1.0
            }
        })
        .fold(1.0, f64::min)
}
