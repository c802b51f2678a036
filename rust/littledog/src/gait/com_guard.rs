//! The COM guard: a static-stability potential with a flat region, as the paper's closing
//! section proposes ("a static stability potential which has a flat region over a portion of
//! the support polygon … while the COM is in the flat region, the [x, y] coordinates of the
//! COM would essentially not be commanded"). The flat region is the support polygon shrunk by
//! a margin. Far from its edge the COM velocity command passes unchanged; towards an edge it
//! is damped so that the COM comes to rest on the flat region's edge (a velocity damper), and
//! a COM already beyond it is sent back in.
//!
//! The environment applies it to the COM command over the stance feet's support polygon
//! (`gait.guard` in Python, [`super::GaitOptions::guard`]): the velocity,
//! damped on the measured COM, and the COM target, kept in the flat region. On rough ground
//! the policies let the COM drift out of the support triangle during a swing, or past the
//! front feet while a lift-off waited, tipped over the polygon's edge, and fell
//! (docs/DESIGN.md §4).

use nalgebra::Vector2;

/// The guard's time constant, s: the COM may approach the flat region's edge at most at its
/// distance from it over this time (a velocity damper, as the joint limits have,
/// [`crate::controller::joint_limits`]), so it slows down exponentially before the edge, and
/// a COM beyond the edge is sent back at the shortfall over this time. Project choice: at the
/// environment's full forward COM speed (15 cm/s) the COM starts to brake 3 cm before the
/// edge, within the weak COM feedback (2 /s) and soft servos of the simulated robot.
pub const GUARD_TIME_S: f64 = 0.2;

/// The largest inward speed the guard asks, m/s. Project choice: the environment's full
/// lateral COM speed, so that the guard asks no more of the controller than a policy could.
pub const MAX_RESTORE_SPEED: f64 = 0.10;

/// The horizontal velocity `v` of a point `p` in or near the convex polygon `hull`
/// (counter-clockwise, [`crate::support::convex_hull`]), guarded: for every edge, the
/// velocity's component towards it is at most `p`'s distance from the flat region's edge (the
/// edge moved `margin` inwards) over [`GUARD_TIME_S`]; beyond it, the velocity's component
/// away from the edge is at least the shortfall over that time (at most
/// [`MAX_RESTORE_SPEED`]). Far inside, `v` passes unchanged. A hull of fewer than three points
/// has no inside and leaves `v` unchanged.
pub fn guard_velocity(
    hull: &[Vector2<f64>],
    p: &Vector2<f64>,
    v: &Vector2<f64>,
    margin: f64,
) -> Vector2<f64> {
    half_planes(hull, *v, |i, out| {
        let (inward, distance) = edge(hull, i, p)?;
        let least = ((margin - distance) / GUARD_TIME_S).min(MAX_RESTORE_SPEED);
        let along = inward.dot(out);
        (along < least - 1e-12).then(|| inward * (least - along))
    })
}

/// `p` moved into the flat region of `hull` (the polygon shrunk by `margin`), by projection
/// onto the shrunk edges' half-planes in turn; unchanged where it is inside already, or where
/// the hull has fewer than three points.
pub fn clamp_point(hull: &[Vector2<f64>], p: &Vector2<f64>, margin: f64) -> Vector2<f64> {
    half_planes(hull, *p, |i, out| {
        let (inward, distance) = edge(hull, i, out)?;
        (distance < margin - 1e-12).then(|| inward * (margin - distance))
    })
}

