//! CPU rendering of the robot to an RGB frame, for videos and Gymnasium's
//! `render_mode="rgb_array"`.
//!
//! This module owns the picture: a perspective camera that follows the body over the ground
//! (its own 3-D → 2-D projection, clipped against the view frustum so that nothing behind the
//! camera or far off screen reaches the rasteriser), and what is drawn, back to front:
//!
//! 1. the ground plane with a grid under a plain sky: the sky/ground split row by row, the
//!    grid as anti-aliased 1-px lines clipped to the view and faded out with depth;
//! 2. the support polygon of the feet in contact (translucent fill and outline);
//! 3. the robot's shadow: body box and legs projected straight down onto z = 0;
//! 4. the COM's ground projection (a cross) and the ZMP (a ring), when known;
//! 5. the robot: legs behind the body, the body box's visible faces with Lambert shading, then
//!    the legs in front of it (painter's order); feet in contact and in the air have different
//!    colours.
//!
//! Anti-aliased filling and stroking is done by `tiny-skia`. Every colour, size and camera
//! default chosen here is a named constant below. Drawing never panics on finite or
//! non-finite input: primitives with a NaN or infinite point are skipped.

use std::f64::consts::PI;

use nalgebra::{Vector2, Vector3};
use tiny_skia::{
    FillRule, LineCap, LineJoin, Mask, Paint, Path, PathBuilder, Pixmap, Rect, Stroke, Transform,
};

use crate::error::Error;
use crate::kinematics::Kinematics;
use crate::model::{Model, NUM_LEGS};
use crate::sim::SimState;
use crate::support::convex_hull;

type V3 = Vector3<f64>;

// ---------------------------------------------------------------------------------------------
// Chosen values: camera defaults and limits, sizes, colours.
// ---------------------------------------------------------------------------------------------

/// Default frame width, px.
pub const DEFAULT_WIDTH: u32 = 480;
/// Default frame height, px.
pub const DEFAULT_HEIGHT: u32 = 360;
/// Largest accepted frame width or height, px.
pub const MAX_IMAGE_SIZE: u32 = 4096;
/// Default camera distance from the look-at point, m.
pub const DEFAULT_DISTANCE: f64 = 0.7;
/// Default camera azimuth: direction from the look-at point to the camera, counter-clockwise
/// from world +x, rad. 135° puts the camera behind-left of a robot walking along +x.
pub const DEFAULT_AZIMUTH: f64 = 0.75 * PI;
/// Default camera elevation above the horizontal, rad (25°).
pub const DEFAULT_ELEVATION: f64 = 25.0 * PI / 180.0;
/// Default vertical field of view, rad (45°).
pub const DEFAULT_FOV_Y: f64 = 45.0 * PI / 180.0;
/// Default height of the look-at point above the ground, m (between the feet and the body of
/// the standing robot).
pub const DEFAULT_TARGET_HEIGHT: f64 = 0.08;
/// Default grid square size, m.
pub const DEFAULT_GRID_SPACING: f64 = 0.1;
/// Default half-size of the gridded square around the look-at point, m (the ground beyond is
/// plain).
pub const DEFAULT_GRID_EXTENT: f64 = 3.0;
/// Accepted camera distances, m.
pub const DISTANCE_RANGE: (f64, f64) = (0.05, 100.0);
/// Largest accepted |elevation|, rad (89°; the camera may not look straight down or up).
pub const MAX_ELEVATION: f64 = 89.0 * PI / 180.0;
/// Accepted vertical fields of view, rad (1° to 170°).
pub const FOV_Y_RANGE: (f64, f64) = (PI / 180.0, 170.0 * PI / 180.0);
/// Largest accepted |target_height|, m.
pub const MAX_TARGET_HEIGHT: f64 = 100.0;
/// Smallest accepted grid spacing, m.
pub const MIN_GRID_SPACING: f64 = 1e-3;
/// Most grid lines per direction (bounds `2 * grid_extent / grid_spacing`).
pub const MAX_GRID_LINES: f64 = 2000.0;

