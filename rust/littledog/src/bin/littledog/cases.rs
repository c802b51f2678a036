//! `littledog cases`: the paper's four cases with the three controllers (the table, its CSV
//! and series), and the physics-settings sweep judged against the first setting.

use std::path::PathBuf;

use clap::Args;
use littledog::cases::Conditions;
use littledog::sim::{JointModel, MassMatrixUpdate};
use littledog::Model;

/// Arguments of `littledog cases`.
#[derive(Args)]
pub struct CasesArgs {
    /// Output folder.
    #[arg(long, default_value = "out/cases")]
    out: PathBuf,
    /// Physics time step, s (default: the simulation's, 0.005).
    #[arg(long)]
    dt: Option<f64>,
    /// Also run the table at each of these settings and write DIR/sweep.csv, comparing each
    /// with the first: comma-separated DT[:ITERATIONS[:PGS[:MASS_MATRIX]]] (physics step in
    /// s, solver iterations, PGS sweeps, `step` or `substep`; missing parts are this run's),
    /// e.g. 0.0005:4:1:substep,0.001:4:1,0.001:1:4.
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
    /// The conditions: `hardware` (default: LittleDog's servo gains, the robustness protocol)
    /// or `paper` (near-ideal servos, the paper's protocol: one traversal per case).
    #[arg(long, default_value = "hardware")]
    conditions: Conditions,
    /// Then the paper's second experiment: play this run's hybrid servo commands back
    /// feed-forward on LittleDog's hardware servos, at each `--replay-friction`, beside the three
    /// feedback controllers there, all with this run's protocol; writes
    /// DIR/replay_friction_F/ (run it with `--conditions paper`).
    #[arg(long)]
    replay: bool,
    /// Foot-ground friction coefficients of the replay (default: the model's 1.0, and 0.3 for
    /// the slipping the paper describes on the real robot; project choice: at 0.5 the stance
    /// feet slip no farther than at 1.0, at 0.3 the feedback controllers' slip 2.5× as far).
    #[arg(long, value_delimiter = ',', default_value = "1.0,0.3")]
    replay_friction: Vec<f64>,
    /// Multiply the conditions' servo gains kp and kd by this factor (default 1), to study how
    /// servo stiffness changes the table.
    #[arg(long, default_value_t = 1.0)]
    servo_scale: f64,
    /// Leg joint model: multibody (default) or impulse.
    #[arg(long, default_value = "multibody")]
    joints: JointModel,
    /// How often the mass matrix is rebuilt: once per physics `step` (default) or per
    /// `substep`.
    #[arg(long, default_value = "step")]
    mass_matrix: MassMatrixUpdate,
    /// The whole-body controllers solve over the joint motions that keep the stance feet in
    /// place (`ControllerOptions::consistent_motions`; default off, the paper's formulation).
    #[arg(long)]
    consistent_motions: bool,
}

/// One setting of `cases --sweep`.
#[derive(Clone, Copy, Debug)]
struct SweepPoint {
    dt: f64,
    iterations: Option<usize>,
    pgs: Option<usize>,
    mass_matrix: Option<MassMatrixUpdate>,
}

fn parse_sweep_point(s: &str) -> Result<SweepPoint, String> {
    let parts: Vec<&str> = s.split(':').collect();
    let bad = || format!("expected DT[:ITERATIONS[:PGS[:MASS_MATRIX]]], got {s:?}");
    if parts.is_empty() || parts.len() > 4 {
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
        mass_matrix: parts
            .get(3)
            .map(|p| p.parse::<MassMatrixUpdate>().map_err(|e| e.to_string()))
            .transpose()?,
    })
}

