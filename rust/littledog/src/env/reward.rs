//! The reward of one step, term by term ([`RewardTerms`]), from what the step did
//! ([`StepFacts`]) and the weights ([`RewardWeights`]): the environment gathers the facts,
//! this module owns the formulas. The terms are named as Gymnasium's MuJoCo environments name
//! theirs (Ant-v5's `reward_forward`, `reward_ctrl`, `reward_survive`).

use super::options::RewardWeights;
use crate::model::NUM_LEGS;

/// The reward of one step, term by term; `total()` is the reward. [`RewardTerms::NAMES`] are
/// the `info` keys.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RewardTerms {
    /// Forward progress: w · min(Δx_COM / Δt, cap).
    pub forward: f64,
    /// Healthy (alive) bonus, 0 on the terminating step.
    pub survive: f64,
    /// Control cost: −w · mean(a²).
    pub ctrl: f64,
    /// Tilt cost: −w · tilt².
    pub tilt: f64,
    /// Stability: w · clip(margin, ±0.05 m).
    pub stability: f64,
    /// Foot slip: −w · Σ slip speed at the ground contact (`SimState::foot_slip` over the
    /// step; the ball feet's rolling is not slip) of the feet on the ground at both ends of
    /// the step.
    pub slip: f64,
    /// Grounded swing: −w while the swing foot touches the ground during its swing (the
    /// step whose touch-down ends the swing excluded).
    pub swing_contact: f64,
    /// Action rate: −w · mean((a − a_previous)²).
    pub action_rate: f64,
    /// Swing clearance: −w · max(0, target − the swing foot's height above the ground) while
    /// a foot swings.
    pub clearance: f64,
    /// Stance feet off the ground: −w per foot of the gait's stance (all four in a shift,
    /// the three others in a swing) that has no contact after the step.
    pub stance_off: f64,
    /// Contact changes: −w per foot that touched down or lifted off in the step.
    pub contact_change: f64,
}

impl RewardTerms {
    /// Each term's `info` key, in the order of [`RewardTerms::values`].
    pub const NAMES: [&'static str; 11] = [
        "reward_forward",
        "reward_survive",
        "reward_ctrl",
        "reward_tilt",
        "reward_stability",
        "reward_slip",
        "reward_swing_contact",
        "reward_action_rate",
        "reward_clearance",
        "reward_stance_off",
        "reward_contact_change",
    ];

    /// The terms in the order of [`RewardTerms::NAMES`].
    pub fn values(&self) -> [f64; 11] {
        [
            self.forward,
            self.survive,
            self.ctrl,
            self.tilt,
            self.stability,
            self.slip,
            self.swing_contact,
            self.action_rate,
            self.clearance,
            self.stance_off,
            self.contact_change,
        ]
    }

    /// The reward: the sum of the terms, in this fixed order.
    pub fn total(&self) -> f64 {
        self.values().iter().sum()
    }
}

/// What a step did, as the reward reads it.
pub(crate) struct StepFacts<'a> {
    /// The control period, s.
    pub dt: f64,
    /// The COM's forward (world x) travel in the step, m.
    pub forward_travel: f64,
    /// The step ended the episode.
    pub terminated: bool,
    /// The clipped action.
    pub action: &'a [f64],
    /// The previous step's action, clipped as this one (`None` before the episode's first).
    pub previous_action: Option<&'a [f64]>,
    /// The body's tilt from upright, rad.
    pub tilt: f64,
    /// The static stability margin after the step, m.
    pub margin: f64,
    /// Foot contacts before and after the step.
    pub contacts_before: [bool; NUM_LEGS],
    pub contacts: [bool; NUM_LEGS],
    /// Each foot's slip at its contact in the step, m.
    pub foot_slip: [f64; NUM_LEGS],
    /// The gait's stance feet after the step (all four in a shift).
    pub stance: [bool; NUM_LEGS],
    /// While a foot swings after the step: which, and its lowest point's height above the
    /// ground under its centre, m.
    pub swing: Option<(usize, f64)>,
}

impl RewardWeights {
    /// The reward terms of a step that did not diverge.
    pub(crate) fn terms(&self, f: &StepFacts<'_>) -> RewardTerms {
        let both = |i: usize| f.contacts_before[i] && f.contacts[i];
        let slip_speed: f64 = (0..NUM_LEGS)
            .filter(|&i| both(i))
            .map(|i| f.foot_slip[i] / f.dt)
            .sum();
        let n = f.action.len();
        // The step before an episode's first is taken as zero.
        let previous = |i: usize| f.previous_action.map_or(0.0, |p| p[i]);
        let rate = (0..n)
            .map(|i| (f.action[i] - previous(i)).powi(2))
            .sum::<f64>()
            / n as f64;
        let off = (0..NUM_LEGS)
            .filter(|&i| f.stance[i] && !f.contacts[i])
            .count();
        let changes = (0..NUM_LEGS)
            .filter(|&i| f.contacts_before[i] != f.contacts[i])
            .count();
        RewardTerms {
            forward: self.forward_reward_weight
                * (f.forward_travel / f.dt).min(self.forward_speed_cap),
            survive: if f.terminated {
                0.0
            } else {
                self.healthy_reward
            },
            ctrl: -self.ctrl_cost_weight * f.action.iter().map(|x| x * x).sum::<f64>() / n as f64,
            tilt: -self.tilt_cost_weight * f.tilt.powi(2),
            stability: self.stability_reward_weight * f.margin.clamp(-0.05, 0.05),
            slip: -self.slip_cost_weight * slip_speed,
            swing_contact: match f.swing {
                Some((leg, _)) if f.contacts[leg] => -self.swing_contact_cost_weight,
                _ => 0.0,
            },
            action_rate: if self.action_rate_cost_weight == 0.0 {
                0.0
            } else {
                -self.action_rate_cost_weight * rate
            },
            clearance: match f.swing {
                Some((_, gap)) => {
                    -self.clearance_cost_weight * (self.clearance_target - gap).max(0.0)
                }
                None => 0.0,
            },
            stance_off: -self.stance_off_cost_weight * off as f64,
            contact_change: -self.contact_change_cost_weight * changes as f64,
        }
    }
}
