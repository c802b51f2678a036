//! The reference COM height ([`super::ReferenceCom::height`]): a vertical COM velocity
//! that holds the COM a set height above the stance feet, which the policy's vertical COM
//! action adds to.
//!
//! The whole-body IK tracks a COM target that the COM command moves, kept within a lead of
//! the measured COM (`CrawlEnv::advance`), so with zero vertical action the target follows
//! whatever height the COM has: a swing's sag stays. With zero actions the reference crawl
//! with the timed swing (`swing_duration=0.25`) sank on the flat board until its body was
//! below half its standing height (`"height"` falls, 8 of 8 episodes), and on the rough
//! board its COM came down from 13.8 cm to 9.5 cm over feet standing on rocks, until a knee
//! hit one. A crawl controller holds its body's height over its feet; this is that term.
//!
//! The height to hold is the caller's: on the rocks at difficulty 0.4 the untimed reference
//! crawl with `com_centering` fell in 13 of 20 minute-long episodes holding the home pose's
//! 0.13 m, in 1 holding 0.11 m and in none without the hold (its body sinks slowly, and a
//! lower body stands better on rocks); `littledog.gaits.TIMED` holds 0.11 m.

use nalgebra::Vector3;

use super::foothold::REFERENCE_COM_SPEED;

/// The reference COM height's feedback gain, 1/s. Project choice: a 1 cm sag closes at
/// 2 cm/s, within the reference COM shift's largest speed ([`REFERENCE_COM_SPEED`], which
/// also bounds this term), so that the height is held over a swing (0.25–0.8 s) without
/// jerking the body.
pub const REFERENCE_HEIGHT_GAIN: f64 = 2.0;

/// The reference vertical COM velocity, m/s (up): [`REFERENCE_HEIGHT_GAIN`] times the way
/// from the COM's height to `height` above the mean height of `feet` (the stance feet's
/// centres), at most [`REFERENCE_COM_SPEED`] either way; zero without feet.
pub fn reference_height_velocity<'a>(
    height: f64,
    feet: impl Iterator<Item = &'a Vector3<f64>>,
    com: &Vector3<f64>,
) -> f64 {
    let (sum, n) = feet.fold((0.0, 0usize), |(sum, n), f| (sum + f.z, n + 1));
    if n == 0 {
        return 0.0;
    }
    let error = height + sum / n as f64 - com.z;
    (REFERENCE_HEIGHT_GAIN * error).clamp(-REFERENCE_COM_SPEED, REFERENCE_COM_SPEED)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_reference_height_closes_on_the_height_above_the_feet_at_a_bounded_speed() {
        let feet = [
            Vector3::new(0.1, 0.07, 0.01),
            Vector3::new(0.1, -0.07, 0.03),
            Vector3::new(-0.1, 0.07, 0.02),
        ];
        // Mean foot height 2 cm: the COM's wanted height is 0.13 + 0.02 = 0.15 m.
        let at = |z: f64| reference_height_velocity(0.13, feet.iter(), &Vector3::new(0.0, 0.0, z));
        assert!(at(0.15).abs() < 1e-12);
        // 5 mm low: up at 2 /s × 5 mm = 1 cm/s; 5 mm high: down as fast.
        assert!((at(0.145) - 0.01).abs() < 1e-12);
        assert!((at(0.155) + 0.01).abs() < 1e-12);
        // Far off: the speed bound, either way.
        assert_eq!(at(0.05), REFERENCE_COM_SPEED);
        assert_eq!(at(0.30), -REFERENCE_COM_SPEED);
        assert_eq!(
            reference_height_velocity(0.13, std::iter::empty(), &Vector3::zeros()),
            0.0
        );
    }
}
