//! The background: the sky, the ground plane and its grid, drawn straight into the canvas
//! before anything else (every pixel is written, so the frame is opaque).

use tiny_skia::{Color, Paint, PathBuilder, Pixmap, Stroke, Transform};

use super::camera::Camera;
use super::style::{palette, size, MAX_GRID_LINES};
use super::V3;

/// Sky and ground with its grid. The sky/ground split is filled row by row (the camera has no
/// roll, so the horizon is a pixel row; its row is blended). Grid lines are 1-px anti-aliased
/// hairlines stroked by `tiny-skia`, faded out with depth where the squares get smaller on
/// screen than [`size::GRID_FADE_PX`], so there is no moiré towards the horizon.
pub(super) fn draw_ground(
    pixmap: &mut Pixmap,
    cam: &Camera,
    target: &V3,
    spacing: f64,
    extent: f64,
) {
    fill_sky_and_ground(pixmap, cam);
    if extent > 0.0 {
        draw_grid(pixmap, cam, target, spacing, extent);
    }
}

/// Writes every pixel: sky above the horizon, ground below (the other way round with the camera
/// under the ground), the horizon's row blended.
fn fill_sky_and_ground(pixmap: &mut Pixmap, cam: &Camera) {
    let w = pixmap.width() as usize;
    let above = cam.eye.z >= 0.0;
    let (sky, ground) = (palette::SKY, palette::GROUND);
    // Horizon row: the ray forward + up (cy − v)/f is horizontal; up.z = cos(elevation) > 0.
    let horizon = cam.cy + cam.focal * cam.forward.z / cam.up.z;
    for (row, px) in pixmap.data_mut().chunks_exact_mut(4 * w).enumerate() {
        let v = row as f64 + 0.5;
        // Fraction of this row on the ground side of the horizon.
        let frac = if above {
            v + 0.5 - horizon
        } else {
            horizon - (v - 0.5)
        }
        .clamp(0.0, 1.0);
        let c: [u8; 4] = std::array::from_fn(|i| {
            let (s, g) = (f64::from(sky[i]), f64::from(ground[i]));
            (s + (g - s) * frac + 0.5) as u8
        });
        for p in px.chunks_exact_mut(4) {
            p.copy_from_slice(&c);
        }
    }
}

/// The grid lines of the square of half-size `extent` > 0 around `target`, each clipped to the
/// view and faded with depth: its intensity is linear in 1/z, 1 nearer than a depth `z_full`
/// and 0 past `z_zero` (per level, minor or major lines, from the size of their squares on
/// screen). The lines are collected per level and per step of the fade
/// ([`size::GRID_FADE_STEPS`]) and each set is stroked at once as hairlines of one opacity:
/// a `tiny-skia` gradient shader would give the exact ramp but costs more per pixel than the
/// hairline it shades.
fn draw_grid(pixmap: &mut Pixmap, cam: &Camera, target: &V3, spacing: f64, extent: f64) {
    let (f, eye) = (cam.focal, cam.eye);
    // Line indices k: lines at k * spacing, at most MAX_GRID_LINES + 2 per direction.
    let count = (2.0 * extent / spacing).ceil().min(MAX_GRID_LINES) as usize + 1;
    let kx0 = ((target.x - extent) / spacing).floor();
    let ky0 = ((target.y - extent) / spacing).floor();
    let (x0, x1) = (kx0 * spacing, (kx0 + count as f64) * spacing);
    let (y0, y1) = (ky0 * spacing, (ky0 + count as f64) * spacing);
    // A square of `s` m at depth z is about focal s |eye.z| / z² px tall on screen.
    let fade = |s: f64| {
        let z = |px: f64| (f * s * eye.z.abs() / px).sqrt();
        (z(size::GRID_FADE_PX.1), z(size::GRID_FADE_PX.0))
    };
    let mut levels = [
        GridLevel::new(palette::GRID_MINOR, fade(spacing)),
        GridLevel::new(palette::GRID_MAJOR, fade(spacing * size::GRID_MAJOR_EVERY)),
    ];
    for i in 0..=count {
        for (k0, along_y) in [(kx0, true), (ky0, false)] {
            let k = k0 + i as f64;
            let c = k * spacing;
            let (a, b) = if along_y {
                (V3::new(c, y0, 0.0), V3::new(c, y1, 0.0))
            } else {
                (V3::new(x0, c, 0.0), V3::new(x1, c, 0.0))
            };
            let level = usize::from(k.rem_euclid(size::GRID_MAJOR_EVERY) == 0.0);
            let Some((ca, cb)) = cam.clip_segment(cam.to_camera(&a), cam.to_camera(&b)) else {
                continue;
            };
            let (Some(pa), Some(pb)) = (cam.project(&ca), cam.project(&cb)) else {
                continue;
            };
            let l = &mut levels[level];
            let intensity = (l.intensity(ca.z), l.intensity(cb.z));
            l.push_line(pa, pb, intensity);
        }
    }
    for level in levels {
        level.stroke(pixmap);
    }
}

