//! The `littledog` command line: model export and controller inspection.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};
use littledog::controller::{ControllerKind, ControllerOptions, MeasuredState, TaskCommand};
use littledog::sim::JointModel;
use littledog::{Kinematics, Model, StanceSet};
use nalgebra::{UnitQuaternion, Vector3};

#[derive(Parser)]
#[command(
    name = "littledog",
    version,
    about = "LittleDog quadruped: model, whole-body IK"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Write the robot's URDF (to stdout, or to --out).
    Urdf {
        /// Output file.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// One controller step from the home pose, standing on four feet, for a commanded COM
    /// velocity; prints the joint rates.
    Step {
        /// Controller: single_leg, workspace_centering or hybrid.
        #[arg(long, default_value = "hybrid")]
        controller: ControllerKind,
        /// Commanded COM velocity vx,vy,vz in m/s (world frame).
        #[arg(
            long,
            default_value = "0.05,0,0",
            value_delimiter = ',',
            allow_negative_numbers = true
        )]
        com_velocity: Vec<f64>,
    },
    /// Environment step speed: steps per second, simulated seconds per wall-clock second, and
    /// the share of time in physics, IK and the rest, for each physics time step.
    Bench {
        /// Environment steps per setting.
        #[arg(long, default_value_t = 3000)]
        steps: u64,
        /// Physics time steps to measure, s (comma-separated; the first is the default 1 ms).
        #[arg(
            long,
            value_delimiter = ',',
            default_value = "0.001,0.0005,0.002,0.005"
        )]
        dt: Vec<f64>,
        /// rapier solver iterations (default: the simulation's, 4).
        #[arg(long)]
        solver_iterations: Option<usize>,
        /// PGS sweeps inside each solver iteration (default: the simulation's).
        #[arg(long)]
        pgs_iterations: Option<usize>,
        /// Leg joint model: multibody (default) or impulse.
        #[arg(long, default_value = "multibody")]
        joints: JointModel,
        /// Then a batch of this many environments at the default physics, on one thread and on
        /// `--threads` threads, side by side (0: skip).
        #[arg(long, default_value_t = 4)]
        num_envs: usize,
        /// Threads for the batch (default: all CPUs).
        #[arg(long)]
        threads: Option<usize>,
        /// Interleaved rounds of the batch measurement (the medians are printed).
        #[arg(long, default_value_t = 5)]
        rounds: usize,
    },
    /// Run the paper's four test cases with its three controllers in the simulation: print
    /// the table and write DIR/cases.csv and DIR/series/*.csv.
    Cases(CasesArgs),
}

fn step(kind: ControllerKind, vel: &[f64]) -> Result<(), String> {
    if vel.len() != 3 || vel.iter().any(|v| !v.is_finite()) {
        return Err(format!(
            "--com-velocity needs three finite numbers vx,vy,vz, got {vel:?}"
        ));
    }
    let model = Model::littledog();
    let ctrl = kind
        .build(&model, ControllerOptions::default())
        .map_err(|e| e.to_string())?;
    let q = model.home_pose();
    let kin = Kinematics::new(&model, &q);
    let height = -kin.feet[0].z + model.foot_radius;
    let state = MeasuredState {
        q,
        base_position: Vector3::new(0.0, 0.0, height),
        base_orientation: UnitQuaternion::identity(),
    };
    let com = state.base_position + kin.com;
    let cmd = TaskCommand {
        stance: StanceSet::ALL,
        com_position: com,
        com_velocity: Vector3::new(vel[0], vel[1], vel[2]),
        swing: None,
        body_yaw: 0.0,
    };
    let sol = ctrl.solve(&cmd, &state).map_err(|e| e.to_string())?;
    println!("controller: {}", kind.name());
    println!(
        "state: home pose, four feet down, body at z = {height:.4} m, COM at ({:.4}, {:.4}, {:.4}) m",
        com.x, com.y, com.z
    );
    println!(
        "commanded COM velocity: ({}, {}, {}) m/s",
        vel[0], vel[1], vel[2]
    );
    println!("joint rates (rad/s):");
    for (j, name) in model.joint_names().iter().enumerate() {
        println!("  {name:<14} {:+.5}", sol.qdot[j]);
    }
    let jac = littledog::whole_body_jacobians(&kin, &nalgebra::Matrix3::identity(), StanceSet::ALL)
        .map_err(|e| e.to_string())?;
    let achieved = jac.com * sol.qdot;
    println!(
        "predicted COM velocity J_XMG q̇: ({:.6}, {:.6}, {:.6}) m/s; speed scale {:.3}; limit activations {}",
        achieved.x,
        achieved.y,
        achieved.z,
        sol.speed_scale,
        sol.limit_activations()
    );
    Ok(())
}

