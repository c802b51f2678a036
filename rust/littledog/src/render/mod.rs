//! CPU rendering of the robot to an RGB frame, for videos and Gymnasium's
//! `render_mode="rgb_array"`.
//!
//! This module owns the picture: a perspective camera that follows the body over the ground
//! (its own 3-D → 2-D projection, clipped against the view frustum so that nothing behind the
//! camera or far off screen reaches the rasteriser), and what is drawn, back to front:
//!
//! 1. the ground plane with a grid under a plain sky: the sky/ground split row by row, the
//!    grid as anti-aliased 1-px lines clipped to the view and faded out with depth;
//!    then a terrain's relief, if there is one (`terrain`), shaded triangles back to front;
//! 2. the support polygon of the feet in contact (translucent fill and outline);
//! 3. the robot's shadow: body box and legs projected straight down onto z = 0;
//! 4. the COM's ground projection (a cross) and the ZMP (a ring), when known;
//! 5. the robot: legs behind the body, the body box's visible faces with Lambert shading, then
//!    the legs in front of it (painter's order); feet in contact and in the air have different
//!    colours.
//!
//! Anti-aliased filling and stroking is done by `tiny-skia`. Drawing never panics on finite or
//! non-finite input: primitives with a NaN or infinite point are skipped.
//!
//! This file holds the public API, [`RenderOptions`] (and their validation) and [`Renderer`],
//! which runs the passes above in order. The rest is split by concept:
//!
//! - `style`: every colour, size and camera default or limit chosen here, as named constants
//!   (the public ones are re-exported here);
//! - `camera`: the projection and the frustum clipping;
//! - `canvas`: the `tiny-skia` drawing primitives (paint and stroke helpers; clipped, projected
//!   polygons, segments and discs);
//! - `ground`: the sky, the ground and its grid (pass 1);
//! - `terrain`: a terrain's relief (pass 1, after the ground);
//! - `overlay`: the support polygon and the COM/ZMP markers (passes 2 and 4);
//! - `robot`: the robot's pose, its shadow and the robot itself (passes 3 and 5).

mod camera;
mod canvas;
mod ground;
mod overlay;
mod robot;
mod style;
mod terrain;

use nalgebra::Vector3;
use tiny_skia::{Mask, Pixmap};

use crate::error::Error;
use crate::model::Model;
use crate::sim::SimState;
use crate::terrain::HeightMap;
use camera::Camera;
use canvas::Canvas;
use robot::Pose;
pub use style::{
    DEFAULT_AZIMUTH, DEFAULT_DISTANCE, DEFAULT_ELEVATION, DEFAULT_FOV_Y, DEFAULT_GRID_EXTENT,
    DEFAULT_GRID_SPACING, DEFAULT_HEIGHT, DEFAULT_TARGET_HEIGHT, DEFAULT_WIDTH, DISTANCE_RANGE,
    FOV_Y_RANGE, MAX_ELEVATION, MAX_GRID_LINES, MAX_IMAGE_SIZE, MAX_TARGET_HEIGHT,
    MIN_GRID_SPACING,
};

type V3 = Vector3<f64>;

// ---------------------------------------------------------------------------------------------
// Options
// ---------------------------------------------------------------------------------------------

