//! The observation vector (float32, [`OBS_DIM`] = 60 entries, each within ±[`OBS_BOUND`]), in
//! this order. "Heading frame":
//! the world frame turned by the body's yaw, so that forward is +x whatever the heading.
//!
//! | index | entries | what | unit |
//! |---|---|---|---|
//! | 0 | 1 | body height (origin above the local ground: `SimState::body_height`) | m |
//! | 1–4 | 4 | body orientation quaternion (w, x, y, z), w ≥ 0 | – |
//! | 5–7 | 3 | body linear velocity, body frame | m/s |
//! | 8–10 | 3 | body angular velocity, body frame | rad/s |
//! | 11–22 | 12 | joint angles (FL, FR, HL, HR × roll, pitch, knee) | rad |
//! | 23–34 | 12 | joint rates | rad/s |
//! | 35–46 | 12 | foot centres relative to the COM, heading frame (FL, FR, HL, HR × x, y, z) | m |
//! | 47–50 | 4 | foot contact flags (1 touching, 0 not) | – |
//! | 51–54 | 4 | gait leg one-hot: the swinging foot, or during a four-foot phase the next one | – |
//! | 55 | 1 | gait phase: 1 during a swing, 0 during a four-foot phase | – |
//! | 56 | 1 | phase progress in [0, 1] | – |
//! | 57–58 | 2 | COM relative to the centroid of the stance feet, heading frame (x, y) | m |
//! | 59 | 1 | static stability margin over the stance feet (negative outside) | m |
//! | 60–95 | 36 | perception only: the body's height above the ground around each foot ([`super::perception`]) | m |
//! | 96–144 | 49 | perception only: the same on a grid ahead of the body | m |

use nalgebra::{UnitQuaternion, Vector2, Vector3};

use super::perception::{push_heights, PERCEPTION_DIM};
use crate::gait::GaitScheduler;
use crate::model::NUM_LEGS;
use crate::sim::SimState;

/// Length of the blind observation vector.
pub const OBS_DIM: usize = 60;

/// Length of the observation: [`OBS_DIM`], plus [`PERCEPTION_DIM`] with perception.
pub fn obs_dim(perception: bool) -> usize {
    OBS_DIM + if perception { PERCEPTION_DIM } else { 0 }
}

/// Every entry is clipped to ±this bound (the observation space's box); only a diverging
/// simulation reaches it (joint rates of 100 rad/s).
pub const OBS_BOUND: f32 = 100.0;

/// Writes the observation of `state` into `out` (length [`obs_dim`]: with `terrain`, the
/// ground's height at (x, y), the perception entries too); non-finite values are written as 0
/// and every value is clipped to ±[`OBS_BOUND`], so observations always stay in the
/// observation space.
pub fn write_observation(
    state: &SimState,
    gait: &GaitScheduler,
    margin: f64,
    terrain: Option<&dyn Fn(f64, f64) -> f64>,
    out: &mut [f32],
) {
    let r = state.base_orientation;
    let yaw = r.euler_angles().2;
    let heading_inv = UnitQuaternion::from_euler_angles(0.0, 0.0, -yaw);
    let mut v: Vec<f64> = Vec::with_capacity(obs_dim(terrain.is_some()));
    v.push(state.body_height());
    let q = r.coords; // (i, j, k, w)
    let sign = if q.w < 0.0 { -1.0 } else { 1.0 };
    v.extend([q.w * sign, q.x * sign, q.y * sign, q.z * sign]);
    let inv = r.inverse();
    v.extend((inv * state.base_linear_velocity).iter());
    v.extend((inv * state.base_angular_velocity).iter());
    v.extend(state.q.iter());
    v.extend(state.qdot.iter());
    for i in 0..NUM_LEGS {
        v.extend((heading_inv * (state.feet[i] - state.com)).iter());
    }
    v.extend(state.contacts.iter().map(|&c| c as u8 as f64));
    let leg = gait.leg().index();
    v.extend((0..NUM_LEGS).map(|i| (i == leg) as u8 as f64));
    v.push(gait.swinging() as u8 as f64);
    v.push(gait.progress());
    let stance: Vec<Vector2<f64>> = gait
        .stance()
        .legs()
        .map(|l| state.feet[l.index()].xy())
        .collect();
    let centroid = stance.iter().sum::<Vector2<f64>>() / stance.len().max(1) as f64;
    let rel = heading_inv * Vector3::new(state.com.x - centroid.x, state.com.y - centroid.y, 0.0);
    v.extend([rel.x, rel.y]);
    v.push(margin);
    debug_assert_eq!(v.len(), OBS_DIM);
    if let Some(height_at) = terrain {
        push_heights(state, height_at, &mut v);
    }
    debug_assert_eq!(v.len(), out.len());
    for (o, x) in out.iter_mut().zip(v) {
        *o = if x.is_finite() {
            (x as f32).clamp(-OBS_BOUND, OBS_BOUND)
        } else {
            0.0
        };
    }
}
