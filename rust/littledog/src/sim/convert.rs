//! Conversions between rapier's glam `f32` maths types and the project's `f64` nalgebra
//! types: the simulation module converts here and nowhere else.

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};
use rapier3d::prelude::{Pose, Rotation, Vector};

pub(crate) fn v32(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x as f32, v.y as f32, v.z as f32)
}

pub(crate) fn v64(v: Vector) -> Vector3<f64> {
    Vector3::new(v.x as f64, v.y as f64, v.z as f64)
}

pub(crate) fn q64(r: &Rotation) -> UnitQuaternion<f64> {
    UnitQuaternion::new_normalize(Quaternion::new(
        r.w as f64, r.x as f64, r.y as f64, r.z as f64,
    ))
}

pub(crate) fn q32(r: &UnitQuaternion<f64>) -> Rotation {
    Rotation::from_xyzw(r.i as f32, r.j as f32, r.k as f32, r.w as f32)
}

/// A rigid body's pose in `f64`.
pub(crate) fn pose64(p: &Pose) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::from(v64(p.translation)), q64(&p.rotation))
}
