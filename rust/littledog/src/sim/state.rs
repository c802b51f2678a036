//! What the simulation reads out every control step: body pose and twist, joint angles and
//! rates, foot positions, contacts, foot forces, the ZMP, the COM, and non-foot contact.

use nalgebra::{UnitQuaternion, Vector2, Vector3};

use crate::kinematics::Kinematics;
use crate::model::{JointVector, Model, NUM_LEGS};

/// Mean normal force above which a foot counts as touching the ground, N. Project choice:
/// 0.5 % of a foot's share of the weight.
pub const CONTACT_FORCE_THRESHOLD: f64 = 0.03;

/// The measured state after a control step (world frame, SI units).
#[derive(Clone, Debug, PartialEq)]
pub struct SimState {
    /// Simulated time since reset, s.
    pub time: f64,
    /// Body frame origin (COB), m.
    pub base_position: Vector3<f64>,
    /// Body orientation, world from body.
    pub base_orientation: UnitQuaternion<f64>,
    /// Body linear velocity (of its origin, which is its COM), m/s.
    pub base_linear_velocity: Vector3<f64>,
    /// Body angular velocity, world frame, rad/s.
    pub base_angular_velocity: Vector3<f64>,
    /// Joint angles, rad.
    pub q: JointVector,
    /// Joint rates, rad/s.
    pub qdot: JointVector,
    /// Servo position targets in force during the last step (clamped to the limits), rad.
    pub q_target: JointVector,
    /// Servo velocity references during the last step, rad/s.
    pub qdot_target: JointVector,
    /// Servo torques implied by the PD law at the end of the step (clamped to the torque
    /// limit), N·m. rapier does not report motor torques; this is the law it applies.
    pub torques: JointVector,
    /// Body-frame kinematics at `q` (feet, leg Jacobians, COM and its Jacobian): computed once
    /// per control step here and handed to the controller (see
    /// [`crate::controller::Controller::solve_at`]).
    pub kinematics: Kinematics,
    /// Foot centres, m.
    pub feet: [Vector3<f64>; NUM_LEGS],
    /// How far each foot's point that touched the ground at the control step's start moved
    /// horizontally by its end, m (`super::foot_slip`): the slip, without the ball's rolling
    /// that moves its centre. Meaningful for a foot on the ground at both ends of the step;
    /// zero after a reset.
    pub foot_slip: [f64; NUM_LEGS],
    /// Normal contact force on each foot from the ground, averaged over the control step, N.
    pub foot_forces: [Vector3<f64>; NUM_LEGS],
    /// Whether each foot touches the ground: the vertical part of its mean contact force is
    /// above [`CONTACT_FORCE_THRESHOLD`]. On a terrain the contact normal tilts on a rock's
    /// edge or a slope; the rule asks that the foot bears weight, so a foot landing on an edge
    /// counts (`tests/terrain.rs`) and one brushing a rock's side does not.
    pub contacts: [bool; NUM_LEGS],
    /// Whole-robot centre of mass, m.
    pub com: Vector3<f64>,
    /// Zero-moment point on the ground: the centre of pressure of the foot forces (equal to
    /// the ZMP on flat ground); `None` when no foot pushes.
    pub zmp: Option<Vector2<f64>>,
    /// Whether the body box or a knee touches the ground.
    pub non_foot_contact: bool,
    /// The local ground's height, m: the mean of the ground's heights under the four feet
    /// (0 on the flat ground). Body heights (the fall rule, the observation) are measured
    /// from it.
    pub ground_height: f64,
    /// The physics blew up (non-finite state, or the engine failed): the readout is the last
    /// finite one and stepping does nothing until the next reset.
    pub diverged: bool,
}

impl Default for SimState {
    fn default() -> Self {
        SimState {
            time: 0.0,
            base_position: Vector3::zeros(),
            base_orientation: UnitQuaternion::identity(),
            base_linear_velocity: Vector3::zeros(),
            base_angular_velocity: Vector3::zeros(),
            q: JointVector::zeros(),
            qdot: JointVector::zeros(),
            q_target: JointVector::zeros(),
            qdot_target: JointVector::zeros(),
            torques: JointVector::zeros(),
            kinematics: Kinematics::new(&Model::littledog(), &JointVector::zeros()),
            feet: [Vector3::zeros(); NUM_LEGS],
            foot_slip: [0.0; NUM_LEGS],
            foot_forces: [Vector3::zeros(); NUM_LEGS],
            contacts: [false; NUM_LEGS],
            com: Vector3::zeros(),
            zmp: None,
            non_foot_contact: false,
            ground_height: 0.0,
            diverged: false,
        }
    }
}

impl SimState {
    /// Recomputes feet, COM, contacts and ZMP from the base pose, joints and foot forces.
    pub(crate) fn update_derived(&mut self, model: &Model) {
        self.kinematics = Kinematics::new(model, &self.q);
        let (kin, r) = (&self.kinematics, self.base_orientation);
        self.feet = kin.feet.map(|p| self.base_position + r * p);
        self.com = self.base_position + r * kin.com;
        self.contacts = self.foot_forces.map(|f| f.z > CONTACT_FORCE_THRESHOLD);
        let total: f64 = self.foot_forces.iter().map(|f| f.z.max(0.0)).sum();
        self.zmp = (total > CONTACT_FORCE_THRESHOLD).then(|| {
            let moment: Vector2<f64> = (0..NUM_LEGS)
                .map(|i| self.feet[i].xy() * self.foot_forces[i].z.max(0.0))
                .sum();
            moment / total
        });
    }

    /// Height of the body origin above the local ground ([`SimState::ground_height`]), m.
    pub fn body_height(&self) -> f64 {
        self.base_position.z - self.ground_height
    }

    /// Body tilt: the angle between the body's z axis and the world's, rad.
    pub fn tilt(&self) -> f64 {
        let z = self.base_orientation * Vector3::z();
        z.z.clamp(-1.0, 1.0).acos()
    }

    /// Total normal force of the ground on the feet, N.
    pub fn total_foot_force(&self) -> f64 {
        self.foot_forces.iter().map(|f| f.z).sum()
    }
}
