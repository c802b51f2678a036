//! The swing foot's nominal footholds and what is built on them: the reach box
//! ([`super::GaitOptions::swing_reach`]), a rectangle about the leg's nominal foothold that
//! moves with the COM and that a swing may not take its foot out of; and the reference swing
//! ([`super::GaitOptions::swing_stride`]), a swing velocity that takes the foot to that
//! foothold advanced by half a stride and then puts it down, which the policy's swing action
//! adds to (a crawl from zero actions, as a residual policy's base). The nominal
//! foothold is the home pose's foot relative to the home pose's COM, in the heading frame (the
//! world turned by the body's yaw), so that a crawl whose every foot lands in its box keeps
//! the four feet in the home pose's rectangle, give or take the box: the support triangles
//! stay wide, whatever gait the policy learns.

use nalgebra::{UnitQuaternion, Vector2, Vector3};

use crate::kinematics::Kinematics;
use crate::model::{Model, NUM_LEGS};

/// The home pose's footholds relative to its COM, body frame (x forward, y left), m.
pub fn nominal_footholds(model: &Model) -> [Vector2<f64>; NUM_LEGS] {
    let kin = Kinematics::new(model, &model.home_pose());
    std::array::from_fn(|i| (kin.feet[i] - kin.com).xy())
}

/// Keeps the swing target's ground position within `reach` = (forward, sideways) half-sizes
/// of the box about `nominal` (heading frame, relative to `com`), and removes the part of the
/// swing velocity that would carry it further out along a side it is on. The height and the
/// vertical velocity are left as they are.
pub fn clamp_to_reach(
    target: &mut Vector3<f64>,
    velocity: &mut Vector3<f64>,
    com: &Vector3<f64>,
    heading: &UnitQuaternion<f64>,
    nominal: &Vector2<f64>,
    reach: [f64; 2],
) {
    let inv = heading.inverse();
    let rel = inv * (*target - com);
    let vel = inv * *velocity;
    let (mut r, mut v) = (rel, vel);
    for k in 0..2 {
        let (lo, hi) = (nominal[k] - reach[k], nominal[k] + reach[k]);
        if r[k] <= lo {
            r[k] = lo;
            v[k] = v[k].max(0.0);
        } else if r[k] >= hi {
            r[k] = hi;
            v[k] = v[k].min(0.0);
        }
    }
    if r != rel {
        *target = com + heading * r;
    }
    if v != vel {
        *velocity = heading * v;
    }
}

/// The reference swing's horizontal feedback gain, 1/s. Project choice: a 4 cm step closes
/// in about 0.3 s (a quarter of a crawl cycle), and at the 5 cm steps of a 10 cm stride the
/// foot moves at 0.3 m/s, well within the hip speed limit (about 1 m/s).
pub const REFERENCE_SWING_GAIN: f64 = 6.0;

/// How near (m) the reference swing brings the foot to its target before lowering it.
pub const REFERENCE_NEAR: f64 = 0.01;

/// The reference swing's descent speed once near its target, m/s: 1 cm in the 0.03 s of a
/// touch-down's last three control steps, about LittleDog's touch-down speeds.
pub const REFERENCE_DESCENT: f64 = 0.3;

