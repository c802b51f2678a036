//! Closed-form inverse kinematics of one leg: the joint angles that put the foot centre at a
//! body-frame target, within the joint limits, or [`Error::OutOfReach`] saying why not.
//!
//! The roll angle follows from the fact that, in the hip-roll frame, the whole pitch/knee chain
//! lies in the plane y = `roll_to_pitch.y`; the knee from the law of cosines on the planar
//! two-link chain; the pitch from the angle between the chain's vector and the target. Of the
//! up to four solutions, those within the limits are kept and the one closest to a seed
//! (default: the home pose) is returned. The geometry assumption (no y offsets below the hip
//! pitch) is what [`crate::model::Model::validate`] checks.

use std::f64::consts::PI;

use nalgebra::{Rotation3, Vector3};

use crate::error::Error;
use crate::leg::foot_position;
use crate::model::LegParams;

/// Foot-position error above which a solution is rejected (numerical guard), m.
const RESIDUAL_TOLERANCE: f64 = 1e-9;

/// Angle `a` moved by a whole number of turns into `[lo, hi]`, if one exists.
fn wrap_into(a: f64, lo: f64, hi: f64) -> Option<f64> {
    let mut x = (a + PI).rem_euclid(2.0 * PI) - PI;
    while x > lo {
        x -= 2.0 * PI;
    }
    while x < lo {
        x += 2.0 * PI;
    }
    (x <= hi).then_some(x)
}

/// Joint angles (roll, pitch, knee) that put `leg`'s foot centre at `target` (body frame).
///
/// `seed` picks among the valid solutions (closest in joint space); `None` means the home pose.
pub fn leg_ik(
    leg: &LegParams,
    target: &Vector3<f64>,
    seed: Option<[f64; 3]>,
) -> Result<[f64; 3], Error> {
    let out = |reason: String| Error::OutOfReach {
        leg: leg.leg.name(),
        reason,
    };
    if !target.iter().all(|c| c.is_finite()) {
        return Err(Error::invalid("target", "contains NaN or infinite values"));
    }
    let seed = seed.unwrap_or(leg.home);
    let d = target - leg.hip_position;
    let w = leg.roll_to_pitch.y;
    let r = d.y.hypot(d.z);
    if r < w.abs() {
        return Err(out(format!(
            "target is {r:.4} m from the roll axis, closer than the hip offset {:.4} m",
            w.abs()
        )));
    }
    let beta = d.z.atan2(d.y);
    let spread = (w / r).clamp(-1.0, 1.0).acos();
    let u = leg.pitch_to_knee;
    let l = leg.knee_to_foot;
    let a = u.x * l.x + u.z * l.z;
    let b = u.x * l.z - u.z * l.x;
    let coupling = a.hypot(b);
    let gamma = b.atan2(a);

    let mut best: Option<([f64; 3], f64)> = None;
    let mut reach_error = None;
    for roll in [beta + spread, beta - spread] {
        let in_roll = Rotation3::from_axis_angle(&Vector3::x_axis(), -roll) * d;
        let p = in_roll - leg.roll_to_pitch;
        let cos_arg =
            (p.x * p.x + p.z * p.z - u.norm_squared() - l.norm_squared()) / (2.0 * coupling);
        if !(-1.0..=1.0).contains(&cos_arg) {
            reach_error = Some(format!(
                "target is {:.4} m from the hip pitch; the leg reaches {:.4}..{:.4} m",
                p.x.hypot(p.z),
                (u.norm() - l.norm()).abs(),
                u.norm() + l.norm()
            ));
            continue;
        }
        for knee in [gamma + cos_arg.acos(), gamma - cos_arg.acos()] {
            let (s, c) = knee.sin_cos();
            // v = u + R_y(knee) l, in the (x, z) plane of the hip-roll frame.
            let vx = u.x + l.x * c + l.z * s;
            let vz = u.z - l.x * s + l.z * c;
            let pitch = p.x.atan2(p.z) - vx.atan2(vz);
            let raw = [roll, pitch, knee];
            let mut q = [0.0; 3];
            let mut ok = true;
            for k in 0..3 {
                match wrap_into(raw[k], leg.lower_limits[k], leg.upper_limits[k]) {
                    Some(x) => q[k] = x,
                    None => ok = false,
                }
            }
            if !ok || (foot_position(leg, q) - target).norm() > RESIDUAL_TOLERANCE {
                continue;
            }
            let dist: f64 = (0..3).map(|k| (q[k] - seed[k]).powi(2)).sum();
            if best.is_none_or(|(_, bd)| dist < bd) {
                best = Some((q, dist));
            }
        }
    }
    match best {
        Some((q, _)) => Ok(q),
        None => Err(out(reach_error.unwrap_or_else(|| {
            "every geometric solution violates the joint limits".to_string()
        }))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Leg, Model};

    #[test]
    fn ik_recovers_home_pose() {
        let m = Model::littledog();
        for leg in Leg::ALL {
            let p = m.leg(leg);
            let q = leg_ik(p, &foot_position(p, p.home), None).unwrap();
            for k in 0..3 {
                assert!((q[k] - p.home[k]).abs() < 1e-9, "{leg:?} {q:?}");
            }
        }
    }

    #[test]
    fn ik_rejects_far_target() {
        let m = Model::littledog();
        let p = m.leg(Leg::FL);
        let err = leg_ik(p, &Vector3::new(0.1, 0.06, -0.4), None).unwrap_err();
        assert!(matches!(err, Error::OutOfReach { leg: "FL", .. }), "{err}");
        assert!(leg_ik(p, &Vector3::new(f64::NAN, 0.0, 0.0), None).is_err());
    }
}
