//! Physics simulation of LittleDog with rapier3d: the only module that touches the physics
//! engine. [`Simulation`] steps the world at the control rate and reads out a [`SimState`].

mod command;
mod convert;
mod foot_slip;
mod ground;
mod options;
mod state;
mod variation;
mod world;

pub use command::JointCommand;
pub use options::{JointModel, MassMatrixUpdate, SimOptions};
pub use state::{SimState, CONTACT_FORCE_THRESHOLD};
pub use variation::PhysicsVariation;
pub use world::Simulation;
