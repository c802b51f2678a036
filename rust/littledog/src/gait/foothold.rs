//! The swing foot's nominal footholds and what is built on them: the reach box
//! ([`super::GaitOptions::reach`]), a rectangle about the leg's nominal foothold that
//! moves with the COM and that a swing may not take its foot out of; and the reference swing
//! ([`super::GaitOptions::swing`]), a swing velocity that takes the foot to that
//! foothold advanced by half a stride and then puts it down, which the policy's swing action
//! adds to (a crawl from zero actions, as a residual policy's base). The nominal
//! foothold is the home pose's foot relative to the home pose's COM, in the heading frame (the
//! world turned by the body's yaw), so that a crawl whose every foot lands in its box keeps
//! the four feet in the home pose's rectangle, give or take the box: the support triangles
//! stay wide, whatever gait the policy learns.
//!
//! On a terrain the reference swing can read the board ([`super::ReferenceSwing::foothold_search`]):
//! its target moves to the nearest level spot within a search radius ([`select_foothold`]),
//! and the foot rises until it clears the ground between it and the target
//! ([`path_clearance_height`]) before it heads there. LittleDog's terrain controllers chose
//! footholds on the board's height map in the same spirit (Kalakrishnan et al., "Learning,
//! planning, and control for quadruped locomotion over challenging terrain", IJRR 2011, scored
//! candidate footholds by terrain templates): a point foot on a rock's edge slides off it.

use nalgebra::{UnitQuaternion, Vector2, Vector3};

use crate::kinematics::Kinematics;
use crate::model::{Model, NUM_LEGS};
use crate::terrain::HeightMap;

/// The home pose's footholds relative to its COM, body frame (x forward, y left), m.
pub fn nominal_footholds(model: &Model) -> [Vector2<f64>; NUM_LEGS] {
    let kin = Kinematics::new(model, &model.home_pose());
    std::array::from_fn(|i| (kin.feet[i] - kin.com).xy())
}