/// The grid lines of one level (minor or major) on screen, as hairline paths by opacity:
/// `paths[k]` holds the parts whose intensity is within step `k` of the fade
/// (`k / GRID_FADE_STEPS` up to the next step), drawn at the step's middle; the last holds the
/// parts at full intensity. Invisible parts are dropped.
struct GridLevel {
    colour: [u8; 4],
    /// Camera depths of full and of zero intensity, m.
    fade: (f64, f64),
    paths: [PathBuilder; size::GRID_FADE_STEPS + 1],
}

impl GridLevel {
    fn new(colour: [u8; 4], fade: (f64, f64)) -> GridLevel {
        GridLevel {
            colour,
            fade,
            paths: std::array::from_fn(|_| PathBuilder::new()),
        }
    }

    /// Intensity at camera depth `z` before clamping to [0, 1]: linear in 1/z, 1 at `fade.0`
    /// and 0 at `fade.1`; always finite (1 where the fade is degenerate).
    fn intensity(&self, z: f64) -> f64 {
        let (z_full, z_zero) = self.fade;
        let t = (1.0 / z - 1.0 / z_zero) / (1.0 / z_full - 1.0 / z_zero);
        // Bounded so that the arithmetic on it in `push_line` stays finite; ±1e6 is far past
        // the visible 0..1 either way.
        if t.is_finite() {
            t.clamp(-1e6, 1e6)
        } else {
            1.0
        }
    }

    /// Adds the screen line `from`–`to`, whose intensity goes linearly from `intensity.0` to
    /// `intensity.1` (both finite), cut where the intensity crosses a step of the fade.
    ///
    /// `tiny-skia` steps a hairline pixel by pixel along its major axis and covers the end
    /// pixels in proportion to their part of the line, so a cut inside a pixel leaves it to both
    /// pieces, blended twice and lighter than either. Each cut is therefore moved to the nearest
    /// pixel boundary along the major axis, where the pieces share no pixel.
    fn push_line(&mut self, from: (f32, f32), to: (f32, f32), intensity: (f64, f64)) {
        const STEPS: usize = size::GRID_FADE_STEPS;
        let (ia, ib) = intensity;
        if ia <= 0.0 && ib <= 0.0 {
            return;
        }
        let (fx, fy) = (f64::from(from.0), f64::from(from.1));
        let (dx, dy) = (f64::from(to.0) - fx, f64::from(to.1) - fy);
        // As tiny-skia decides: x is the major axis only if strictly longer.
        let x_major = dx.abs() > dy.abs();
        let (m0, dm) = if x_major { (fx, dx) } else { (fy, dy) };
        // Parameters along from → to where the intensity crosses j / STEPS, j = 0..=STEPS
        // (only if ia ≠ ib), moved to whole pixels along the major axis; in order, in [0, 1].
        let mut cuts = [0.0f64; STEPS + 3];
        let mut n = 1;
        let (lo, hi) = (ia.min(ib), ia.max(ib));
        for j in 0..=STEPS {
            let level = j as f64 / STEPS as f64;
            if lo < level && level < hi {
                let t = (level - ia) / (ib - ia);
                cuts[n] = if dm != 0.0 {
                    (((m0 + dm * t).round() - m0) / dm).clamp(0.0, 1.0)
                } else {
                    t
                };
                n += 1;
            }
        }
        if ib < ia {
            cuts[1..n].reverse();
        }
        cuts[n] = 1.0;
        // The point at cuts[c]; the inner cuts exactly on their pixel boundary.
        let point = |c: usize| {
            let t = cuts[c];
            let (x, y) = ((fx + dx * t) as f32, (fy + dy * t) as f32);
            match (c == 0 || c == n, x_major) {
                (true, _) => (x, y),
                (false, true) => (x.round(), y),
                (false, false) => (x, y.round()),
            }
        };
        for c in 0..n {
            let (t0, t1) = (cuts[c], cuts[c + 1]);
            let i = ia + (ib - ia) * (0.5 * (t0 + t1));
            if !(t0 < t1 && i > 0.0) {
                continue;
            }
            // The step holding the piece's midpoint, STEPS at full intensity.
            let k = ((i * STEPS as f64) as usize).min(STEPS);
            let (a, b) = (point(c), point(c + 1));
            self.paths[k].move_to(a.0, a.1);
            self.paths[k].line_to(b.0, b.1);
        }
    }

