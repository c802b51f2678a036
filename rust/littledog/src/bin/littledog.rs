//! The `littledog` command line: model export and controller inspection.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use littledog::controller::{ControllerKind, ControllerOptions, MeasuredState, TaskCommand};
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
        controller: String,
        /// Commanded COM velocity vx,vy,vz in m/s (world frame).
        #[arg(
            long,
            default_value = "0.05,0,0",
            value_delimiter = ',',
            allow_negative_numbers = true
        )]
        com_velocity: Vec<f64>,
    },
}

fn step(controller: &str, vel: &[f64]) -> Result<(), String> {
    if vel.len() != 3 || vel.iter().any(|v| !v.is_finite()) {
        return Err(format!(
            "--com-velocity needs three finite numbers vx,vy,vz, got {vel:?}"
        ));
    }
    let model = Model::littledog();
    let kind = ControllerKind::from_name(controller).map_err(|e| e.to_string())?;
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
        } => step(&controller, &com_velocity),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
