//! The ground the robot stands on, in the rapier world: one fixed box whose top face is z = 0,
//! and with a terrain ([`crate::terrain::HeightMap`]) parry's triangle mesh of the map's raised
//! cells on it (a cell whose four corners are at 0 is the box's top face; no point has two
//! surfaces under it but the rims where the mesh meets the box).
//!
//! Why a mesh and not parry's height field, which is the same surface. A ball's intersection
//! test (the knee sensors') projects its centre on the shape; the height field searches for the
//! nearest point in a square that grows fourfold until it finds one, about 2,000 triangles for
//! a knee 6 cm above the ground, and steps were 8 times slower than on flat ground. The mesh
//! answers through its bounding-volume tree. Its internal edges are fixed (`FIX_INTERNAL_EDGES`:
//! contacts on a flat patch take the face's normal, not an edge's): without it steps were half
//! as fast again, the feet meeting more contact points.

use std::sync::Arc;

use rapier3d::prelude::*;

use crate::terrain::HeightMap;

/// The collision group of the ground (the flat plane or a terrain's mesh), which the feet
/// collide with and the body's and knees' sensors watch ([`super::world`]).
pub(crate) const GROUND_GROUP: Group = Group::GROUP_1;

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
    /// The raised cells' mesh (`None` where the map is flat).
    shape: Option<SharedShape>,
}

impl TerrainGround {
    /// parry's triangle mesh of `map`'s raised cells, split as [`HeightMap::height_at`]
    /// interpolates.
    pub fn new(map: Arc<HeightMap>) -> TerrainGround {
        let (nx, ny) = map.size();
        let mut vertices = Vec::with_capacity(nx * ny);
        for i in 0..ny {
            for j in 0..nx {
                let [x, y, z] = map.vertex(i, j);
                vertices.push(Vector::new(x as f32, y as f32, z as f32));
            }
        }
        let id = |i: usize, j: usize| (i * nx + j) as u32;
        let mut triangles = Vec::new();
        for i in 0..ny - 1 {
            for j in 0..nx - 1 {
                let corners = [(i, j), (i, j + 1), (i + 1, j), (i + 1, j + 1)];
                if corners.iter().all(|&(a, b)| map.height(a, b) == 0.0) {
                    continue;
                }
                // Counter-clockwise from above, split along (x₁, y₀)–(x₀, y₁).
                triangles.push([id(i, j), id(i, j + 1), id(i + 1, j)]);
                triangles.push([id(i + 1, j + 1), id(i + 1, j), id(i, j + 1)]);
            }
        }
        let shape = (!triangles.is_empty()).then(|| {
            SharedShape::trimesh_with_flags(vertices, triangles, TriMeshFlags::FIX_INTERNAL_EDGES)
                .expect("triangles of a height map's grid make a valid mesh")
        });
        TerrainGround { map, shape }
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

/// Adds the ground to `world`: the flat box, and `terrain`'s mesh on it. Returns its colliders.
pub fn add_ground(
    world: &mut PhysicsWorld,
    friction: f32,
    terrain: Option<&TerrainGround>,
) -> Vec<ColliderHandle> {
    let body = world
        .bodies
        .insert(RigidBodyBuilder::fixed().translation(Vector::new(
            0.0,
            0.0,
            -GROUND_HALF_THICKNESS,
        )));
    let mut colliders = vec![world.colliders.insert_with_parent(
        ground_collider(
            ColliderBuilder::cuboid(GROUND_HALF_SIZE, GROUND_HALF_SIZE, GROUND_HALF_THICKNESS),
            friction,
        ),
        body,
        &mut world.bodies,
    )];
    if let Some(shape) = terrain.and_then(|t| t.shape.clone()) {
        colliders.push(world.colliders.insert_with_parent(
            ground_collider(ColliderBuilder::new(shape), friction).translation(Vector::new(
                0.0,
                0.0,
                GROUND_HALF_THICKNESS,
            )),
            body,
            &mut world.bodies,
        ));
    }
    colliders
}
