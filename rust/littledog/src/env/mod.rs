//! The crawl environments in plain Rust: [`CrawlEnv`] (one robot), [`CrawlBatch`] (many, stepped
//! together on threads the batch owns), the gait scheduler, the observation layout and the
//! options. The Python package wraps these as `littledog/Crawl-v0` and `littledog/JointCrawl-v0`.

pub mod batch;
pub mod com_height;
pub mod crawl;
pub mod foothold;
pub mod gait;
pub mod info;
pub mod observation;
pub mod options;
pub mod perception;
mod profile;
pub mod push;
pub mod randomization;
pub mod swing_path;
mod workers;

pub use batch::{AutoReset, BatchStep, CrawlBatch};
pub use crawl::{CrawlEnv, RewardTerms, StepOutcome};
pub use gait::{GaitOptions, GaitScheduler, Phase, SwingEnd};
pub use info::StepInfo;
pub use observation::{obs_dim, OBS_BOUND, OBS_DIM};
pub use options::{ActionMode, ActionScale, EnvOptions, RewardWeights};
pub use perception::PERCEPTION_DIM;
#[cfg(feature = "profile")]
pub use profile::StepTimings;
pub use randomization::RandomizationOptions;
