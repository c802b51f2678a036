//! Reference trajectories for the test cases: minimum-jerk transfers and figure-8s (a
//! lemniscate of Gerono drawn in a plane, faded in over its first period).

use nalgebra::Vector3;

/// A position and velocity at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Position, m.
    pub position: Vector3<f64>,
    /// Velocity, m/s.
    pub velocity: Vector3<f64>,
}

/// Minimum-jerk blend s(u) = 10u³ − 15u⁴ + 6u⁵ on [0, 1] and its derivative ds/du.
pub fn min_jerk(u: f64) -> (f64, f64) {
    let u = u.clamp(0.0, 1.0);
    let s = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
    let ds = 30.0 * u * u * (1.0 - u) * (1.0 - u);
    (s, ds)
}

/// Minimum-jerk transfer from `from` to `to` over `duration` s, sampled at `t` (clamped).
pub fn transfer(from: &Vector3<f64>, to: &Vector3<f64>, duration: f64, t: f64) -> Sample {
    let (s, ds) = min_jerk(t / duration);
    let rate = if (0.0..=duration).contains(&t) {
        ds / duration
    } else {
        0.0
    };
    Sample {
        position: from + (to - from) * s,
        velocity: (to - from) * rate,
    }
}

/// A figure-8 p = c + e·(a₁ sin 2φ u₁ + a₂ sin φ u₂): two lobes along u₂, crossing at the
/// centre c. With `fade_in` it repeats at φ = ωt, ω = 2π/T, and the envelope e rises from 0 to
/// 1 with a minimum-jerk blend over the first period so that the motion starts at rest; without
/// it (one traversal) e = 1 and φ = 2π·s(t/T) with the minimum-jerk s: the figure is drawn
/// once in T, from rest at the centre to rest at the centre, its peak speed 1.875× that of
/// the uniform φ = ωt.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Figure8 {
    /// Centre (and start point), m.
    pub centre: Vector3<f64>,
    /// Unit axis of the fast (double-frequency) component.
    pub axis1: Vector3<f64>,
    /// Unit axis of the lobes.
    pub axis2: Vector3<f64>,
    /// Half-width along `axis1`, m.
    pub amplitude1: f64,
    /// Half-length along `axis2`, m.
    pub amplitude2: f64,
    /// Period, s.
    pub period: f64,
    /// Whether the figure repeats, its first period fading in from rest (else it is drawn once,
    /// rest to rest).
    pub fade_in: bool,
}

impl Figure8 {
    /// Sample at time `t` ≥ 0 since the figure started.
    pub fn sample(&self, t: f64) -> Sample {
        let two_pi = 2.0 * std::f64::consts::PI;
        let (s, ds) = min_jerk(t / self.period);
        let ds = if t < self.period {
            ds / self.period
        } else {
            0.0
        };
        // Fading in: the envelope blends, the phase is uniform. Once: the phase blends.
        let (e, de, phase, dphase) = if self.fade_in {
            (s, ds, two_pi * t / self.period, two_pi / self.period)
        } else {
            (1.0, 0.0, two_pi * s, two_pi * ds)
        };
        let shape = self.axis1 * (self.amplitude1 * (2.0 * phase).sin())
            + self.axis2 * (self.amplitude2 * phase.sin());
        let shape_rate = (self.axis1 * (self.amplitude1 * 2.0 * (2.0 * phase).cos())
            + self.axis2 * (self.amplitude2 * phase.cos()))
            * dphase;
        Sample {
            position: self.centre + shape * e,
            velocity: shape * de + shape_rate * e,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn velocities_are_derivatives_of_positions() {
        let f = Figure8 {
            centre: Vector3::new(0.1, 0.2, 0.3),
            axis1: Vector3::x(),
            axis2: Vector3::z(),
            amplitude1: 0.02,
            amplitude2: 0.03,
            period: 1.5,
            fade_in: true,
        };
        let h = 1e-6;
        for k in 0..60 {
            let t = 0.05 * k as f64 + 0.013;
            let fd = (f.sample(t + h).position - f.sample(t - h).position) / (2.0 * h);
            assert!((fd - f.sample(t).velocity).norm() < 1e-7, "t = {t}");
            let a = Vector3::zeros();
            let b = Vector3::new(1.0, -2.0, 0.5);
            let fd = (transfer(&a, &b, 2.0, t + h).position
                - transfer(&a, &b, 2.0, t - h).position)
                / (2.0 * h);
            assert!((fd - transfer(&a, &b, 2.0, t).velocity).norm() < 1e-7);
        }
        assert_eq!(f.sample(0.0).velocity, Vector3::zeros());
        let once = Figure8 {
            fade_in: false,
            ..f
        };
        for k in 0..60 {
            let t = 0.025 * k as f64 + 0.013;
            let fd = (once.sample(t + h).position - once.sample(t - h).position) / (2.0 * h);
            assert!((fd - once.sample(t).velocity).norm() < 1e-7, "t = {t}");
        }
        for t in [0.0, once.period, 2.0 * once.period] {
            assert!((once.sample(t).position - once.centre).norm() < 1e-12);
            assert!(once.sample(t).velocity.norm() < 1e-12);
        }
    }
}
