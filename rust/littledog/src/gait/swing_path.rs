//! The timed reference swing ([`super::ReferenceSwing::duration`]): a swing path of a set
//! duration from the foot's lift-off point, over the ground between, to its target, which
//! the swing foot tracks (the path's velocity plus a feedback on its position) and the
//! policy's swing action adds to.
//!
//! The path is the usual one of a crawl controller's swing (LittleDog's terrain controllers
//! planned theirs as splines of a set duration over the board's height map): the foot rises
//! to an apex in the first quarter of the swing, moves across between 10 % and 90 % of it,
//! and comes down in the last quarter, each part a minimum-jerk polynomial, so that the
//! path's position and velocity are continuous and its velocity is zero at both ends. It
//! aims [`SWING_PATH_SINK`] below the target's ground so that the foot touches down by the
//! path's end; a foot still in the air after it goes straight down at [`REFERENCE_DESCENT`].
//!
//! Where [`super::foothold`]'s untimed reference swing lifts the foot, then heads for the
//! target at a gain and lowers it near the target, one after the other, this one overlaps
//! the three: a swing of 0.25 s carries a foot 10 cm at a peak of 0.94 m/s ([`ACROSS`]),
//! within the servos' speed (hips 7 rad/s on 15 cm legs, about 1 m/s).

use nalgebra::Vector3;

use super::foothold::REFERENCE_DESCENT;

/// Where in the swing (fraction of its duration) the rise to the apex ends.
pub const RISE_END: f64 = 0.25;
/// Where in the swing the descent from the apex starts.
pub const DESCENT_START: f64 = 0.75;
/// The fractions of the swing between which the foot moves across (minimum jerk): its peak
/// speed is 1.875 / 0.8 = 2.3 times the way over the duration.
pub const ACROSS: (f64, f64) = (0.1, 0.9);
/// The apex's least height above the higher of the path's two ends, m. Project choice: with
/// the path's clearance over the ground between ([`super::foothold::path_clearance_height`],
/// 1.5 cm above the highest ground) it lifts the foot over what perception sees, and on the
/// flat ground a 2 cm lift, twice the foot's radius.
pub const SWING_PATH_LIFT: f64 = 0.02;
/// How far below the target's ground (m) the path ends: a foot that lands a little short
/// still touches down by the path's end. Project choice: the foot's radius.
pub const SWING_PATH_SINK: f64 = 0.01;
/// The feedback gain on the path's position, 1/s. Project choice: a 1 cm lag closes at
/// 15 cm/s, and the gain times the control step (0.15) keeps the loop well damped.
pub const SWING_PATH_GAIN: f64 = 15.0;

/// A minimum-jerk blend over `s` in [0, 1] and its derivative: 0 and 1 outside.
fn min_jerk(s: f64) -> (f64, f64) {
    if s <= 0.0 {
        (0.0, 0.0)
    } else if s >= 1.0 {
        (1.0, 0.0)
    } else {
        let s2 = s * s;
        (
            s2 * s * (10.0 - 15.0 * s + 6.0 * s2),
            30.0 * s2 * (1.0 - 2.0 * s + s2),
        )
    }
}

/// One swing's path, planned at its start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SwingPath {
    start: Vector3<f64>,
    end: Vector3<f64>,
    apex: f64,
    duration: f64,
}

impl SwingPath {
    /// The path of `duration` s from `start` (the foot's centre at lift-off, world) to
    /// `target`: the foot's centre resting on the ground there (world x, y and the ground's
    /// height plus the foot's radius). Its apex is `clearance` (the height the foot must
    /// clear between, `None` where no terrain is known) or [`SWING_PATH_LIFT`] above the
    /// higher end, whichever is higher.
    pub fn new(
        start: Vector3<f64>,
        target: Vector3<f64>,
        clearance: Option<f64>,
        duration: f64,
    ) -> SwingPath {
        let apex = (start.z.max(target.z) + SWING_PATH_LIFT).max(clearance.unwrap_or(f64::MIN));
        SwingPath {
            start,
            end: target - Vector3::new(0.0, 0.0, SWING_PATH_SINK),
            apex,
            duration,
        }
    }

    /// The apex's height, m.
    pub fn apex(&self) -> f64 {
        self.apex
    }

