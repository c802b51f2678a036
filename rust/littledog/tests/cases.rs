//! The case runner: determinism, and references whose feed-forward velocity is the derivative
//! of their position.

use littledog::cases::plan::{Case, CaseParameters, Plan};
use littledog::cases::{run_case, RunOptions};
use littledog::controller::ControllerKind;
use littledog::model::Model;
use littledog::sim::{MassMatrixUpdate, SimOptions, Simulation};
use nalgebra::Vector3;

#[test]
fn a_case_run_is_deterministic_bit_for_bit() {
    let model = Model::littledog();
    let mut opts = RunOptions::default();
    opts.params.periods = [1, 1, 2, 1];
    let a = run_case(&model, Case::Three, ControllerKind::Hybrid, &opts).unwrap();
    let b = run_case(&model, Case::Three, ControllerKind::Hybrid, &opts).unwrap();
    assert!(!a.metrics.fell);
    assert_eq!(format!("{:?}", a.metrics), format!("{:?}", b.metrics));
    assert_eq!(a.series.len(), b.series.len());
    for (x, y) in a.series.iter().zip(&b.series) {
        assert_eq!(x.com.map(f64::to_bits), y.com.map(f64::to_bits));
        assert_eq!(x.swing.map(f64::to_bits), y.swing.map(f64::to_bits));
    }
}

#[test]
fn plan_velocities_are_derivatives_of_positions() {
    let model = Model::littledog();
    let sim = Simulation::new(&model, SimOptions::default()).unwrap();
    let s = sim.state();
    let h = 1e-6;
    for case in Case::ALL {
        let plan = Plan::new(case, &CaseParameters::default(), &s.com, &s.feet);
        let mut t = 0.0123;
        let mut measured = 0;
        while t < plan.duration() {
            let (a, b, c) = (plan.at(t - h), plan.at(t), plan.at(t + h));
            if a.stance == c.stance {
                let fd = (c.com.position - a.com.position) / (2.0 * h);
                assert!((fd - b.com.velocity).norm() < 1e-6, "{case:?} COM at {t}");
                if let (Some(sa), Some(sb), Some(sc)) = (a.swing, b.swing, c.swing) {
                    let fd = (sc.position - sa.position) / (2.0 * h);
                    assert!((fd - sb.velocity).norm() < 1e-6, "{case:?} swing at {t}");
                }
            }
            measured += b.measuring as usize;
            t += 0.0371;
        }
        assert!(measured > 10, "{case:?} has a measured window");
        // The measured window starts at rest-free motion and the COM starts where it stood.
        assert!((plan.at(0.0).com.position - s.com).norm() < 1e-12);
        assert_eq!(plan.at(0.0).com.velocity, Vector3::zeros());
    }
}

/// The default physics keeps the finest setting's case table (0.5 ms of 4 substeps of 1 PGS
/// sweep, the mass matrix rebuilt at every substep; `cases::fidelity`'s criterion:
/// the same falls at the same times, RMS errors within 0.3 mm), so a change of the default
/// settings or of the simulation that loses the paper's results fails here. The full table at
/// both settings: about a minute in the test profile.
#[test]
fn the_default_physics_keeps_the_finest_settings_case_table() {
    use littledog::cases::{fidelity, table};
    let model = Model::littledog();
    let default = RunOptions::default();
    let mut finest = default;
    finest.sim.physics_dt = 0.0005;
    finest.sim.solver_iterations = 4;
    finest.sim.pgs_iterations = 1;
    finest.sim.mass_matrix = MassMatrixUpdate::Substep;
    let reference = table::run_all(&model, &finest, 2).unwrap();
    let results = table::run_all(&model, &default, 2).unwrap();
    let f = fidelity::compare(&reference, &results);
    assert!(f.same(), "{f:?}");
}
