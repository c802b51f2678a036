//! `SimState::foot_slip` against the foot centres' motion: planted feet that roll as the body
//! sways over them do not slip, though their centres move by the ball's radius times the
//! shank's rotation; feet sliding on ice slip by as much as their centres move.

use littledog::model::Model;
use littledog::sim::{JointCommand, PhysicsVariation, SimOptions, Simulation};
use nalgebra::Vector3;

const SETTLE_S: f64 = 0.5;

/// The body sways fore and aft over planted feet (every hip pitch driven by a 0.08 rad, 1 Hz
/// sine, the legs a parallelogram): the foot centres travel r·|Δθ| with the shank's pitch θ (world: the
/// body's pitch plus hip pitch plus knee, the legs' pitch axes being parallel), the contact
/// points stay (measured: centres 87.7 mm, r·|Δθ| 91.5 mm, slip 9.3 mm: the per-step slips'
/// magnitudes add the contact's jitter up).
#[test]
fn rolling_feet_do_not_slip() {
    let model = Model::littledog();
    let mut sim = Simulation::new(&model, SimOptions::default()).unwrap();
    let home = model.home_pose();
    let mut cmd = JointCommand::hold(&model, &home).unwrap();
    let (mut centre, mut rolled, mut slip) = (0.0, 0.0, 0.0);
    let mut last: Option<([Vector3<f64>; 4], [f64; 4])> = None;
    while sim.state().time < 3.0 {
        let t = sim.state().time;
        let mut q = home;
        let sway = 0.08 * (2.0 * std::f64::consts::PI * (t - SETTLE_S).max(0.0)).sin();
        for leg in 0..4 {
            q[3 * leg + 1] += sway;
        }
        cmd.set_position(&q).unwrap();
        sim.step(&cmd).unwrap();
        let s = sim.state();
        let (_, pitch, _) = s.base_orientation.euler_angles();
        let shank: [f64; 4] = std::array::from_fn(|i| pitch + s.q[3 * i + 1] + s.q[3 * i + 2]);
        if s.time > SETTLE_S {
            assert!(
                s.contacts.iter().all(|&c| c),
                "a foot left the ground at {}",
                s.time
            );
            if let Some((feet, angles)) = last {
                for i in 0..4 {
                    centre += (s.feet[i] - feet[i]).xy().norm();
                    rolled += model.foot_radius * (shank[i] - angles[i]).abs();
                    slip += s.foot_slip[i];
                }
            }
        }
        last = Some((s.feet, shank));
    }
    eprintln!(
        "swaying 2.5 s: centres {:.2} mm, r·|Δθ| {:.2} mm, slip {:.3} mm",
        centre * 1e3,
        rolled * 1e3,
        slip * 1e3
    );
    assert!(centre > 0.02, "the feet hardly rolled: {centre} m");
    assert!(
        (centre - rolled).abs() < 0.15 * rolled,
        "centres {centre} vs r·|Δθ| {rolled}"
    );
    assert!(
        slip < 0.15 * centre,
        "slip {slip} m against centres {centre} m"
    );
}

/// On ice (friction 0.02) a sideways push slides the standing robot: the feet slip as far
/// as their centres move, the body hardly turning.
#[test]
fn sliding_feet_slip_as_far_as_they_move() {
    let model = Model::littledog();
    let mut sim = Simulation::new(&model, SimOptions::default()).unwrap();
    sim.set_variation(PhysicsVariation {
        friction: Some(0.02),
        ..PhysicsVariation::default()
    })
    .unwrap();
    let home = model.home_pose();
    sim.reset(&home, 0.0, 0.0, 0.0).unwrap();
    let cmd = JointCommand::hold(&model, &home).unwrap();
    let (mut centre, mut slip) = (0.0, 0.0);
    let mut pushed = false;
    let mut last: Option<[Vector3<f64>; 4]> = None;
    while sim.state().time < 1.5 {
        if !pushed && sim.state().time > SETTLE_S {
            sim.push(&Vector3::new(0.0, 0.3, 0.0)).unwrap();
            pushed = true;
        }
        sim.step(&cmd).unwrap();
        let s = sim.state();
        if let (Some(feet), true) = (last, pushed) {
            for i in 0..4 {
                if s.contacts[i] {
                    centre += (s.feet[i] - feet[i]).xy().norm();
                    slip += s.foot_slip[i];
                }
            }
        }
        last = Some(s.feet);
    }
    eprintln!(
        "sliding: centres {:.2} mm, slip {:.2} mm",
        centre * 1e3,
        slip * 1e3
    );
    assert!(centre > 0.02, "the push hardly slid the feet: {centre} m");
    assert!(
        (slip - centre).abs() < 0.1 * centre,
        "slip {slip} vs centres {centre}"
    );
}
