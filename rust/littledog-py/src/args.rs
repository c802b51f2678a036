//! The Python environments' arguments: one table from each keyword the binding takes to the
//! core option it sets, with the core's defaults (`ENV_DEFAULTS`, which the Python signatures
//! read). Only types are checked here; every range is the core's (`EnvOptions::validate`,
//! `RenderOptions::validate`), and its errors name the Python argument.

use littledog::controller::ControllerKind;
use littledog::env::{ActionMode, EnvOptions, RandomizationOptions};
use littledog::model::Model;
use littledog::render::RenderOptions;
use littledog::sim::MassMatrixUpdate;
use littledog::terrain::TerrainKind;
use littledog::Error;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict};

use crate::convert::to_py;

/// Everything the keywords configure.
pub struct EnvArgs {
    pub options: EnvOptions,
    pub render: RenderOptions,
}

fn invalid(name: &str, reason: impl Into<String>) -> PyErr {
    to_py(Error::invalid(name, reason))
}

/// A real number (int, float, numpy scalars; not a bool).
fn real(name: &str, v: &Bound<'_, PyAny>) -> PyResult<f64> {
    let x = (!v.is_instance_of::<PyBool>())
        .then(|| v.extract::<f64>().ok())
        .flatten();
    x.ok_or_else(|| invalid(name, format!("must be a real number, got {v}")))
}

/// A real number, or None.
fn optional_real(name: &str, v: &Bound<'_, PyAny>) -> PyResult<Option<f64>> {
    if v.is_none() {
        Ok(None)
    } else {
        real(name, v).map(Some)
    }
}

/// A non-negative int (numpy ints included; not a bool).
fn count(name: &str, v: &Bound<'_, PyAny>) -> PyResult<u64> {
    if v.is_instance_of::<PyBool>() || !v.hasattr("__index__")? {
        return Err(invalid(name, format!("must be an int, got {v}")));
    }
    v.extract::<u64>()
        .map_err(|_| invalid(name, format!("must be an int >= 0, got {v}")))
}

/// A bool (numpy bools included; not an int).
fn flag(name: &str, v: &Bound<'_, PyAny>) -> PyResult<bool> {
    v.extract::<bool>()
        .map_err(|_| invalid(name, format!("must be a bool, got {v}")))
}

/// `N` real numbers (a list, tuple or array of them); `what` names the shape in the error.
fn reals<const N: usize>(name: &str, v: &Bound<'_, PyAny>, what: &str) -> PyResult<[f64; N]> {
    let wrong = || invalid(name, format!("must be {what}, got {v}"));
    let items: Vec<Bound<'_, PyAny>> = v
        .try_iter()
        .and_then(|it| it.collect())
        .map_err(|_| wrong())?;
    if items.len() != N {
        return Err(wrong());
    }
    let mut out = [0.0; N];
    for (o, x) in out.iter_mut().zip(&items) {
        *o = real(name, x)?;
    }
    Ok(out)
}

/// A (lo, hi) pair of real numbers, or None.
fn range(name: &str, v: &Bound<'_, PyAny>) -> PyResult<Option<(f64, f64)>> {
    if v.is_none() {
        return Ok(None);
    }
    let [lo, hi] = reals::<2>(name, v, "a (lo, hi) pair or None")?;
    Ok(Some((lo, hi)))
}