/// The reference swing's velocity for a foot at `foot` (world): zero during the lift-off
/// (`lifted` false: the foot rises straight up first), then `REFERENCE_SWING_GAIN` times the
/// horizontal way to the target, the nominal foothold advanced by `stride / 2` along the
/// heading, relative to `com`, and, once within `REFERENCE_NEAR` of it,
/// `REFERENCE_DESCENT` downwards.
pub fn reference_swing_velocity(
    foot: &Vector3<f64>,
    com: &Vector3<f64>,
    heading: &UnitQuaternion<f64>,
    nominal: &Vector2<f64>,
    stride: f64,
    lifted: bool,
) -> Vector3<f64> {
    if !lifted {
        return Vector3::zeros();
    }
    let offset = heading * Vector3::new(nominal.x + stride / 2.0, nominal.y, 0.0);
    let way = (com + offset - foot).xy();
    let down = if way.norm() < REFERENCE_NEAR {
        REFERENCE_DESCENT
    } else {
        0.0
    };
    Vector3::new(
        REFERENCE_SWING_GAIN * way.x,
        REFERENCE_SWING_GAIN * way.y,
        -down,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The nominal footholds are the home pose's feet less its COM, worked out here from the
    /// model's own numbers: the legs' hip offsets are symmetric, so the footholds are too.
    #[test]
    fn nominal_footholds_are_symmetric_about_the_home_com() {
        let n = nominal_footholds(&Model::littledog());
        // FL, FR, HL, HR: mirror images in y (left/right) and, to within the COM's small
        // forward offset, in x (front/hind).
        assert!((n[0].x - n[1].x).abs() < 1e-12 && (n[0].y + n[1].y).abs() < 1e-12);
        assert!((n[2].x - n[3].x).abs() < 1e-12 && (n[2].y + n[3].y).abs() < 1e-12);
        assert!(n[0].x > 0.03 && n[2].x < -0.03 && n[0].y > 0.03);
    }

    #[test]
    fn a_target_outside_the_box_is_brought_to_its_edge_in_the_heading_frame() {
        let yaw = 0.5f64;
        let heading = UnitQuaternion::from_euler_angles(0.0, 0.0, yaw);
        let com = Vector3::new(1.0, 2.0, 0.13);
        let nominal = Vector2::new(0.07, 0.08);
        // 10 cm ahead and 1 cm inside of nominal, in the heading frame; moving further ahead.
        let rel = Vector3::new(0.17, 0.07, -0.1);
        let mut target = com + heading * rel;
        let mut v = heading * Vector3::new(0.5, -0.2, 0.3);
        clamp_to_reach(&mut target, &mut v, &com, &heading, &nominal, [0.06, 0.04]);
        let r = heading.inverse() * (target - com);
        assert!(
            (r.x - 0.13).abs() < 1e-12,
            "forward clamped to nominal + 6 cm: {r}"
        );
        assert!(
            (r.y - 0.07).abs() < 1e-12 && (r.z + 0.1).abs() < 1e-12,
            "{r}"
        );
        let vh = heading.inverse() * v;
        assert!(vh.x.abs() < 1e-12, "outward forward velocity removed: {vh}");
        assert!(
            (vh.y + 0.2).abs() < 1e-12 && (vh.z - 0.3).abs() < 1e-12,
            "{vh}"
        );
        // Moving back in is left alone.
        let mut v_in = heading * Vector3::new(-0.5, 0.0, 0.0);
        let before = v_in;
        clamp_to_reach(
            &mut target,
            &mut v_in,
            &com,
            &heading,
            &nominal,
            [0.06, 0.04],
        );
        assert_eq!(v_in, before);
    }

    #[test]
    fn a_target_inside_the_box_is_unchanged() {
        let heading = UnitQuaternion::identity();
        let com = Vector3::new(0.0, 0.0, 0.13);
        let nominal = Vector2::new(0.07, 0.08);
        let mut target = Vector3::new(0.09, 0.05, 0.02);
        let mut v = Vector3::new(0.3, 0.1, -0.2);
        let (t0, v0) = (target, v);
        clamp_to_reach(&mut target, &mut v, &com, &heading, &nominal, [0.06, 0.04]);
        assert_eq!((target, v), (t0, v0));
    }

    #[test]
    fn the_reference_swing_heads_for_the_advanced_foothold_then_goes_down() {
        let heading = UnitQuaternion::from_euler_angles(0.0, 0.0, std::f64::consts::FRAC_PI_2);
        let com = Vector3::new(1.0, 1.0, 0.13);
        let nominal = Vector2::new(0.07, -0.08);
        // Heading +y: forward is world +y, the leg's right (-y body) is world +x. The target
        // is com + (0.08, 0.07 + 0.05) in world (x, y).
        let foot = Vector3::new(1.08, 1.02, 0.03);
        let v = reference_swing_velocity(&foot, &com, &heading, &nominal, 0.1, true);
        assert!((v.x - 0.0).abs() < 1e-9 && (v.y - 6.0 * 0.10).abs() < 1e-9 && v.z == 0.0);
        let near = Vector3::new(1.085, 1.115, 0.03);
        let v = reference_swing_velocity(&near, &com, &heading, &nominal, 0.1, true);
        assert!(v.z == -REFERENCE_DESCENT, "{v}");
        // Nothing before the lift-off.
        let v = reference_swing_velocity(&foot, &com, &heading, &nominal, 0.1, false);
        assert_eq!(v, Vector3::zeros());
    }
}