/// Arguments of `littledog cases`.
#[derive(Args)]
struct CasesArgs {
    /// Output folder.
    #[arg(long, default_value = "out/cases")]
    out: PathBuf,
    /// Physics time step, s (default: the simulation's, 0.001).
    #[arg(long)]
    dt: Option<f64>,
    /// Also run the table at each of these settings and write DIR/sweep.csv, comparing each
    /// with the first: comma-separated DT[:ITERATIONS[:PGS]] (physics step in s, solver
    /// iterations, PGS sweeps; missing parts are this run's), e.g.
    /// 0.0005:4:1,0.001:4:1,0.001:1:4.
    #[arg(long, value_delimiter = ',', value_parser = parse_sweep_point)]
    sweep: Vec<SweepPoint>,
    /// Worker threads.
    #[arg(long, default_value_t = 2)]
    threads: usize,
    /// COM feedback gain, 1/s (default: the controllers' default).
    #[arg(long)]
    com_gain: Option<f64>,
    /// Swing-foot feedback gain, 1/s (default: the controllers' default).
    #[arg(long)]
    swing_gain: Option<f64>,
    /// rapier solver iterations (default: the simulation's).
    #[arg(long)]
    solver_iterations: Option<usize>,
    /// PGS sweeps inside each solver iteration (default: the simulation's).
    #[arg(long)]
    pgs_iterations: Option<usize>,
    /// Multiply the servo gains kp and kd by this factor (default 1: LittleDog's hardware
    /// gains), to study how servo stiffness changes the table.
    #[arg(long, default_value_t = 1.0)]
    servo_scale: f64,
    /// Leg joint model: multibody (default) or impulse.
    #[arg(long, default_value = "multibody")]
    joints: JointModel,
}

/// One setting of `cases --sweep`.
#[derive(Clone, Copy, Debug)]
struct SweepPoint {
    dt: f64,
    iterations: Option<usize>,
    pgs: Option<usize>,
}

fn parse_sweep_point(s: &str) -> Result<SweepPoint, String> {
    let parts: Vec<&str> = s.split(':').collect();
    let bad = || format!("expected DT[:ITERATIONS[:PGS]], got {s:?}");
    if parts.is_empty() || parts.len() > 3 {
        return Err(bad());
    }
    let dt = parts[0].parse::<f64>().map_err(|_| bad())?;
    let count = |i: usize| -> Result<Option<usize>, String> {
        parts
            .get(i)
            .map(|p| p.parse::<usize>().map_err(|_| bad()))
            .transpose()
    };
    Ok(SweepPoint {
        dt,
        iterations: count(1)?,
        pgs: count(2)?,
    })
}

fn cases(args: CasesArgs) -> Result<(), String> {
    use littledog::cases::{table, RunOptions};
    let (out, sweep, threads) = (args.out.as_path(), &args.sweep, args.threads);
    let mut model = Model::littledog();
    for k in 0..3 {
        model.servo.kp[k] *= args.servo_scale;
        model.servo.kd[k] *= args.servo_scale;
    }
    model.validate().map_err(|e| e.to_string())?;
    let mut opts = RunOptions::default();
    if let Some(dt) = args.dt {
        opts.sim.physics_dt = dt;
    }
    if let Some(g) = args.com_gain {
        opts.controller.gains.com = g;
    }
    if let Some(g) = args.swing_gain {
        opts.controller.gains.swing = g;
    }
    if let Some(n) = args.solver_iterations {
        opts.sim.solver_iterations = n;
    }
    if let Some(n) = args.pgs_iterations {
        opts.sim.pgs_iterations = n;
    }
    opts.sim.joints = args.joints;
    opts.sim.validate().map_err(|e| e.to_string())?;
    opts.controller.validate().map_err(|e| e.to_string())?;
    let started = std::time::Instant::now();
    let results = table::run_all(&model, &opts, threads).map_err(|e| e.to_string())?;
    println!(
        "The paper's four cases, {} joints, physics dt {} ms, {} solver iterations x {} PGS sweeps, control {} Hz ({:.1} s wall):",
        opts.sim.joints.name(),
        opts.sim.physics_dt * 1e3,
        opts.sim.solver_iterations,
        opts.sim.pgs_iterations,
        1.0 / opts.sim.control_dt,
        started.elapsed().as_secs_f64()
    );
    print!("{}", table::format_table(&results));
    table::write(out, &results).map_err(|e| e.to_string())?;
    println!(
        "wrote {}/cases.csv and {}/series/",
        out.display(),
        out.display()
    );
    if !sweep.is_empty() {
        sweep_cases(&model, &opts, sweep, threads, out)?;
    }
    Ok(())
}

