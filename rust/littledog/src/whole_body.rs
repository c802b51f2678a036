//! The paper's whole-body Jacobians (§IV-A–D) for a stance set of 3 or 4 feet and at most one
//! swing foot, under its assumption that stance feet do not move:
//!
//! - COB, eqs. (8)–(10): J_XB = [∂L/∂X_B]⁺ · ∂L/∂P_L · ∂P_L/∂q, with L_i = ‖P_L,i‖ over the
//!   stance feet, row i of ∂L/∂X_B = (X_B − P_G,i)ᵀ/‖X_B − P_G,i‖ = −(R_B P_L,i)ᵀ/L_i and
//!   row i of ∂L/∂P_L·∂P_L/∂q = P_L,iᵀ J_leg,i / L_i in leg i's columns. The left inverse
//!   (AᵀA)⁻¹Aᵀ is exact here: with fixed feet the distances depend on X_B alone.
//! - Body rotation, eqs. (11)–(12): J_RB,j = −(J_XB[:,j]·1ᵀ + R_B ∂P_L/∂q_j) · P_L⁺ with
//!   P_L = [P_L,i]_{i∈S} (3×n) and the right inverse P_L⁺ = P_Lᵀ(P_L P_Lᵀ)⁻¹.
//! - COM, eq. (14): J_XMG[:,j] = J_XB[:,j] + R_B ∂X_ML/∂q_j + J_RB,j X_ML.
//! - Swing foot, eq. (16): J_SW[:,j] = J_XB[:,j] + R_B ∂P_L,sw/∂q_j + J_RB,j P_L,sw.
//!
//! The products are evaluated in closed form rather than with dense n×12 matrices: since
//! ∂P_L/∂q_j has a single non-zero column (the leg owning joint j), column j of eq. (10) is
//! (AᵀA)⁻¹ A_iᵀ (P_L,iᵀ J_leg,i[:,k] / L_i), and eq. (12) becomes
//! J_RB,j = −J_XB[:,j] (1ᵀP_L⁺) − (R_B J_leg,i[:,k]) (P_L⁺ row i). Swing-leg joints have zero
//! columns in J_XB and J_RB (they do not move the body while the stance feet hold). The test
//! suite checks this against a literal dense evaluation of the equations.
//!
//! The Jacobians do not depend on the body position X_B (only on X_B − P_G,i = −R_B P_L,i).

use nalgebra::{Matrix3, Vector3};

use crate::com::Matrix3x12;
use crate::error::Error;
use crate::kinematics::Kinematics;
use crate::model::{Leg, JOINTS_PER_LEG, NUM_JOINTS, NUM_LEGS};
use crate::pinv::min_eigenvalue_sym3;
use crate::stance::StanceSet;

/// Smallest eigenvalue of AᵀA (A's rows are unit vectors, so its eigenvalues lie in [0, n])
/// below which the stance is called degenerate: the stance feet are (nearly) collinear, so the
/// body could swing about their line without changing any leg length. Project choice: 1e-10
/// (σ_min(A) = 1e-5) rejects only numerically singular stances; random poses within ±0.4 rad
/// of home reach 1e-8 with three feet on a skinny support triangle, and the Jacobians are
/// still accurate there (the test suite checks them).
const MIN_DISTANCE_RANK: f64 = 1e-10;
/// Smallest ratio λ_min/trace of P_L P_Lᵀ below which the foot vectors are called coplanar
/// with the body origin (no body rotation can be resolved). Project choice, as above.
const MIN_FOOT_SPAN: f64 = 1e-10;

/// The whole-body Jacobians at one configuration.
#[derive(Clone, Debug)]
pub struct WholeBodyJacobians {
    /// The stance set they were built for.
    pub stance: StanceSet,
    /// J_XB = ∂X_B/∂q (3×12), eq. (10).
    pub cob: Matrix3x12,
    /// J_RB,j = ∂R_B/∂q_j for each joint j, eq. (12).
    pub rotation: [Matrix3<f64>; NUM_JOINTS],
    /// J_XMG = ∂X_MG/∂q (3×12), eq. (14).
    pub com: Matrix3x12,
    /// The swing foot and J_SW = ∂P_G,sw/∂q (3×12), eq. (16), when one foot swings.
    pub swing: Option<(Leg, Matrix3x12)>,
}

