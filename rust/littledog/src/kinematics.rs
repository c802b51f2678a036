//! Whole-robot kinematics in the body frame at one joint configuration: every leg's chain,
//! foot positions P_L, leg Jacobians J_leg, and the COM X_ML with ∂X_ML/∂q. Computed once per
//! control step and shared by the whole-body Jacobians and the controllers.

use nalgebra::{Matrix3, Vector3};

use crate::com::{com_and_jacobian, Matrix3x12};
use crate::error::{ensure_finite, Error};
use crate::leg::LegChain;
use crate::model::{JointVector, Leg, Model, JOINTS_PER_LEG, NUM_LEGS};

/// Body-frame kinematics of the robot at joint angles `q`.
#[derive(Clone, Debug, PartialEq)]
pub struct Kinematics {
    /// The joint angles this was evaluated at.
    pub q: JointVector,
    /// Each leg's frames.
    pub chains: [LegChain; NUM_LEGS],
    /// Foot centres P_L,i (body frame), m.
    pub feet: [Vector3<f64>; NUM_LEGS],
    /// Leg Jacobians J_leg,i = ∂P_L,i/∂q_i, m/rad.
    pub leg_jacobians: [Matrix3<f64>; NUM_LEGS],
    /// Body-frame centre of mass X_ML, m.
    pub com: Vector3<f64>,
    /// ∂X_ML/∂q, m/rad.
    pub com_jacobian: Matrix3x12,
}

/// The three joint angles of `leg` in a joint vector.
pub fn leg_angles(q: &JointVector, leg: Leg) -> [f64; JOINTS_PER_LEG] {
    let j = leg.first_joint();
    [q[j], q[j + 1], q[j + 2]]
}

impl Kinematics {
    /// Evaluates every leg at `q` (no checks; see [`Kinematics::checked`]).
    pub fn new(model: &Model, q: &JointVector) -> Kinematics {
        let chains = Leg::ALL.map(|leg| LegChain::new(model.leg(leg), leg_angles(q, leg)));
        let feet = chains.map(|c| c.foot);
        let leg_jacobians = chains.map(|c| c.foot_jacobian());
        let (com, com_jacobian) = com_and_jacobian(model, &chains);
        Kinematics {
            q: *q,
            chains,
            feet,
            leg_jacobians,
            com,
            com_jacobian,
        }
    }

    /// Like [`Kinematics::new`], failing if `q` has a NaN or infinite entry.
    pub fn checked(model: &Model, q: &JointVector) -> Result<Kinematics, Error> {
        ensure_finite("q", q.iter())?;
        Ok(Kinematics::new(model, q))
    }
}
