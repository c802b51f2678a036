//! Terrain perception (`EnvOptions::perception`): the ground's height sampled on a grid around
//! each foot and on a grid ahead of the body, in the body's heading (yaw) frame, as
//! legged_gym's `measured_heights`. Appended to the blind observation, [`PERCEPTION_DIM`]
//! entries, in this order:
//!
//! | entries | what |
//! |---|---|
//! | 4 × 9 | around each foot (FL, FR, HL, HR): a 3 × 3 grid [`FOOT_GRID_SPACING`] apart centred on the foot's ground projection, forward-major (x = −s, 0, +s; for each, y = −s, 0, +s) |
//! | 7 × 7 | ahead of the body: x = 0, 5, …, 30 cm forward of the body origin, y = −15, −10, …, 15 cm, forward-major |
//!
//! Each entry is the height of the body origin above the ground at the sample point, m (on the
//! flat ground, the body's height): what is under a foot or ahead is read against where the
//! body is. Project choices: 4 cm around the feet resolves a rock's edge against a foot's
//! 1 cm radius and the boards' 4–12 cm rocks; the forward grid reaches the footholds of the next
//! two strides (a 9 cm step, the front feet about 12 cm ahead of the body origin).

use nalgebra::{UnitQuaternion, Vector3};

use crate::model::NUM_LEGS;
use crate::sim::SimState;

/// Spacing of the grid around each foot, m.
pub const FOOT_GRID_SPACING: f64 = 0.04;
/// Forward offsets of the grid ahead of the body, m.
const AHEAD_X: [f64; 7] = [0.0, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30];
/// Lateral offsets of the grid ahead of the body, m.
const AHEAD_Y: [f64; 7] = [-0.15, -0.10, -0.05, 0.0, 0.05, 0.10, 0.15];
/// Entries appended by perception.
pub const PERCEPTION_DIM: usize = NUM_LEGS * 9 + AHEAD_X.len() * AHEAD_Y.len();

/// The sample points, world frame (x, y), in the order of the module doc.
pub fn sample_points(state: &SimState) -> Vec<(f64, f64)> {
    let yaw = state.base_orientation.euler_angles().2;
    let heading = UnitQuaternion::from_euler_angles(0.0, 0.0, yaw);
    let mut points = Vec::with_capacity(PERCEPTION_DIM);
    let s = FOOT_GRID_SPACING;
    for foot in &state.feet {
        for dx in [-s, 0.0, s] {
            for dy in [-s, 0.0, s] {
                let p = foot + heading * Vector3::new(dx, dy, 0.0);
                points.push((p.x, p.y));
            }
        }
    }
    for dx in AHEAD_X {
        for dy in AHEAD_Y {
            let p = state.base_position + heading * Vector3::new(dx, dy, 0.0);
            points.push((p.x, p.y));
        }
    }
    points
}

/// Appends the [`PERCEPTION_DIM`] heights of `state` over the ground `height_at` to `out`.
pub fn push_heights(state: &SimState, height_at: impl Fn(f64, f64) -> f64, out: &mut Vec<f64>) {
    let z = state.base_position.z;
    out.extend(
        sample_points(state)
            .into_iter()
            .map(|(x, y)| z - height_at(x, y)),
    );
}