/// `cases --sweep`: the table at each setting, written to DIR/sweep.csv, and each compared
/// with the first setting's by `cases::fidelity`'s criterion.
fn sweep_cases(
    model: &Model,
    opts: &littledog::cases::RunOptions,
    sweep: &[SweepPoint],
    threads: usize,
    out: &std::path::Path,
) -> Result<(), String> {
    use littledog::cases::{fidelity, table};
    let err = |e: csv::Error| e.to_string();
    let mut w = csv::Writer::from_path(out.join("sweep.csv")).map_err(err)?;
    let mut header: Vec<String> = ["physics_dt_s", "solver_iterations", "pgs_iterations"]
        .map(String::from)
        .to_vec();
    header.extend(table::TABLE_COLUMNS.iter().map(|s| s.to_string()));
    w.write_record(&header).map_err(err)?;
    let mut summary = Vec::new();
    let mut reference = None;
    for point in sweep {
        let mut o = *opts;
        o.sim.physics_dt = point.dt;
        o.sim.solver_iterations = point.iterations.unwrap_or(o.sim.solver_iterations);
        o.sim.pgs_iterations = point.pgs.unwrap_or(o.sim.pgs_iterations);
        o.sim.validate().map_err(|e| e.to_string())?;
        let label = format!(
            "{} ms x {} x {}",
            o.sim.physics_dt * 1e3,
            o.sim.solver_iterations,
            o.sim.pgs_iterations
        );
        let started = std::time::Instant::now();
        let results = table::run_all(model, &o, threads).map_err(|e| e.to_string())?;
        let wall = started.elapsed().as_secs_f64();
        println!("\n{label} (physics dt, solver iterations, PGS sweeps; {wall:.1} s wall):");
        print!("{}", table::format_table(&results));
        for r in &results {
            let mut row = vec![
                o.sim.physics_dt.to_string(),
                o.sim.solver_iterations.to_string(),
                o.sim.pgs_iterations.to_string(),
            ];
            row.extend(table::row(r));
            w.write_record(&row).map_err(err)?;
        }
        let reference = reference.get_or_insert(results.clone());
        let f = fidelity::compare(reference, &results);
        summary.push((label, wall, f));
    }
    w.flush().map_err(|e| e.to_string())?;
    println!(
        "\nEach setting against the first (same falls within {} s except case 4 hybrid's time, RMS within {} mm):",
        fidelity::FALL_TIME_TOLERANCE_S,
        fidelity::RMS_TOLERANCE_M * 1e3
    );
    for (label, wall, f) in &summary {
        println!(
            "  {label:<18} {:<9} max RMS difference {:.2} mm, {wall:.1} s wall{}",
            if f.same() { "same" } else { "different" },
            f.max_rms_difference * 1e3,
            if f.fall_mismatches.is_empty() {
                String::new()
            } else {
                format!("; {}", f.fall_mismatches.join("; "))
            }
        );
    }
    println!("wrote {}/sweep.csv", out.display());
    Ok(())
}

