//! The case runner: determinism, references whose feed-forward velocity is the derivative of
//! their position, the paper's protocol, and the feed-forward replay.

use littledog::cases::plan::{Case, CaseParameters, Plan};
use littledog::cases::{replay_case, run_case, Conditions, RunOptions};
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

#[test]
fn the_papers_protocol_is_one_traversal_rest_to_rest() {
    let model = Model::littledog();
    let sim = Simulation::new(&model, SimOptions::default()).unwrap();
    let s = sim.state();
    let params = CaseParameters::paper();
    let h = 1e-6;
    for case in Case::ALL {
        let plan = Plan::new(case, &params, &s.com, &s.feet);
        let f = *plan.figure();
        // The paper's periods, one traversal, all of it measured.
        let period = [2.0, 3.0, 1.0, 15.0][case as usize - 1];
        assert_eq!(f.period, period);
        assert!((plan.duration() - plan.measure_start() - period).abs() < 1e-12);
        assert_eq!(plan.measure_start(), plan.figure_start());
        // Drawn once, from rest at the centre to rest at the centre, and through both lobes:
        // at a quarter of the phase (where the minimum-jerk s reaches 1/4, found by bisection)
        // it is at +a₂ along the lobes.
        for t in [0.0, period] {
            assert!((f.sample(t).position - f.centre).norm() < 1e-12);
            assert!(f.sample(t).velocity.norm() < 1e-12);
        }
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if littledog::cases::trajectory::min_jerk(mid).0 < 0.25 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let quarter = 0.5 * (lo + hi);
        let lobe = f.sample(quarter * period).position - f.centre;
        assert!(
            (lobe.dot(&f.axis2) - f.amplitude2).abs() < 1e-3 * f.amplitude2,
            "{case:?}"
        );
        // Finite differences of the positions give the velocities.
        for k in 1..40 {
            let t = period * k as f64 / 40.0;
            let fd = (f.sample(t + h).position - f.sample(t - h).position) / (2.0 * h);
            assert!((fd - f.sample(t).velocity).norm() < 1e-6, "{case:?} at {t}");
        }
        let t0 = plan.figure_start();
        let inside = plan.at(t0 + 0.25 * period);
        let outside = plan.at(plan.duration() + 0.1);
        assert!(inside.measuring && !outside.measuring);
    }
}

#[test]
fn a_replay_in_the_same_simulation_is_the_run_bit_for_bit() {
    // The recorded servo commands, played back from the same settled start, give the same
    // trajectory: the replay drives the servos exactly as the controller did.
    let model = Model::littledog();
    let (model, opts) = Conditions::Paper.apply(&model, &RunOptions::default());
    let run = run_case(&model, Case::Three, ControllerKind::Hybrid, &opts).unwrap();
    assert!(!run.metrics.fell);
    let replay = replay_case(&model, &run, &opts).unwrap();
    assert!(replay.replayed && replay.label() == "hybrid_replay");
    assert_eq!(run.series.len(), replay.series.len());
    for (x, y) in run.series.iter().zip(&replay.series) {
        assert_eq!(x.com.map(f64::to_bits), y.com.map(f64::to_bits));
        assert_eq!(x.swing.map(f64::to_bits), y.swing.map(f64::to_bits));
    }
    assert_eq!(run.metrics.rms_error, replay.metrics.rms_error);
    // On the compliant hardware servos the same commands no longer give the same motion.
    let (hardware, hw_opts) = Conditions::Hardware.apply(&Model::littledog(), &opts);
    let hw_opts = RunOptions {
        params: opts.params,
        ..hw_opts
    };
    let soft = replay_case(&hardware, &run, &hw_opts).unwrap();
    assert!(soft.metrics.rms_error > run.metrics.rms_error);
}

#[test]
fn the_papers_com_figures_keep_the_zmp_within_a_centimetre_of_the_com() {
    // CaseParameters::paper's criterion for cases 1 and 2: the commanded COM's peak
    // acceleration a (here by finite differences of the plan's velocities) moves the ZMP of a
    // point mass at the settled COM height h at most a·h/g = 1 cm from the COM.
    let model = Model::littledog();
    let sim = Simulation::new(&model, SimOptions::default()).unwrap();
    let s = sim.state();
    let h = s.com.z - s.feet.iter().map(|f| f.z).sum::<f64>() / 4.0 + model.foot_radius;
    for case in [Case::One, Case::Two] {
        let plan = Plan::new(case, &CaseParameters::paper(), &s.com, &s.feet);
        let (t0, period) = (plan.figure_start(), plan.figure().period);
        let dt = 1e-5;
        let peak = (1..4000)
            .map(|k| {
                let t = t0 + period * k as f64 / 4000.0;
                ((plan.at(t + dt).com.velocity - plan.at(t - dt).com.velocity) / (2.0 * dt)).norm()
            })
            .fold(0.0, f64::max);
        let shift = peak * h / 9.81;
        assert!(
            shift <= 0.0101,
            "{case:?}: the ZMP moves {:.2} cm",
            shift * 100.0
        );
        assert!(
            shift > 0.008,
            "{case:?}: as large as the bound allows ({shift})"
        );
    }
}