pub fn run(args: CasesArgs) -> Result<(), String> {
    use littledog::cases::{table, RunOptions};
    let (out, sweep, threads) = (args.out.as_path(), &args.sweep, args.threads);
    let (mut model, mut opts) = args
        .conditions
        .apply(&Model::littledog(), &RunOptions::default());
    for k in 0..3 {
        model.servo.kp[k] *= args.servo_scale;
        model.servo.kd[k] *= args.servo_scale;
    }
    model.validate().map_err(|e| e.to_string())?;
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
    opts.sim.mass_matrix = args.mass_matrix;
    opts.controller.consistent_motions = args.consistent_motions;
    opts.sim.validate().map_err(|e| e.to_string())?;
    opts.controller.validate().map_err(|e| e.to_string())?;
    if args.replay {
        // Every replay friction is checked before anything runs or is written.
        for &f in &args.replay_friction {
            let mut o = opts.sim;
            o.friction = Some(f);
            o.validate().map_err(|e| e.to_string())?;
        }
    }
    let started = std::time::Instant::now();
    let results = table::run_all(&model, &opts, threads).map_err(|e| e.to_string())?;
    println!(
        "The paper's four cases, {} conditions (servo kp {:?} N·m/rad), {} joints, physics dt {} ms, {} solver iterations x {} PGS sweeps, mass matrix once per {}, control {} Hz ({:.1} s wall):",
        args.conditions.name(),
        model.servo.kp,
        opts.sim.joints.name(),
        opts.sim.physics_dt * 1e3,
        opts.sim.solver_iterations,
        opts.sim.pgs_iterations,
        opts.sim.mass_matrix.name(),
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
    if args.replay {
        replay_tables(&results, &opts, &args.replay_friction, threads, out)?;
    }
    Ok(())
}

/// `cases --replay`: the hybrid's recorded commands played back on the hardware servos beside
/// the feedback controllers there, at each friction, with the recording's protocol.
fn replay_tables(
    recorded: &[littledog::cases::RunResult],
    opts: &littledog::cases::RunOptions,
    frictions: &[f64],
    threads: usize,
    out: &std::path::Path,
) -> Result<(), String> {
    use littledog::cases::table;
    use littledog::controller::ControllerKind;
    // The hardware's servos; the recording's protocol and physics (`run` checked every
    // friction before anything ran).
    let (hardware, _) = Conditions::Hardware.apply(&Model::littledog(), opts);
    for &friction in frictions {
        let mut o = *opts;
        o.sim.friction = Some(friction);
        let mut results = table::run_all(&hardware, &o, threads).map_err(|e| e.to_string())?;
        results.extend(
            table::replay_all(&hardware, &o, recorded, ControllerKind::Hybrid, threads)
                .map_err(|e| e.to_string())?,
        );
        results.sort_by_key(|r| r.case.number());
        let dir = out.join(format!("replay_friction_{friction}"));
        println!(
            "\nThe hybrid's commands played back feed-forward on the hardware servos (kp {:?} N·m/rad), friction {friction}, beside the feedback controllers there:",
            hardware.servo.kp
        );
        print!("{}", table::format_table(&results));
        table::write(&dir, &results).map_err(|e| e.to_string())?;
        println!(
            "wrote {}/cases.csv and {}/series/",
            dir.display(),
            dir.display()
        );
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
    let mut header: Vec<String> = [
        "physics_dt_s",
        "solver_iterations",
        "pgs_iterations",
        "mass_matrix",
    ]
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
        o.sim.mass_matrix = point.mass_matrix.unwrap_or(o.sim.mass_matrix);
        o.sim.validate().map_err(|e| e.to_string())?;
        let label = format!(
            "{} ms x {} x {} {}",
            o.sim.physics_dt * 1e3,
            o.sim.solver_iterations,
            o.sim.pgs_iterations,
            o.sim.mass_matrix.name()
        );
        let started = std::time::Instant::now();
        let results = table::run_all(model, &o, threads).map_err(|e| e.to_string())?;
        let wall = started.elapsed().as_secs_f64();
        println!(
            "\n{label} (physics dt, solver iterations, PGS sweeps, mass matrix; {wall:.1} s wall):"
        );
        print!("{}", table::format_table(&results));
        for r in &results {
            let mut row = vec![
                o.sim.physics_dt.to_string(),
                o.sim.solver_iterations.to_string(),
                o.sim.pgs_iterations.to_string(),
                o.sim.mass_matrix.name().to_string(),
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
            "  {label:<26} {:<9} max RMS difference {:.2} mm, {wall:.1} s wall{}",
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