    /// The path's position and velocity `t` s into the swing; after its duration, straight
    /// down from its end at [`REFERENCE_DESCENT`].
    pub fn at(&self, t: f64) -> (Vector3<f64>, Vector3<f64>) {
        let d = self.duration;
        let u = t / d;
        if u >= 1.0 {
            let p = self.end - Vector3::new(0.0, 0.0, REFERENCE_DESCENT * (t - d));
            return (p, Vector3::new(0.0, 0.0, -REFERENCE_DESCENT));
        }
        let (a0, a1) = ACROSS;
        let (s, ds) = min_jerk((u - a0) / (a1 - a0));
        let way = (self.end - self.start).xy();
        let xy = self.start.xy() + way * s;
        let vxy = way * (ds / ((a1 - a0) * d));
        let (z, vz) = if u < RISE_END {
            let (s, ds) = min_jerk(u / RISE_END);
            let h = self.apex - self.start.z;
            (self.start.z + h * s, h * ds / (RISE_END * d))
        } else if u < DESCENT_START {
            (self.apex, 0.0)
        } else {
            let f = 1.0 - DESCENT_START;
            let (s, ds) = min_jerk((u - DESCENT_START) / f);
            let h = self.end.z - self.apex;
            (self.apex + h * s, h * ds / (f * d))
        };
        (Vector3::new(xy.x, xy.y, z), Vector3::new(vxy.x, vxy.y, vz))
    }

    /// The swing velocity that tracks the path with the foot at `foot`, `t` s into the swing:
    /// the path's velocity plus [`SWING_PATH_GAIN`] times the way to its position.
    pub fn velocity(&self, t: f64, foot: &Vector3<f64>) -> Vector3<f64> {
        let (p, v) = self.at(t);
        v + (p - foot) * SWING_PATH_GAIN
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn path() -> SwingPath {
        SwingPath::new(
            Vector3::new(0.0, 0.1, 0.0103),
            Vector3::new(0.12, 0.08, 0.0303),
            Some(0.06),
            0.25,
        )
    }

    #[test]
    fn the_path_starts_at_the_foot_and_ends_below_the_target_at_rest() {
        let p = path();
        let (p0, v0) = p.at(0.0);
        assert!((p0 - Vector3::new(0.0, 0.1, 0.0103)).norm() < 1e-12);
        assert!(v0.norm() < 1e-12);
        let (p1, v1) = p.at(0.25);
        assert!(
            (p1 - Vector3::new(0.12, 0.08, 0.0203)).norm() < 1e-12,
            "{p1}"
        );
        assert!((v1 - Vector3::new(0.0, 0.0, -REFERENCE_DESCENT)).norm() < 1e-12);
        // Half-way it is at its apex, half-way across.
        let (pm, vm) = p.at(0.125);
        assert!(
            (pm.z - 0.06).abs() < 1e-12 && (pm.x - 0.06).abs() < 1e-12,
            "{pm}"
        );
        assert!(vm.z.abs() < 1e-12);
        // Past the end, straight down.
        let (p2, _) = p.at(0.35);
        assert!((p2 - Vector3::new(0.12, 0.08, 0.0203 - 0.03)).norm() < 1e-12);
    }

    /// The velocity is the position's time derivative: central differences over the whole
    /// swing, an independent computation of it.
    #[test]
    fn the_velocity_is_the_derivative_of_the_position() {
        let p = path();
        let h = 1e-6;
        for k in 1..250 {
            let t = k as f64 * 1e-3;
            let fd = (p.at(t + h).0 - p.at(t - h).0) / (2.0 * h);
            let (_, v) = p.at(t);
            assert!((fd - v).norm() < 1e-5, "t {t}: {fd} against {v}");
        }
    }

    #[test]
    fn the_apex_clears_the_higher_end_or_the_ground_between() {
        let low = |clear| {
            SwingPath::new(
                Vector3::new(0.0, 0.0, 0.01),
                Vector3::new(0.1, 0.0, 0.03),
                clear,
                0.3,
            )
            .apex()
        };
        assert!((low(None) - 0.05).abs() < 1e-12);
        assert!((low(Some(0.02)) - 0.05).abs() < 1e-12);
        assert!((low(Some(0.08)) - 0.08).abs() < 1e-12);
        // Over the middle 90 % of the way the foot is at its apex: the rise ends before it
        // has gone 5 % of the way, the descent starts after 95 %.
        let p = path();
        for k in 0..=1000 {
            let (q, _) = p.at(0.25 * k as f64 / 1000.0);
            if (0.05..=0.95).contains(&(q.x / 0.12)) {
                assert!(q.z >= p.apex() - 1e-12, "{q}");
            }
        }
    }

    #[test]
    fn the_velocity_command_closes_on_the_path() {
        let p = path();
        let (q, v) = p.at(0.1);
        let behind = q - Vector3::new(0.01, 0.0, 0.0);
        let cmd = p.velocity(0.1, &behind);
        assert!((cmd - v - Vector3::new(0.01 * SWING_PATH_GAIN, 0.0, 0.0)).norm() < 1e-12);
    }
}
