//! The body-frame centre of mass X_ML(q) of all 13 links (paper eq. (13)'s relative COM) and
//! its analytic 3×12 Jacobian ∂X_ML/∂q used in eq. (14).

use nalgebra::{SMatrix, Vector3};

use crate::leg::LegChain;
use crate::model::{Model, JOINTS_PER_LEG, NUM_JOINTS, NUM_LEGS};

/// A 3×12 matrix: one column per actuated joint.
pub type Matrix3x12 = SMatrix<f64, 3, NUM_JOINTS>;

/// Body-frame COM of the whole robot and ∂X_ML/∂q, from the four legs' chains.
pub fn com_and_jacobian(
    model: &Model,
    chains: &[LegChain; NUM_LEGS],
) -> (Vector3<f64>, Matrix3x12) {
    let total = model.total_mass();
    let mut moment = model.body.mass * model.body.com;
    let mut jac = Matrix3x12::zeros();
    for (i, chain) in chains.iter().enumerate() {
        let (m, dm) = chain.mass_moment(&model.legs[i]);
        moment += m;
        jac.fixed_view_mut::<3, JOINTS_PER_LEG>(0, JOINTS_PER_LEG * i)
            .copy_from(&(dm / total));
    }
    (moment / total, jac)
}
