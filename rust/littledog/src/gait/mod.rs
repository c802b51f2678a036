//! The crawl gait: its options ([`GaitOptions`]), the scheduler that decides which foot swings
//! and when ([`GaitScheduler`]), and the reference crawl the task actions add to
//! ([`ReferenceCrawl`]) with the parts it is made of: footholds and the reach box
//! ([`foothold`]), the timed swing path ([`swing_path`]), the COM guard ([`com_guard`]), the
//! extrapolated COM ([`capture_point`]), the COM height ([`com_height`]) and push ([`push`]),
//! and the servos' load compensation ([`load_compensation`]).
//!
//! The crawl environment ([`crate::env`]) drives them; nothing here depends on it.

pub mod capture_point;
pub mod com_guard;
pub mod com_height;
pub mod foothold;
pub mod load_compensation;
mod options;
pub mod push;
pub mod reference;
mod scheduler;
pub mod swing_path;

pub use options::{
    ComGuard, ComPush, GaitOptions, LiftGate, ReferenceCom, ReferenceSwing, TouchdownSearch,
};
pub use reference::{ReferenceCrawl, Situation};
pub use scheduler::{
    GaitScheduler, Phase, SwingEnd, CRAWL_ORDER, PLACING_GAIN, PLACING_SINK, TOUCHDOWN_SEARCH_S,
};