/// `domain_randomization`: False (none), True (the full set) or a dict of the full set's
/// parts to change (`None` or 0 turns a part off).
fn randomization(v: &Bound<'_, PyAny>) -> PyResult<RandomizationOptions> {
    let name = "domain_randomization";
    if let Ok(on) = v.extract::<bool>() {
        return Ok(if on {
            RandomizationOptions::full()
        } else {
            RandomizationOptions::off()
        });
    }
    let dict = v
        .cast::<PyDict>()
        .map_err(|_| invalid(name, format!("must be a bool or a dict, got {v}")))?;
    let mut r = RandomizationOptions::full();
    for (k, v) in dict.iter() {
        let key = text(name, &k)?;
        let full = format!("{name}.{key}");
        let n = full.as_str();
        let amount = |v: &Bound<'_, PyAny>| -> PyResult<f64> {
            if v.is_none() {
                Ok(0.0)
            } else {
                real(n, v)
            }
        };
        match key.as_str() {
            "friction" => r.friction = range(n, &v)?,
            "body_mass_scale" => r.body_mass_scale = range(n, &v)?,
            "body_com_offset" => r.body_com_offset = amount(&v)?,
            "servo_gain_scale" => r.servo_gain_scale = range(n, &v)?,
            "action_latency" => r.action_latency = flag(n, &v)?,
            "observation_noise" => r.observation_noise = amount(&v)?,
            "push_impulse" => r.push_impulse = amount(&v)?,
            "push_interval" => {
                r.push_interval =
                    range(n, &v)?.ok_or_else(|| invalid(n, "must be a (lo, hi) pair"))?
            }
            other => {
                return Err(invalid(
                    name,
                    format!(
                        "unknown part {other:?}; expected friction, body_mass_scale, \
                         body_com_offset, servo_gain_scale, action_latency, observation_noise, \
                         push_impulse or push_interval"
                    ),
                ))
            }
        }
    }
    Ok(r)
}

/// The full set of domain randomisation as a dict (`RANDOMIZATION_DEFAULTS`).
pub fn randomization_defaults(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let r = RandomizationOptions::full();
    let d = PyDict::new(py);
    d.set_item("friction", r.friction)?;
    d.set_item("body_mass_scale", r.body_mass_scale)?;
    d.set_item("body_com_offset", r.body_com_offset)?;
    d.set_item("servo_gain_scale", r.servo_gain_scale)?;
    d.set_item("action_latency", r.action_latency)?;
    d.set_item("observation_noise", r.observation_noise)?;
    d.set_item("push_impulse", r.push_impulse)?;
    d.set_item("push_interval", r.push_interval)?;
    Ok(d)
}

fn text(name: &str, v: &Bound<'_, PyAny>) -> PyResult<String> {
    v.extract::<String>()
        .map_err(|_| invalid(name, format!("must be a str, got {v}")))
}

/// The gait options whose Python name is the core's without its `gait.` prefix.
const SAME_NAME_IN_GAIT: [&str; 12] = [
    "gait.swing_reach",
    "gait.swing_stride",
    "gait.foothold_search",
    "gait.swing_widening",
    "gait.swing_lengthening",
    "gait.swing_duration",
    "gait.com_height",
    "gait.stance_placing",
    "gait.com_speed",
    "gait.load_compensation",
    "gait.com_speed_waits",
    "gait.com_speed_lead",
];

/// A core error with the option named as the Python argument that sets it: the core's names
/// are the Python ones but for `control_dt` (Python gives the control rate), the gait's
/// `shift_s`, `lift_height`, `lift_margin`, `lift_wait_s`, `com_margin`, `touchdown_speed` and
/// `touchdown_force` (Python's `shift_duration`, `swing_lift_height`, `swing_lift_margin`,
/// `swing_lift_wait`, `com_guard_margin`, `swing_touchdown_speed`, `swing_touchdown_force`),
/// the gait's [`SAME_NAME_IN_GAIT`] (Python's without `gait.`), the action scales
/// `scale.com_velocity` and `scale.swing_velocity` (`com_velocity_scale`,
/// `swing_velocity_scale`) and the render options' `render.` prefix.
fn renamed(e: Error) -> PyErr {
    match e {
        Error::Invalid { what, reason } if what == "control_dt" => to_py(Error::invalid(
            "control_hz",
            format!("1/control_hz {reason}"),
        )),
        Error::Invalid { what, reason } if what == "gait.shift_s" => {
            to_py(Error::invalid("shift_duration", reason))
        }
        Error::Invalid { what, reason } if what == "gait.lift_height" => {
            to_py(Error::invalid("swing_lift_height", reason))
        }
        Error::Invalid { what, reason } if what == "gait.lift_margin" => {
            to_py(Error::invalid("swing_lift_margin", reason))
        }
        Error::Invalid { what, reason } if what == "gait.lift_wait_s" => {
            to_py(Error::invalid("swing_lift_wait", reason))
        }
        Error::Invalid { what, reason } if what == "gait.com_margin" => {
            to_py(Error::invalid("com_guard_margin", reason))
        }
        Error::Invalid { what, reason } if what == "scale.com_velocity" => {
            to_py(Error::invalid("com_velocity_scale", reason))
        }
        Error::Invalid { what, reason } if what == "scale.swing_velocity" => {
            to_py(Error::invalid("swing_velocity_scale", reason))
        }
        Error::Invalid { what, reason } if SAME_NAME_IN_GAIT.contains(&what.as_str()) => {
            to_py(Error::invalid(&what["gait.".len()..], reason))
        }
        Error::Invalid { what, reason } if what == "gait.touchdown_speed" => {
            to_py(Error::invalid("swing_touchdown_speed", reason))
        }
        Error::Invalid { what, reason } if what == "gait.touchdown_force" => {
            to_py(Error::invalid("swing_touchdown_force", reason))
        }
        Error::Invalid { what, reason } if what.starts_with("render.") => {
            to_py(Error::invalid(&what["render.".len()..], reason))
        }
        other => to_py(other),
    }
}

