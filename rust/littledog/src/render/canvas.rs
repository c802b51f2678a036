//! The drawing primitives on top of `tiny-skia`: paint and stroke helpers, and [`Canvas`],
//! which projects and clips world polygons, segments and discs through the [`Camera`] and fills
//! or strokes them anti-aliased. Primitives with a NaN or infinite point are skipped.

use std::f64::consts::PI;

use nalgebra::Vector2;
use tiny_skia::{FillRule, LineCap, LineJoin, Paint, Path, PathBuilder, Pixmap, Stroke, Transform};

use super::camera::Camera;
use super::style::size;
use super::V3;

pub(super) fn paint(rgba: [u8; 4]) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color_rgba8(rgba[0], rgba[1], rgba[2], rgba[3]);
    p.anti_alias = true;
    p
}

pub(super) fn scaled(rgba: [u8; 4], s: f64) -> [u8; 4] {
    let f = |c: u8| (f64::from(c) * s).round().clamp(0.0, 255.0) as u8;
    [f(rgba[0]), f(rgba[1]), f(rgba[2]), rgba[3]]
}

pub(super) fn stroke(width_px: f32) -> Stroke {
    Stroke {
        width: width_px,
        line_cap: LineCap::Round,
        line_join: LineJoin::Round,
        ..Stroke::default()
    }
}

pub(super) fn finite(p: &V3) -> bool {
    p.x.is_finite() && p.y.is_finite() && p.z.is_finite()
}

pub(super) fn on_ground(p: &Vector2<f64>) -> V3 {
    V3::new(p.x, p.y, 0.0)
}

/// Points of a circle of `radius` around `c` on the ground.
pub(super) fn ground_circle(c: &Vector2<f64>, radius: f64) -> impl Iterator<Item = V3> + '_ {
    (0..size::GROUND_CIRCLE_SEGMENTS).map(move |i| {
        let a = 2.0 * PI * i as f64 / size::GROUND_CIRCLE_SEGMENTS as f64;
        V3::new(c.x + radius * a.cos(), c.y + radius * a.sin(), 0.0)
    })
}

/// One frame's drawing state: the canvas, the camera and scratch buffers.
pub(super) struct Canvas<'a> {
    pub(super) pixmap: &'a mut Pixmap,
    pub(super) cam: &'a Camera,
    pub(super) poly: &'a mut Vec<V3>,
    pub(super) scratch: &'a mut Vec<V3>,
}

impl Canvas<'_> {
    /// The visible part of a world polygon as a closed path.
    pub(super) fn polygon_path(&mut self, points: impl IntoIterator<Item = V3>) -> Option<Path> {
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

    /// Strokes `path` `width_px` wide with `rgba`.
    fn stroke(&mut self, path: &Path, width_px: f32, rgba: [u8; 4]) {
        self.pixmap.stroke_path(
            path,
            &paint(rgba),
            &stroke(width_px),
            Transform::identity(),
            None,
        );
    }

    /// Fills `path` (non-zero winding) with `rgba`.
    fn fill(&mut self, path: &Path, rgba: [u8; 4]) {
        self.pixmap.fill_path(
            path,
            &paint(rgba),
            FillRule::Winding,
            Transform::identity(),
            None,
        );
    }

    pub(super) fn fill_polygon(&mut self, points: impl IntoIterator<Item = V3>, rgba: [u8; 4]) {
        if let Some(path) = self.polygon_path(points) {
            self.fill(&path, rgba);
        }
    }

    /// Fills a world polygon without anti-aliasing: polygons sharing edges (a mesh) then tile
    /// the screen exactly, with no light seams where anti-aliased edges would blend twice.
    pub(super) fn fill_polygon_solid(
        &mut self,
        points: impl IntoIterator<Item = V3>,
        rgba: [u8; 4],
    ) {
        if let Some(path) = self.polygon_path(points) {
            let mut p = paint(rgba);
            p.anti_alias = false;
            self.pixmap
                .fill_path(&path, &p, FillRule::Winding, Transform::identity(), None);
        }
    }

    pub(super) fn stroke_polygon(
        &mut self,
        points: impl IntoIterator<Item = V3>,
        width_px: f32,
        rgba: [u8; 4],
    ) {
        if let Some(path) = self.polygon_path(points) {
            self.stroke(&path, width_px, rgba);
        }
    }

    /// Adds the visible part of world segment `a`–`b` to `pb`; returns the camera depth of its
    /// midpoint.
    pub(super) fn push_segment(&self, pb: &mut PathBuilder, a: &V3, b: &V3) -> Option<f64> {
        let cam = self.cam;
        let (ca, cb) = cam.clip_segment(cam.to_camera(a), cam.to_camera(b))?;
        let (pa, pbb) = (cam.project(&ca)?, cam.project(&cb)?);
        pb.move_to(pa.0, pa.1);
        pb.line_to(pbb.0, pbb.1);
        Some(0.5 * (ca.z + cb.z))
    }

    /// Strokes world segment `a`–`b` with a world thickness `width` m (perspective-scaled).
    pub(super) fn segment(&mut self, a: &V3, b: &V3, width: f64, rgba: [u8; 4]) {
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
    pub(super) fn segments_px(&mut self, segments: &[(V3, V3)], width_px: f32, rgba: [u8; 4]) {
        let mut pb = PathBuilder::new();
        for (a, b) in segments {
            let _ = self.push_segment(&mut pb, a, b);
        }
        if let Some(path) = pb.finish() {
            self.stroke(&path, width_px, rgba);
        }
    }

    /// A filled disc facing the camera: a sphere of `radius` m at world point `c`.
    pub(super) fn disc(&mut self, c: &V3, radius: f64, rgba: [u8; 4]) {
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
            self.fill(&path, rgba);
        }
    }
}
