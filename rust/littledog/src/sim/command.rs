//! The servo command: what the simulated position servos track during a control step, position
//! targets q_cmd always within the joint limits and a velocity reference for their damping
//! term. It owns the integration q_cmd ← clamp(q_cmd + q̇ Δt) of a controller's joint rates
//! (docs/DESIGN.md §3), so that no caller integrates or clamps on its own and the command
//! cannot wind up past a limit; [`super::Simulation::step`] takes nothing else.

use crate::error::{ensure_finite, Error};
use crate::model::{JointVector, Model};

/// Position targets within the joint limits and a velocity reference, rad and rad/s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointCommand {
    position: JointVector,
    velocity: JointVector,
    lower: JointVector,
    upper: JointVector,
}

impl JointCommand {
    /// Holds `q` (clamped to `model`'s joint limits) with a zero velocity reference. Fails on a
    /// NaN or infinite angle.
    pub fn hold(model: &Model, q: &JointVector) -> Result<JointCommand, Error> {
        let mut c = JointCommand {
            position: JointVector::zeros(),
            velocity: JointVector::zeros(),
            lower: model.lower_limits(),
            upper: model.upper_limits(),
        };
        c.set_position(q)?;
        Ok(c)
    }

    /// Position targets `q`, clamped to the limits, with a zero velocity reference (the joint
    /// action). Fails on a NaN or infinite angle and then changes nothing.
    pub fn set_position(&mut self, q: &JointVector) -> Result<(), Error> {
        ensure_finite("q_target", q.iter())?;
        self.position = self.clamped(q);
        self.velocity = JointVector::zeros();
        Ok(())
    }

    /// Integrates joint rates over `dt`: q_cmd ← clamp(q_cmd + q̇ Δt), with q̇ as the velocity
    /// reference. Fails on a NaN or infinite rate and then changes nothing.
    pub fn integrate(&mut self, qdot: &JointVector, dt: f64) -> Result<(), Error> {
        ensure_finite("qdot_target", qdot.iter())?;
        self.position = self.clamped(&(self.position + qdot * dt));
        self.velocity = *qdot;
        Ok(())
    }

    /// Keeps the position targets with a zero velocity reference.
    pub fn stop(&mut self) {
        self.velocity = JointVector::zeros();
    }

    /// Position targets, rad, within the joint limits.
    pub fn position(&self) -> &JointVector {
        &self.position
    }

    /// Velocity reference, rad/s.
    pub fn velocity(&self) -> &JointVector {
        &self.velocity
    }

    fn clamped(&self, q: &JointVector) -> JointVector {
        q.zip_map(&self.lower, f64::max)
            .zip_map(&self.upper, f64::min)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integration_stops_at_the_limits_and_comes_back_at_once() {
        let model = Model::littledog();
        let (lo, hi) = (model.lower_limits(), model.upper_limits());
        let mut c = JointCommand::hold(&model, &model.home_pose()).unwrap();
        let up = JointVector::repeat(1.0);
        for _ in 0..1000 {
            c.integrate(&up, 0.01).unwrap();
        }
        assert_eq!(
            *c.position(),
            hi,
            "10 rad of integration ends at the upper limits"
        );
        // No wind-up: one step back leaves the limit by exactly that step.
        c.integrate(&(-up), 0.01).unwrap();
        for j in 0..12 {
            assert!((c.position()[j] - (hi[j] - 0.01)).abs() < 1e-12);
        }
        c.set_position(&JointVector::repeat(-10.0)).unwrap();
        assert_eq!(*c.position(), lo);
        assert_eq!(*c.velocity(), JointVector::zeros());
    }

    #[test]
    fn non_finite_input_is_refused_and_changes_nothing() {
        let model = Model::littledog();
        let mut c = JointCommand::hold(&model, &model.home_pose()).unwrap();
        c.integrate(&JointVector::repeat(0.5), 0.01).unwrap();
        let before = c;
        let mut bad = JointVector::zeros();
        bad[4] = f64::NAN;
        assert!(c.integrate(&bad, 0.01).is_err());
        assert!(c.set_position(&bad).is_err());
        bad[4] = f64::INFINITY;
        assert!(c.integrate(&bad, 0.01).is_err());
        assert_eq!(c, before);
        assert!(JointCommand::hold(&model, &bad).is_err());
    }
}
