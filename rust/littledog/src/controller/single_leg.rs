//! Single-leg (partial) inverse kinematics, paper §III, eqs. (1)–(3), and the reference rates
//! of the hybrid controller, eq. (17).
//!
//! The body is commanded directly, as the paper states it: "a control for COB, not COM". Its
//! linear velocity is the COB command Ẋ_B = ẋ_M,des + K_M (X_B,des − X_B) with the COB target
//! X_B,des = x_M,des − R_des·c₀, the COM target less the body-frame COM offset c₀ of the home
//! pose (project choice: the fixed offset the partial IK can know without whole-body
//! kinematics; with every foot down at the home pose COB and COM targets then coincide), and
//! its angular velocity ω = K_R·log(R_des R_Bᵀ) drives it to zero roll and pitch at the
//! commanded yaw. With a foot lifted the COM moves against the body (the swing leg's mass
//! moves with it), which this controller does not see: that is why the paper's partial IK
//! cannot follow a COM figure-8 on three feet, and why eq. (14) exists. Each foot's body-frame velocity is
//! eq. (2), Ṗ_L,i = R_Bᵀ(Ṗ_G,i − Ẋ_B − ω × R_B P_L,i), with Ṗ_G,i = 0 for stance feet and the
//! swing command for the swing foot, and each leg's rates are eq. (3), q̇_i = J_leg,i⁻¹ Ṗ_L,i.

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

use super::joint_limits::{solve_with_limits, LockedJoints};
use super::stance_descent::add_stance_descent;
use super::{
    Controller, ControllerKind, ControllerOptions, MeasuredState, Solution, StepContext,
    TaskCommand,
};
use crate::error::Error;
use crate::kinematics::Kinematics;
use crate::model::{JointVector, Leg, Model, JOINTS_PER_LEG, NUM_LEGS};
use crate::pinv::damped_solve;

/// The single-leg IK controller.
#[derive(Clone, Debug)]
pub struct SingleLegController {
    model: Model,
    options: ControllerOptions,
    /// c₀: the body-frame COM offset of the home pose, m.
    home_com: Vector3<f64>,
}

impl SingleLegController {
    /// A controller for `model`; fails on invalid options or model.
    pub fn new(model: &Model, options: ControllerOptions) -> Result<Self, Error> {
        model.validate()?;
        options.validate()?;
        Ok(SingleLegController {
            model: model.clone(),
            options,
            home_com: Kinematics::new(model, &model.home_pose()).com,
        })
    }

    /// The COB command with feedback on the COB, world frame (module docs).
    fn cob_velocity(&self, cmd: &TaskCommand, state: &MeasuredState) -> Vector3<f64> {
        let desired = UnitQuaternion::from_euler_angles(0.0, 0.0, cmd.body_yaw);
        let cob_target = cmd.com_position - desired * self.home_com;
        cmd.com_velocity + self.options.gains.com * (cob_target - state.base_position)
    }

    /// Eq. (2): every foot's commanded velocity in the body frame, for the body moving at
    /// `body_velocity` (world) and turning towards zero roll and pitch at the commanded yaw.
    pub(crate) fn foot_rates(
        &self,
        ctx: &StepContext,
        cmd: &TaskCommand,
        state: &MeasuredState,
        body_velocity: &Vector3<f64>,
    ) -> [Vector3<f64>; NUM_LEGS] {
        let desired = UnitQuaternion::from_euler_angles(0.0, 0.0, cmd.body_yaw);
        let error = (desired * state.base_orientation.inverse()).scaled_axis();
        let w = self.options.gains.orientation * error;
        let rt = ctx.r_b.transpose();
        Leg::ALL.map(|leg| {
            let i = leg.index();
            let foot_world = if ctx.swing_leg == Some(leg) {
                ctx.swing_velocity
            } else {
                Vector3::zeros()
            };
            rt * (foot_world - body_velocity - w.cross(&(ctx.r_b * ctx.kin.feet[i])))
        })
    }

    /// Eq. (3) for each leg, with locked joints' columns removed and their motion subtracted:
    /// the rates equal `locked.rates` on locked joints, and each leg's free joints move its
    /// foot as `pdot` asks as nearly as they can with them.
    pub(crate) fn leg_rates(
        ctx: &StepContext,
        pdot: &[Vector3<f64>; NUM_LEGS],
        locked: &LockedJoints,
        opts: &ControllerOptions,
    ) -> JointVector {
        let mut qdot = locked.rates;
        for leg in Leg::ALL {
            let i = leg.index();
            let j0 = leg.first_joint();
            let mut jac: Matrix3<f64> = ctx.kin.leg_jacobians[i];
            let fixed = Vector3::new(locked.rates[j0], locked.rates[j0 + 1], locked.rates[j0 + 2]);
            let target = pdot[i] - jac * fixed;
            for k in 0..JOINTS_PER_LEG {
                if locked.mask[j0 + k] {
                    jac.column_mut(k).fill(0.0);
                }
            }
            let (rates, _) = damped_solve(&jac, &target, &opts.pinv);
            for k in 0..JOINTS_PER_LEG {
                if !locked.mask[j0 + k] {
                    qdot[j0 + k] = rates[k];
                }
            }
        }
        qdot
    }
}

impl Controller for SingleLegController {
    fn kind(&self) -> ControllerKind {
        ControllerKind::SingleLeg
    }

    fn options(&self) -> &ControllerOptions {
        &self.options
    }

    fn model(&self) -> &Model {
        &self.model
    }

    fn solve_at(
        &self,
        cmd: &TaskCommand,
        state: &MeasuredState,
        kin: &Kinematics,
    ) -> Result<Solution, Error> {
        let ctx = StepContext::new(&self.options.gains, cmd, state, kin)?;
        let pdot = self.foot_rates(&ctx, cmd, state, &self.cob_velocity(cmd, state));
        let (qdot, limited) =
            solve_with_limits(&self.model, &self.options.limits, &state.q, |locked| {
                Self::leg_rates(&ctx, &pdot, locked, &self.options)
            });
        let qdot = add_stance_descent(&ctx, cmd, qdot, &self.options.pinv);
        Ok(ctx.solution(&self.model, &self.options.limits, qdot, limited))
    }
}
