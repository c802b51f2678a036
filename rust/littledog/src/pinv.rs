//! The singularity-robust right pseudo-inverse J⁺ = Jᵀ(JJᵀ + λ²I)⁻¹ of a 3×N task Jacobian,
//! used by eqs. (6), (7) and (18).
//!
//! Erratum (docs/DESIGN.md §3): the paper prints J⁺ = (JᵀJ)⁻¹Jᵀ, the left inverse, but its tasks are
//! redundant (3 < 12), so the right inverse Jᵀ(JJᵀ)⁻¹ is meant. Choice: damped least squares
//! with damping switched on only near a singularity (Nakamura & Hanafusa 1986; Chiaverini
//! 1997): with σ_min the smallest singular value of J, λ² = 0 while σ_min ≥ ε, and
//! λ² = λ_max²·(1 − (σ_min/ε)²) below it. Away from singularities this is the exact
//! Moore–Penrose inverse, so the task is tracked exactly; at a singularity joint rates stay
//! bounded by about ‖ẋ‖/(2λ_max).

use nalgebra::{Matrix3, SMatrix};

/// Options of the damped pseudo-inverse.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PinvOptions {
    /// ε: smallest singular value (task units per rad) below which damping starts.
    /// Default 1e-3 (project choice: the COM and swing Jacobians of LittleDog have singular
    /// values of 0.02–0.2 m/rad at the poses the gaits use, so damping stays off there).
    pub threshold: f64,
    /// λ_max: damping at an exact singularity (task units per rad). Default 1e-3.
    pub max_damping: f64,
}

impl Default for PinvOptions {
    fn default() -> Self {
        PinvOptions {
            threshold: 1e-3,
            max_damping: 1e-3,
        }
    }
}

/// Smallest eigenvalue of a symmetric positive semi-definite 3×3 matrix (closed form).
pub fn min_eigenvalue_sym3(g: &Matrix3<f64>) -> f64 {
    // Trigonometric solution of the characteristic cubic (Smith 1961).
    let p1 = g[(0, 1)].powi(2) + g[(0, 2)].powi(2) + g[(1, 2)].powi(2);
    let q = g.trace() / 3.0;
    if p1 == 0.0 {
        return g[(0, 0)].min(g[(1, 1)]).min(g[(2, 2)]);
    }
    let p2 = (g[(0, 0)] - q).powi(2) + (g[(1, 1)] - q).powi(2) + (g[(2, 2)] - q).powi(2) + 2.0 * p1;
    let p = (p2 / 6.0).sqrt();
    let b = (g - Matrix3::identity() * q) / p;
    let r = (b.determinant() / 2.0).clamp(-1.0, 1.0);
    let phi = r.acos() / 3.0;
    q + 2.0 * p * (phi + 2.0 * std::f64::consts::PI / 3.0).cos()
}

/// Whether the symmetric 3×3 matrix `g − t·I` is positive definite (Sylvester's criterion on
/// its leading minors), i.e. whether every eigenvalue of `g` exceeds `t`. No square roots or
/// trigonometry: the common case of [`damped_pinv`] needs only this test.
fn exceeds(g: &Matrix3<f64>, t: f64) -> bool {
    let a = g[(0, 0)] - t;
    let b = g[(1, 1)] - t;
    let c = g[(2, 2)] - t;
    let (d, e, f) = (g[(0, 1)], g[(0, 2)], g[(1, 2)]);
    a > 0.0
        && a * b - d * d > 0.0
        && a * (b * c - f * f) - d * (d * c - f * e) + e * (d * f - b * e) > 0.0
}

/// Damped right pseudo-inverse of a 3×N matrix, and the damping λ² it used.
pub fn damped_pinv<const N: usize>(
    j: &SMatrix<f64, 3, N>,
    opts: &PinvOptions,
) -> (SMatrix<f64, N, 3>, f64) {
    let g = j * j.transpose();
    let eps_sq = opts.threshold * opts.threshold;
    let sigma_min_sq = if exceeds(&g, eps_sq) {
        eps_sq
    } else {
        min_eigenvalue_sym3(&g).max(0.0)
    };
    let lambda_sq = if sigma_min_sq >= eps_sq {
        0.0
    } else {
        opts.max_damping * opts.max_damping * (1.0 - sigma_min_sq / eps_sq)
    };
    let inv = (g + Matrix3::identity() * lambda_sq)
        .try_inverse()
        .unwrap_or_else(Matrix3::zeros);
    (j.transpose() * inv, lambda_sq)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix3x4, SymmetricEigen};

    #[test]
    fn min_eigenvalue_matches_iterative_solver() {
        let a = Matrix3x4::new(
            0.3, -0.2, 0.1, 0.05, 0.0, 0.4, -0.1, 0.2, 0.01, 0.02, 0.5, -0.3,
        );
        let g = a * a.transpose();
        let expected = SymmetricEigen::new(g).eigenvalues.min();
        assert!((min_eigenvalue_sym3(&g) - expected).abs() < 1e-14);
        let diag = Matrix3::from_diagonal(&nalgebra::Vector3::new(3.0, 1.0, 2.0));
        assert_eq!(min_eigenvalue_sym3(&diag), 1.0);
    }

    #[test]
    fn undamped_away_from_singularity_is_a_right_inverse() {
        let a = Matrix3x4::new(
            0.3, -0.2, 0.1, 0.05, 0.0, 0.4, -0.1, 0.2, 0.01, 0.02, 0.5, -0.3,
        );
        let (p, lambda_sq) = damped_pinv(&a, &PinvOptions::default());
        assert_eq!(lambda_sq, 0.0);
        assert!((a * p - Matrix3::identity()).amax() < 1e-12);
        // Moore–Penrose: P A is symmetric.
        let pa = p * a;
        assert!((pa - pa.transpose()).amax() < 1e-12);
    }

    #[test]
    fn definiteness_test_agrees_with_the_smallest_eigenvalue() {
        let mut x: u64 = 7;
        let mut r = || {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((x >> 11) as f64) / (1u64 << 53) as f64 - 0.5
        };
        for _ in 0..20000 {
            let a = Matrix3x4::from_fn(|_, _| r() * 0.1);
            let g = a * a.transpose();
            let t = r().abs() * 1e-3;
            let lmin = SymmetricEigen::new(g).eigenvalues.min();
            if (lmin - t).abs() > 1e-12 {
                assert_eq!(super::exceeds(&g, t), lmin > t, "{g} {t} {lmin}");
            }
        }
    }

    #[test]
    fn singular_matrix_gets_bounded_inverse() {
        let a = Matrix3x4::new(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        let (p, lambda_sq) = damped_pinv(&a, &PinvOptions::default());
        assert!(lambda_sq > 0.0);
        assert!(p.iter().all(|x| x.is_finite()) && p.amax() <= 1.0 + 1e-9);
    }
}
