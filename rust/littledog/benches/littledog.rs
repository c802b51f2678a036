//! Criterion benchmarks of the hot paths, on states taken from a running crawl (not only the
//! home pose): leg kinematics, whole-body Jacobians, each controller's solve, the multibody's
//! mass matrix on the vendored rapier's sparse and dense paths, one physics step at the default
//! and at the previous default settings, one environment step, and batched steps for
//! N = 1, 2, 4, 8, 16 environments.
//!
//! Run: `cargo bench -p littledog --bench littledog` (add `-- <filter>` for one group).

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use littledog::controller::{
    ControllerKind, ControllerOptions, MeasuredState, SwingTarget, TaskCommand,
};
use littledog::env::{AutoReset, CrawlBatch, CrawlEnv, EnvOptions};
use littledog::sim::{MassMatrixUpdate, SimOptions, Simulation};
use littledog::{whole_body_jacobians, Kinematics, Model, StanceSet};
use nalgebra::{DVector, Vector3};

#[path = "../tests/common/tree.rs"]
#[allow(dead_code)]
mod tree;

/// A deterministic "policy" that makes the crawl move: forward COM push, swing forward-up.
fn action(k: usize) -> [f64; 6] {
    let phase = (k as f64 * 0.05).sin();
    [0.4, 0.1 * phase, 0.0, 0.5, 0.0, 0.3 * phase]
}

/// Environments advanced `warm` steps into a running gait.
fn running_env(warm: usize) -> CrawlEnv {
    let mut env = CrawlEnv::new(EnvOptions::default()).unwrap();
    env.reset(Some(1)).unwrap();
    for k in 0..warm {
        if env.done() {
            env.reset(None).unwrap();
        }
        env.step(&action(k)).unwrap();
    }
    env
}

/// (measured state, command) pairs sampled from a running gait, three-foot stances included.
fn gait_samples() -> Vec<(MeasuredState, TaskCommand)> {
    let mut env = running_env(0);
    let mut out = Vec::new();
    for k in 0..600 {
        if env.done() {
            env.reset(None).unwrap();
        }
        env.step(&action(k)).unwrap();
        let s = env.state();
        let stance = env.gait().stance();
        let leg = env.gait().leg();
        let swing = stance.swing_leg().map(|_| SwingTarget {
            position: s.feet[leg.index()] + Vector3::new(0.002, 0.0, 0.001),
            velocity: Vector3::new(0.1, 0.0, 0.05),
        });
        if k % 10 == 0 {
            out.push((
                MeasuredState {
                    q: s.q,
                    base_position: s.base_position,
                    base_orientation: s.base_orientation,
                },
                TaskCommand {
                    stance,
                    com_position: s.com + Vector3::new(0.001, 0.0, 0.0),
                    com_velocity: Vector3::new(0.05, 0.0, 0.0),
                    swing,
                    body_yaw: 0.0,
                    stance_descent: [0.0; 4],
                },
            ));
        }
    }
    out
}

fn kinematics(c: &mut Criterion) {
    let model = Model::littledog();
    let samples = gait_samples();
    let mut i = 0;
    c.bench_function("kinematics/legs_and_com", |b| {
        b.iter(|| {
            i = (i + 1) % samples.len();
            black_box(Kinematics::new(&model, &samples[i].0.q))
        })
    });
    let three: Vec<_> = samples
        .iter()
        .filter(|(_, c)| c.stance.count() == 3)
        .collect();
    let mut j = 0;
    c.bench_function("whole_body_jacobians/three_feet", |b| {
        b.iter(|| {
            j = (j + 1) % three.len();
            let (s, cmd) = three[j];
            let kin = Kinematics::new(&model, &s.q);
            let r = *s.base_orientation.to_rotation_matrix().matrix();
            black_box(whole_body_jacobians(&kin, &r, cmd.stance).unwrap())
        })
    });
    c.bench_function("whole_body_jacobians/four_feet", |b| {
        b.iter(|| {
            i = (i + 1) % samples.len();
            let s = &samples[i].0;
            let kin = Kinematics::new(&model, &s.q);
            let r = *s.base_orientation.to_rotation_matrix().matrix();
            black_box(whole_body_jacobians(&kin, &r, StanceSet::ALL).unwrap())
        })
    });
}

