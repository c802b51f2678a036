//! Load compensation of the position servos: the stance legs' servo targets offset by the
//! deflection their share of the robot's weight causes, so that a foot's lift-off does not
//! let the body sag towards it.
//!
//! LittleDog's joints are position servos, τ = k_p (q_cmd − q) + k_d (q̇_cmd − q̇) (`docs/DESIGN.md`
//! §6), with soft gains (k_p = 7.5 N·m/rad at the hips): a leg bearing a third of the 27 N
//! weight at a 5–10 cm lever deflects by 0.06–0.12 rad. The controllers integrate joint rates
//! into q_cmd ([`crate::sim::JointCommand`]) with feedback on the COM, which takes up a
//! deflection only at the feedback's rate (seconds); at each lift-off the three stance legs'
//! loads jump by a third and the body rolls towards the lifted corner before the feedback
//! catches it. This module gives the deflection ahead of time: the stance feet's vertical loads
//! from statics ([`support_loads`]: the weight over the stance feet with no moment about the
//! COM), the joint torques that bear them (τ = −J_legᵀ Rᵀ f, the ground force f on the foot
//! turned into the body frame), and the offset τ / k_p added to the servo targets
//! ([`servo_offsets`]). A position-controlled robot with known servo gains can do this with its
//! own kinematics and mass model alone; it is an option of the crawl environment
//! ([`super::GaitOptions::load_compensation`]).

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

use crate::kinematics::Kinematics;
use crate::model::{JointVector, Leg, Model, JOINTS_PER_LEG, NUM_LEGS};
use crate::stance::StanceSet;

/// The vertical ground loads (N) on the `stance` feet that bear `weight` (N) with no moment
/// about the COM's vertical line: for three feet the one solution of Σ f_i = W and
/// Σ f_i (p_i − c)_xy = 0, for four the least-squares (smallest Σ f_i²) one. A COM outside
/// the support asks a foot to pull; such loads are set to zero and the others scaled to bear
/// the weight. Feet not in stance, and every foot of a stance of fewer than three, get
/// zero; so does a degenerate stance (feet on one line).
pub fn support_loads(
    feet: &[Vector3<f64>; NUM_LEGS],
    stance: StanceSet,
    com: &Vector3<f64>,
    weight: f64,
) -> [f64; NUM_LEGS] {
    let mut loads = [0.0; NUM_LEGS];
    if stance.count() < 3 {
        return loads;
    }
    // Column i of A f = b: foot i's share of the loads' sum and of their moments about the
    // COM in x and y.
    let column = |l: Leg| {
        let p = feet[l.index()] - com;
        Vector3::new(1.0, p.x, p.y)
    };
    let b = Vector3::new(weight, 0.0, 0.0);
    // f = Aᵀ (A Aᵀ)⁻¹ b: the exact solution for three feet, the least-norm one for four.
    let aat: Matrix3<f64> = stance
        .legs()
        .map(|l| column(l) * column(l).transpose())
        .sum();
    let Some(inv) = aat.try_inverse() else {
        return loads;
    };
    let y = inv * b;
    for l in stance.legs() {
        loads[l.index()] = column(l).dot(&y).max(0.0);
    }
    let total: f64 = loads.iter().sum();
    if total > 0.0 {
        loads.iter_mut().for_each(|f| *f *= weight / total);
    }
    loads
}