/// Sizes and drawing constants (world sizes in m, screen sizes in px).
mod size {
    /// Near clipping distance in front of the camera, m.
    pub const NEAR: f64 = 0.01;
    /// The frustum is widened by this much on every side so anti-aliased edges of clipped
    /// shapes stay off screen, px.
    pub const CLIP_MARGIN_PX: f64 = 4.0;
    /// Every this many grid lines is a darker major line (1 m with 0.1 m squares).
    pub const GRID_MAJOR_EVERY: f64 = 10.0;
    /// Grid lines fade out with depth where their squares shrink on screen from the second
    /// value (full intensity) to the first (invisible), px.
    pub const GRID_FADE_PX: (f64, f64) = (2.0, 6.0);
    /// Hip-roll link (roll → pitch joint) thickness, m.
    pub const HIP_WIDTH: f64 = 0.016;
    /// Upper leg (pitch joint → knee) thickness, m.
    pub const UPPER_WIDTH: f64 = 0.016;
    /// Lower leg (knee → foot) thickness, m.
    pub const LOWER_WIDTH: f64 = 0.011;
    /// Knee joint disc radius, m.
    pub const KNEE_RADIUS: f64 = 0.009;
    /// Leg shadow thickness, m.
    pub const LEG_SHADOW_WIDTH: f64 = 0.013;
    /// Half-length of the COM cross arms, m.
    pub const COM_CROSS: f64 = 0.018;
    /// COM cross line width, px.
    pub const COM_LINE_PX: f32 = 2.5;
    /// ZMP ring radius, m.
    pub const ZMP_RADIUS: f64 = 0.01;
    /// ZMP ring line width, px.
    pub const ZMP_LINE_PX: f32 = 1.5;
    /// Support polygon outline width, px.
    pub const SUPPORT_LINE_PX: f32 = 1.5;
    /// Body edge line width, px.
    pub const BODY_EDGE_PX: f32 = 1.0;
    /// Vertices of a circle drawn on the ground.
    pub const GROUND_CIRCLE_SEGMENTS: usize = 20;
    /// Thinnest and thickest strokes, px.
    pub const STROKE_PX_RANGE: (f64, f64) = (0.75, 200.0);
    /// Smallest and largest disc radii, px.
    pub const DISC_PX_RANGE: (f64, f64) = (1.0, 400.0);
    /// A leg point this close to, or beyond, a visible body face's plane puts the leg in
    /// front of the body in the painter's order, m.
    pub const FRONT_TOLERANCE: f64 = 0.004;
    /// Direction towards the light (world frame, need not be unit): above, behind-left.
    pub const LIGHT: [f64; 3] = [-0.35, 0.45, 1.0];
    /// Lambert shading: colour scale = AMBIENT + DIFFUSE * max(0, n · light).
    pub const AMBIENT: f64 = 0.45;
    /// See [`AMBIENT`].
    pub const DIFFUSE: f64 = 0.55;
}

/// Colours, RGBA (straight alpha).
mod palette {
    /// Sky (above the horizon).
    pub const SKY: [u8; 4] = [206, 221, 236, 255];
    /// Ground plane.
    pub const GROUND: [u8; 4] = [236, 236, 231, 255];
    /// Minor grid lines.
    pub const GRID_MINOR: [u8; 4] = [208, 208, 203, 255];
    /// Major grid lines.
    pub const GRID_MAJOR: [u8; 4] = [182, 182, 177, 255];
    /// Support polygon fill.
    pub const SUPPORT_FILL: [u8; 4] = [70, 180, 100, 60];
    /// Support polygon outline.
    pub const SUPPORT_LINE: [u8; 4] = [40, 140, 70, 200];
    /// Shadow (one translucent layer, overlaps do not darken twice).
    pub const SHADOW: [u8; 4] = [20, 20, 30, 64];
    /// COM ground projection cross.
    pub const COM: [u8; 4] = [200, 30, 120, 255];
    /// ZMP ring.
    pub const ZMP: [u8; 4] = [40, 90, 220, 255];
    /// Body box base colour (shaded per face).
    pub const BODY: [u8; 4] = [235, 140, 30, 255];
    /// Body box edges.
    pub const BODY_EDGE: [u8; 4] = [110, 62, 14, 255];
    /// Hip-roll links.
    pub const HIP: [u8; 4] = [60, 64, 72, 255];
    /// Upper legs.
    pub const UPPER: [u8; 4] = [72, 78, 90, 255];
    /// Lower legs.
    pub const LOWER: [u8; 4] = [120, 126, 138, 255];
    /// Knee discs.
    pub const KNEE: [u8; 4] = [45, 48, 55, 255];
    /// Feet touching the ground.
    pub const FOOT_CONTACT: [u8; 4] = [40, 170, 70, 255];
    /// Feet in the air.
    pub const FOOT_AIR: [u8; 4] = [215, 55, 50, 255];
}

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
// Camera: projection and frustum clipping
// ---------------------------------------------------------------------------------------------

