//! # littledog
//!
//! The core of the littledog project, in plain Rust: the LittleDog point-foot quadruped's
//! model ([`model`]), its kinematics ([`leg`], [`com`], [`kinematics`], [`leg_ik`]), the
//! whole-body Jacobians of the paper "Inverse Kinematics for a Point-Foot Quadruped Robot with
//! Dynamic Redundancy Resolution" ([`whole_body`], eqs. (8)–(16)), and its
//! three controllers ([`controller`], eqs. (1)–(3), (17), (18)), and the rapier3d simulation
//! ([`sim`]). On top of them: the crawl gait and its reference crawl ([`gait`]), the terrain
//! boards ([`terrain`]), the Gymnasium-style environments ([`env`](mod@env)), the paper's test cases
//! ([`cases`]) and rendering ([`render`]). [`urdf`] exports the model for other rigid-body
//! libraries.
//!
//! Conventions (public API): SI units; world z up; body frame x forward, y left; joints
//! leg-major FL, FR, HL, HR, each (hip_roll, hip_pitch, knee), index `3 * leg + joint`;
//! quaternions (w, x, y, z) at every boundary that takes them as numbers.

pub mod cases;
pub mod com;
pub mod controller;
pub mod env;
pub mod error;
pub mod gait;
pub mod kinematics;
pub mod leg;
pub mod leg_ik;
pub mod model;
pub mod names;
pub mod pinv;
pub mod render;
pub mod sim;
pub mod stance;
pub mod support;
pub mod terrain;
pub mod urdf;
pub mod whole_body;

pub use controller::{
    Controller, ControllerKind, ControllerOptions, MeasuredState, Solution, SwingTarget,
    TaskCommand,
};
pub use error::Error;
pub use kinematics::Kinematics;
pub use model::{JointVector, Leg, Model, NUM_JOINTS};
pub use stance::StanceSet;
pub use whole_body::{whole_body_jacobians, WholeBodyJacobians};
