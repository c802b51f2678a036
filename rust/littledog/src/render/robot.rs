//! The robot: its pose in the world (body box corners and faces, leg joints and feet), its
//! shadow on the ground and the robot itself, body and legs in painter's order with Lambert
//! shading on the body's faces.

use nalgebra::Vector2;
use tiny_skia::{FillRule, Mask, Path, PathBuilder, Rect, Transform};

use super::canvas::{finite, on_ground, paint, scaled, stroke, Canvas};
use super::style::{palette, size};
use super::V3;
use crate::kinematics::Kinematics;
use crate::model::{Model, NUM_LEGS};
use crate::sim::SimState;
use crate::support::convex_hull;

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
pub(super) struct Pose {
    /// Body box corners, world.
    corners: [V3; 8],
    /// Per leg: roll joint, pitch joint, knee, foot; world.
    legs: [[V3; 4]; NUM_LEGS],
    /// The same, body frame.
    legs_body: [[V3; 4]; NUM_LEGS],
}

impl Pose {
    pub(super) fn new(model: &Model, state: &SimState) -> Pose {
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

pub(super) fn draw_shadow(canvas: &mut Canvas, mask: &mut Mask, pose: &Pose) {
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

pub(super) fn draw_robot(canvas: &mut Canvas, model: &Model, state: &SimState, pose: &Pose) {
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
