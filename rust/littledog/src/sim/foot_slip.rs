//! Foot slip at the ground contact: how far the point of each foot that touched the ground at
//! the start of a control step moved horizontally by its end ([`super::SimState::foot_slip`]).
//!
//! A point foot is a ball welded to its lower leg (`super::world`'s module doc). As the leg
//! pivots over a planted foot the ball rolls: its centre moves by r·Δθ (1 cm of radius, about
//! 0.5 rad of shank rotation in a stance: 5 mm a stance) while the point in contact stays where
//! it is. The foot centres' motion counts that rolling as slip; the contact point's material
//! point does not. For a ball rolling through a small angle θ in a step the material point
//! moves r·(θ − sin θ) ≈ r·θ³/6 horizontally: nothing at the control rate.

use nalgebra::{Isometry3, Point3, Vector3};
use rapier3d::prelude::*;

use super::convert::{pose64, v64};
use crate::model::NUM_LEGS;

/// The feet's material points at the ground contact, remembered from one control step to the
/// next.
#[derive(Clone, Debug)]
pub(crate) struct ContactPoints {
    /// Each foot's contact point in its foot body's frame.
    local: [Point3<f64>; NUM_LEGS],
    /// The same points in the world at the step's start, m.
    world: [Point3<f64>; NUM_LEGS],
}

impl Default for ContactPoints {
    fn default() -> Self {
        let origin = [Point3::origin(); NUM_LEGS];
        ContactPoints {
            local: origin,
            world: origin,
        }
    }
}

impl ContactPoints {
    /// The contact points of feet at `poses`, each `directions[i]` (world, from the ball's
    /// centre to its contact point, of the ball's radius) away from the centre.
    pub(crate) fn new(
        poses: &[Isometry3<f64>; NUM_LEGS],
        directions: &[Vector3<f64>; NUM_LEGS],
    ) -> Self {
        let world: [Point3<f64>; NUM_LEGS] =
            std::array::from_fn(|i| Point3::from(poses[i].translation.vector + directions[i]));
        ContactPoints {
            local: std::array::from_fn(|i| poses[i].inverse_transform_point(&world[i])),
            world,
        }
    }

    /// The horizontal distance, m, that each foot's remembered material point moved to reach
    /// the feet's new `poses`; then remembers the contact points at the new poses.
    pub(crate) fn advance(
        &mut self,
        poses: &[Isometry3<f64>; NUM_LEGS],
        directions: &[Vector3<f64>; NUM_LEGS],
    ) -> [f64; NUM_LEGS] {
        let slip = std::array::from_fn(|i| (poses[i] * self.local[i] - self.world[i]).xy().norm());
        *self = Self::new(poses, directions);
        slip
    }
}

/// The foot bodies' poses.
pub(crate) fn foot_poses(
    bodies: &RigidBodySet,
    feet: &[RigidBodyHandle; NUM_LEGS],
) -> [Isometry3<f64>; NUM_LEGS] {
    feet.map(|h| pose64(bodies[h].position()))
}

/// From the centre of the ball `foot` (radius `radius`) to where it touches one of the
/// `ground` colliders (the deepest contact's normal), or straight down when it touches none.
pub(crate) fn contact_direction(
    narrow_phase: &NarrowPhase,
    foot: ColliderHandle,
    ground: &[ColliderHandle],
    radius: f64,
) -> Vector3<f64> {
    for g in ground {
        let Some(pair) = narrow_phase.contact_pair(foot, *g) else {
            continue;
        };
        if let Some((manifold, _)) = pair.find_deepest_contact() {
            // The manifold's normal points from collider 1 into collider 2.
            let n = v64(manifold.data.normal);
            let into_ground = if pair.collider1 == foot { n } else { -n };
            if into_ground.norm() > 0.5 {
                return into_ground.normalize() * radius;
            }
        }
    }
    Vector3::new(0.0, 0.0, -radius)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Translation3, UnitQuaternion};

    /// A ball of radius r rolling through θ about the y axis without slipping: its centre moves
    /// r·θ along x, its contact's material point r·(θ − sin θ) (an independent formula, the
    /// cycloid's).
    #[test]
    fn rolling_is_not_slip() {
        let r = 0.0103;
        let down = [Vector3::new(0.0, 0.0, -r); NUM_LEGS];
        let pose = |x: f64, theta: f64| {
            Isometry3::from_parts(
                Translation3::new(x, 0.0, r),
                UnitQuaternion::from_axis_angle(&Vector3::y_axis(), theta),
            )
        };
        let mut points = ContactPoints::new(&[pose(0.0, 0.0); NUM_LEGS], &down);
        let theta = 0.05;
        let slip = points.advance(&[pose(r * theta, theta); NUM_LEGS], &down);
        let cycloid = r * (theta - theta.sin());
        assert!(
            (slip[0] - cycloid).abs() < 1e-12,
            "{} vs {cycloid}",
            slip[0]
        );
        assert!(slip[0] < 1e-3 * r * theta);
        // Sliding without rolling: the whole displacement is slip.
        let slip = points.advance(&[pose(r * theta + 0.002, theta); NUM_LEGS], &down);
        assert!((slip[0] - 0.002).abs() < 1e-12);
    }
}
