//! Markers on the ground: the support polygon of the feet in contact (translucent fill and
//! outline), the COM's ground projection (a cross) and the ZMP (a ring).

use nalgebra::Vector2;

use super::canvas::{finite, ground_circle, on_ground, Canvas};
use super::style::{palette, size};
use super::V3;
use crate::model::NUM_LEGS;
use crate::sim::SimState;
use crate::support::convex_hull;

pub(super) fn draw_support(canvas: &mut Canvas, state: &SimState) {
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

pub(super) fn draw_markers(canvas: &mut Canvas, state: &SimState) {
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
