//! The support polygon of the stance feet on flat ground and the static stability margin: the
//! signed distance from the COM's ground projection to the polygon's nearest edge (positive
//! inside). Used by the case metrics and the environment's observation and reward.

use nalgebra::{Vector2, Vector3};

use crate::model::NUM_LEGS;
use crate::stance::StanceSet;

/// Static stability margin of `com` over the feet of `stance` (their ground projections), m:
/// [`stability_margin`] of the COM's projection and [`stance_hull`].
pub fn stance_margin(
    stance: StanceSet,
    feet: &[Vector3<f64>; NUM_LEGS],
    com: &Vector3<f64>,
) -> f64 {
    stability_margin(&stance_hull(stance, feet), &com.xy())
}

/// The support polygon of the feet of `stance`: the [`convex_hull`] of their ground
/// projections.
pub fn stance_hull(stance: StanceSet, feet: &[Vector3<f64>; NUM_LEGS]) -> Vec<Vector2<f64>> {
    let mut pts = [Vector2::zeros(); NUM_LEGS];
    let mut n = 0;
    for leg in stance.legs() {
        pts[n] = feet[leg.index()].xy();
        n += 1;
    }
    convex_hull(&pts[..n])
}

/// Convex hull of ground points, counter-clockwise, without collinear points.
pub fn convex_hull(points: &[Vector2<f64>]) -> Vec<Vector2<f64>> {
    let mut pts: Vec<Vector2<f64>> = points.to_vec();
    pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let cross = |o: &Vector2<f64>, a: &Vector2<f64>, b: &Vector2<f64>| (a - o).perp(&(b - o));
    let mut hull: Vec<Vector2<f64>> = Vec::with_capacity(2 * pts.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &Vector2<f64>>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for p in iter {
            while hull.len() >= start + 2
                && cross(&hull[hull.len() - 2], &hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(*p);
        }
        hull.pop();
    }
    hull
}

/// Signed distance from `p` to the boundary of the convex polygon `hull` (counter-clockwise):
/// positive inside, negative outside. A polygon of fewer than 3 points gives minus the
/// distance to it (a point or segment has no inside).
pub fn stability_margin(hull: &[Vector2<f64>], p: &Vector2<f64>) -> f64 {
    match hull.len() {
        0 => f64::NEG_INFINITY,
        1 => -(p - hull[0]).norm(),
        2 => -segment_distance(&hull[0], &hull[1], p),
        n => {
            let mut inside = true;
            let mut best = f64::INFINITY;
            for i in 0..n {
                let (a, b) = (&hull[i], &hull[(i + 1) % n]);
                if (b - a).perp(&(p - a)) < 0.0 {
                    inside = false;
                }
                best = best.min(segment_distance(a, b, p));
            }
            if inside {
                best
            } else {
                -best
            }
        }
    }
}

fn segment_distance(a: &Vector2<f64>, b: &Vector2<f64>, p: &Vector2<f64>) -> f64 {
    let ab = b - a;
    let t = ((p - a).dot(&ab) / ab.norm_squared().max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
    (a + ab * t - p).norm()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64) -> Vector2<f64> {
        Vector2::new(x, y)
    }

    #[test]
    fn square_margin() {
        let hull = convex_hull(&[
            v(1.0, 1.0),
            v(-1.0, 1.0),
            v(-1.0, -1.0),
            v(1.0, -1.0),
            v(0.0, 0.5),
        ]);
        assert_eq!(hull.len(), 4);
        assert!((stability_margin(&hull, &v(0.0, 0.0)) - 1.0).abs() < 1e-15);
        assert!((stability_margin(&hull, &v(0.5, 0.0)) - 0.5).abs() < 1e-15);
        assert!((stability_margin(&hull, &v(2.0, 0.0)) + 1.0).abs() < 1e-15);
        assert!((stability_margin(&hull, &v(2.0, 2.0)) + 2f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn triangle_incircle() {
        // Right triangle with legs 3 and 4: inradius (3 + 4 − 5)/2 = 1 at (1, 1).
        let hull = convex_hull(&[v(0.0, 0.0), v(4.0, 0.0), v(0.0, 3.0)]);
        assert!((stability_margin(&hull, &v(1.0, 1.0)) - 1.0).abs() < 1e-12);
    }
}
