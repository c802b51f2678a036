//! The swing foot's reach box ([`super::GaitOptions::swing_reach`]): where a swing may take
//! its foot, a rectangle about the leg's nominal foothold that moves with the COM. The nominal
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
}
