//! The paper's four simulated test cases (§V-A), run with each of its three controllers and
//! measured: [`plan`] defines the references, [`run`] runs and measures one case with one
//! controller, [`table`] runs them all and writes the table and time series, [`fidelity`]
//! compares a table with a reference one.

pub mod fidelity;
pub mod plan;
pub mod run;
pub mod table;
pub mod trajectory;

pub use plan::{Case, CaseParameters};
pub use run::{run_case, FallCriteria, Metrics, RunOptions, RunResult};
