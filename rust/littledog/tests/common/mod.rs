//! Shared helpers for the integration tests: random poses as docs/DESIGN.md §2 specifies them.

#![allow(dead_code)]

pub mod tree;

use littledog::model::{JointVector, Model, NUM_JOINTS};
use nalgebra::{UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A seeded generator, so every failure is reproducible.
pub fn rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

/// Joints within ±`spread` rad of the home pose and inside the limits.
pub fn random_pose(model: &Model, rng: &mut impl Rng, spread: f64) -> JointVector {
    let home = model.home_pose();
    let (lo, hi) = (model.lower_limits(), model.upper_limits());
    JointVector::from_fn(|j, _| {
        let x = home[j] + rng.random_range(-spread..spread);
        x.clamp(lo[j], hi[j])
    })
}

/// A body orientation with roll, pitch and yaw each within ±`spread` rad.
pub fn random_orientation(rng: &mut impl Rng, spread: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_euler_angles(
        rng.random_range(-spread..spread),
        rng.random_range(-spread..spread),
        rng.random_range(-spread..spread),
    )
}

/// A vector with components uniform in ±`scale`.
pub fn random_vector(rng: &mut impl Rng, scale: f64) -> Vector3<f64> {
    Vector3::new(
        rng.random_range(-scale..scale),
        rng.random_range(-scale..scale),
        rng.random_range(-scale..scale),
    )
}

/// A joint vector with components uniform in ±`scale`.
pub fn random_rates(rng: &mut impl Rng, scale: f64) -> JointVector {
    JointVector::from_fn(|_, _| rng.random_range(-scale..scale))
}

/// ‖a − b‖ / max(‖b‖, floor).
pub fn rel_err(a: &[f64], b: &[f64], floor: f64) -> f64 {
    assert_eq!(a.len(), b.len());
    let diff: f64 = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<f64>()
        .sqrt();
    let norm: f64 = b.iter().map(|y| y * y).sum::<f64>().sqrt();
    diff / norm.max(floor)
}

pub const _N: usize = NUM_JOINTS;
