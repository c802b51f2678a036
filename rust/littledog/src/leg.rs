//! Forward kinematics of one leg in the body frame: joint frames, foot position P_L,i (paper
//! eq. (1)'s relative foot position), the analytic 3×3 leg Jacobian J_leg,i = ∂P_L,i/∂q_i used
//! by eqs. (3), (10) and (17), and the mass-weighted link positions from which [`crate::com`]
//! builds the centre of mass.
//!
//! Chain: body → hip_roll (axis +x at `hip_position`) → hip-roll link → hip_pitch (axis +y,
//! offset `roll_to_pitch`) → upper leg → knee (axis +y, offset `pitch_to_knee`) → lower leg →
//! foot centre (offset `knee_to_foot`). Rotations are right-handed: R_x(q_roll), then
//! R_y(q_pitch), then R_y(q_knee).

use nalgebra::{Matrix3, Vector3};

use crate::model::LegParams;

/// Every frame of one leg at given joint angles, in the body frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegChain {
    /// Hip-roll joint position (= `hip_position`).
    pub roll_origin: Vector3<f64>,
    /// Hip-pitch joint position.
    pub pitch_origin: Vector3<f64>,
    /// Knee position.
    pub knee_origin: Vector3<f64>,
    /// Foot centre P_L,i.
    pub foot: Vector3<f64>,
    /// Hip-roll link orientation R_x(q_roll).
    pub hip_rotation: Matrix3<f64>,
    /// Upper-leg orientation R_x(q_roll) R_y(q_pitch).
    pub upper_rotation: Matrix3<f64>,
    /// Lower-leg orientation R_x(q_roll) R_y(q_pitch + q_knee).
    pub lower_rotation: Matrix3<f64>,
    /// Axis of the hip pitch and knee (the hip-roll link's +y) in the body frame. The roll
    /// axis is the body's +x.
    pub pitch_axis: Vector3<f64>,
}

fn rot_x(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

fn rot_y(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

impl LegChain {
    /// Forward kinematics of `leg` at joint angles `q` = (roll, pitch, knee).
    pub fn new(leg: &LegParams, q: [f64; 3]) -> LegChain {
        let hip_rotation = rot_x(q[0]);
        let upper_rotation = hip_rotation * rot_y(q[1]);
        let lower_rotation = hip_rotation * rot_y(q[1] + q[2]);
        let roll_origin = leg.hip_position;
        let pitch_origin = roll_origin + hip_rotation * leg.roll_to_pitch;
        let knee_origin = pitch_origin + upper_rotation * leg.pitch_to_knee;
        let foot = knee_origin + lower_rotation * leg.knee_to_foot;
        LegChain {
            roll_origin,
            pitch_origin,
            knee_origin,
            foot,
            hip_rotation,
            upper_rotation,
            lower_rotation,
            pitch_axis: hip_rotation.column(1).into_owned(),
        }
    }

    /// Positions of the three link centres of mass (hip, upper, lower) in the body frame.
    pub fn link_coms(&self, leg: &LegParams) -> [Vector3<f64>; 3] {
        [
            self.roll_origin + self.hip_rotation * leg.hip.com,
            self.pitch_origin + self.upper_rotation * leg.upper.com,
            self.knee_origin + self.lower_rotation * leg.lower.com,
        ]
    }

    /// Jacobian of a point rigidly attached to link `link` (0 hip, 1 upper, 2 lower) with
    /// respect to (roll, pitch, knee): column k is a_k × (p − o_k) for the joints k ≤ link.
    pub fn point_jacobian(&self, p: &Vector3<f64>, link: usize) -> Matrix3<f64> {
        let mut jac = Matrix3::zeros();
        jac.set_column(0, &Vector3::x().cross(&(p - self.roll_origin)));
        if link >= 1 {
            jac.set_column(1, &self.pitch_axis.cross(&(p - self.pitch_origin)));
        }
        if link >= 2 {
            jac.set_column(2, &self.pitch_axis.cross(&(p - self.knee_origin)));
        }
        jac
    }

    /// Analytic leg Jacobian J_leg,i = ∂P_L,i/∂q_i (3×3, columns roll, pitch, knee).
    pub fn foot_jacobian(&self) -> Matrix3<f64> {
        self.point_jacobian(&self.foot, 2)
    }

    /// The leg's mass moment Σ m_k c_k over its three links (kg·m, body frame) and its
    /// Jacobian with respect to the leg's joints (kg·m/rad).
    pub fn mass_moment(&self, leg: &LegParams) -> (Vector3<f64>, Matrix3<f64>) {
        let [c_hip, c_upper, c_lower] = self.link_coms(leg);
        let (m_h, m_u, m_l) = (leg.hip.mass, leg.upper.mass, leg.lower.mass);
        let moment = m_h * c_hip + m_u * c_upper + m_l * c_lower;
        let mass = m_h + m_u + m_l;
        let mut jac = Matrix3::zeros();
        // All three links turn with the roll joint.
        jac.set_column(0, &Vector3::x().cross(&(moment - mass * self.roll_origin)));
        // Upper and lower links turn with the pitch joint.
        let below_pitch = m_u * (c_upper - self.pitch_origin) + m_l * (c_lower - self.pitch_origin);
        jac.set_column(1, &self.pitch_axis.cross(&below_pitch));
        // Only the lower link turns with the knee.
        jac.set_column(
            2,
            &self.pitch_axis.cross(&(m_l * (c_lower - self.knee_origin))),
        );
        (moment, jac)
    }
}

/// Foot position P_L,i of `leg` at joint angles `q` (body frame).
pub fn foot_position(leg: &LegParams, q: [f64; 3]) -> Vector3<f64> {
    LegChain::new(leg, q).foot
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Leg, Model};

    #[test]
    fn home_pose_feet_match_model_file() {
        let m = Model::littledog();
        for leg in Leg::ALL {
            let p = m.leg(leg);
            let f = foot_position(p, p.home);
            let sx = if leg.is_front() { 1.0 } else { -1.0 };
            let sy = if leg.is_left() { 1.0 } else { -1.0 };
            let expected = Vector3::new(sx * 0.0667, sy * 0.0735, -0.1354);
            assert!((f - expected).amax() < 6e-4, "{leg:?}: {f:?}");
        }
    }

    #[test]
    fn rotations_match_nalgebra() {
        for a in [-2.0, -0.3, 0.0, 0.7, 3.0] {
            let rx = *nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), a).matrix();
            let ry = *nalgebra::Rotation3::from_axis_angle(&Vector3::y_axis(), a).matrix();
            assert!((rot_x(a) - rx).amax() < 1e-15 && (rot_y(a) - ry).amax() < 1e-15);
        }
    }

    #[test]
    fn zero_configuration_hangs_straight_down() {
        let m = Model::littledog();
        let p = m.leg(Leg::HR);
        let f = foot_position(p, [0.0; 3]);
        let expected = p.hip_position + p.roll_to_pitch + p.pitch_to_knee + p.knee_to_foot;
        assert!((f - expected).norm() < 1e-15);
    }
}
