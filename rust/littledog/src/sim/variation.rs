//! How one episode's physical robot and ground differ from the nominal model (domain
//! randomisation draws these: `env::randomization`). Only the simulated physics varies: the
//! kinematics the readout and the controllers use stay the nominal model's, as a real robot's
//! software knows only its nominal model.

use nalgebra::Vector3;

use crate::error::Error;

/// The physical variation of an episode; the default is none (the nominal model, bit for bit).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhysicsVariation {
    /// Foot-ground friction coefficient, replacing the options' (None: the options').
    pub friction: Option<f64>,
    /// Factor on the body's (trunk's) mass and inertia. Default 1.
    pub body_mass_scale: f64,
    /// Offset of the body's centre of mass, body frame, m. Default zero.
    pub body_com_offset: Vector3<f64>,
    /// Factor on every servo's proportional gain. Default 1.
    pub kp_scale: f64,
    /// Factor on every servo's damping gain. Default 1.
    pub kd_scale: f64,
}

impl Default for PhysicsVariation {
    fn default() -> Self {
        PhysicsVariation {
            friction: None,
            body_mass_scale: 1.0,
            body_com_offset: Vector3::zeros(),
            kp_scale: 1.0,
            kd_scale: 1.0,
        }
    }
}

impl PhysicsVariation {
    /// Fails on a friction outside [0, 10], a scale outside [0.1, 10] or an offset above 5 cm.
    pub fn validate(&self) -> Result<(), Error> {
        if let Some(f) = self.friction {
            if !(f.is_finite() && (0.0..=10.0).contains(&f)) {
                return Err(Error::invalid(
                    "friction",
                    format!("must be in [0, 10], got {f}"),
                ));
            }
        }
        for (name, s) in [
            ("body_mass_scale", self.body_mass_scale),
            ("kp_scale", self.kp_scale),
            ("kd_scale", self.kd_scale),
        ] {
            if !(s.is_finite() && (0.1..=10.0).contains(&s)) {
                return Err(Error::invalid(
                    name,
                    format!("must be in [0.1, 10], got {s}"),
                ));
            }
        }
        let d = self.body_com_offset;
        if !(d.iter().all(|x| x.is_finite()) && d.norm() <= 0.05) {
            return Err(Error::invalid(
                "body_com_offset",
                "must be finite and at most 5 cm",
            ));
        }
        Ok(())
    }
}
