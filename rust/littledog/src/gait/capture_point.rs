//! The extrapolated centre of mass (Hof, Gazendam and Sinke, "The condition for dynamic
//! stability", J. Biomech. 38, 2005): ξ = x + ẋ / ω₀ with ω₀ = √(g / h), the point on the
//! ground over which the COM of a linear inverted pendulum of height h comes to rest. A static
//! margin measured on ξ instead of the COM's projection is the margin of a COM that moves:
//! it is the static margin for a COM at rest, and a COM moving at ẋ towards an edge counts as
//! ẋ/ω₀ nearer to it (about 1.2 cm at 10 cm/s and LittleDog's 13 cm). The environment's
//! lift-off gate and COM guard may measure it ([`super::GaitOptions::capture_point`]).

use nalgebra::Vector3;

/// Smallest pendulum height used, m: below it ω₀ would grow without bound (a body on the
/// ground); the fall rule ends an episode long before (7 cm).
pub const MIN_PENDULUM_HEIGHT: f64 = 0.01;

/// ξ = com + com_velocity / ω₀, ω₀ = √(gravity / h), h = the COM's height above `ground`
/// (at least [`MIN_PENDULUM_HEIGHT`]); ξ's z is the COM's. Velocities in m/s, positions in m.
pub fn extrapolated_com(
    com: &Vector3<f64>,
    com_velocity: &Vector3<f64>,
    ground: f64,
    gravity: f64,
) -> Vector3<f64> {
    let h = (com.z - ground).max(MIN_PENDULUM_HEIGHT);
    let t = (h / gravity).sqrt();
    Vector3::new(
        com.x + com_velocity.x * t,
        com.y + com_velocity.y * t,
        com.z,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The linear inverted pendulum ẍ = ω₀² (x − p) released at x₀ with ẋ₀ over a pivot p
    /// comes to rest over p exactly when p = x₀ + ẋ₀/ω₀: integrated numerically here, the
    /// pendulum started with ξ on the pivot stays near it, and one started just past or short
    /// of it falls away on the other side.
    #[test]
    fn a_pendulum_released_with_its_xcom_on_the_pivot_comes_to_rest_over_it() {
        let (g, h) = (9.81, 0.13);
        let w2 = g / h;
        let run = |x0: f64, v0: f64| {
            let (mut x, mut v, dt) = (x0, v0, 1e-5);
            for _ in 0..(0.5 / dt) as usize {
                // semi-implicit Euler on ẍ = ω₀² x (pivot at 0)
                v += w2 * x * dt;
                x += v * dt;
            }
            x
        };
        let com = Vector3::new(-0.02, 0.0, h);
        let v = Vector3::new(0.3, 0.0, 0.0);
        let xi = extrapolated_com(&com, &v, 0.0, g);
        // Put the pivot at ξ: the pendulum's final offset is tiny (it would be exactly zero
        // with exact integration).
        let offset = |dx: f64| run(com.x - (xi.x + dx), v.x);
        assert!(offset(0.0).abs() < 2e-3, "{}", offset(0.0));
        // With the pivot 2 mm beyond ξ the COM falls back, 2 mm short of ξ it falls over.
        assert!(offset(0.002) < -0.02, "{}", offset(0.002));
        assert!(offset(-0.002) > 0.02, "{}", offset(-0.002));
    }

    #[test]
    fn at_rest_it_is_the_com_and_it_uses_the_height_above_the_ground() {
        let com = Vector3::new(0.1, -0.2, 0.5);
        assert_eq!(extrapolated_com(&com, &Vector3::zeros(), 0.37, 9.81), com);
        let v = Vector3::new(0.1, 0.0, 0.4);
        let xi = extrapolated_com(&com, &v, 0.37, 9.81);
        assert!((xi.x - (0.1 + 0.1 * (0.13f64 / 9.81).sqrt())).abs() < 1e-12);
        assert_eq!((xi.y, xi.z), (-0.2, 0.5));
    }
}
