//! Simulation options with their documented defaults.

use crate::error::Error;

/// How the rapier3d world is stepped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimOptions {
    /// Physics time step, s. Default 0.001 (1 ms). Project choice, from the time-step sweep
    /// of `littledog cases --sweep` (see README): the case table at 1 ms matches 0.5 ms.
    pub physics_dt: f64,
    /// Control period, s: targets are held for `control_dt / physics_dt` physics steps.
    /// Default 0.01 (100 Hz, what LittleDog's host computer ran). Must be a whole multiple
    /// of `physics_dt`.
    pub control_dt: f64,
    /// rapier's `num_solver_iterations` (substeps per physics step). Default 4 (rapier's
    /// default; fewer let the feet creep at 5 ms, see DESIGN.md §4).
    pub solver_iterations: usize,
    /// Foot-ground friction coefficient. Default: the model's (1.0).
    pub friction: Option<f64>,
}

impl Default for SimOptions {
    fn default() -> Self {
        SimOptions {
            physics_dt: 0.001,
            control_dt: 0.01,
            solver_iterations: 4,
            friction: None,
        }
    }
}

impl SimOptions {
    /// Physics steps per control step.
    pub fn substeps(&self) -> usize {
        (self.control_dt / self.physics_dt).round() as usize
    }

    /// Fails on values out of their domain.
    pub fn validate(&self) -> Result<(), Error> {
        if !(self.physics_dt.is_finite() && self.physics_dt > 0.0 && self.physics_dt <= 0.02) {
            return Err(Error::invalid(
                "physics_dt",
                format!("must be in (0, 0.02] s, got {}", self.physics_dt),
            ));
        }
        if !(self.control_dt.is_finite()
            && self.control_dt >= self.physics_dt
            && self.control_dt <= 1.0)
        {
            return Err(Error::invalid(
                "control_dt",
                format!("must be in [physics_dt, 1] s, got {}", self.control_dt),
            ));
        }
        let ratio = self.control_dt / self.physics_dt;
        if (ratio - ratio.round()).abs() > 1e-6 * ratio {
            return Err(Error::invalid(
                "control_dt",
                format!(
                    "must be a whole multiple of physics_dt ({} / {})",
                    self.control_dt, self.physics_dt
                ),
            ));
        }
        if !(1..=64).contains(&self.solver_iterations) {
            return Err(Error::invalid("solver_iterations", "must be in 1..=64"));
        }
        if let Some(f) = self.friction {
            if !(f.is_finite() && (0.0..=10.0).contains(&f)) {
                return Err(Error::invalid(
                    "friction",
                    format!("must be in [0, 10], got {f}"),
                ));
            }
        }
        Ok(())
    }
}