fn controllers(c: &mut Criterion) {
    let model = Model::littledog();
    let samples = gait_samples();
    let mut group = c.benchmark_group("controller_solve");
    for kind in ControllerKind::ALL {
        let ctrl = kind.build(&model, ControllerOptions::default()).unwrap();
        let mut i = 0;
        group.bench_function(kind.name(), |b| {
            b.iter(|| {
                i = (i + 1) % samples.len();
                let (s, cmd) = &samples[i];
                black_box(ctrl.solve(cmd, s).unwrap())
            })
        });
    }
    group.finish();
}

/// What one solver substep does with LittleDog's multibody: forward kinematics, velocities,
/// both mass matrices and the factorization, then 36 solves (the 12 motor rows and the 24 rows
/// of the four foot welds), on rapier's dense path and on the patch's sparse one.
fn mass_matrix(c: &mut Criterion) {
    let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(4);
    let mut group = c.benchmark_group("mass_matrix");
    for dense in [true, false] {
        let mut t = tree::littledog_tree();
        t.randomize(&mut rng);
        let b = DVector::from_fn(18, |i, _| (i as f32 * 0.37).sin());
        let name = if dense { "dense_lu" } else { "sparse_ltdl" };
        group.bench_function(name, |bench| {
            bench.iter(|| {
                let w = &mut t.world;
                let mb = w.multibody_joints.get_mut(t.joints[0]).unwrap().0;
                mb.set_dense_mass_matrix(dense);
                mb.forward_kinematics(&w.bodies, false);
                mb.update_velocities(&mut w.bodies);
                mb.update_mass_matrix(1e-3, &w.bodies);
                let mut x = b.clone();
                for _ in 0..36 {
                    x.copy_from(&b);
                    mb.inv_augmented_mass().solve_mut(&mut x);
                }
                black_box(x)
            })
        });
    }
    group.finish();
}

fn physics(c: &mut Criterion) {
    let model = Model::littledog();
    let hold = littledog::sim::JointCommand::hold(&model, &model.home_pose()).unwrap();
    // The default physics step (5 ms of five 1 ms substeps of 4 PGS sweeps, the mass matrix
    // once per step), the same with the mass matrix at every substep, one 1 ms substep of 4
    // sweeps (the default before contacts were rebuilt every 5 ms), and 1 ms of 4 substeps of
    // 1 sweep (the default before that).
    for (name, dt, iterations, pgs, mass_matrix) in [
        ("physics/one_step_5ms", 0.005, 5, 4, MassMatrixUpdate::Step),
        (
            "physics/one_step_5ms_mass_matrix_per_substep",
            0.005,
            5,
            4,
            MassMatrixUpdate::Substep,
        ),
        ("physics/one_step_1ms", 0.001, 1, 4, MassMatrixUpdate::Step),
        (
            "physics/one_step_1ms_4x1",
            0.001,
            4,
            1,
            MassMatrixUpdate::Substep,
        ),
    ] {
        let opts = SimOptions {
            physics_dt: dt,
            control_dt: dt,
            solver_iterations: iterations,
            pgs_iterations: pgs,
            mass_matrix,
            ..SimOptions::default()
        };
        let mut sim = Simulation::new(&model, opts).unwrap();
        c.bench_function(name, |b| b.iter(|| sim.step(&hold).unwrap()));
    }
}

fn env_steps(c: &mut Criterion) {
    let mut env = running_env(200);
    let mut k = 0;
    c.bench_function("env/step_crawl_hybrid", |b| {
        b.iter(|| {
            k += 1;
            if env.done() {
                env.reset(None).unwrap();
            }
            black_box(env.step(&action(k)).unwrap())
        })
    });
    let mut group = c.benchmark_group("batch_step");
    group.sample_size(20);
    for n in [1usize, 2, 4, 8, 16] {
        let mut batch = CrawlBatch::new(
            n,
            EnvOptions::default(),
            AutoReset::NextStep,
            Some(2000),
            n.min(2),
        )
        .unwrap();
        let seeds: Vec<Option<u64>> = (0..n).map(|i| Some(i as u64)).collect();
        batch.reset(&seeds).unwrap();
        let mut k = 0;
        for _ in 0..100 {
            k += 1;
            let a: Vec<f64> = (0..n).flat_map(|_| action(k)).collect();
            batch.step(&a).unwrap();
        }
        group.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, &n| {
            b.iter(|| {
                k += 1;
                let a: Vec<f64> = (0..n).flat_map(|_| action(k)).collect();
                black_box(batch.step(&a).unwrap())
            })
        });
    }
    group.finish();
}

criterion_group!(
    benches,
    kinematics,
    controllers,
    mass_matrix,
    physics,
    env_steps
);
criterion_main!(benches);