impl EnvArgs {
    /// Parses the keywords (`kwargs` may omit any; `render` whether `width`/`height` are
    /// accepted). Unknown keywords, wrong types and out-of-range values raise
    /// `littledog.InvalidArgument` naming the argument.
    pub fn parse(kwargs: Option<&Bound<'_, PyDict>>, render: bool) -> PyResult<EnvArgs> {
        let mut o = EnvOptions::default();
        let mut r = RenderOptions::default();
        let mut task = true;
        let mut controller = None;
        if let Some(kwargs) = kwargs {
            for (k, v) in kwargs.iter() {
                let key = text("keyword", &k)?;
                let name = key.as_str();
                match name {
                    "mode" => {
                        task = match text(name, &v)?.as_str() {
                            "task" => true,
                            "joint" => false,
                            m => {
                                return Err(invalid(
                                    name,
                                    format!("must be 'task' or 'joint', got {m:?}"),
                                ))
                            }
                        }
                    }
                    "controller" => {
                        let c = text(name, &v)?;
                        controller = Some(c.parse::<ControllerKind>().map_err(to_py)?);
                    }
                    "control_hz" => {
                        let hz = real(name, &v)?;
                        if !(hz.is_finite() && hz > 0.0) {
                            return Err(invalid(name, format!("must be finite and > 0, got {hz}")));
                        }
                        o.sim.control_dt = 1.0 / hz;
                    }
                    "physics_dt" => o.sim.physics_dt = real(name, &v)?,
                    "solver_iterations" => {
                        o.sim.solver_iterations = count(name, &v)?.try_into().unwrap_or(usize::MAX)
                    }
                    "pgs_iterations" => {
                        o.sim.pgs_iterations = count(name, &v)?.try_into().unwrap_or(usize::MAX)
                    }
                    "mass_matrix" => {
                        o.sim.mass_matrix =
                            text(name, &v)?.parse::<MassMatrixUpdate>().map_err(to_py)?
                    }
                    "friction" => o.sim.friction = Some(real(name, &v)?),
                    "reset_noise_scale" => o.reset_noise_scale = real(name, &v)?,
                    "terrain" => {
                        o.terrain.kind = text(name, &v)?.parse::<TerrainKind>().map_err(to_py)?
                    }
                    "terrain_difficulty" => o.terrain.difficulty = real(name, &v)?,
                    "perception" => o.perception = flag(name, &v)?,
                    "domain_randomization" => o.randomization = randomization(&v)?,
                    "forward_reward_weight" => o.reward.forward_reward_weight = real(name, &v)?,
                    "forward_speed_cap" => o.reward.forward_speed_cap = real(name, &v)?,
                    "healthy_reward" => o.reward.healthy_reward = real(name, &v)?,
                    "ctrl_cost_weight" => o.reward.ctrl_cost_weight = real(name, &v)?,
                    "tilt_cost_weight" => o.reward.tilt_cost_weight = real(name, &v)?,
                    "stability_reward_weight" => o.reward.stability_reward_weight = real(name, &v)?,
                    "slip_cost_weight" => o.reward.slip_cost_weight = real(name, &v)?,
                    "swing_lift_height" => o.gait.lift_height = real(name, &v)?,
                    "swing_lift_margin" => o.gait.lift_margin = optional_real(name, &v)?,
                    "swing_lift_wait" => o.gait.lift_wait_s = optional_real(name, &v)?,
                    "com_guard_next_triangle" => o.gait.com_guard_next = flag(name, &v)?,
                    "capture_point" => o.gait.capture_point = flag(name, &v)?,
                    "com_centering" => o.gait.com_centering = flag(name, &v)?,
                    "swing_stride" => o.gait.swing_stride = optional_real(name, &v)?,
                    "foothold_search" => o.gait.foothold_search = optional_real(name, &v)?,
                    "swing_widening" => o.gait.swing_widening = optional_real(name, &v)?,
                    "swing_lengthening" => o.gait.swing_lengthening = optional_real(name, &v)?,
                    "swing_duration" => o.gait.swing_duration = optional_real(name, &v)?,
                    "shift_duration" => o.gait.shift_s = real(name, &v)?,
                    "com_height" => o.gait.com_height = optional_real(name, &v)?,
                    "stance_placing" => o.gait.stance_placing = flag(name, &v)?,
                    "load_compensation" => o.gait.load_compensation = flag(name, &v)?,
                    "com_speed" => o.gait.com_speed = optional_real(name, &v)?,
                    "com_speed_waits" => o.gait.com_speed_waits = flag(name, &v)?,
                    "com_speed_lead" => o.gait.com_speed_lead = optional_real(name, &v)?,
                    "swing_reach" => {
                        o.gait.swing_reach = if v.is_none() {
                            None
                        } else {
                            Some(reals(name, &v, "a (forward, sideways) pair or None")?)
                        }
                    }
                    "com_guard_margin" => o.gait.com_margin = optional_real(name, &v)?,
                    "com_velocity_scale" => {
                        o.scale.com_velocity = reals(name, &v, "three real numbers")?
                    }
                    "swing_velocity_scale" => {
                        o.scale.swing_velocity = reals(name, &v, "three real numbers")?
                    }
                    "swing_touchdown_speed" => o.gait.touchdown_speed = real(name, &v)?,
                    "swing_touchdown_force" => o.gait.touchdown_force = optional_real(name, &v)?,
                    "swing_contact_cost_weight" => {
                        o.reward.swing_contact_cost_weight = real(name, &v)?
                    }
                    "action_rate_cost_weight" => o.reward.action_rate_cost_weight = real(name, &v)?,
                    "width" | "height" if render => {
                        let px = u32::try_from(count(name, &v)?).unwrap_or(u32::MAX);
                        if name == "width" {
                            r.width = px;
                        } else {
                            r.height = px;
                        }
                    }
                    _ => {
                        // The keywords: `mode` and those of ENV_DEFAULTS.
                        let mut known = vec!["mode".to_string()];
                        for k in env_defaults(kwargs.py())?.keys() {
                            let k: String = k.extract()?;
                            if render || !matches!(k.as_str(), "width" | "height") {
                                known.push(k);
                            }
                        }
                        return Err(invalid(
                            name,
                            format!("unknown argument; the arguments are {known:?}"),
                        ));
                    }
                }
            }
        }
        o.mode = match (task, controller) {
            (true, c) => ActionMode::Task(c.unwrap_or(ControllerKind::Hybrid)),
            (false, None) => ActionMode::Joint,
            (false, Some(_)) => {
                return Err(invalid(
                    "controller",
                    "JointCrawl-v0 takes no controller (its actions are joints)",
                ))
            }
        };
        o.validate().map_err(renamed)?;
        if render {
            r.validate().map_err(renamed)?;
        }
        Ok(EnvArgs {
            options: o,
            render: r,
        })
    }
}