/// Sequential projection of `x` onto one half-plane per edge of `hull`: `correction(i, x)` is
/// what edge `i` adds to `x` to satisfy it (`None` when it is satisfied). Near a vertex two
/// of them bind, and a few sweeps settle both. A hull of fewer than three points leaves `x`.
fn half_planes(
    hull: &[Vector2<f64>],
    mut x: Vector2<f64>,
    correction: impl Fn(usize, &Vector2<f64>) -> Option<Vector2<f64>>,
) -> Vector2<f64> {
    if hull.len() < 3 {
        return x;
    }
    for _ in 0..4 {
        let mut changed = false;
        for i in 0..hull.len() {
            if let Some(dx) = correction(i, &x) {
                x += dx;
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    x
}

/// Edge `i`'s inward unit normal (from `hull[i]` to the next vertex) and `p`'s signed distance
/// from its line (positive inside); `None` for a degenerate edge.
fn edge(hull: &[Vector2<f64>], i: usize, p: &Vector2<f64>) -> Option<(Vector2<f64>, f64)> {
    let a = hull[i];
    let e = hull[(i + 1) % hull.len()] - a;
    let len = e.norm();
    (len > f64::EPSILON).then(|| {
        let inward = Vector2::new(-e.y, e.x) / len;
        (inward, inward.dot(&(p - a)))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::support::{convex_hull, stability_margin};

    fn v(x: f64, y: f64) -> Vector2<f64> {
        Vector2::new(x, y)
    }

    /// A 0.2 × 0.2 m triangle, the size of LittleDog's support triangles.
    fn triangle() -> Vec<Vector2<f64>> {
        convex_hull(&[v(0.1, 0.1), v(-0.1, 0.1), v(0.1, -0.1)])
    }

    #[test]
    fn inside_the_flat_region_the_command_passes_unchanged() {
        let hull = triangle();
        let p = v(0.03, 0.03);
        assert!(stability_margin(&hull, &p) > 0.04);
        let cmd = v(0.15, -0.1);
        assert_eq!(guard_velocity(&hull, &p, &cmd, 0.02), cmd);
        assert_eq!(guard_velocity(&hull[..2], &p, &cmd, 0.02), cmd);
    }

    #[test]
    fn at_the_edge_the_outward_part_is_removed_and_the_tangential_part_kept() {
        let hull = triangle();
        // 1.9 cm inside the edge y = 0.1, far from the others; margin 2 cm: the outward
        // 10 cm/s becomes the 1 mm / 0.2 s = 5 mm/s inward, the 5 cm/s along the edge stays.
        let p = v(0.02, 0.081);
        let g = guard_velocity(&hull, &p, &v(0.05, 0.1), 0.02);
        assert!((g - v(0.05, -0.005)).norm() < 1e-12, "{g}");
        // Moving inward is left alone.
        assert_eq!(guard_velocity(&hull, &p, &v(0.0, -0.1), 0.02), v(0.0, -0.1));
    }

    #[test]
    fn beyond_the_edge_the_com_is_sent_back_in_and_stepping_keeps_it_in() {
        let hull = triangle();
        // 1 cm short of the 2 cm margin: asked back at 1 cm / 0.2 s = 5 cm/s.
        let g = guard_velocity(&hull, &v(0.02, 0.09), &v(0.0, 0.1), 0.02);
        assert!((g - v(0.0, -0.05)).norm() < 1e-12, "{g}");
        // A point pushed outwards into the corner at (0.1, 0.1) for 2 s at 10 cm/s, 10 ms
        // steps: the guarded point never comes nearer than the margin to the boundary (the
        // margin less one step's travel), by the independent distance of support.rs.
        let mut p = v(0.03, 0.03);
        let mut least = f64::INFINITY;
        for _ in 0..200 {
            p += guard_velocity(&hull, &p, &v(0.07, 0.07), 0.02) * 0.01;
            least = least.min(stability_margin(&hull, &p));
        }
        assert!(least > 0.02 - 0.0011, "{least}");
        assert!(
            stability_margin(&hull, &p) < 0.021,
            "it goes as far as it may"
        );
    }

    #[test]
    fn a_point_is_clamped_into_the_flat_region() {
        let hull = triangle();
        let inside = v(0.03, 0.03);
        assert_eq!(clamp_point(&hull, &inside, 0.02), inside);
        // Outside, beyond the corner at (0.1, 0.1): onto the flat region's corner (0.08, 0.08).
        let c = clamp_point(&hull, &v(0.2, 0.15), 0.02);
        assert!((c - v(0.08, 0.08)).norm() < 1e-9, "{c}");
        assert!((stability_margin(&hull, &c) - 0.02).abs() < 1e-9);
    }
}
