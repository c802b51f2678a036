//! The paper's four simulated test cases (§V-A), run with each of its three controllers and
//! measured: [`plan`] defines the references, [`run`] runs and measures one case with one
//! controller, [`table`] runs them all and writes the table and time series, [`fidelity`]
//! compares a table with a reference one, [`conditions`] sets the servos and protocol of the
//! paper's table and of the robustness table.

pub mod conditions;
pub mod fidelity;
pub mod plan;
pub mod run;
pub mod table;
pub mod trajectory;

pub use conditions::Conditions;
pub use plan::{Case, CaseParameters};
pub use run::{replay_case, run_case, FallCause, FallCriteria, Metrics, RunOptions, RunResult};
