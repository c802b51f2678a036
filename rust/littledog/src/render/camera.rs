//! The perspective camera: world → camera coordinates, the pinhole projection to pixels and
//! clipping of segments and polygons against the view frustum (widened by a small margin), so
//! that nothing behind the camera or far off screen reaches the rasteriser.

use super::style::size;
use super::{RenderOptions, V3};

/// A pinhole camera. Camera coordinates: x right, y up, z forward (depth).
pub(super) struct Camera {
    pub(super) eye: V3,
    right: V3,
    pub(super) up: V3,
    pub(super) forward: V3,
    pub(super) focal: f64,
    cx: f64,
    pub(super) cy: f64,
    /// Frustum half-spaces `n · c + k ≥ 0` in camera coordinates, `n` unit: near, left,
    /// right, bottom, top (the sides widened by [`size::CLIP_MARGIN_PX`]).
    planes: [(V3, f64); 5],
}

impl Camera {
    pub(super) fn new(options: &RenderOptions, target: V3) -> Camera {
        let (se, ce) = options.elevation.sin_cos();
        let (sa, ca) = options.azimuth.sin_cos();
        let back = V3::new(ce * ca, ce * sa, se);
        let forward = -back;
        // |elevation| ≤ 89°, so forward is never parallel to z.
        let right = forward.cross(&V3::z()).normalize();
        let up = right.cross(&forward);
        let (w, h) = (f64::from(options.width), f64::from(options.height));
        let focal = 0.5 * h / (0.5 * options.fov_y).tan();
        let tx = (0.5 * w + size::CLIP_MARGIN_PX) / focal;
        let ty = (0.5 * h + size::CLIP_MARGIN_PX) / focal;
        let plane = |n: V3| {
            let norm = n.norm();
            (n / norm, 0.0)
        };
        Camera {
            eye: target + back * options.distance,
            right,
            up,
            forward,
            focal,
            cx: 0.5 * w,
            cy: 0.5 * h,
            planes: [
                (V3::z(), -size::NEAR),
                plane(V3::new(1.0, 0.0, tx)),
                plane(V3::new(-1.0, 0.0, tx)),
                plane(V3::new(0.0, 1.0, ty)),
                plane(V3::new(0.0, -1.0, ty)),
            ],
        }
    }

    /// World point → camera coordinates.
    pub(super) fn to_camera(&self, p: &V3) -> V3 {
        let d = p - self.eye;
        V3::new(d.dot(&self.right), d.dot(&self.up), d.dot(&self.forward))
    }

    /// Camera coordinates (in the frustum) → pixel coordinates; `None` if not finite.
    pub(super) fn project(&self, c: &V3) -> Option<(f32, f32)> {
        if c.z.is_nan() || c.z < 0.5 * size::NEAR {
            return None;
        }
        let x = self.cx + self.focal * c.x / c.z;
        let y = self.cy - self.focal * c.y / c.z;
        (x.is_finite() && y.is_finite()).then_some((x as f32, y as f32))
    }

    /// World length at camera depth `z` → pixels.
    pub(super) fn scale(&self, length: f64, z: f64) -> f64 {
        self.focal * length / z
    }

    /// Whether camera point `c` is within the frustum widened by `slack` m.
    pub(super) fn inside(&self, c: &V3, slack: f64) -> bool {
        self.planes.iter().all(|(n, k)| n.dot(c) + k >= -slack)
    }

    /// The part of camera-space segment `a`–`b` inside the frustum.
    pub(super) fn clip_segment(&self, a: V3, b: V3) -> Option<(V3, V3)> {
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (n, k) in &self.planes {
            let da = n.dot(&a) + k;
            let db = n.dot(&b) + k;
            if !(da.is_finite() && db.is_finite()) {
                return None;
            }
            if da < 0.0 && db < 0.0 {
                return None;
            }
            if da < 0.0 {
                t0 = t0.max(da / (da - db));
            } else if db < 0.0 {
                t1 = t1.min(da / (da - db));
            }
        }
        (t0 <= t1).then(|| (a + (b - a) * t0, a + (b - a) * t1))
    }

    /// Clips the camera-space polygon in `poly` to the frustum in place (Sutherland–Hodgman);
    /// leaves it empty if nothing (or a degenerate sliver) remains or a point is not finite.
    pub(super) fn clip_polygon(&self, poly: &mut Vec<V3>, scratch: &mut Vec<V3>) {
        if poly
            .iter()
            .any(|p| !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()))
        {
            poly.clear();
        }
        for (n, k) in &self.planes {
            if poly.len() < 3 {
                poly.clear();
                return;
            }
            scratch.clear();
            for i in 0..poly.len() {
                let cur = poly[i];
                let next = poly[(i + 1) % poly.len()];
                let dc = n.dot(&cur) + k;
                let dn = n.dot(&next) + k;
                if dc >= 0.0 {
                    scratch.push(cur);
                }
                if (dc >= 0.0) != (dn >= 0.0) {
                    scratch.push(cur + (next - cur) * (dc / (dc - dn)));
                }
            }
            std::mem::swap(poly, scratch);
        }
        if poly.len() < 3 {
            poly.clear();
        }
    }
}