    /// Strokes each path in the colour at its step's opacity.
    fn stroke(self, pixmap: &mut Pixmap) {
        const STEPS: usize = size::GRID_FADE_STEPS;
        // Width 0: a hairline, one pixel wide and anti-aliased.
        let hairline = Stroke {
            width: 0.0,
            ..Stroke::default()
        };
        let [r, g, b, a] = self.colour;
        let mut paint = Paint {
            anti_alias: true,
            ..Paint::default()
        };
        for (k, pb) in self.paths.into_iter().enumerate() {
            let Some(path) = pb.finish() else {
                continue;
            };
            let opacity = if k == STEPS {
                1.0
            } else {
                (k as f32 + 0.5) / STEPS as f32
            };
            let mut colour = Color::from_rgba8(r, g, b, a);
            colour.set_alpha(colour.alpha() * opacity);
            paint.set_color(colour);
            pixmap.stroke_path(&path, &paint, &hairline, Transform::identity(), None);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Opacity along the major axis of `pixmap` (transparent before drawing): per column if
    /// `x_major`, else per row, summed across.
    fn profile(pixmap: &Pixmap, x_major: bool) -> Vec<f64> {
        let (w, h) = (pixmap.width(), pixmap.height());
        let alpha = |x, y| f64::from(pixmap.pixel(x, y).unwrap().alpha()) / 255.0;
        if x_major {
            (0..w).map(|x| (0..h).map(|y| alpha(x, y)).sum()).collect()
        } else {
            (0..h).map(|y| (0..w).map(|x| alpha(x, y)).sum()).collect()
        }
    }

    #[test]
    fn grid_line_follows_its_fade_without_seams() {
        // Intensity from 1.25 down to -0.25 along 120 px: full, fading over 80 px, then gone;
        // shallow and steep, either way.
        let swap = |p: (f32, f32)| (p.1, p.0);
        let shallow = [((0.0, 10.3), (120.0, 11.1)), ((120.0, 10.3), (0.0, 11.1))];
        for x_major in [true, false] {
            for (from, to) in shallow {
                let (from, to, (w, h)) = if x_major {
                    (from, to, (120, 20))
                } else {
                    (swap(from), swap(to), (20, 120))
                };
                let mut pixmap = Pixmap::new(w, h).unwrap();
                let mut level = GridLevel::new([0, 0, 0, 255], (1.0, 2.0));
                level.push_line(from, to, (1.25, -0.25));
                level.stroke(&mut pixmap);
                let (m0, m1) = if x_major {
                    (from.0, to.0)
                } else {
                    (from.1, to.1)
                };
                for (m, alpha) in profile(&pixmap, x_major).into_iter().enumerate() {
                    let t = (m as f64 + 0.5 - f64::from(m0)) / f64::from(m1 - m0);
                    let exact = (1.25 - 1.5 * t).clamp(0.0, 1.0);
                    // Half a step, half a pixel's change of intensity, 8-bit rounding.
                    let tolerance = 0.5 / size::GRID_FADE_STEPS as f64 + 0.5 * 1.5 / 120.0 + 0.01;
                    assert!(
                        (alpha - exact).abs() <= tolerance,
                        "{from:?}–{to:?}, pixel {m}: opacity {alpha:.3}, intensity {exact:.3}"
                    );
                }
            }
        }
    }

    #[test]
    fn grid_intensity_is_finite_and_linear_in_inverse_depth() {
        let level = GridLevel::new(palette::GRID_MINOR, (2.0, 4.0));
        assert_eq!(level.intensity(2.0), 1.0);
        assert_eq!(level.intensity(4.0), 0.0);
        assert!((level.intensity(8.0 / 3.0) - 0.5).abs() < 1e-12);
        for fade in [(0.0, 0.0), (f64::NAN, 1.0), (1.0, 1.0), (1e-300, 1e300)] {
            let level = GridLevel::new(palette::GRID_MINOR, fade);
            for z in [0.0, 1e-300, 0.005, 1.0, 1e300, f64::INFINITY, f64::NAN] {
                let i = level.intensity(z);
                assert!(i.is_finite() && i.abs() <= 1e6, "{fade:?} {z}: {i}");
            }
        }
    }
}