/// Frame size and camera. The camera looks at the point (body x, body y, `target_height`) from
/// `distance` away, in the direction given by `azimuth` and `elevation`, so the robot stays
/// centred as it walks; it does not turn with the body.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderOptions {
    /// Frame width, px, 1 to [`MAX_IMAGE_SIZE`]. Default [`DEFAULT_WIDTH`] (480).
    pub width: u32,
    /// Frame height, px, 1 to [`MAX_IMAGE_SIZE`]. Default [`DEFAULT_HEIGHT`] (360).
    pub height: u32,
    /// Camera distance from the look-at point, m, within [`DISTANCE_RANGE`]. Default
    /// [`DEFAULT_DISTANCE`] (0.7).
    pub distance: f64,
    /// Direction from the look-at point to the camera, counter-clockwise from world +x, rad
    /// (any finite value). Default [`DEFAULT_AZIMUTH`] (135°: behind-left).
    pub azimuth: f64,
    /// Camera elevation above the horizontal, rad, |elevation| ≤ [`MAX_ELEVATION`]. Default
    /// [`DEFAULT_ELEVATION`] (25°).
    pub elevation: f64,
    /// Vertical field of view, rad, within [`FOV_Y_RANGE`]. Default [`DEFAULT_FOV_Y`] (45°).
    pub fov_y: f64,
    /// Height of the look-at point above the ground, m, |h| ≤ [`MAX_TARGET_HEIGHT`]. Default
    /// [`DEFAULT_TARGET_HEIGHT`] (0.08).
    pub target_height: f64,
    /// Grid square size, m, at least [`MIN_GRID_SPACING`]. Default [`DEFAULT_GRID_SPACING`]
    /// (0.1).
    pub grid_spacing: f64,
    /// Half-size of the gridded square around the look-at point, m (0 draws no grid; at most
    /// [`MAX_GRID_LINES`] / 2 squares). Default [`DEFAULT_GRID_EXTENT`] (3.0).
    pub grid_extent: f64,
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions {
            width: DEFAULT_WIDTH,
            height: DEFAULT_HEIGHT,
            distance: DEFAULT_DISTANCE,
            azimuth: DEFAULT_AZIMUTH,
            elevation: DEFAULT_ELEVATION,
            fov_y: DEFAULT_FOV_Y,
            target_height: DEFAULT_TARGET_HEIGHT,
            grid_spacing: DEFAULT_GRID_SPACING,
            grid_extent: DEFAULT_GRID_EXTENT,
        }
    }
}

impl RenderOptions {
    /// Fails with [`Error::Invalid`] naming the field (`render.width`, …) unless every field is
    /// within its documented range.
    pub fn validate(&self) -> Result<(), Error> {
        for (what, n) in [("render.width", self.width), ("render.height", self.height)] {
            if n == 0 || n > MAX_IMAGE_SIZE {
                return Err(Error::invalid(
                    what,
                    format!("{n} px is not within 1..={MAX_IMAGE_SIZE}"),
                ));
            }
        }
        let within = |what: &str, x: f64, lo: f64, hi: f64| {
            if x.is_finite() && (lo..=hi).contains(&x) {
                Ok(())
            } else {
                Err(Error::invalid(
                    what,
                    format!("{x} is not a finite value within [{lo}, {hi}]"),
                ))
            }
        };
        within(
            "render.distance",
            self.distance,
            DISTANCE_RANGE.0,
            DISTANCE_RANGE.1,
        )?;
        if !self.azimuth.is_finite() {
            return Err(Error::invalid("render.azimuth", "must be finite"));
        }
        within(
            "render.elevation",
            self.elevation,
            -MAX_ELEVATION,
            MAX_ELEVATION,
        )?;
        within("render.fov_y", self.fov_y, FOV_Y_RANGE.0, FOV_Y_RANGE.1)?;
        within(
            "render.target_height",
            self.target_height,
            -MAX_TARGET_HEIGHT,
            MAX_TARGET_HEIGHT,
        )?;
        within(
            "render.grid_spacing",
            self.grid_spacing,
            MIN_GRID_SPACING,
            f64::MAX,
        )?;
        within("render.grid_extent", self.grid_extent, 0.0, f64::MAX)?;
        if 2.0 * self.grid_extent / self.grid_spacing > MAX_GRID_LINES {
            return Err(Error::invalid(
                "render.grid_extent",
                format!("2 * grid_extent / grid_spacing exceeds {MAX_GRID_LINES} grid lines"),
            ));
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// Renderer
// ---------------------------------------------------------------------------------------------

/// Draws [`SimState`]s to RGB frames. Holds its canvas and scratch buffers, so frames after
/// the first do not reallocate them.
pub struct Renderer {
    options: RenderOptions,
    pixmap: Pixmap,
    shadow: Mask,
    poly: Vec<V3>,
    scratch: Vec<V3>,
}

impl std::fmt::Debug for Renderer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Renderer")
            .field("options", &self.options)
            .finish_non_exhaustive()
    }
}

impl Renderer {
    /// A renderer for frames of `options.width` × `options.height`; fails with
    /// [`Error::Invalid`] if the options are out of range (see [`RenderOptions::validate`]).
    pub fn new(options: RenderOptions) -> Result<Renderer, Error> {
        options.validate()?;
        let (w, h) = (options.width, options.height);
        let too_big = || Error::invalid("render.width", format!("cannot allocate {w}x{h}"));
        let pixmap = Pixmap::new(w, h).ok_or_else(too_big)?;
        let shadow = Mask::new(w, h).ok_or_else(too_big)?;
        Ok(Renderer {
            options,
            pixmap,
            shadow,
            poly: Vec::with_capacity(16),
            scratch: Vec::with_capacity(16),
        })
    }

