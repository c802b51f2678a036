//! The servo command: what the simulated position servos track during a control step, position
//! targets q_cmd always within the joint limits and a velocity reference for their damping
//! term. It owns the integration q_cmd ← clamp(q_cmd + q̇ Δt) of a controller's joint rates
//! (docs/DESIGN.md §3), so that no caller integrates or clamps on its own; [`super::Simulation::step`]
//! takes nothing else.
//!
//! The command cannot wind up, neither past a limit nor against the ground: it leads the
//! measured angles by at most the servo's saturation error e_sat = τ_max / k_p per joint (0.4 rad
//! at LittleDog's hardware gains, 3 N·m / 7.5 N·m/rad). Beyond it the servo's torque is at its
//! limit, so more lead adds no force; rates the stance feet do not allow (the whole-body
//! controllers assume feet that do not move) would otherwise pile up in q_cmd as stored
//! stress, released all at once when a foot slips or lifts.

use crate::error::{ensure_finite, Error};
use crate::model::{JointVector, Model};

/// Position targets within the joint limits and a velocity reference, rad and rad/s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointCommand {
    position: JointVector,
    velocity: JointVector,
    lower: JointVector,
    upper: JointVector,
    /// e_sat, the largest lead over the measured angles, rad.
    max_lead: JointVector,
    /// Added to the position targets the servos track ([`JointCommand::target`]), rad: the
    /// load compensation's deflections (`crate::gait::load_compensation`). Zero unless set.
    offset: JointVector,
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
            max_lead: JointVector::from_fn(|j, _| {
                model.servo.torque_limit / model.servo.kp[j % crate::model::JOINTS_PER_LEG]
            }),
            offset: JointVector::zeros(),
        };
        c.set_position(q)?;
        Ok(c)
    }

    /// Position targets `q`, clamped to the limits, with a zero velocity reference (a hold).
    /// Fails on a NaN or infinite angle and then changes nothing.
    pub fn set_position(&mut self, q: &JointVector) -> Result<(), Error> {
        ensure_finite("q_target", q.iter())?;
        self.position = self.clamped(q);
        self.velocity = JointVector::zeros();
        Ok(())
    }

    /// Integrates joint rates over `dt` from the servos' state at `measured` angles:
    /// q_cmd ← q_cmd + q̇ Δt, kept within e_sat of `measured` and within the joint limits, with
    /// q̇ as the velocity reference. Fails on a NaN or infinite rate or angle and then changes
    /// nothing.
    pub fn integrate(
        &mut self,
        qdot: &JointVector,
        dt: f64,
        measured: &JointVector,
    ) -> Result<(), Error> {
        ensure_finite("qdot_target", qdot.iter())?;
        ensure_finite("q_measured", measured.iter())?;
        let next = self.position + qdot * dt;
        let led = next
            .zip_map(&(measured - self.max_lead), f64::max)
            .zip_map(&(measured + self.max_lead), f64::min);
        self.position = self.clamped(&led);
        self.velocity = *qdot;
        Ok(())
    }

    /// e_sat per joint: the largest lead of the position target over the measured angle, rad.
    pub fn max_lead(&self) -> &JointVector {
        &self.max_lead
    }

    /// Position targets `q` (clamped to the limits) with the velocity reference `qdot`: a
    /// recorded command played back. Fails on a NaN or infinite value and then changes nothing.
    pub fn set(&mut self, q: &JointVector, qdot: &JointVector) -> Result<(), Error> {
        ensure_finite("q_target", q.iter())?;
        ensure_finite("qdot_target", qdot.iter())?;
        self.position = self.clamped(q);
        self.velocity = *qdot;
        Ok(())
    }

    /// Sets the offsets added to the position targets the servos track (the integrated
    /// targets stay as they are). Fails on a NaN or infinite offset and then changes nothing.
    pub fn set_offset(&mut self, offset: &JointVector) -> Result<(), Error> {
        ensure_finite("q_offset", offset.iter())?;
        self.offset = *offset;
        Ok(())
    }

    /// What the servos track: the position targets plus the offsets, within the joint limits
    /// (the position targets themselves with no offset set).
    pub fn target(&self) -> JointVector {
        self.clamped(&(self.position + self.offset))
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
        // The joints follow the command (measured = commanded), so only the limits bind.
        for _ in 0..1000 {
            let q = *c.position();
            c.integrate(&up, 0.01, &q).unwrap();
        }
        assert_eq!(
            *c.position(),
            hi,
            "10 rad of integration ends at the upper limits"
        );
        // No wind-up: one step back leaves the limit by exactly that step.
        let q = *c.position();
        c.integrate(&(-up), 0.01, &q).unwrap();
        for j in 0..12 {
            assert!((c.position()[j] - (hi[j] - 0.01)).abs() < 1e-12);
        }
        c.set_position(&JointVector::repeat(-10.0)).unwrap();
        assert_eq!(*c.position(), lo);
        assert_eq!(*c.velocity(), JointVector::zeros());
    }

    #[test]
    fn the_lead_over_blocked_joints_stops_at_the_servo_saturation() {
        let model = Model::littledog();
        let home = model.home_pose();
        let mut c = JointCommand::hold(&model, &home).unwrap();
        // The joints cannot move (feet against the ground): 3 s of 0.2 rad/s would be a 0.6 rad
        // lead; it stops at τ_max / k_p, the knee's 3 / 6.7 and the hips' 3 / 7.5 rad.
        let rate = JointVector::repeat(0.2);
        for _ in 0..300 {
            c.integrate(&rate, 0.01, &home).unwrap();
        }
        for j in 0..12 {
            let sat = model.servo.torque_limit / model.servo.kp[j % 3];
            assert!(
                ((c.position()[j] - home[j]) - sat).abs() < 1e-12,
                "joint {j}"
            );
            assert_eq!(c.max_lead()[j], sat);
        }
        // Reversing takes effect at once: one step back is one step less lead.
        c.integrate(&(-rate), 0.01, &home).unwrap();
        for j in 0..12 {
            let sat = model.servo.torque_limit / model.servo.kp[j % 3];
            assert!(((c.position()[j] - home[j]) - (sat - 0.002)).abs() < 1e-12);
        }
    }

    #[test]
    fn non_finite_input_is_refused_and_changes_nothing() {
        let model = Model::littledog();
        let mut c = JointCommand::hold(&model, &model.home_pose()).unwrap();
        let home = model.home_pose();
        c.integrate(&JointVector::repeat(0.5), 0.01, &home).unwrap();
        let before = c;
        let mut bad = JointVector::zeros();
        bad[4] = f64::NAN;
        assert!(c.integrate(&bad, 0.01, &home).is_err());
        assert!(c.integrate(&home, 0.01, &bad).is_err());
        assert!(c.set_position(&bad).is_err());
        bad[4] = f64::INFINITY;
        assert!(c.integrate(&bad, 0.01, &home).is_err());
        assert_eq!(c, before);
        assert!(JointCommand::hold(&model, &bad).is_err());
    }

    #[test]
    fn the_servos_track_the_targets_plus_the_offsets_within_the_limits() {
        let model = Model::littledog();
        let home = model.home_pose();
        let mut c = JointCommand::hold(&model, &home).unwrap();
        assert_eq!(c.target(), home);
        let mut offset = JointVector::zeros();
        offset[1] = 0.05;
        offset[2] = -10.0;
        c.set_offset(&offset).unwrap();
        let t = c.target();
        assert!((t[1] - (home[1] + 0.05)).abs() < 1e-15);
        assert_eq!(t[2], model.lower_limits()[2]);
        assert_eq!(
            *c.position(),
            home,
            "the integrated targets stay as they were"
        );
        let before = c;
        offset[4] = f64::NAN;
        assert!(c.set_offset(&offset).is_err());
        assert_eq!(c, before);
    }
}