/// Builds every whole-body Jacobian for body orientation `r_b` (world from body) and `stance`.
///
/// Fails with [`Error::Stance`] for fewer than three stance feet or a degenerate stance.
pub fn whole_body_jacobians(
    kin: &Kinematics,
    r_b: &Matrix3<f64>,
    stance: StanceSet,
) -> Result<WholeBodyJacobians, Error> {
    stance.require_support()?;
    // Unit foot directions u_i = P_L,i / L_i and A_i = −R_B u_i (rows of ∂L/∂X_B).
    let mut unit = [Vector3::zeros(); NUM_LEGS];
    let mut a_rows = [Vector3::zeros(); NUM_LEGS];
    let mut ata = Matrix3::zeros();
    let mut pl_plt = Matrix3::zeros();
    let mut foot_sum = Vector3::zeros();
    for leg in stance.legs() {
        let i = leg.index();
        let p = kin.feet[i];
        let len = p.norm();
        if len < 1e-9 {
            return Err(Error::Stance(format!(
                "foot {} is at the body origin",
                leg.name()
            )));
        }
        unit[i] = p / len;
        a_rows[i] = -(r_b * unit[i]);
        ata += a_rows[i] * a_rows[i].transpose();
        pl_plt += p * p.transpose();
        foot_sum += p;
    }
    if min_eigenvalue_sym3(&ata) < MIN_DISTANCE_RANK {
        return Err(Error::Stance(
            "the stance feet are collinear with the body: the COB is not determined by leg lengths"
                .into(),
        ));
    }
    let span_min = min_eigenvalue_sym3(&pl_plt);
    if span_min < MIN_FOOT_SPAN * pl_plt.trace() {
        return Err(Error::Stance(
            "the stance foot vectors do not span 3-D: body rotation is not determined".into(),
        ));
    }
    let ata_inv = ata
        .try_inverse()
        .ok_or_else(|| Error::Stance("singular ∂L/∂X_B".into()))?;
    let d = pl_plt
        .try_inverse()
        .ok_or_else(|| Error::Stance("singular P_L P_Lᵀ".into()))?;
    // 1ᵀ P_L⁺ as a column vector: D Σ P_L,i.
    let w = d * foot_sum;

    let mut cob = Matrix3x12::zeros();
    let mut rotation = [Matrix3::zeros(); NUM_JOINTS];
    // Per stance leg: R_B J_leg columns and the row i of P_L⁺ (as a column D P_L,i).
    for leg in stance.legs() {
        let i = leg.index();
        let jl = &kin.leg_jacobians[i];
        let c_i = ata_inv * a_rows[i];
        let pinv_row = d * kin.feet[i];
        for k in 0..JOINTS_PER_LEG {
            let j = JOINTS_PER_LEG * i + k;
            // Eq. (9)/(10): ∂L_i/∂q_j = u_iᵀ J_leg,i[:,k].
            let dl = unit[i].dot(&jl.column(k));
            let col = c_i * dl;
            cob.set_column(j, &col);
            // Eq. (12).
            let r_dp = r_b * jl.column(k);
            rotation[j] = -(col * w.transpose()) - r_dp * pinv_row.transpose();
        }
    }

    // Eq. (14).
    let mut com = Matrix3x12::zeros();
    let r_dcom = r_b * kin.com_jacobian;
    for j in 0..NUM_JOINTS {
        let col = cob.column(j) + r_dcom.column(j) + rotation[j] * kin.com;
        com.set_column(j, &col);
    }

    // Eq. (16).
    let swing = stance.swing_leg().map(|sw| {
        let s = sw.index();
        let p_sw = kin.feet[s];
        let mut jsw = Matrix3x12::zeros();
        for j in 0..NUM_JOINTS {
            let mut col = cob.column(j) + rotation[j] * p_sw;
            if j / JOINTS_PER_LEG == s {
                col += r_b * kin.leg_jacobians[s].column(j % JOINTS_PER_LEG);
            }
            jsw.set_column(j, &col);
        }
        (sw, jsw)
    });

    Ok(WholeBodyJacobians {
        stance,
        cob,
        rotation,
        com,
        swing,
    })
}
