//! The crawl environments in plain Rust: [`CrawlEnv`] (one robot), [`CrawlBatch`] (many, stepped
//! together on threads the batch owns), the observation layout, the reward and the options; the
//! gait and its reference crawl are [`crate::gait`]'s. The Python package wraps these as
//! `littledog/Crawl-v1` and `littledog/JointCrawl-v1` (and their variants).

pub mod batch;
pub mod crawl;
pub mod info;
pub mod observation;
pub mod options;
pub mod perception;
mod profile;
pub mod randomization;
mod reward;
mod workers;

pub use crate::gait::{GaitOptions, GaitScheduler, Phase, SwingEnd};
pub use batch::{AutoReset, BatchStep, CrawlBatch};
pub use crawl::{CrawlEnv, StepOutcome};
pub use info::StepInfo;
pub use observation::{obs_dim, OBS_BOUND, OBS_DIM};
pub use options::{ActionMode, ActionScale, EnvOptions, RewardWeights};
pub use perception::PERCEPTION_DIM;
#[cfg(feature = "profile")]
pub use profile::StepTimings;
pub use randomization::RandomizationOptions;
pub use reward::RewardTerms;
