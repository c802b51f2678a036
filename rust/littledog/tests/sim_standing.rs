//! The simulated robot standing still at the home pose: height, slip, force balance, ZMP.

mod common;

use littledog::model::Model;
use littledog::sim::{JointModel, SimOptions, Simulation};

const SETTLE_S: f64 = 0.5;

/// Reset places every body where the kinematics of the requested angles put it, and the
/// readout gives those angles back, in both joint models.
#[test]
fn reset_places_the_links_at_the_requested_angles() {
    let model = Model::littledog();
    let mut rng = common::rng(7);
    for joints in [JointModel::Multibody, JointModel::Impulse] {
        let opts = SimOptions {
            joints,
            ..SimOptions::default()
        };
        let mut sim = Simulation::new(&model, opts).unwrap();
        for _ in 0..5 {
            let q = common::random_pose(&model, &mut rng, 0.3);
            sim.reset(&q, 0.1, -0.2, 0.4).unwrap();
            let s = sim.state();
            let err = (s.q - q).amax();
            assert!(err < 1e-5, "{joints:?}: q readout off by {err}");
            let bodies = sim.foot_body_positions();
            for i in 0..4 {
                let d = (bodies[i] - s.feet[i]).norm();
                assert!(
                    d < 1e-5,
                    "{joints:?}: foot {i} body {d} m from the kinematics"
                );
            }
        }
    }
}

#[test]
fn standing_still_for_ten_seconds() {
    standing(JointModel::Multibody);
}

/// Impulse joints at the default 1 ms / 4 iterations sag: height error 10.5 mm, slip 0.94 mm
/// (multibody: 3.3 mm, 0.001 mm).
#[test]
#[ignore = "impulse joints sag about 10 mm standing (JointModel::Impulse is an experiment)"]
fn standing_still_for_ten_seconds_impulse_joints() {
    standing(JointModel::Impulse);
}

fn standing(joints: JointModel) {
    let model = Model::littledog();
    let opts = SimOptions {
        joints,
        ..SimOptions::default()
    };
    let mut sim = Simulation::new(&model, opts).unwrap();
    let q = model.home_pose();
    let hold = littledog::sim::JointCommand::hold(&model, &q).unwrap();
    let weight = model.total_mass() * model.gravity;
    let nominal_height = 0.146;
    let mut feet0 = None;
    let (mut worst_height, mut worst_slip, mut worst_force, mut worst_zmp) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    while sim.state().time < 10.0 {
        sim.step(&hold).unwrap();
        let s = sim.state();
        assert!(!s.non_foot_contact);
        if s.time < SETTLE_S {
            continue;
        }
        let feet0 = *feet0.get_or_insert(s.feet);
        worst_height = worst_height.max((s.base_position.z - nominal_height).abs());
        for i in 0..4 {
            assert!(s.contacts[i]);
            worst_slip = worst_slip.max((s.feet[i].xy() - feet0[i].xy()).norm());
        }
        worst_force = worst_force.max((s.total_foot_force() - weight).abs() / weight);
        worst_zmp = worst_zmp.max((s.zmp.unwrap() - s.com.xy()).norm());
    }
    eprintln!(
        "{joints:?} standing 10 s: height error {:.2} mm, slip {:.3} mm, force error {:.3} %, ZMP-COM {:.3} mm",
        worst_height * 1e3,
        worst_slip * 1e3,
        worst_force * 100.0,
        worst_zmp * 1e3
    );
    assert!(worst_height < 0.005, "height error {worst_height}");
    assert!(worst_slip < 0.001, "slip {worst_slip}");
    assert!(worst_force < 0.01, "force error {worst_force}");
    assert!(worst_zmp < 0.002, "ZMP error {worst_zmp}");
}
