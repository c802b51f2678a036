//! The reference forward push ([`super::ComPush`]) and when it pauses.
//!
//! With `com_speed` the COM command carries a steady forward velocity along the heading, under
//! the COM guard like the policy's own forward action. A static crawl cannot follow a push
//! blindly: the push moves the COM whatever the legs do, and on the rocks the compensated
//! crawl (`docs/presets.md`) fell when the COM went on while the legs could
//! not. Two pauses, each off by default, withhold the push (never the policy's action):
//!
//! - [`super::ComPush::waits`]: while the lift-off gate holds a four-foot phase
//!   past its nominal length ([`super::GaitScheduler::gate_waiting`]). Under the push the COM
//!   stayed pinned against the coming triangle's front edge, 3 mm inside it, short of both
//!   the guard's 6 mm and the gate's 3.9 mm, for seconds, until the body pitched over its
//!   front feet.
//! - [`super::ComPush::lead`]: while the COM is more than a set distance ahead
//!   of the mean of the four feet along the heading ([`com_lead`]). Pushed at 6 cm/s, the
//!   compensated crawl's falls came with the COM 8–9 cm ahead of the feet, where it walks a
//!   median 1.2 cm (3.2 cm at the 99th percentile): the feet had fallen behind a COM that
//!   kept going.

use nalgebra::{UnitQuaternion, Vector3};

use crate::model::NUM_LEGS;

/// How far the COM is ahead of the mean of `feet` (world positions), m, along the heading
/// `heading` (a yaw rotation, world from heading frame): the mean's offset turned into the
/// heading frame, its forward part; negative when the COM is behind it.
pub fn com_lead(
    com: &Vector3<f64>,
    feet: &[Vector3<f64>; NUM_LEGS],
    heading: &UnitQuaternion<f64>,
) -> f64 {
    let mean = feet.iter().sum::<Vector3<f64>>() / NUM_LEGS as f64;
    let way = com - mean;
    (heading.inverse() * Vector3::new(way.x, way.y, 0.0)).x
}

/// Whether the push pauses this control step: with `waits`, while the gate is waiting
/// (`gate_waiting`); with a `lead_limit`, while the COM's lead ([`com_lead`], which `lead`
/// computes only then) exceeds it.
pub fn push_paused(
    waits: bool,
    gate_waiting: bool,
    lead_limit: Option<f64>,
    lead: impl FnOnce() -> f64,
) -> bool {
    (waits && gate_waiting) || lead_limit.is_some_and(|limit| lead() > limit)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lead_is_the_coms_way_ahead_of_the_feet_along_the_heading() {
        // A 20 × 14 cm stance about (1, 2) on a 3 cm step, the body heading along +y (yaw 90°).
        let feet = [
            Vector3::new(1.07, 2.1, 0.03),
            Vector3::new(0.93, 2.1, 0.03),
            Vector3::new(1.07, 1.9, 0.0),
            Vector3::new(0.93, 1.9, 0.0),
        ];
        let heading = UnitQuaternion::from_euler_angles(0.0, 0.0, std::f64::consts::FRAC_PI_2);
        // 3 cm along +y is 3 cm ahead; 5 cm to the side (−x, the body's right) and any height
        // count for nothing.
        let com = Vector3::new(0.95, 2.03, 0.14);
        assert!((com_lead(&com, &feet, &heading) - 0.03).abs() < 1e-12);
        // Behind the feet: negative. Heading along +x, the same COM is 5 cm behind.
        assert!((com_lead(&com, &feet, &UnitQuaternion::identity()) + 0.05).abs() < 1e-12);
    }

    #[test]
    fn the_push_pauses_only_for_the_conditions_asked_for() {
        let never = || -> f64 { panic!("the lead is not needed without a limit") };
        assert!(!push_paused(false, true, None, never));
        assert!(push_paused(true, true, None, never));
        assert!(!push_paused(true, false, None, never));
        assert!(push_paused(false, false, Some(0.02), || 0.021));
        assert!(!push_paused(false, false, Some(0.02), || 0.02));
        assert!(!push_paused(true, false, Some(0.02), || -0.1));
    }
}