    /// The options this renderer was built with.
    pub fn options(&self) -> &RenderOptions {
        &self.options
    }

    /// Frame shape as (height, width, 3), the shape of the array [`Renderer::render`] fills.
    pub fn shape(&self) -> (usize, usize, usize) {
        (self.options.height as usize, self.options.width as usize, 3)
    }

    /// Draws `state` of the robot `model` and returns a fresh `height * width * 3` RGB buffer
    /// (row-major, top row first, 8 bits per channel).
    pub fn render(&mut self, model: &Model, state: &SimState) -> Vec<u8> {
        let mut out = Vec::new();
        self.render_into(model, state, None, &mut out);
        out
    }

    /// Like [`Renderer::render`], over `terrain` if given, writing into `out` (cleared first)
    /// to reuse its allocation.
    pub fn render_into(
        &mut self,
        model: &Model,
        state: &SimState,
        terrain: Option<&HeightMap>,
        out: &mut Vec<u8>,
    ) {
        self.draw(model, state, terrain);
        let data = self.pixmap.data();
        out.clear();
        out.resize(data.len() / 4 * 3, 0);
        // Every pixel is opaque (the ground pass writes them all), so premultiplied = straight.
        for (o, px) in out.chunks_exact_mut(3).zip(data.chunks_exact(4)) {
            o.copy_from_slice(&px[..3]);
        }
    }

    fn draw(&mut self, model: &Model, state: &SimState, terrain: Option<&HeightMap>) {
        let o = &self.options;
        let base = state.base_position;
        let (tx, ty) = if base.x.is_finite() && base.y.is_finite() {
            (base.x, base.y)
        } else {
            (0.0, 0.0)
        };
        let target = V3::new(tx, ty, o.target_height);
        let cam = Camera::new(o, target);
        let (grid_spacing, grid_extent) = (o.grid_spacing, o.grid_extent);
        ground::draw_ground(&mut self.pixmap, &cam, &target, grid_spacing, grid_extent);
        let mut canvas = Canvas {
            pixmap: &mut self.pixmap,
            cam: &cam,
            poly: &mut self.poly,
            scratch: &mut self.scratch,
        };
        if let Some(map) = terrain {
            terrain::draw_terrain(&mut canvas, map, &target);
        }
        overlay::draw_support(&mut canvas, state);
        let pose = Pose::new(model, state);
        robot::draw_shadow(&mut canvas, &mut self.shadow, &pose);
        overlay::draw_markers(&mut canvas, state);
        robot::draw_robot(&mut canvas, model, state, &pose);
    }
}

// ---------------------------------------------------------------------------------------------
// Tests
// ---------------------------------------------------------------------------------------------

#[cfg(test)]
mod tests {
    use std::f64::consts::PI;

    use nalgebra::Vector2;

    use super::*;
    use crate::sim::{SimOptions, Simulation};

    fn standing() -> (Model, SimState) {
        let model = Model::littledog();
        let sim = Simulation::new(&model, SimOptions::default()).unwrap();
        (model, sim.state().clone())
    }

    /// A standing robot after settling on the ground, so its feet are in contact.
    fn settled() -> (Model, SimState) {
        let model = Model::littledog();
        let mut sim = Simulation::new(&model, SimOptions::default()).unwrap();
        let hold = crate::sim::JointCommand::hold(&model, &model.home_pose()).unwrap();
        for _ in 0..100 {
            sim.step(&hold).unwrap();
        }
        (model, sim.state().clone())
    }

    fn shifted(state: &SimState, d: V3) -> SimState {
        let mut s = state.clone();
        s.base_position += d;
        s.com += d;
        for f in &mut s.feet {
            *f += d;
        }
        s.zmp = s.zmp.map(|z| z + d.xy());
        s
    }

    /// Body-coloured (orange) pixels, whatever the shading.
    fn is_body(px: &[u8]) -> bool {
        let (r, g, b) = (i32::from(px[0]), i32::from(px[1]), i32::from(px[2]));
        r > 2 * b + 40 && g > b + 20 && r > g
    }

    fn body_centroid(frame: &[u8], w: usize) -> (f64, f64, usize) {
        let (mut sx, mut sy, mut n) = (0.0, 0.0, 0usize);
        for (i, px) in frame.chunks_exact(3).enumerate() {
            if is_body(px) {
                sx += (i % w) as f64;
                sy += (i / w) as f64;
                n += 1;
            }
        }
        (sx / n.max(1) as f64, sy / n.max(1) as f64, n)
    }