/// A pinhole camera. Camera coordinates: x right, y up, z forward (depth).
struct Camera {
    eye: V3,
    right: V3,
    up: V3,
    forward: V3,
    focal: f64,
    cx: f64,
    cy: f64,
    /// Frustum half-spaces `n · c + k ≥ 0` in camera coordinates, `n` unit: near, left,
    /// right, bottom, top (the sides widened by [`size::CLIP_MARGIN_PX`]).
    planes: [(V3, f64); 5],
}

impl Camera {
    fn new(options: &RenderOptions, target: V3) -> Camera {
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
    fn to_camera(&self, p: &V3) -> V3 {
        let d = p - self.eye;
        V3::new(d.dot(&self.right), d.dot(&self.up), d.dot(&self.forward))
    }

    /// Camera coordinates (in the frustum) → pixel coordinates; `None` if not finite.
    fn project(&self, c: &V3) -> Option<(f32, f32)> {
        if c.z.is_nan() || c.z < 0.5 * size::NEAR {
            return None;
        }
        let x = self.cx + self.focal * c.x / c.z;
        let y = self.cy - self.focal * c.y / c.z;
        (x.is_finite() && y.is_finite()).then_some((x as f32, y as f32))
    }

    /// World length at camera depth `z` → pixels.
    fn scale(&self, length: f64, z: f64) -> f64 {
        self.focal * length / z
    }

    /// Whether camera point `c` is within the frustum widened by `slack` m.
    fn inside(&self, c: &V3, slack: f64) -> bool {
        self.planes.iter().all(|(n, k)| n.dot(c) + k >= -slack)
    }

    /// The part of camera-space segment `a`–`b` inside the frustum.
    fn clip_segment(&self, a: V3, b: V3) -> Option<(V3, V3)> {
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
    fn clip_polygon(&self, poly: &mut Vec<V3>, scratch: &mut Vec<V3>) {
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

// ---------------------------------------------------------------------------------------------
// Drawing helpers
// ---------------------------------------------------------------------------------------------

fn paint(rgba: [u8; 4]) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color_rgba8(rgba[0], rgba[1], rgba[2], rgba[3]);
    p.anti_alias = true;
    p
}

fn scaled(rgba: [u8; 4], s: f64) -> [u8; 4] {
    let f = |c: u8| (f64::from(c) * s).round().clamp(0.0, 255.0) as u8;
    [f(rgba[0]), f(rgba[1]), f(rgba[2]), rgba[3]]
}

fn stroke(width_px: f32) -> Stroke {
    Stroke {
        width: width_px,
        line_cap: LineCap::Round,
        line_join: LineJoin::Round,
        ..Stroke::default()
    }
}

fn finite(p: &V3) -> bool {
    p.x.is_finite() && p.y.is_finite() && p.z.is_finite()
}

fn on_ground(p: &Vector2<f64>) -> V3 {
    V3::new(p.x, p.y, 0.0)
}

/// Points of a circle of `radius` around `c` on the ground.
fn ground_circle(c: &Vector2<f64>, radius: f64) -> impl Iterator<Item = V3> + '_ {
    (0..size::GROUND_CIRCLE_SEGMENTS).map(move |i| {
        let a = 2.0 * PI * i as f64 / size::GROUND_CIRCLE_SEGMENTS as f64;
        V3::new(c.x + radius * a.cos(), c.y + radius * a.sin(), 0.0)
    })
}

/// One frame's drawing state: the canvas, the camera and scratch buffers.
struct Canvas<'a> {
    pixmap: &'a mut Pixmap,
    cam: &'a Camera,
    poly: &'a mut Vec<V3>,
    scratch: &'a mut Vec<V3>,
}

impl Canvas<'_> {
    /// The visible part of a world polygon as a closed path.
    fn polygon_path(&mut self, points: impl IntoIterator<Item = V3>) -> Option<Path> {
        self.poly.clear();
        let cam = self.cam;
        self.poly
            .extend(points.into_iter().map(|p| cam.to_camera(&p)));
        cam.clip_polygon(self.poly, self.scratch);
        let mut pb = PathBuilder::with_capacity(self.poly.len() + 1, self.poly.len());
        for (i, c) in self.poly.iter().enumerate() {
            let (x, y) = cam.project(c)?;
            if i == 0 {
                pb.move_to(x, y);
            } else {
                pb.line_to(x, y);
            }
        }
        pb.close();
        pb.finish()
    }

