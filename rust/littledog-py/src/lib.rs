//! `littledog._core`: thin pyo3 bindings of the littledog core crate. This crate only
//! converts (array-likes in, fresh numpy arrays out) and maps errors (a core
//! [`littledog::Error::Invalid`] and every malformed argument becomes `InvalidArgument`, a
//! `ValueError` naming the argument); all behaviour lives in the core crate.

mod args;
mod controller;
mod convert;
mod env;
mod robot;

use pyo3::prelude::*;

/// The compiled core of the littledog package.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<robot::Robot>()?;
    m.add_class::<controller::PyController>()?;
    m.add_class::<env::PyCrawlEnv>()?;
    m.add_class::<env::PyCrawlBatch>()?;
    m.add_function(wrap_pyfunction!(robot::whole_body_jacobians, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add(
        "InvalidArgument",
        m.py().get_type::<convert::InvalidArgument>(),
    )?;
    m.add("ENV_DEFAULTS", args::env_defaults(m.py())?)?;
    m.add("GROUP_DEFAULTS", args::group_defaults(m.py())?)?;
    m.add(
        "RANDOMIZATION_DEFAULTS",
        args::randomization_defaults(m.py())?,
    )?;
    m.add("REWARD_TERMS", littledog::env::RewardTerms::NAMES)?;
    m.add("INFO_KEYS", littledog::env::StepInfo::NAMES)?;
    m.add("PROFILE", cfg!(feature = "profile"))?;
    m.add("OBS_DIM", littledog::env::OBS_DIM)?;
    m.add("PERCEPTION_DIM", littledog::env::PERCEPTION_DIM)?;
    m.add("OBS_BOUND", f64::from(littledog::env::OBS_BOUND))?;
    m.add("FOOTHOLD_PATCH", littledog::gait::foothold::FOOTHOLD_PATCH)?;
    m.add("FOOTHOLD_LEVEL", littledog::gait::foothold::FOOTHOLD_LEVEL)?;
    m.add(
        "CONTROLLERS",
        littledog::controller::ControllerKind::ALL.map(|k| k.name()),
    )?;
    m.add(
        "TERRAINS",
        littledog::terrain::TerrainKind::ALL.map(|k| k.name()),
    )?;
    Ok(())
}