    #[test]
    fn a_terrain_block_is_drawn_with_its_lambert_shade_and_flat_ground_without_it() {
        let (model, state) = settled();
        let mut map = HeightMap::flat(-0.5, -0.5, 0.01, 101, 101).unwrap();
        map.raise_block((0.15, 0.4), (-0.2, 0.2), 0.05).unwrap();
        let mut r = Renderer::new(RenderOptions::default()).unwrap();
        let (mut flat, mut board) = (Vec::new(), Vec::new());
        r.render_into(&model, &state, None, &mut flat);
        r.render_into(&model, &state, Some(&map), &mut board);
        assert_eq!(
            flat,
            r.render(&model, &state),
            "no terrain, the plain frame"
        );
        // The block's top faces up: its colour is the terrain's at the Lambert shade of the
        // world z normal, computed here.
        use style::{palette, size};
        let light = V3::from(size::LIGHT).normalize();
        let top = canvas::scaled(palette::TERRAIN, size::AMBIENT + size::DIFFUSE * light.z);
        let count = |f: &[u8], c: [u8; 4]| f.chunks_exact(3).filter(|px| px[..] == c[..3]).count();
        assert_eq!(count(&flat, top), 0);
        assert!(
            count(&board, top) > 2000,
            "top face pixels: {}",
            count(&board, top)
        );
        // The robot is drawn over the relief: its body is as visible (to its anti-aliased
        // edge, blended over another background).
        let (a, b) = (body_centroid(&flat, 480).2, body_centroid(&board, 480).2);
        assert!(
            a.abs_diff(b) * 200 < a,
            "body pixels {a} on flat ground, {b} on the board"
        );
    }

    #[test]
    fn render_buffer_has_frame_size_and_content() {
        let (model, state) = standing();
        let mut r = Renderer::new(RenderOptions::default()).unwrap();
        let frame = r.render(&model, &state);
        assert_eq!(frame.len(), 480 * 360 * 3);
        assert_eq!(r.shape(), (360, 480, 3));
        assert!(frame.chunks_exact(3).any(|px| px != &frame[..3]));
        let (_, _, n) = body_centroid(&frame, 480);
        assert!(n > 500, "only {n} body pixels");
        let small = RenderOptions {
            width: 7,
            height: 3,
            ..RenderOptions::default()
        };
        let frame = Renderer::new(small).unwrap().render(&model, &state);
        assert_eq!(frame.len(), 7 * 3 * 3);
    }

    #[test]
    fn render_is_deterministic() {
        let (model, state) = settled();
        let mut r = Renderer::new(RenderOptions::default()).unwrap();
        let a = r.render(&model, &state);
        let b = r.render(&model, &state);
        let c = Renderer::new(RenderOptions::default())
            .unwrap()
            .render(&model, &state);
        assert!(a == b && a == c);
    }

    #[test]
    fn render_camera_follows_the_robot() {
        let (model, state) = settled();
        let mut r = Renderer::new(RenderOptions::default()).unwrap();
        let (x0, y0, n0) = body_centroid(&r.render(&model, &state), 480);
        let far = shifted(&state, V3::new(5.0, -3.0, 0.0));
        let (x1, y1, n1) = body_centroid(&r.render(&model, &far), 480);
        assert!(n0 > 500 && n1 > 500, "{n0} {n1}");
        assert!(
            (x0 - 240.0).abs() < 60.0 && (y0 - 180.0).abs() < 60.0,
            "{x0} {y0}"
        );
        assert!(
            (x0 - x1).abs() < 2.0 && (y0 - y1).abs() < 2.0,
            "{x0},{y0} vs {x1},{y1}"
        );
        let n = n0.abs_diff(n1);
        assert!(n * 50 < n0, "{n0} vs {n1} body pixels");
    }