    fn fill_polygon(&mut self, points: impl IntoIterator<Item = V3>, rgba: [u8; 4]) {
        if let Some(path) = self.polygon_path(points) {
            self.pixmap.fill_path(
                &path,
                &paint(rgba),
                FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
    }

    fn stroke_polygon(
        &mut self,
        points: impl IntoIterator<Item = V3>,
        width_px: f32,
        rgba: [u8; 4],
    ) {
        if let Some(path) = self.polygon_path(points) {
            self.pixmap.stroke_path(
                &path,
                &paint(rgba),
                &stroke(width_px),
                Transform::identity(),
                None,
            );
        }
    }

    /// Adds the visible part of world segment `a`–`b` to `pb`; returns the camera depth of its
    /// midpoint.
    fn push_segment(&self, pb: &mut PathBuilder, a: &V3, b: &V3) -> Option<f64> {
        let cam = self.cam;
        let (ca, cb) = cam.clip_segment(cam.to_camera(a), cam.to_camera(b))?;
        let (pa, pbb) = (cam.project(&ca)?, cam.project(&cb)?);
        pb.move_to(pa.0, pa.1);
        pb.line_to(pbb.0, pbb.1);
        Some(0.5 * (ca.z + cb.z))
    }

    /// Strokes world segment `a`–`b` with a world thickness `width` m (perspective-scaled).
    fn segment(&mut self, a: &V3, b: &V3, width: f64, rgba: [u8; 4]) {
        let mut pb = PathBuilder::with_capacity(2, 2);
        let Some(depth) = self.push_segment(&mut pb, a, b) else {
            return;
        };
        let (lo, hi) = size::STROKE_PX_RANGE;
        let px = self.cam.scale(width, depth).clamp(lo, hi);
        if let Some(path) = pb.finish() {
            self.pixmap.stroke_path(
                &path,
                &paint(rgba),
                &stroke(px as f32),
                Transform::identity(),
                None,
            );
        }
    }

    /// Strokes world segments with a fixed screen width.
    fn segments_px(&mut self, segments: &[(V3, V3)], width_px: f32, rgba: [u8; 4]) {
        let mut pb = PathBuilder::new();
        for (a, b) in segments {
            let _ = self.push_segment(&mut pb, a, b);
        }
        if let Some(path) = pb.finish() {
            self.pixmap.stroke_path(
                &path,
                &paint(rgba),
                &stroke(width_px),
                Transform::identity(),
                None,
            );
        }
    }

    /// A filled disc facing the camera: a sphere of `radius` m at world point `c`.
    fn disc(&mut self, c: &V3, radius: f64, rgba: [u8; 4]) {
        let cam = self.cam;
        let cc = cam.to_camera(c);
        if !(finite(&cc) && cc.z >= size::NEAR && cam.inside(&cc, radius)) {
            return;
        }
        let Some((x, y)) = cam.project(&cc) else {
            return;
        };
        let (lo, hi) = size::DISC_PX_RANGE;
        let r = cam.scale(radius, cc.z).clamp(lo, hi);
        if let Some(path) = PathBuilder::from_circle(x, y, r as f32) {
            self.pixmap.fill_path(
                &path,
                &paint(rgba),
                FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Robot geometry
// ---------------------------------------------------------------------------------------------

/// One face of the body box, body frame.
struct Face {
    normal: V3,
    corners: [V3; 4],
}

fn box_faces(half: &V3) -> [Face; 6] {
    std::array::from_fn(|i| {
        let axis = i / 2;
        let sign = if i % 2 == 0 { 1.0 } else { -1.0 };
        let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
        let corner = |su: f64, sv: f64| {
            let mut p = V3::zeros();
            p[axis] = sign * half[axis];
            p[u] = su * half[u];
            p[v] = sv * half[v];
            p
        };
        let mut normal = V3::zeros();
        normal[axis] = sign;
        Face {
            normal,
            corners: [
                corner(-1.0, -1.0),
                corner(1.0, -1.0),
                corner(1.0, 1.0),
                corner(-1.0, 1.0),
            ],
        }
    })
}

/// The robot's points in the world frame (and the leg points in the body frame, for the
/// painter's order).
struct Pose {
    /// Body box corners, world.
    corners: [V3; 8],
    /// Per leg: roll joint, pitch joint, knee, foot; world.
    legs: [[V3; 4]; NUM_LEGS],
    /// The same, body frame.
    legs_body: [[V3; 4]; NUM_LEGS],
}

impl Pose {
    fn new(model: &Model, state: &SimState) -> Pose {
        let kin = Kinematics::new(model, &state.q);
        let r = state.base_orientation;
        let p = state.base_position;
        let world = |b: &V3| p + r * b;
        let half = model.body_size * 0.5;
        let corners = std::array::from_fn(|i| {
            let s = |bit: usize| if i & (1 << bit) != 0 { 1.0 } else { -1.0 };
            world(&V3::new(s(0) * half.x, s(1) * half.y, s(2) * half.z))
        });
        let legs_body = kin
            .chains
            .map(|c| [c.roll_origin, c.pitch_origin, c.knee_origin, c.foot]);
        let legs = legs_body.map(|l| l.map(|b| world(&b)));
        Pose {
            corners,
            legs,
            legs_body,
        }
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
        self.render_into(model, state, &mut out);
        out
    }

    /// Like [`Renderer::render`], writing into `out` (cleared first) to reuse its allocation.
    pub fn render_into(&mut self, model: &Model, state: &SimState, out: &mut Vec<u8>) {
        self.draw(model, state);
        let data = self.pixmap.data();
        out.clear();
        out.resize(data.len() / 4 * 3, 0);
        // Every pixel is opaque (the ground pass writes them all), so premultiplied = straight.
        for (o, px) in out.chunks_exact_mut(3).zip(data.chunks_exact(4)) {
            o.copy_from_slice(&px[..3]);
        }
    }

    fn draw(&mut self, model: &Model, state: &SimState) {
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
        draw_ground(&mut self.pixmap, &cam, &target, grid_spacing, grid_extent);
        let mut canvas = Canvas {
            pixmap: &mut self.pixmap,
            cam: &cam,
            poly: &mut self.poly,
            scratch: &mut self.scratch,
        };
        draw_support(&mut canvas, state);
        let pose = Pose::new(model, state);
        draw_shadow(&mut canvas, &mut self.shadow, &pose);
        draw_markers(&mut canvas, state);
        draw_robot(&mut canvas, model, state, &pose);
    }
}

/// Sky and ground with its grid. The sky/ground split is filled row by row (the camera has no
/// roll, so the horizon is a pixel row; its row is blended). Grid lines are 1-px anti-aliased
/// lines (Xiaolin Wu's algorithm, written straight into the opaque canvas: much cheaper than
/// rasterising a hundred long thin polygons), faded out with depth where the squares get
/// smaller on screen than [`size::GRID_FADE_PX`], so there is no moiré towards the horizon.
fn draw_ground(pixmap: &mut Pixmap, cam: &Camera, target: &V3, spacing: f64, extent: f64) {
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

fn draw_support(canvas: &mut Canvas, state: &SimState) {
    let stance: Vec<Vector2<f64>> = (0..NUM_LEGS)
        .filter(|&i| state.contacts[i] && finite(&state.feet[i]))
        .map(|i| state.feet[i].xy())
        .collect();
    let hull = convex_hull(&stance);
    match hull.len() {
        0 | 1 => {}
        2 => canvas.segments_px(
            &[(on_ground(&hull[0]), on_ground(&hull[1]))],
            size::SUPPORT_LINE_PX,
            palette::SUPPORT_LINE,
        ),
        _ => {
            canvas.fill_polygon(hull.iter().map(on_ground), palette::SUPPORT_FILL);
            canvas.stroke_polygon(
                hull.iter().map(on_ground),
                size::SUPPORT_LINE_PX,
                palette::SUPPORT_LINE,
            );
        }
    }
}

fn draw_shadow(canvas: &mut Canvas, mask: &mut Mask, pose: &Pose) {
    mask.clear();
    let mut bounds: Option<Rect> = None;
    let mut add = |mask: &mut Mask, path: &Path| {
        mask.fill_path(path, FillRule::Winding, true, Transform::identity());
        let b = path.bounds();
        bounds = Some(match bounds {
            None => b,
            Some(u) => Rect::from_ltrb(
                u.left().min(b.left()),
                u.top().min(b.top()),
                u.right().max(b.right()),
                u.bottom().max(b.bottom()),
            )
            .unwrap_or(u),
        });
    };
    // Body footprint.
    let footprint: Vec<Vector2<f64>> = pose
        .corners
        .iter()
        .filter(|c| finite(c))
        .map(|c| c.xy())
        .collect();
    let hull = convex_hull(&footprint);
    if hull.len() >= 3 {
        if let Some(path) = canvas.polygon_path(hull.iter().map(on_ground)) {
            add(mask, &path);
        }
    }
    // Legs, one stroke of all segments at the depth of the body's ground projection.
    let mut pb = PathBuilder::new();
    let mut depth: Option<f64> = None;
    for leg in &pose.legs {
        for s in 0..3 {
            let (a, b) = (&leg[s], &leg[s + 1]);
            let ground = |p: &V3| V3::new(p.x, p.y, 0.0);
            if let Some(d) = canvas.push_segment(&mut pb, &ground(a), &ground(b)) {
                depth.get_or_insert(d);
            }
        }
    }
    if let (Some(path), Some(depth)) = (pb.finish(), depth) {
        let (lo, hi) = size::STROKE_PX_RANGE;
        let px = canvas
            .cam
            .scale(size::LEG_SHADOW_WIDTH, depth)
            .clamp(lo, hi);
        if let Some(outline) = path.stroke(&stroke(px as f32), 1.0) {
            add(mask, &outline);
        }
    }
    let Some(b) = bounds else {
        return;
    };
    let (w, h) = (canvas.pixmap.width() as f32, canvas.pixmap.height() as f32);
    let rect = Rect::from_ltrb(
        (b.left() - 2.0).max(0.0),
        (b.top() - 2.0).max(0.0),
        (b.right() + 2.0).min(w),
        (b.bottom() + 2.0).min(h),
    );
    if let Some(rect) = rect {
        canvas.pixmap.fill_rect(
            rect,
            &paint(palette::SHADOW),
            Transform::identity(),
            Some(mask),
        );
    }
}

fn draw_markers(canvas: &mut Canvas, state: &SimState) {
    let com = state.com;
    if finite(&com) {
        let d = size::COM_CROSS;
        let g = |dx: f64, dy: f64| V3::new(com.x + dx, com.y + dy, 0.0);
        canvas.segments_px(
            &[(g(-d, -d), g(d, d)), (g(-d, d), g(d, -d))],
            size::COM_LINE_PX,
            palette::COM,
        );
    }
    if let Some(zmp) = state.zmp {
        if zmp.x.is_finite() && zmp.y.is_finite() {
            canvas.stroke_polygon(
                ground_circle(&zmp, size::ZMP_RADIUS),
                size::ZMP_LINE_PX,
                palette::ZMP,
            );
        }
    }
}

fn draw_robot(canvas: &mut Canvas, model: &Model, state: &SimState, pose: &Pose) {
    let cam = canvas.cam;
    let r = state.base_orientation;
    let p = state.base_position;
    let half = model.body_size * 0.5;
    let light = V3::from(size::LIGHT).normalize();
    let faces = box_faces(&half);
    // Visible faces: outward normal towards the camera.
    let visible: [bool; 6] = std::array::from_fn(|i| {
        let f = &faces[i];
        let centre = p + r * (f.normal.component_mul(&half));
        (r * f.normal).dot(&(centre - cam.eye)) < 0.0
    });
    // Legs in front of a visible face are drawn after the body, the others before it.
    let in_front: [bool; NUM_LEGS] = std::array::from_fn(|leg| {
        pose.legs_body[leg][1..].iter().any(|b| {
            (0..6).any(|i| {
                visible[i]
                    && faces[i].normal.dot(b)
                        > half.dot(&faces[i].normal.abs()) - size::FRONT_TOLERANCE
            })
        })
    });
    let leg_depth = |leg: usize| {
        let c = pose.legs[leg].iter().sum::<V3>() / 4.0;
        cam.to_camera(&c).z
    };
    let mut order: [usize; NUM_LEGS] = std::array::from_fn(|i| i);
    // Far to near; NaN depths sort last (those legs are skipped while drawing anyway).
    order.sort_by(|&a, &b| leg_depth(b).total_cmp(&leg_depth(a)));
    for &leg in order.iter().filter(|&&l| !in_front[l]) {
        draw_leg(canvas, pose, state, model, leg);
    }
    // Face outlines, stroked together after the fills.
    let mut edges = PathBuilder::new();
    for (i, face) in faces.iter().enumerate() {
        if !visible[i] {
            continue;
        }
        let n = r * face.normal;
        let shade = size::AMBIENT + size::DIFFUSE * n.dot(&light).max(0.0);
        let fill = scaled(palette::BODY, shade);
        let corners = face.corners.map(|c| p + r * c);
        if let Some(path) = canvas.polygon_path(corners) {
            canvas.pixmap.fill_path(
                &path,
                &paint(fill),
                FillRule::Winding,
                Transform::identity(),
                None,
            );
            edges.push_path(&path);
        }
    }
    if let Some(path) = edges.finish() {
        canvas.pixmap.stroke_path(
            &path,
            &paint(palette::BODY_EDGE),
            &stroke(size::BODY_EDGE_PX),
            Transform::identity(),
            None,
        );
    }
    for &leg in order.iter().filter(|&&l| in_front[l]) {
        draw_leg(canvas, pose, state, model, leg);
    }
}

fn draw_leg(canvas: &mut Canvas, pose: &Pose, state: &SimState, model: &Model, leg: usize) {
    let [roll, pitch, knee, foot] = &pose.legs[leg];
    canvas.segment(roll, pitch, size::HIP_WIDTH, palette::HIP);
    canvas.segment(pitch, knee, size::UPPER_WIDTH, palette::UPPER);
    canvas.segment(knee, foot, size::LOWER_WIDTH, palette::LOWER);
    canvas.disc(knee, size::KNEE_RADIUS, palette::KNEE);
    let foot_colour = if state.contacts[leg] {
        palette::FOOT_CONTACT
    } else {
        palette::FOOT_AIR
    };
    canvas.disc(foot, model.foot_radius, foot_colour);
}

// ---------------------------------------------------------------------------------------------
// Tests
// ---------------------------------------------------------------------------------------------

#[cfg(test)]
mod tests {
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