/// The servo-target offsets (rad) that make each leg's position servo give the torque that
/// bears its vertical ground load `loads[i]` (N) at the commanded angles: Δq = τ / k_p with
/// τ = −J_legᵀ Rᵀ (0, 0, f_i), `kin` the body-frame kinematics at the measured angles and
/// `orientation` the body's. Legs with no load get zero.
pub fn servo_offsets(
    model: &Model,
    kin: &Kinematics,
    orientation: &UnitQuaternion<f64>,
    loads: &[f64; NUM_LEGS],
) -> JointVector {
    let mut dq = JointVector::zeros();
    // World up in the body frame: every load's direction.
    let up = orientation.inverse() * Vector3::z();
    for (i, &f) in loads.iter().enumerate() {
        if f == 0.0 {
            continue;
        }
        let tau = -(kin.leg_jacobians[i].transpose() * (up * f));
        for k in 0..JOINTS_PER_LEG {
            dq[JOINTS_PER_LEG * i + k] = tau[k] / model.servo.kp[k];
        }
    }
    dq
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rectangle() -> [Vector3<f64>; NUM_LEGS] {
        // FL, FR, HL, HR at (±0.07, ±0.08), on the ground.
        [
            Vector3::new(0.07, 0.08, 0.0),
            Vector3::new(0.07, -0.08, 0.0),
            Vector3::new(-0.07, 0.08, 0.0),
            Vector3::new(-0.07, -0.08, 0.0),
        ]
    }

    /// The loads balance the weight and have no moment about the COM: checked on the sums
    /// themselves, for a COM inside each three-foot triangle and the four-foot rectangle.
    #[test]
    fn the_loads_bear_the_weight_with_no_moment_about_the_com() {
        let feet = rectangle();
        let com = Vector3::new(0.01, -0.015, 0.12);
        for stance in [
            StanceSet::ALL,
            StanceSet::without(Leg::FL),
            StanceSet::without(Leg::HL),
        ] {
            let f = support_loads(&feet, stance, &com, 27.0);
            let sum: f64 = f.iter().sum();
            assert!((sum - 27.0).abs() < 1e-9, "{stance:?}: {f:?}");
            let moment: Vector3<f64> = (0..4).map(|i| (feet[i] - com) * f[i]).sum();
            assert!(moment.x.abs() < 1e-9 && moment.y.abs() < 1e-9, "{moment}");
            for l in Leg::ALL {
                assert!(stance.contains(l) || f[l.index()] == 0.0);
            }
        }
        // Four feet, COM at the centre: a quarter each.
        let f = support_loads(&feet, StanceSet::ALL, &Vector3::zeros(), 20.0);
        assert!(f.iter().all(|x| (x - 5.0).abs() < 1e-12), "{f:?}");
        // Three feet, COM on the FR-HL diagonal's midpoint: FL bears nothing.
        let f = support_loads(&feet, StanceSet::without(Leg::HR), &Vector3::zeros(), 20.0);
        assert!(f[0].abs() < 1e-9 && (f[1] - 10.0).abs() < 1e-9 && (f[2] - 10.0).abs() < 1e-9);
    }

    #[test]
    fn a_com_outside_the_triangle_puts_no_pull_on_a_foot_and_two_feet_bear_nothing() {
        let feet = rectangle();
        // Behind the FL-FR-HR triangle's diagonal, towards HL: FL would have to pull.
        let com = Vector3::new(-0.03, 0.03, 0.12);
        let f = support_loads(&feet, StanceSet::without(Leg::HL), &com, 27.0);
        assert!(f.iter().all(|&x| x >= 0.0), "{f:?}");
        assert!((f.iter().sum::<f64>() - 27.0).abs() < 1e-9);
        let two = StanceSet::from_flags([true, false, false, true]);
        assert_eq!(support_loads(&feet, two, &com, 27.0), [0.0; 4]);
    }

    /// The torques the offsets ask of the servos do the work the ground's force does on a
    /// small leg motion (virtual work: τ · δq = −f · δp, with δp from finite differences of
    /// the foot position, independent of the Jacobian).
    #[test]
    fn the_offsets_give_the_torques_that_balance_the_ground_force_by_virtual_work() {
        let model = Model::littledog();
        let q = model.home_pose();
        let kin = Kinematics::new(&model, &q);
        let tilt = UnitQuaternion::from_euler_angles(0.05, -0.1, 0.3);
        let loads = [6.0, 7.0, 0.0, 8.0];
        let dq = servo_offsets(&model, &kin, &tilt, &loads);
        let h = 1e-6;
        for (i, &f) in loads.iter().enumerate() {
            let force_body = tilt.inverse() * Vector3::new(0.0, 0.0, f);
            for k in 0..JOINTS_PER_LEG {
                let j = JOINTS_PER_LEG * i + k;
                let tau = dq[j] * model.servo.kp[k];
                let (mut qp, mut qm) = (q, q);
                qp[j] += h;
                qm[j] -= h;
                let dp = (Kinematics::new(&model, &qp).feet[i]
                    - Kinematics::new(&model, &qm).feet[i])
                    / (2.0 * h);
                assert!((tau + force_body.dot(&dp)).abs() < 1e-6, "joint {j}: {tau}");
            }
        }
        assert!(dq.fixed_rows::<3>(6).iter().all(|&x| x == 0.0));
    }

    /// In the physics engine, the robot standing on its servos at the home pose: the knees'
    /// torques are those the ground's measured vertical loads ask for (statics; the hips'
    /// share some of theirs with the feet's friction, which the engine does not report), and
    /// targets offset by the loads' deflections bring the joints back near the commanded
    /// angles, which the plain targets leave deflected by about 0.03 rad.
    #[test]
    fn in_the_simulation_the_offsets_take_up_the_servos_deflection_under_the_weight() {
        use crate::sim::{JointCommand, SimOptions, Simulation};
        let model = Model::littledog();
        let home = model.home_pose();
        let mut sim = Simulation::new(&model, SimOptions::default()).unwrap();
        sim.reset(&home, 0.0, 0.0, 0.0).unwrap();
        let mut command = JointCommand::hold(&model, &home).unwrap();
        for _ in 0..100 {
            sim.step(&command).unwrap();
        }
        let s = sim.state().clone();
        let measured = s.foot_forces.map(|f| f.z);
        let predicted = servo_offsets(&model, &s.kinematics, &s.base_orientation, &measured);
        for leg in 0..NUM_LEGS {
            let knee = JOINTS_PER_LEG * leg + 2;
            let tau = predicted[knee] * model.servo.kp[2];
            assert!(
                (tau - s.torques[knee]).abs() < 0.1 * tau.abs(),
                "knee {leg}: {} N·m against {tau} from the loads",
                s.torques[knee]
            );
        }
        let before = s.q - home;
        let weight = model.total_mass() * model.gravity;
        let loads = support_loads(&s.feet, StanceSet::ALL, &s.com, weight);
        for (l, m) in loads.iter().zip(measured) {
            assert!((l - m).abs() < 0.02 * m, "{loads:?} against {measured:?}");
        }
        let offsets = servo_offsets(&model, &s.kinematics, &s.base_orientation, &loads);
        command.set_offset(&offsets).unwrap();
        for _ in 0..100 {
            sim.step(&command).unwrap();
        }
        let after = sim.state().q - home;
        assert!(before.amax() > 0.025, "{before}");
        assert!(after.amax() < before.amax() / 4.0, "{before} -> {after}");
    }
}