/// `nominal` (a nominal foothold, body frame: x forward, y left) moved outwards: `lengthening`
/// m away from the body's middle along x (forward for a front foot, backward for a hind one)
/// and `widening` m away from its midline along y (to the left for a left foot, to the right
/// for a right one). With both 0 it is `nominal`, bit for bit.
pub fn spread_foothold(nominal: &Vector2<f64>, lengthening: f64, widening: f64) -> Vector2<f64> {
    Vector2::new(
        nominal.x + nominal.x.signum() * lengthening,
        nominal.y + nominal.y.signum() * widening,
    )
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

/// The reference swing's target on the ground (world x, y): the nominal foothold advanced
/// by `stride / 2` along the heading, relative to `com`.
pub fn reference_target(
    com: &Vector3<f64>,
    heading: &UnitQuaternion<f64>,
    nominal: &Vector2<f64>,
    stride: f64,
) -> Vector2<f64> {
    (com + heading * Vector3::new(nominal.x + stride / 2.0, nominal.y, 0.0)).xy()
}

/// The reference swing's velocity for a foot at `foot` (world) heading for `target` (its
/// ground position): zero during the lift-off (`lifted` false: the foot rises straight up
/// first); within `REFERENCE_NEAR` of the target, `REFERENCE_DESCENT` downwards; further
/// away, `REFERENCE_SWING_GAIN` times the horizontal way to the target, except that more than
/// `2 × REFERENCE_NEAR` away a foot below `clear` (the height it must reach first,
/// [`path_clearance_height`], or `None`) goes `REFERENCE_RISE` straight up instead. (The
/// band between keeps a foot that hovers about `REFERENCE_NEAR` from going down and up in
/// turn: the swing's tracking leaves it about that short of its target.)
pub fn reference_swing_velocity(
    foot: &Vector3<f64>,
    target: &Vector2<f64>,
    lifted: bool,
    clear: Option<f64>,
) -> Vector3<f64> {
    if !lifted {
        return Vector3::zeros();
    }
    let way = target - foot.xy();
    if way.norm() < REFERENCE_NEAR {
        return Vector3::new(0.0, 0.0, -REFERENCE_DESCENT);
    }
    if way.norm() > 2.0 * REFERENCE_NEAR && clear.is_some_and(|h| foot.z < h) {
        return Vector3::new(0.0, 0.0, REFERENCE_RISE);
    }
    Vector3::new(
        REFERENCE_SWING_GAIN * way.x,
        REFERENCE_SWING_GAIN * way.y,
        0.0,
    )
}

/// The reference COM shift's feedback gain, 1/s ([`super::ReferenceCom::centering`]).
/// Project choice, with [`REFERENCE_COM_SPEED`]: at 2 /s and 0.1 m/s (the guard's restoring
/// speed) the reference crawl fell on the flat board, its stance feet sliding as
/// the COM swung across a three-foot stance; at 0.5 /s and 3 cm/s it crawls, faster than
/// without the shift (README, "The reference crawl on rocks").
pub const REFERENCE_COM_GAIN: f64 = 0.5;

/// The reference COM shift's largest speed, m/s (see [`REFERENCE_COM_GAIN`]).
pub const REFERENCE_COM_SPEED: f64 = 0.03;

/// The reference COM velocity (horizontal, world): `REFERENCE_COM_GAIN` times the way from
/// `com` to the centroid of the support polygon `hull` (its vertices' mean; the guarded
/// support, the coming triangle in a shift), at most `REFERENCE_COM_SPEED`; zero for a hull
/// of fewer than three feet. A static crawl's COM then heads well inside each triangle (a
/// triangle's centroid is a third of each height from its edge: 3.3 cm for LittleDog's
/// home stance) instead of stopping where the guard parks it, at its margin.
pub fn reference_com_velocity(hull: &[Vector2<f64>], com: &Vector3<f64>) -> Vector3<f64> {
    if hull.len() < 3 {
        return Vector3::zeros();
    }
    let centroid = hull.iter().sum::<Vector2<f64>>() / hull.len() as f64;
    let mut v = (centroid - com.xy()) * REFERENCE_COM_GAIN;
    if v.norm() > REFERENCE_COM_SPEED {
        v *= REFERENCE_COM_SPEED / v.norm();
    }
    Vector3::new(v.x, v.y, 0.0)
}

/// Half-size of the square a foothold must be level over, m. Project choice: the foot's
/// radius (1.03 cm) and half a centimetre for the touch-down's slide (the learned crawls'
/// median touch-down slide is 5 mm, `training/evaluate.py`'s `touchdown_slide_m`).
pub const FOOTHOLD_PATCH: f64 = 0.015;

/// Height spread (max − min) within the patch below which a foothold counts as level, m.
/// Project choice: a third of the foot's radius; a 1 cm cell's rock edge spreads it by the
/// rock's height, at least 0.4 cm on the rough board at difficulty 0.1.
pub const FOOTHOLD_LEVEL: f64 = 0.003;

/// Spacing of the foothold search's candidates and of the patch's and the path's samples, m
/// (half the boards' 1 cm cell).
pub const FOOTHOLD_STEP: f64 = 0.005;

/// How far (m) the foot's lowest point stays above the highest ground between it and its
/// target before the reference swing moves it there. Project choice: the learned crawls'
/// swing foot drags at 1.5 cm of mean clearance (the first rough-terrain checkpoint, `docs/presets.md`).
pub const SWING_CLEARANCE: f64 = 0.015;

/// Upward speed of the reference swing while the foot is below its path's clearance, m/s (the
/// descent's speed).
pub const REFERENCE_RISE: f64 = REFERENCE_DESCENT;

/// The spread of the ground's heights (max − min) over the square of half-size
/// [`FOOTHOLD_PATCH`] about `p`, sampled every [`FOOTHOLD_STEP`].
pub fn patch_spread(map: &HeightMap, p: &Vector2<f64>) -> f64 {
    let n = (FOOTHOLD_PATCH / FOOTHOLD_STEP).round() as i32;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for i in -n..=n {
        for j in -n..=n {
            let z = map.height_at(
                p.x + i as f64 * FOOTHOLD_STEP,
                p.y + j as f64 * FOOTHOLD_STEP,
            );
            lo = lo.min(z);
            hi = hi.max(z);
        }
    }
    hi - lo
}

/// The lowest ground within `radius` of `foot` (world x, y), m: the least of the heights at
/// its centre and at the eight points `radius` away along x, y and their diagonals' square
/// (a 3 × 3 grid). A foot hanging beside a rock's edge, its centre over the rock, is over the
/// ground below the edge ([`super::GaitScheduler::placing`] puts it down there).
pub fn lowest_ground_under(map: &HeightMap, foot: &Vector3<f64>, radius: f64) -> f64 {
    let mut lo = f64::INFINITY;
    for i in -1..=1 {
        for j in -1..=1 {
            let (x, y) = (foot.x + i as f64 * radius, foot.y + j as f64 * radius);
            lo = lo.min(map.height_at(x, y));
        }
    }
    lo
}

/// The foothold chosen for `wanted` (ground position, m): among the candidates on a
/// [`FOOTHOLD_STEP`] grid within `radius` of it, the nearest whose patch is level
/// ([`FOOTHOLD_LEVEL`]); where none is, the one whose patch spreads least (nearest first
/// among equals, so that on an even slope it is `wanted` itself).
pub fn select_foothold(map: &HeightMap, wanted: &Vector2<f64>, radius: f64) -> Vector2<f64> {
    let n = (radius / FOOTHOLD_STEP).floor() as i32;
    let mut candidates: Vec<(f64, Vector2<f64>)> = (-n..=n)
        .flat_map(|i| (-n..=n).map(move |j| Vector2::new(i as f64, j as f64) * FOOTHOLD_STEP))
        .filter(|d| d.norm() <= radius + 1e-12)
        .map(|d| (d.norm(), wanted + d))
        .collect();
    // Stable: equal distances keep the grid's order, so the choice is deterministic.
    candidates.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut best = (f64::INFINITY, *wanted);
    for (_, c) in candidates {
        let excess = (patch_spread(map, &c) - FOOTHOLD_LEVEL).max(0.0);
        if excess == 0.0 {
            return c;
        }
        if excess < best.0 - 1e-12 {
            best = (excess, c);
        }
    }
    best.1
}

/// The height (m) the swing foot's centre must reach before it heads from `foot` to
/// `target`: the highest ground in the corridor between their ground positions, as wide as
/// the foot, plus the foot's radius and [`SWING_CLEARANCE`].
pub fn path_clearance_height(
    map: &HeightMap,
    foot: &Vector2<f64>,
    target: &Vector2<f64>,
    foot_radius: f64,
) -> f64 {
    let way = target - foot;
    let along = (way.norm() / FOOTHOLD_STEP).ceil().max(1.0) as usize;
    let side = if way.norm() > 1e-9 {
        Vector2::new(-way.y, way.x) / way.norm()
    } else {
        Vector2::zeros()
    };
    let mut top = f64::NEG_INFINITY;
    for k in 0..=along {
        let c = foot + way * (k as f64 / along as f64);
        for w in [-foot_radius, 0.0, foot_radius] {
            let q = c + side * w;
            top = top.max(map.height_at(q.x, q.y));
        }
    }
    top + foot_radius + SWING_CLEARANCE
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
    fn widening_moves_each_foothold_out_from_the_midline_and_nowhere_else() {
        let n = nominal_footholds(&Model::littledog());
        let w = spread_foothold(&n[0], 0.0, 0.01);
        assert!((w.x - n[0].x).abs() < 1e-15 && (w.y - (n[0].y + 0.01)).abs() < 1e-15);
        let w = spread_foothold(&n[3], 0.0, 0.01);
        assert!((w.x - n[3].x).abs() < 1e-15 && (w.y - (n[3].y - 0.01)).abs() < 1e-15);
        // The left and right footholds stay mirror images; no widening leaves them as they are.
        let (l, r) = (
            spread_foothold(&n[2], 0.0, 0.02),
            spread_foothold(&n[3], 0.0, 0.02),
        );
        assert!((l.y + r.y).abs() < 1e-12 && l.y - r.y > n[2].y - n[3].y + 0.04 - 1e-12);
        for f in &n {
            assert_eq!(spread_foothold(f, 0.0, 0.0), *f);
        }
    }

    #[test]
    fn lengthening_moves_the_front_footholds_forward_and_the_hind_ones_back() {
        let n = nominal_footholds(&Model::littledog());
        // FL, FR forward by 1 cm; HL, HR back by 1 cm; y untouched.
        for (f, dx) in n.iter().zip([0.01, 0.01, -0.01, -0.01]) {
            let l = spread_foothold(f, 0.01, 0.0);
            assert!((l.x - (f.x + dx)).abs() < 1e-15 && l.y == f.y);
        }
        // The front-to-hind distance grows by twice the lengthening, the width by twice the
        // widening, with both at once.
        let (fl, hl) = (
            spread_foothold(&n[0], 0.01, 0.02),
            spread_foothold(&n[2], 0.01, 0.02),
        );
        assert!((fl.x - hl.x - (n[0].x - n[2].x + 0.02)).abs() < 1e-12);
        let hr = spread_foothold(&n[3], 0.01, 0.02);
        assert!((hl.y - hr.y - (n[2].y - n[3].y + 0.04)).abs() < 1e-12);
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
        let target = reference_target(&com, &heading, &nominal, 0.1);
        assert!(
            (target - Vector2::new(1.08, 1.12)).norm() < 1e-12,
            "{target}"
        );
        let foot = Vector3::new(1.08, 1.02, 0.03);
        let v = reference_swing_velocity(&foot, &target, true, None);
        assert!((v.x - 0.0).abs() < 1e-9 && (v.y - 6.0 * 0.10).abs() < 1e-9 && v.z == 0.0);
        let near = Vector3::new(1.085, 1.115, 0.03);
        let v = reference_swing_velocity(&near, &target, true, None);
        assert!(v.z == -REFERENCE_DESCENT, "{v}");
        // Nothing before the lift-off.
        let v = reference_swing_velocity(&foot, &target, false, None);
        assert_eq!(v, Vector3::zeros());
        // Below the path's clearance: straight up first; near the target it still goes down.
        let v = reference_swing_velocity(&foot, &target, true, Some(0.05));
        assert_eq!(v, Vector3::new(0.0, 0.0, REFERENCE_RISE));
        let v = reference_swing_velocity(&near, &target, true, Some(0.05));
        assert!(v.z == -REFERENCE_DESCENT, "{v}");
        let band = Vector3::new(1.085, 1.105, 0.03);
        let v = reference_swing_velocity(&band, &target, true, Some(0.05));
        assert!(
            v.z == 0.0 && v.y > 0.0,
            "between near and twice near: across, {v}"
        );
    }

    #[test]
    fn the_reference_com_shift_heads_for_the_centroid_at_a_bounded_speed() {
        let tri = [
            Vector2::new(0.0, 0.0),
            Vector2::new(0.12, 0.0),
            Vector2::new(0.0, 0.15),
        ];
        // Centroid (0.04, 0.05); from 1 cm left of it, 2 cm/s right.
        let v = reference_com_velocity(&tri, &Vector3::new(0.04, 0.06, 0.13));
        assert!(
            (v - Vector3::new(0.0, -0.01 * REFERENCE_COM_GAIN, 0.0)).norm() < 1e-12,
            "{v}"
        );
        // From far away: capped, still towards it.
        let v = reference_com_velocity(&tri, &Vector3::new(0.54, 0.05, 0.13));
        assert!((v.norm() - REFERENCE_COM_SPEED).abs() < 1e-12 && v.x < 0.0 && v.y.abs() < 1e-12);
        // Two feet are no support.
        assert_eq!(
            reference_com_velocity(&tri[..2], &Vector3::zeros()),
            Vector3::zeros()
        );
    }

    /// A 3 cm block on an otherwise flat 1 cm map: its vertices from x = 0.11 on are raised,
    /// so the mesh's face runs from x = 0.10 (ground) to 0.11 (top).
    fn ledge() -> HeightMap {
        let mut m = HeightMap::flat(-0.2, -0.2, 0.01, 51, 41).unwrap();
        m.raise_block((0.105, 0.3), (-0.2, 0.2), 0.03).unwrap();
        m
    }

    #[test]
    fn a_foothold_on_a_rock_edge_moves_to_the_nearest_level_spot() {
        let m = ledge();
        // Spreads, measured independently of patch_spread on a fine grid of the surface,
        // vanish more than the patch's half-size from the face on either side.
        let spread = |x: f64| {
            let zs: Vec<f64> = (0..=30)
                .map(|k| m.height_at(x - FOOTHOLD_PATCH + k as f64 * 0.001, 0.0))
                .collect();
            zs.iter().cloned().fold(f64::MIN, f64::max)
                - zs.iter().cloned().fold(f64::MAX, f64::min)
        };
        assert!(spread(0.105) > 0.02 && spread(0.08) == 0.0 && spread(0.13) == 0.0);
        // Wanted just below the edge: the nearest level spot is on the ground side, at most a
        // patch from the face's foot, and the search stays within its radius.
        let p = select_foothold(&m, &Vector2::new(0.095, 0.0), 0.03);
        assert!(patch_spread(&m, &p) <= FOOTHOLD_LEVEL, "{p}");
        assert!(
            p.x <= 0.10 - FOOTHOLD_PATCH + 1e-9 && p.x >= 0.095 - 0.03 - 1e-9,
            "{p}"
        );
        assert!(p.y.abs() < 1e-12, "straight back, not sideways: {p}");
        // Wanted just above it: onto the top.
        let p = select_foothold(&m, &Vector2::new(0.115, 0.01), 0.03);
        assert!(
            p.x >= 0.11 + FOOTHOLD_PATCH - 1e-9 && (p.y - 0.01).abs() < 1e-12,
            "{p}"
        );
        // A level spot stays where it is.
        let w = Vector2::new(0.0, 0.05);
        assert_eq!(select_foothold(&m, &w, 0.03), w);
        // Nothing level within reach (every patch spans the face): the wanted spot.
        let w = Vector2::new(0.105, 0.0);
        assert_eq!(select_foothold(&m, &w, 0.005), w);
    }

    #[test]
    fn an_even_slope_keeps_the_wanted_foothold() {
        let mut m = HeightMap::flat(-0.2, -0.2, 0.01, 41, 41).unwrap();
        m.set_with(|x, _| 0.2 * x + 0.05).unwrap();
        let w = Vector2::new(0.013, -0.02);
        assert_eq!(select_foothold(&m, &w, 0.03), w);
    }

    #[test]
    fn the_path_clearance_clears_the_highest_rock_between_foot_and_target() {
        let m = ledge();
        let r = 0.0103;
        // Across the ledge: its top plus the foot's radius and the clearance.
        let h = path_clearance_height(&m, &Vector2::new(0.0, 0.0), &Vector2::new(0.15, 0.0), r);
        assert!((h - (0.03 + r + SWING_CLEARANCE)).abs() < 1e-12, "{h}");
        // Parallel to it, a foot's radius off the face's foot: the ground.
        let h = path_clearance_height(&m, &Vector2::new(0.07, -0.1), &Vector2::new(0.07, 0.1), r);
        assert!((h - (r + SWING_CLEARANCE)).abs() < 1e-12, "{h}");
        // A foot's width matters: 0.5 cm off the face's foot, the corridor's edge is on it.
        let h = path_clearance_height(&m, &Vector2::new(0.095, -0.1), &Vector2::new(0.095, 0.1), r);
        assert!(h > r + SWING_CLEARANCE + 0.01, "{h}");
    }

    #[test]
    fn the_lowest_ground_under_a_foot_beside_a_ledge_is_below_the_ledge() {
        // The ledge rises 3 cm from x = 0.105 (the cells from 0.11 on; the mesh slopes
        // between 0.10 and 0.11).
        let m = ledge();
        let r = 0.0103;
        let at = |x: f64| lowest_ground_under(&m, &Vector3::new(x, 0.0, 0.05), r);
        assert!(at(0.0).abs() < 1e-12);
        assert!((at(0.2) - 0.03).abs() < 1e-12);
        // Centre over the ledge's top but its radius over the slope down: below the top.
        assert!(at(0.115) < 0.03 - 0.005, "{}", at(0.115));
        assert!(m.height_at(0.115, 0.0) > 0.03 - 1e-12);
        // Centre 1.5 cm short of the edge: the ground below it.
        assert!(at(0.09).abs() < 1e-12);
    }
}