fn bench(
    steps: u64,
    dts: &[f64],
    iterations: Option<usize>,
    pgs: Option<usize>,
    joints: JointModel,
) -> Result<(), String> {
    use littledog::env::{CrawlEnv, EnvOptions};
    println!("{} joints", joints.name());
    println!(
        "{:>8} {:>6} {:>4} {:>12} {:>10}{}",
        "dt_ms",
        "iters",
        "pgs",
        "steps/s",
        "sim_s/s",
        Split::HEADER
    );
    for &dt in dts {
        let mut opts = EnvOptions::default();
        opts.sim.physics_dt = dt;
        opts.sim.joints = joints;
        if let Some(n) = iterations {
            opts.sim.solver_iterations = n;
        }
        if let Some(n) = pgs {
            opts.sim.pgs_iterations = n;
        }
        let mut env = CrawlEnv::new(opts).map_err(|e| e.to_string())?;
        env.reset(Some(0)).map_err(|e| e.to_string())?;
        // A running gait, not the home pose.
        let action = bench_action;
        for k in 0..100 {
            if env.done() {
                env.reset(None).map_err(|e| e.to_string())?;
            }
            env.step(&action(k)).map_err(|e| e.to_string())?;
        }
        let split = Split::start(&mut env);
        let started = std::time::Instant::now();
        for k in 0..steps {
            if env.done() {
                env.reset(None).map_err(|e| e.to_string())?;
            }
            env.step(&action(k)).map_err(|e| e.to_string())?;
        }
        let wall = started.elapsed().as_secs_f64();
        println!(
            "{:>8} {:>6} {:>4} {:>12.0} {:>10.2}{}",
            dt * 1e3,
            opts.sim.solver_iterations,
            opts.sim.pgs_iterations,
            steps as f64 / wall,
            steps as f64 * opts.sim.control_dt / wall,
            split.row(&env, wall)
        );
    }
    println!(
        "(one hybrid Crawl-v0 environment on one thread{})",
        Split::NOTE
    );
    Ok(())
}

/// The share of a bench's wall time in physics, IK and the rest: columns only in a build with
/// the crate feature `profile` (`cargo run --release --features profile -- bench`), whose
/// step times its phases; the product's step reads no clock.
struct Split;

impl Split {
    #[cfg(feature = "profile")]
    const HEADER: &str = "   physics      ik    rest";
    #[cfg(not(feature = "profile"))]
    const HEADER: &str = "";
    #[cfg(feature = "profile")]
    const NOTE: &str = "; 'rest' includes resets, gait, reward, readout";
    #[cfg(not(feature = "profile"))]
    const NOTE: &str = "; build with --features profile for the physics/IK split";

    fn start(env: &mut littledog::env::CrawlEnv) -> Split {
        #[cfg(feature = "profile")]
        env.reset_timings();
        let _ = env;
        Split
    }

    #[cfg(feature = "profile")]
    fn row(&self, env: &littledog::env::CrawlEnv, wall: f64) -> String {
        let t = env.timings();
        let rest = wall - t.physics - t.controller;
        format!(
            " {:>8.1}% {:>6.1}% {:>6.1}%",
            100.0 * t.physics / wall,
            100.0 * t.controller / wall,
            100.0 * rest / wall
        )
    }

    #[cfg(not(feature = "profile"))]
    fn row(&self, _env: &littledog::env::CrawlEnv, _wall: f64) -> String {
        String::new()
    }
}

/// A running gait's action for step `k`: a forward COM push and a forward-up swing.
fn bench_action(k: u64) -> [f64; 6] {
    let p = (k as f64 * 0.05).sin();
    [0.4, 0.1 * p, 0.0, 0.5, 0.0, 0.3 * p]
}

