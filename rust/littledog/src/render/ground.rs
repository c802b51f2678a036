//! The background: the sky, the ground plane and its grid, drawn straight into the canvas
//! before anything else (every pixel is written, so the frame is opaque).

use tiny_skia::Pixmap;

use super::camera::Camera;
use super::style::{palette, size, MAX_GRID_LINES};
use super::V3;

/// Sky and ground with its grid. The sky/ground split is filled row by row (the camera has no
/// roll, so the horizon is a pixel row; its row is blended). Grid lines are 1-px anti-aliased
/// lines (Xiaolin Wu's algorithm, written straight into the opaque canvas: much cheaper than
/// rasterising a hundred long thin polygons), faded out with depth where the squares get
/// smaller on screen than [`size::GRID_FADE_PX`], so there is no moiré towards the horizon.
pub(super) fn draw_ground(
    pixmap: &mut Pixmap,
    cam: &Camera,
    target: &V3,
    spacing: f64,
    extent: f64,
) {
    let (w, h) = (pixmap.width() as usize, pixmap.height() as usize);
    let f = cam.focal;
    let eye = cam.eye;
    let above = eye.z >= 0.0;
    let (sky, ground) = (palette::SKY, palette::GROUND);
    // Horizon row: the ray forward + up (cy − v)/f is horizontal; up.z = cos(elevation) > 0.
    let horizon = cam.cy + f * cam.forward.z / cam.up.z;
    let data = pixmap.data_mut();
    for (row, px) in data.chunks_exact_mut(4 * w).enumerate() {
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
    if extent <= 0.0 {
        return;
    }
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
    let major_spacing = spacing * size::GRID_MAJOR_EVERY;
    let fades = [fade(spacing), fade(major_spacing)];
    let colours = [palette::GRID_MINOR, palette::GRID_MAJOR];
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
            // Intensity is linear in 1/z along the screen line: 1 nearer than z_full, 0 past
            // z_zero.
            let (z_full, z_zero) = fades[level];
            let ramp = |z: f64| {
                let t = (1.0 / z - 1.0 / z_zero) / (1.0 / z_full - 1.0 / z_zero);
                if t.is_finite() {
                    t as f32
                } else {
                    1.0
                }
            };
            let line = WuLine {
                from: pa,
                to: pb,
                intensity: (ramp(ca.z), ramp(cb.z)),
                colour: colours[level],
            };
            line.draw(data, w, h);
        }
    }
}

/// A 1-px anti-aliased line whose opacity varies linearly (then is clamped to [0, 1]) from
/// `intensity.0` at `from` to `intensity.1` at `to`.
struct WuLine {
    from: (f32, f32),
    to: (f32, f32),
    intensity: (f32, f32),
    colour: [u8; 4],
}

impl WuLine {
    /// Blends the line into opaque RGBA `data` of `w` × `h` pixels; pixels off the canvas are
    /// skipped.
    fn draw(&self, data: &mut [u8], w: usize, h: usize) {
        let (mut a, mut b) = (self.from, self.to);
        let (mut ia, mut ib) = self.intensity;
        let steep = (b.1 - a.1).abs() > (b.0 - a.0).abs();
        if steep {
            a = (a.1, a.0);
            b = (b.1, b.0);
        }
        if a.0 > b.0 {
            std::mem::swap(&mut a, &mut b);
            std::mem::swap(&mut ia, &mut ib);
        }
        let dx = b.0 - a.0;
        if dx.is_nan() || dx <= 0.0 {
            return;
        }
        let gradient = (b.1 - a.1) / dx;
        let di = (ib - ia) / dx;
        let (major_len, minor_len) = if steep { (h, w) } else { (w, h) };
        // Pixel centres i + 0.5 within [a.0, b.0], on the canvas, where the intensity is
        // positive.
        let (mut lo, mut hi) = (a.0, b.0);
        if di < 0.0 {
            hi = hi.min(a.0 - ia / di);
        } else if di > 0.0 {
            lo = lo.max(a.0 - ia / di);
        } else if ia <= 0.0 {
            return;
        }
        let first = (lo - 0.5).ceil().max(0.0);
        let last = (hi - 0.5).floor().min(major_len as f32 - 1.0);
        if first.is_nan() || last.is_nan() || first > last {
            return;
        }
        // Fixed point: colour and coverage in 1/256 steps.
        let colour = self.colour.map(i32::from);
        let alpha = f32::from(self.colour[3]) * (256.0 / 255.0);
        let stride = if steep { (4, 4 * w) } else { (4 * w, 4) };
        let (first, last) = (first as usize, last as usize);
        for major in first..=last {
            let t = major as f32 + 0.5 - a.0;
            let y = a.1 + gradient * t - 0.5;
            let intensity = (ia + di * t).clamp(0.0, 1.0) * alpha;
            // floor(y) without a library call; |y| is bounded by the clipped frustum.
            let mut yi = y as i64;
            if (yi as f32) > y {
                yi -= 1;
            }
            let fy = y - yi as f32;
            for (minor, cover) in [(yi, (1.0 - fy) * intensity), (yi + 1, fy * intensity)] {
                if minor < 0 || minor >= minor_len as i64 {
                    continue;
                }
                let cover = cover as i32;
                let i = minor as usize * stride.0 + major * stride.1;
                if let Some(p) = data.get_mut(i..i + 3) {
                    for (d, &c) in p.iter_mut().zip(colour.iter()) {
                        let v = i32::from(*d);
                        *d = (v + (((c - v) * cover) >> 8)) as u8;
                    }
                }
            }
        }
    }
}