    #[test]
    fn render_survives_nan_and_extreme_states() {
        let (model, state) = settled();
        let mut r = Renderer::new(RenderOptions::default()).unwrap();
        let mut s = state.clone();
        s.q[4] = f64::NAN;
        s.feet[1].x = f64::NAN;
        s.com.y = f64::INFINITY;
        s.zmp = Some(Vector2::new(f64::NAN, 0.0));
        assert_eq!(r.render(&model, &s).len(), 480 * 360 * 3);
        let mut s = state.clone();
        s.base_position = V3::new(f64::NAN, 0.0, f64::NAN);
        s.base_orientation = nalgebra::UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(
            f64::NAN,
            0.0,
            0.0,
            0.0,
        ));
        assert_eq!(r.render(&model, &s).len(), 480 * 360 * 3);
        for p in [
            V3::new(1e300, -1e300, 1e300),
            V3::new(0.0, 0.0, -5.0),
            V3::new(0.0, 0.0, 0.45),
            V3::new(f64::MAX, f64::MIN, 0.0),
        ] {
            let s = shifted(&state, p);
            assert_eq!(r.render(&model, &s).len(), 480 * 360 * 3);
        }
        // The camera inside the body, looking from below, tiny field of view.
        for o in [
            RenderOptions {
                distance: 0.05,
                ..RenderOptions::default()
            },
            RenderOptions {
                elevation: -MAX_ELEVATION,
                fov_y: FOV_Y_RANGE.1,
                ..RenderOptions::default()
            },
            RenderOptions {
                elevation: MAX_ELEVATION,
                fov_y: FOV_Y_RANGE.0,
                target_height: -1.0,
                ..RenderOptions::default()
            },
        ] {
            let mut r = Renderer::new(o).unwrap();
            assert_eq!(r.render(&model, &state).len(), 480 * 360 * 3);
        }
    }

    #[test]
    fn render_rejects_invalid_options() {
        let d = RenderOptions::default();
        assert!(d.validate().is_ok());
        let bad = [
            (
                "render.width",
                RenderOptions {
                    width: 0,
                    ..d.clone()
                },
            ),
            (
                "render.height",
                RenderOptions {
                    height: 5000,
                    ..d.clone()
                },
            ),
            (
                "render.distance",
                RenderOptions {
                    distance: f64::NAN,
                    ..d.clone()
                },
            ),
            (
                "render.distance",
                RenderOptions {
                    distance: 0.0,
                    ..d.clone()
                },
            ),
            (
                "render.azimuth",
                RenderOptions {
                    azimuth: f64::INFINITY,
                    ..d.clone()
                },
            ),
            (
                "render.elevation",
                RenderOptions {
                    elevation: 0.5 * PI,
                    ..d.clone()
                },
            ),
            (
                "render.fov_y",
                RenderOptions {
                    fov_y: 0.0,
                    ..d.clone()
                },
            ),
            (
                "render.fov_y",
                RenderOptions {
                    fov_y: PI,
                    ..d.clone()
                },
            ),
            (
                "render.target_height",
                RenderOptions {
                    target_height: f64::NAN,
                    ..d.clone()
                },
            ),
            (
                "render.grid_spacing",
                RenderOptions {
                    grid_spacing: 0.0,
                    ..d.clone()
                },
            ),
            (
                "render.grid_extent",
                RenderOptions {
                    grid_extent: -1.0,
                    ..d.clone()
                },
            ),
            (
                "render.grid_extent",
                RenderOptions {
                    grid_extent: 1e6,
                    ..d.clone()
                },
            ),
        ];
        for (what, o) in bad {
            match Renderer::new(o) {
                Err(Error::Invalid { what: w, .. }) => assert_eq!(w, what),
                other => panic!("{what}: {other:?}"),
            }
        }
    }

    /// Prints the median render time and writes one frame to /tmp/render_sample.png.
    /// `cargo test -p littledog --release --lib render -- --ignored --nocapture`
    #[test]
    #[ignore]
    fn render_timing_and_sample() {
        let (model, state) = settled();
        let mut r = Renderer::new(RenderOptions::default()).unwrap();
        let mut times = Vec::new();
        let mut frame = Vec::new();
        for _ in 0..50 {
            let t = std::time::Instant::now();
            frame = r.render(&model, &state);
            times.push(t.elapsed().as_secs_f64());
        }
        times.sort_by(f64::total_cmp);
        println!(
            "render 480x360: median {:.3} ms, min {:.3} ms",
            times[25] * 1e3,
            times[0] * 1e3
        );
        let rgba: Vec<u8> = frame
            .chunks_exact(3)
            .flat_map(|px| [px[0], px[1], px[2], 255])
            .collect();
        let size = tiny_skia::IntSize::from_wh(480, 360).unwrap();
        Pixmap::from_vec(rgba, size)
            .unwrap()
            .save_png("/tmp/render_sample.png")
            .unwrap();
    }
}
