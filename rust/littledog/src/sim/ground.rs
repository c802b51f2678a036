//! The ground the robot stands on, in the rapier world: without a terrain, one fixed box whose
//! top face is z = 0; with a terrain ([`crate::terrain::HeightMap`]), parry's height field of
//! the map, framed by four flat boxes whose top faces are z = 0, so that the ground goes on
//! past the map's edges (the boards' borders are at height 0) and no point has two ground
//! surfaces under it.
//!
//! parry's 3-D height field is y-up, its rows along its local z and its columns along its
//! local x, centred on its origin. The collider turns it by 120° about (1, 1, 1), which takes
//! local (x, y, z) to world (y, z, x): rows along world x, columns along world y, heights up.
//! Its cells are split along the diagonal [`HeightMap::height_at`] interpolates on.

use std::sync::Arc;

use rapier3d::parry::shape::HeightFieldFlags;
use rapier3d::parry::utils::Array2;
use rapier3d::prelude::*;

use super::world::GROUND_GROUP;
use crate::terrain::HeightMap;

/// Half-size of the flat ground, m.
const GROUND_HALF_SIZE: f32 = 100.0;
/// Half-thickness of the flat ground's boxes, m.
const GROUND_HALF_THICKNESS: f32 = 0.5;

/// A terrain and its rapier shape, built once per map (the world is rebuilt at every reset;
/// the shape is shared, not copied).
#[derive(Clone)]
pub struct TerrainGround {
    /// The map.
    pub map: Arc<HeightMap>,
    shape: SharedShape,
    /// Where the height field's centre is, world frame.
    centre: Vector,
}

impl TerrainGround {
    /// parry's height field of `map`.
    pub fn new(map: Arc<HeightMap>) -> TerrainGround {
        let (nx, ny) = map.size();
        // Rows along world x (parry's local z), columns along world y (its local x).
        let heights = Array2::from_fn(nx, ny, |ix, iy| map.height(iy, ix) as f32);
        let ((x0, x1), (y0, y1)) = map.extent();
        let scale = Vector::new((y1 - y0) as f32, 1.0, (x1 - x0) as f32);
        let shape = SharedShape::heightfield_with_flags(
            heights,
            scale,
            HeightFieldFlags::FIX_INTERNAL_EDGES,
        );
        let centre = Vector::new(((x0 + x1) / 2.0) as f32, ((y0 + y1) / 2.0) as f32, 0.0);
        TerrainGround { map, shape, centre }
    }
}

/// The ground's collider set: what the feet touch and the sensors watch.
fn ground_collider(shape: ColliderBuilder, friction: f32) -> ColliderBuilder {
    shape
        .friction(friction)
        .collision_groups(InteractionGroups::new(
            GROUND_GROUP,
            Group::ALL,
            InteractionTestMode::And,
        ))
}

/// Adds the ground to `world`: the flat box, or `terrain`'s height field and its frame.
/// Returns its colliders.
pub fn add_ground(
    world: &mut PhysicsWorld,
    friction: f32,
    terrain: Option<&TerrainGround>,
) -> Vec<ColliderHandle> {
    let Some(terrain) = terrain else {
        let body = world
            .bodies
            .insert(RigidBodyBuilder::fixed().translation(Vector::new(
                0.0,
                0.0,
                -GROUND_HALF_THICKNESS,
            )));
        return vec![world.colliders.insert_with_parent(
            ground_collider(
                ColliderBuilder::cuboid(GROUND_HALF_SIZE, GROUND_HALF_SIZE, GROUND_HALF_THICKNESS),
                friction,
            ),
            body,
            &mut world.bodies,
        )];
    };
    let body = world.bodies.insert(RigidBodyBuilder::fixed());
    let ((x0, x1), (y0, y1)) = terrain.map.extent();
    let (x0, x1, y0, y1) = (x0 as f32, x1 as f32, y0 as f32, y1 as f32);
    let s = GROUND_HALF_SIZE;
    // Behind, ahead (full width), then right and left of the map (its length).
    let boxes = [
        (-s, x0, -s, s),
        (x1, s, -s, s),
        (x0, x1, -s, y0),
        (x0, x1, y1, s),
    ];
    let parts: Vec<(Pose, SharedShape)> = boxes
        .iter()
        .map(|&(xa, xb, ya, yb)| {
            (
                Pose::from_translation(Vector::new(
                    (xa + xb) / 2.0,
                    (ya + yb) / 2.0,
                    -GROUND_HALF_THICKNESS,
                )),
                SharedShape::cuboid((xb - xa) / 2.0, (yb - ya) / 2.0, GROUND_HALF_THICKNESS),
            )
        })
        .collect();
    let frame = world.colliders.insert_with_parent(
        ground_collider(ColliderBuilder::compound(parts), friction),
        body,
        &mut world.bodies,
    );
    // Local (x, y, z) to world (y, z, x): 120° about (1, 1, 1).
    let turn = Rotation::from_xyzw(0.5, 0.5, 0.5, 0.5);
    let field = world.colliders.insert_with_parent(
        ground_collider(ColliderBuilder::new(terrain.shape.clone()), friction)
            .position(Pose::from_parts(terrain.centre, turn)),
        body,
        &mut world.bodies,
    );
    vec![frame, field]
}
