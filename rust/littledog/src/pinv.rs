//! The singularity-robust right pseudo-inverse J⁺ = Jᵀ(JJᵀ + λ²I)⁻¹ of a 3×N task Jacobian,
//! applied to a task velocity, as eqs. (3), (6), (7) and (18) use it.
//!
//! Erratum (docs/DESIGN.md §3): the paper prints J⁺ = (JᵀJ)⁻¹Jᵀ, the left inverse, but its tasks are
//! redundant (3 < 12), so the right inverse Jᵀ(JJᵀ)⁻¹ is meant. The paper gives no damping;
//! the choice here is damped least squares (Nakamura & Hanafusa 1986; Chiaverini 1997) with
//! the damping set by one stated criterion, the joint speed limit: **for the task velocity ẋ it
//! is given, the inverse never returns a joint rate above `max_joint_rate`, and it is exact
//! whenever the exact inverse already stays below it.** With σ_min the smallest singular value
//! of J, the exact inverse's largest rate is ‖ẋ‖/σ_min, so damping starts at
//! ε = ‖ẋ‖/q̇_max: λ² = 0 while σ_min ≥ ε, and λ² = λ_max²·(1 − σ_min²/ε²) below it. The
//! damped gain along σ is σ/(σ² + λ²), whose peak over σ < ε is 1/(2λ_max·√(1 − λ_max²/ε²));
//! λ_max = ε/√2 makes that peak exactly 1/ε, so the rate is at most ‖ẋ‖/ε = q̇_max at every
//! σ, continuous in σ and in ẋ. The task is tracked exactly wherever ‖ẋ‖/σ_min ≤ q̇_max; where
//! it is not, the speed scaling of [`crate::controller::joint_limits`] would have slowed the
//! whole q̇ anyway.

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// Options of the damped pseudo-inverse.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PinvOptions {
    /// q̇_max: the largest joint rate a damped solve may return for its task velocity, rad/s.
    /// Default 7 (the hips' speed limit, the smaller of LittleDog's two: docs/DESIGN.md §3).
    pub max_joint_rate: f64,
}

impl Default for PinvOptions {
    fn default() -> Self {
        PinvOptions {
            max_joint_rate: 7.0,
        }
    }
}

impl PinvOptions {
    /// Fails unless `max_joint_rate` is finite and positive.
    pub fn validate(&self) -> Result<(), crate::error::Error> {
        if !(self.max_joint_rate.is_finite() && self.max_joint_rate > 0.0) {
            return Err(crate::error::Error::invalid(
                "pinv.max_joint_rate",
                format!("must be finite and > 0, got {}", self.max_joint_rate),
            ));
        }
        Ok(())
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

/// J⁺ẋ with J⁺ the damped right pseudo-inverse of the 3×N matrix `j` (module docs: no joint
/// rate above `opts.max_joint_rate`), and the damping λ² it used.
pub fn damped_solve<const N: usize>(
    j: &SMatrix<f64, 3, N>,
    x: &Vector3<f64>,
    opts: &PinvOptions,
) -> (SVector<f64, N>, f64) {
    let speed = x.norm();
    if speed == 0.0 {
        return (SVector::zeros(), 0.0);
    }
    let g = j * j.transpose();
    let eps = speed / opts.max_joint_rate;
    let eps_sq = eps * eps;
    let lambda_sq = if exceeds(&g, eps_sq) {
        0.0
    } else {
        let sigma_min_sq = min_eigenvalue_sym3(&g).max(0.0).min(eps_sq);
        0.5 * eps_sq * (1.0 - sigma_min_sq / eps_sq)
    };
    let y = (g + Matrix3::identity() * lambda_sq)
        .try_inverse()
        .map_or_else(Vector3::zeros, |inv| inv * x);
    (j.transpose() * y, lambda_sq)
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
    fn undamped_away_from_singularity_is_the_moore_penrose_solution() {
        let a = Matrix3x4::new(
            0.3, -0.2, 0.1, 0.05, 0.0, 0.4, -0.1, 0.2, 0.01, 0.02, 0.5, -0.3,
        );
        let x = Vector3::new(0.1, -0.05, 0.2);
        let (q, lambda_sq) = damped_solve(&a, &x, &PinvOptions::default());
        assert_eq!(lambda_sq, 0.0);
        // The task is met, and q is the minimum-norm solution: in the row space of A (SVD).
        assert!((a * q - x).amax() < 1e-12);
        let svd = a.svd(true, true);
        let expected = svd.solve(&x, 1e-12).unwrap();
        assert!((q - expected).amax() < 1e-12);
    }

    #[test]
    fn no_rate_above_the_limit_near_and_at_a_singularity() {
        // J = diag(1, 1, σ) padded: the weakest direction's exact rate is ‖ẋ‖/σ.
        let opts = PinvOptions::default();
        let x = Vector3::new(0.0, 0.0, 0.3);
        let mut peak: f64 = 0.0;
        for k in 0..=4000 {
            let sigma = k as f64 * 1e-4;
            let a = Matrix3x4::new(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, sigma, 0.0);
            let (q, lambda_sq) = damped_solve(&a, &x, &opts);
            let exact = if sigma > 0.0 {
                0.3 / sigma
            } else {
                f64::INFINITY
            };
            assert!(
                q.amax() <= opts.max_joint_rate * (1.0 + 1e-9),
                "σ {sigma}: {q}"
            );
            // Exact (undamped) exactly when the exact rate is within the limit.
            assert_eq!(lambda_sq == 0.0, exact <= opts.max_joint_rate, "σ {sigma}");
            peak = peak.max(q.amax());
        }
        // The bound is reached (the damping is not more than it needs to be).
        assert!(peak > 0.999 * opts.max_joint_rate, "peak {peak}");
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
}
