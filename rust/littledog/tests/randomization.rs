//! Domain randomisation's physics against statics computed here: a robot standing still
//! carries its (varied) weight on its feet, with its centre of pressure under its (varied)
//! centre of mass, and its servos sag in inverse proportion to their gain.

use littledog::sim::{JointCommand, PhysicsVariation, SimOptions, SimState, Simulation};
use littledog::Model;
use nalgebra::Vector3;

fn standing(variation: PhysicsVariation) -> SimState {
    let model = Model::littledog();
    let mut sim = Simulation::new(&model, SimOptions::default()).unwrap();
    sim.set_variation(variation).unwrap();
    sim.reset(&model.home_pose(), 0.0, 0.0, 0.0).unwrap();
    let hold = JointCommand::hold(&model, &model.home_pose()).unwrap();
    for _ in 0..150 {
        sim.step(&hold).unwrap();
    }
    sim.state().clone()
}

#[test]
fn a_heavier_body_weighs_more_on_the_feet() {
    let model = Model::littledog();
    let g = model.gravity;
    for scale in [1.0, 0.8, 1.25] {
        let s = standing(PhysicsVariation {
            body_mass_scale: scale,
            ..PhysicsVariation::default()
        });
        let weight = (model.total_mass() + (scale - 1.0) * model.body.mass) * g;
        let carried = s.total_foot_force();
        assert!(
            (carried - weight).abs() < 0.01 * weight,
            "scale {scale}: feet carry {carried} N of {weight} N"
        );
    }
}

#[test]
fn the_centre_of_pressure_follows_the_body_com_offset() {
    let model = Model::littledog();
    let nominal = standing(PhysicsVariation::default());
    let offset = Vector3::new(0.012, -0.008, 0.0);
    let shifted = standing(PhysicsVariation {
        body_com_offset: offset,
        ..PhysicsVariation::default()
    });
    // Standing still, the centre of pressure is under the true COM: the kinematic COM of the
    // nominal model (the readout's) moved by the offset times the body's share of the mass.
    let share = model.body.mass / model.total_mass();
    for (s, offset) in [(&nominal, Vector3::zeros()), (&shifted, offset)] {
        let true_com = s.com + s.base_orientation * offset * share;
        let miss = (s.zmp.unwrap() - true_com.xy()).norm();
        assert!(
            miss < 5e-4,
            "the centre of pressure is {miss} m from the COM"
        );
    }
    let moved = shifted.zmp.unwrap() - nominal.zmp.unwrap();
    assert!(moved.norm() > 0.5 * (offset.xy() * share).norm());
}

#[test]
fn softer_servos_sag_more_in_proportion() {
    let nominal = standing(PhysicsVariation::default());
    let soft = standing(PhysicsVariation {
        kp_scale: 0.5,
        ..PhysicsVariation::default()
    });
    // The same weight on the same joints: the servo error is torque / kp, twice as large.
    let err = |s: &SimState| (s.q_target - s.q).norm();
    let ratio = err(&soft) / err(&nominal);
    assert!((1.8..2.2).contains(&ratio), "sag ratio {ratio}");
    assert!(soft.base_position.z < nominal.base_position.z);
}

#[test]
fn bad_variations_are_refused_and_change_nothing() {
    let model = Model::littledog();
    let mut sim = Simulation::new(&model, SimOptions::default()).unwrap();
    for bad in [
        PhysicsVariation {
            friction: Some(-0.1),
            ..PhysicsVariation::default()
        },
        PhysicsVariation {
            kp_scale: 0.0,
            ..PhysicsVariation::default()
        },
        PhysicsVariation {
            body_mass_scale: f64::NAN,
            ..PhysicsVariation::default()
        },
        PhysicsVariation {
            body_com_offset: Vector3::new(0.1, 0.0, 0.0),
            ..PhysicsVariation::default()
        },
    ] {
        assert!(sim.set_variation(bad).is_err());
        assert_eq!(*sim.variation(), PhysicsVariation::default());
    }
}
