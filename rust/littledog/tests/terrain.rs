//! Terrain against independent computations: the height maps' `height_at` against rapier's
//! own ray casts onto the ground colliders the simulation builds (parry's triangle mesh on
//! the flat box), and the robot standing, placed and judged on a terrain.

use std::sync::Arc;

use littledog::sim::{JointCommand, SimOptions, Simulation};
use littledog::terrain::{generate, HeightMap, TerrainKind};
use littledog::Model;
use rand::{Rng, SeedableRng};

fn bumpy_map(rng: &mut rand_chacha::ChaCha8Rng) -> HeightMap {
    let bumps: Vec<(f64, f64, f64, f64)> = (0..30)
        .map(|_| {
            (
                rng.random_range(-0.5..1.5),
                rng.random_range(-0.4..0.4),
                rng.random_range(0.02..0.1),
                rng.random_range(0.005..0.08),
            )
        })
        .collect();
    let mut map = HeightMap::flat(-0.5, -0.4, 0.02, 101, 41).unwrap();
    map.set_with(|x, y| {
        bumps
            .iter()
            .map(|(cx, cy, r, h)| h * (-((x - cx).powi(2) + (y - cy).powi(2)) / (r * r)).exp())
            .sum()
    })
    .unwrap();
    map
}

#[test]
fn height_at_is_the_surface_rapier_collides_with() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
    let model = Model::littledog();
    let mut sim = Simulation::new(&model, SimOptions::default()).unwrap();
    for map in [
        bumpy_map(&mut rng),
        generate(TerrainKind::Course, 0.7, 5).unwrap(),
    ] {
        let map = Arc::new(map);
        sim.set_terrain(Some(map.clone()));
        sim.reset(&model.home_pose(), 0.0, 0.0, 0.0).unwrap();
        let ((x0, x1), (y0, y1)) = map.extent();
        let mut worst: f64 = 0.0;
        for _ in 0..3000 {
            // Inside the map, and a margin around it (the flat frame at z = 0).
            let (x, y) = (
                rng.random_range(x0 - 0.3..x1 + 0.3),
                rng.random_range(y0 - 0.3..y1 + 0.3),
            );
            let expected = if (x0..=x1).contains(&x) && (y0..=y1).contains(&y) {
                map.height_at(x, y)
            } else {
                0.0
            };
            let z = sim
                .ground_surface_at(x, y)
                .expect("the ground is everywhere");
            worst = worst.max((z - expected).abs());
            assert!((sim.ground_height(x, y) - map.height_at(x, y)).abs() < 1e-15);
        }
        // f32 shapes against f64 interpolation.
        assert!(
            worst < 5e-6,
            "height_at differs from rapier's ground by {worst:e} m"
        );
        assert!(map.max_height() > 0.05, "the map has relief");
    }
    sim.set_terrain(None);
    sim.reset(&model.home_pose(), 0.0, 0.0, 0.0).unwrap();
    assert_eq!(sim.ground_surface_at(0.7, -0.2), Some(0.0));
    assert_eq!(sim.ground_height(0.7, -0.2), 0.0);
}

/// Stands the robot for `seconds` at its home pose, placed at (x, 0).
fn stand(sim: &mut Simulation, model: &Model, x: f64, seconds: f64) {
    sim.reset(&model.home_pose(), x, 0.0, 0.0).unwrap();
    let hold = JointCommand::hold(model, &model.home_pose()).unwrap();
    let steps = (seconds / sim.options().control_dt).round() as usize;
    for _ in 0..steps {
        sim.step(&hold).unwrap();
    }
}

#[test]
fn the_robot_stands_on_a_rock_edge_and_is_judged_against_the_local_ground() {
    let model = Model::littledog();
    let mut sim = Simulation::new(&model, SimOptions::default()).unwrap();
    stand(&mut sim, &model, 0.0, 1.0);
    let flat = sim.state().clone();
    // A 3 cm plateau under all four feet whose front edge is 4 mm ahead of the front-left
    // foot's centre: that foot (radius 1 cm) rests on the edge, the others on the top.
    let edge = flat.feet[0].x + 0.004;
    let mut map = HeightMap::flat(-0.5, -0.4, 0.01, 121, 81).unwrap();
    map.raise_block((-0.4, edge), (0.0, 0.3), 0.03).unwrap();
    map.raise_block((-0.4, 0.6), (-0.3, 0.0), 0.03).unwrap();
    sim.set_terrain(Some(Arc::new(map)));
    stand(&mut sim, &model, 0.0, 2.0);
    let s = sim.state();
    assert_eq!(
        s.contacts, [true; 4],
        "every foot bears weight: {:?}",
        s.foot_forces
    );
    assert!(!s.non_foot_contact);
    assert!(
        (s.base_position.xy() - flat.base_position.xy()).norm() < 0.003,
        "the robot stays where it stood: {:?} against {:?}",
        s.base_position.xy(),
        flat.base_position.xy()
    );
    for i in 0..4 {
        let top = s.feet[i].z - model.foot_radius;
        assert!(
            (0.025..0.032).contains(&top),
            "foot {i} rests on the plateau: {top}"
        );
    }
    // The front-left foot overhangs the edge: a radius ahead of its centre the ground is
    // going down.
    let f = s.feet[0];
    assert!(
        sim.ground_height(f.x + model.foot_radius, f.y) < 0.029,
        "foot 0 is on the edge"
    );
    // The body height is measured from the mean ground under the feet, not from z = 0.
    let ground: f64 = s
        .feet
        .iter()
        .map(|f| sim.ground_height(f.x, f.y))
        .sum::<f64>()
        / 4.0;
    assert_eq!(s.ground_height, ground);
    assert!((s.body_height() - (s.base_position.z - ground)).abs() < 1e-15);
    assert!(
        (s.body_height() - flat.body_height()).abs() < 0.01,
        "on the plateau {} m above the local ground, on flat ground {}",
        s.body_height(),
        flat.body_height()
    );
    assert!(s.base_position.z > flat.base_position.z + 0.025);
}

#[test]
fn the_flat_ground_is_unchanged_by_a_terrain_that_came_and_went() {
    let model = Model::littledog();
    let mut a = Simulation::new(&model, SimOptions::default()).unwrap();
    stand(&mut a, &model, 0.0, 0.5);
    let mut b = Simulation::new(&model, SimOptions::default()).unwrap();
    b.set_terrain(Some(Arc::new(
        generate(TerrainKind::Rough, 1.0, 3).unwrap(),
    )));
    stand(&mut b, &model, 0.0, 0.2);
    b.set_terrain(None);
    stand(&mut b, &model, 0.0, 0.5);
    assert_eq!(a.state(), b.state());
    assert_eq!(a.state().ground_height, 0.0);
}
