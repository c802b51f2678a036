//! Feedback gains of the task commands, ẋ_cmd = ẋ_des + K (x_des − x_measured), and of the
//! redundancy-resolution references. One set is shared by every controller in a comparison.
//!
//! The paper gives no values; these are the project's choices, made once and used unchanged by
//! all three controllers. The task gains were chosen from a sweep of the case table
//! (`littledog cases --com-gain K --swing-gain K`, K = 1, 2, 4, 10; README, "What was varied"):
//! the simulated robot stands on compliant position servos (kp = 7.5 N·m/rad), and at
//! K = 4 /s and above the three-foot cases rock the body until it tips over, for every
//! controller; at 2 /s none of the tracking loops oscillates.

use crate::error::Error;

/// Task feedback gains, 1/s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    /// COM position feedback K_M. Default 2 /s.
    pub com: f64,
    /// Swing-foot position feedback K_SW. Default 2 /s.
    pub swing: f64,
    /// Body orientation feedback K_R (single-leg controller and the hybrid's reference).
    /// Default 5 /s.
    pub orientation: f64,
    /// Workspace-centering gain k in q̇_ref = −k (q − q₀). Default 2 /s.
    pub centering: f64,
}

impl Default for Gains {
    fn default() -> Self {
        Gains {
            com: 2.0,
            swing: 2.0,
            orientation: 5.0,
            centering: 2.0,
        }
    }
}

impl Gains {
    /// Fails unless every gain is finite and non-negative.
    pub fn validate(&self) -> Result<(), Error> {
        for (name, g) in [
            ("gains.com", self.com),
            ("gains.swing", self.swing),
            ("gains.orientation", self.orientation),
            ("gains.centering", self.centering),
        ] {
            if !(g.is_finite() && g >= 0.0) {
                return Err(Error::invalid(
                    name,
                    format!("must be finite and >= 0, got {g}"),
                ));
            }
        }
        Ok(())
    }
}