/// Batched steps per second on one thread and on `threads`, and beside them the machine's
/// ceiling: the same environments split over `threads` threads that step on without waiting
/// for each other (a batch must wait for its slowest thread at every step). Measured in
/// `rounds` interleaved rounds of `steps` environment steps each (so a change in the
/// machine's load hits all three); medians are printed.
fn bench_batch(steps: u64, n: usize, threads: usize, rounds: usize) -> Result<(), String> {
    use littledog::env::{AutoReset, CrawlBatch, CrawlEnv, EnvOptions};
    let err = |e: littledog::Error| e.to_string();
    let make = |t: usize| -> Result<CrawlBatch, String> {
        let mut b = CrawlBatch::new(n, EnvOptions::default(), AutoReset::NextStep, Some(2000), t)
            .map_err(err)?;
        let seeds: Vec<Option<u64>> = (0..n as u64).map(Some).collect();
        b.reset(&seeds).map_err(err)?;
        Ok(b)
    };
    let (mut one, mut many) = (make(1)?, make(threads)?);
    let mut free: Vec<CrawlEnv> = (0..n as u64)
        .map(|i| {
            let mut e = CrawlEnv::new(EnvOptions::default())?;
            e.reset(Some(i))?;
            Ok(e)
        })
        .collect::<Result<_, littledog::Error>>()
        .map_err(err)?;
    let calls = (steps / n as u64).max(1);
    let mut k = 0u64;
    let mut rate = |b: &mut CrawlBatch, calls: u64| -> Result<f64, String> {
        let started = std::time::Instant::now();
        for _ in 0..calls {
            k += 1;
            let a: Vec<f64> = (0..n).flat_map(|_| bench_action(k)).collect();
            b.step(&a).map_err(err)?;
        }
        Ok((calls * n as u64) as f64 / started.elapsed().as_secs_f64())
    };
    let mut free_rate = |calls: u64| -> Result<f64, String> {
        let started = std::time::Instant::now();
        let results: Vec<Result<(), littledog::Error>> = std::thread::scope(|scope| {
            let handles: Vec<_> = free
                .chunks_mut(n.div_ceil(threads))
                .map(|part| {
                    scope.spawn(move || {
                        for k in 0..calls {
                            for e in part.iter_mut() {
                                if e.done() {
                                    e.reset(None)?;
                                }
                                e.step(&bench_action(k))?;
                            }
                        }
                        Ok(())
                    })
                })
                .collect();
            handles
                .into_iter()
                .map(|h| h.join().expect("benchmark thread panicked"))
                .collect()
        });
        results
            .into_iter()
            .collect::<Result<Vec<()>, _>>()
            .map_err(err)?;
        Ok((calls * n as u64) as f64 / started.elapsed().as_secs_f64())
    };
    rate(&mut one, 10)?;
    rate(&mut many, 10)?;
    let (mut r1, mut rn, mut rf) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..rounds.max(1) {
        r1.push(rate(&mut one, calls)?);
        rn.push(rate(&mut many, calls)?);
        rf.push(free_rate(calls)?);
    }
    let ratio = |v: &[f64]| -> Vec<f64> { v.iter().zip(&r1).map(|(a, b)| a / b).collect() };
    let median = |v: &[f64]| {
        let mut v = v.to_vec();
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let listed = |v: &[f64]| {
        v.iter()
            .map(|r| format!("{r:.2}"))
            .collect::<Vec<_>>()
            .join(" ")
    };
    let (batch, ceiling) = (ratio(&rn), ratio(&rf));
    println!(
        "batch of {n} at the default physics (medians of {} interleaved rounds):",
        r1.len()
    );
    println!(
        "  1 thread                      {:8.0} steps/s",
        median(&r1)
    );
    println!(
        "  {threads} threads                     {:8.0} steps/s  {:.2}x  (rounds: {})",
        median(&rn),
        median(&batch),
        listed(&batch)
    );
    println!(
        "  {threads} threads, no per-step wait   {:8.0} steps/s  {:.2}x  (rounds: {}; the ceiling)",
        median(&rf),
        median(&ceiling),
        listed(&ceiling)
    );
    Ok(())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Urdf { out } => {
            let text = littledog::urdf::to_urdf(&Model::littledog());
            match out {
                Some(path) => std::fs::write(&path, text)
                    .map(|_| eprintln!("wrote {}", path.display()))
                    .map_err(|e| format!("cannot write {}: {e}", path.display())),
                None => {
                    print!("{text}");
                    Ok(())
                }
            }
        }
        Command::Step {
            controller,
            com_velocity,
        } => step(controller, &com_velocity),
        Command::Bench {
            steps,
            dt,
            solver_iterations,
            pgs_iterations,
            joints,
            num_envs,
            threads,
            rounds,
        } => bench(steps, &dt, solver_iterations, pgs_iterations, joints).and_then(|()| {
            let threads = threads.unwrap_or_else(|| {
                std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
            });
            if num_envs == 0 {
                Ok(())
            } else {
                bench_batch(steps, num_envs, threads, rounds)
            }
        }),
        Command::Cases(args) => cases(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
