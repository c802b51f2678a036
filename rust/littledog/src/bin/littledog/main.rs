//! The `littledog` command line: model export and controller inspection.

mod bench;
mod cases;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use littledog::controller::{ControllerKind, ControllerOptions, MeasuredState, TaskCommand};
use littledog::sim::{JointModel, MassMatrixUpdate, SimOptions};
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
        /// Physics time steps to measure, s (comma-separated; default the simulation's, 5 ms).
        #[arg(long, value_delimiter = ',', default_value = "0.005")]
        dt: Vec<f64>,
        /// rapier solver iterations, substeps per physics step (default: the simulation's, 5).
        #[arg(long)]
        solver_iterations: Option<usize>,
        /// PGS sweeps inside each solver iteration (default: the simulation's).
        #[arg(long)]
        pgs_iterations: Option<usize>,
        /// Leg joint model: multibody (default) or impulse.
        #[arg(long, default_value = "multibody")]
        joints: JointModel,
        /// How often the mass matrix is rebuilt: once per physics `step` (default) or per
        /// `substep`.
        #[arg(long, default_value = "step")]
        mass_matrix: MassMatrixUpdate,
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
    Cases(cases::CasesArgs),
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
        stance_descent: [0.0; 4],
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
            mass_matrix,
            num_envs,
            threads,
            rounds,
        } => {
            let defaults = SimOptions::default();
            let sim = SimOptions {
                solver_iterations: solver_iterations.unwrap_or(defaults.solver_iterations),
                pgs_iterations: pgs_iterations.unwrap_or(defaults.pgs_iterations),
                joints,
                mass_matrix,
                ..defaults
            };
            bench::step_table(steps, &dt, &sim).and_then(|()| {
                let threads = threads.unwrap_or_else(|| {
                    std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
                });
                if num_envs == 0 {
                    Ok(())
                } else {
                    bench::batch_table(steps, num_envs, threads, rounds)
                }
            })
        }
        Command::Cases(args) => cases::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