/// `ENV_DEFAULTS`: every keyword but `mode` (`"task"`, Crawl-v0 with a `controller`, or
/// `"joint"`, JointCrawl-v0 without one) with the core's default, in the Python signatures'
/// order; [`EnvArgs::parse`] takes exactly these.
pub fn env_defaults(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let o = EnvOptions::default();
    let r = RenderOptions::default();
    let w = &o.reward;
    let ActionMode::Task(controller) = o.mode else {
        unreachable!("the default mode is a task mode")
    };
    let d = PyDict::new(py);
    d.set_item("controller", controller.name())?;
    d.set_item("control_hz", 1.0 / o.sim.control_dt)?;
    d.set_item("physics_dt", o.sim.physics_dt)?;
    d.set_item("solver_iterations", o.sim.solver_iterations)?;
    d.set_item("pgs_iterations", o.sim.pgs_iterations)?;
    d.set_item("mass_matrix", o.sim.mass_matrix.name())?;
    d.set_item(
        "friction",
        o.sim.friction.unwrap_or(Model::littledog().friction),
    )?;
    d.set_item("reset_noise_scale", o.reset_noise_scale)?;
    d.set_item("terrain", o.terrain.kind.name())?;
    d.set_item("terrain_difficulty", o.terrain.difficulty)?;
    d.set_item("perception", o.perception)?;
    d.set_item("domain_randomization", o.randomization.any())?;
    d.set_item("forward_reward_weight", w.forward_reward_weight)?;
    d.set_item("forward_speed_cap", w.forward_speed_cap)?;
    d.set_item("healthy_reward", w.healthy_reward)?;
    d.set_item("ctrl_cost_weight", w.ctrl_cost_weight)?;
    d.set_item("tilt_cost_weight", w.tilt_cost_weight)?;
    d.set_item("stability_reward_weight", w.stability_reward_weight)?;
    d.set_item("slip_cost_weight", w.slip_cost_weight)?;
    d.set_item("swing_lift_height", o.gait.lift_height)?;
    d.set_item("swing_lift_margin", o.gait.lift_margin)?;
    d.set_item("swing_lift_wait", o.gait.lift_wait_s)?;
    d.set_item("com_guard_margin", o.gait.com_margin)?;
    d.set_item("com_guard_next_triangle", o.gait.com_guard_next)?;
    d.set_item("capture_point", o.gait.capture_point)?;
    d.set_item("com_centering", o.gait.com_centering)?;
    d.set_item("swing_stride", o.gait.swing_stride)?;
    d.set_item("foothold_search", o.gait.foothold_search)?;
    d.set_item("swing_widening", o.gait.swing_widening)?;
    d.set_item("swing_lengthening", o.gait.swing_lengthening)?;
    d.set_item("swing_duration", o.gait.swing_duration)?;
    d.set_item("shift_duration", o.gait.shift_s)?;
    d.set_item("com_height", o.gait.com_height)?;
    d.set_item("stance_placing", o.gait.stance_placing)?;
    d.set_item("load_compensation", o.gait.load_compensation)?;
    d.set_item("com_speed", o.gait.com_speed)?;
    d.set_item("com_speed_waits", o.gait.com_speed_waits)?;
    d.set_item("com_speed_lead", o.gait.com_speed_lead)?;
    d.set_item(
        "swing_reach",
        o.gait
            .swing_reach
            .map(|r| pyo3::types::PyTuple::new(py, r))
            .transpose()?,
    )?;
    d.set_item(
        "com_velocity_scale",
        pyo3::types::PyTuple::new(py, o.scale.com_velocity)?,
    )?;
    d.set_item(
        "swing_velocity_scale",
        pyo3::types::PyTuple::new(py, o.scale.swing_velocity)?,
    )?;
    d.set_item("swing_touchdown_speed", o.gait.touchdown_speed)?;
    d.set_item("swing_touchdown_force", o.gait.touchdown_force)?;
    d.set_item("swing_contact_cost_weight", w.swing_contact_cost_weight)?;
    d.set_item("action_rate_cost_weight", w.action_rate_cost_weight)?;
    d.set_item("width", r.width)?;
    d.set_item("height", r.height)?;
    Ok(d)
}
