//! The environments' keywords: the configuration groups of `littledog.config` as nested dicts,
//! parsed by name into the core's options (`EnvOptions`, `GaitOptions` and their groups have
//! the same field names), and the core's defaults in the same shape (`ENV_DEFAULTS`,
//! `GROUP_DEFAULTS`, which the Python groups read). Only names and types are checked here;
//! every range is the core's (`EnvOptions::validate`, `RenderOptions::validate`), whose errors
//! name the same paths (`gait.swing.stride`).

use littledog::controller::ControllerKind;
use littledog::env::{ActionMode, ActionScale, EnvOptions, RandomizationOptions, RewardWeights};
use littledog::gait::{
    ComGuard, ComPush, GaitOptions, LiftGate, ReferenceCom, ReferenceSwing, TouchdownSearch,
};
use littledog::model::Model;
use littledog::render::RenderOptions;
use littledog::sim::{MassMatrixUpdate, SimOptions};
use littledog::terrain::{TerrainKind, TerrainOptions};
use littledog::Error;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyTuple};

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

fn text(name: &str, v: &Bound<'_, PyAny>) -> PyResult<String> {
    v.extract::<String>()
        .map_err(|_| invalid(name, format!("must be a str, got {v}")))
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

/// Visits each entry of the group at `path` (a dict) with its key and full path; a key not in
/// `known` is refused, naming its full path and the group's keys.
fn fields<'py>(
    path: &str,
    v: &Bound<'py, PyAny>,
    known: &[&str],
    mut set: impl FnMut(&str, &str, &Bound<'py, PyAny>) -> PyResult<()>,
) -> PyResult<()> {
    let dict = v
        .cast::<PyDict>()
        .map_err(|_| invalid(path, format!("must be a dict of {known:?}, got {v}")))?;
    for (k, value) in dict.iter() {
        let key = text(path, &k)?;
        let full = format!("{path}.{key}");
        if !known.contains(&key.as_str()) {
            return Err(invalid(
                &full,
                format!("unknown option; {path} has {known:?}"),
            ));
        }
        set(&key, &full, &value)?;
    }
    Ok(())
}

/// The value of a required field a group's dict left out.
fn required<T>(path: &str, field: &str, value: Option<T>) -> PyResult<T> {
    value.ok_or_else(|| invalid(&format!("{path}.{field}"), "is required"))
}

fn physics(v: &Bound<'_, PyAny>, o: &mut SimOptions) -> PyResult<()> {
    const KNOWN: [&str; 6] = [
        "control_hz",
        "physics_dt",
        "solver_iterations",
        "pgs_iterations",
        "mass_matrix",
        "friction",
    ];
    fields("physics", v, &KNOWN, |key, n, v| {
        match key {
            "control_hz" => {
                let hz = real(n, v)?;
                if !(hz.is_finite() && hz > 0.0) {
                    return Err(invalid(n, format!("must be finite and > 0, got {hz}")));
                }
                o.control_dt = 1.0 / hz;
            }
            "physics_dt" => o.physics_dt = real(n, v)?,
            "solver_iterations" => {
                o.solver_iterations = count(n, v)?.try_into().unwrap_or(usize::MAX)
            }
            "pgs_iterations" => o.pgs_iterations = count(n, v)?.try_into().unwrap_or(usize::MAX),
            "mass_matrix" => {
                o.mass_matrix = text(n, v)?
                    .parse::<MassMatrixUpdate>()
                    .map_err(|e| renamed(e, n))?
            }
            _ => o.friction = Some(real(n, v)?),
        }
        Ok(())
    })
}

/// The reward weights' names, in `RewardWeights`' order.
const REWARD_KEYS: [&str; 13] = [
    "forward_reward_weight",
    "forward_speed_cap",
    "healthy_reward",
    "ctrl_cost_weight",
    "tilt_cost_weight",
    "stability_reward_weight",
    "slip_cost_weight",
    "swing_contact_cost_weight",
    "action_rate_cost_weight",
    "clearance_cost_weight",
    "clearance_target",
    "stance_off_cost_weight",
    "contact_change_cost_weight",
];

fn reward_fields(w: &mut RewardWeights) -> [&mut f64; 13] {
    [
        &mut w.forward_reward_weight,
        &mut w.forward_speed_cap,
        &mut w.healthy_reward,
        &mut w.ctrl_cost_weight,
        &mut w.tilt_cost_weight,
        &mut w.stability_reward_weight,
        &mut w.slip_cost_weight,
        &mut w.swing_contact_cost_weight,
        &mut w.action_rate_cost_weight,
        &mut w.clearance_cost_weight,
        &mut w.clearance_target,
        &mut w.stance_off_cost_weight,
        &mut w.contact_change_cost_weight,
    ]
}

fn reward(v: &Bound<'_, PyAny>, w: &mut RewardWeights) -> PyResult<()> {
    fields("reward", v, &REWARD_KEYS, |key, n, v| {
        let i = REWARD_KEYS
            .iter()
            .position(|k| *k == key)
            .expect("a known key");
        *reward_fields(w)[i] = real(n, v)?;
        Ok(())
    })
}

fn terrain(v: &Bound<'_, PyAny>, t: &mut TerrainOptions) -> PyResult<()> {
    fields("terrain", v, &["kind", "difficulty"], |key, n, v| {
        match key {
            "kind" => {
                t.kind = text(n, v)?
                    .parse::<TerrainKind>()
                    .map_err(|e| renamed(e, n))?
            }
            _ => t.difficulty = real(n, v)?,
        }
        Ok(())
    })
}

fn action_scale(v: &Bound<'_, PyAny>, s: &mut ActionScale) -> PyResult<()> {
    let known = ["com_velocity", "swing_velocity"];
    fields("action_scale", v, &known, |key, n, v| {
        let three = reals(n, v, "three real numbers")?;
        match key {
            "com_velocity" => s.com_velocity = three,
            _ => s.swing_velocity = three,
        }
        Ok(())
    })
}

/// `domain_randomization`: False (none), True (the full set) or a dict of the full set's
/// parts to change (`None` or 0 turns a part off).
fn randomization(v: &Bound<'_, PyAny>) -> PyResult<RandomizationOptions> {
    let path = "domain_randomization";
    if v.is_instance_of::<PyBool>() {
        return Ok(if flag(path, v)? {
            RandomizationOptions::full()
        } else {
            RandomizationOptions::off()
        });
    }
    const KNOWN: [&str; 8] = [
        "friction",
        "body_mass_scale",
        "body_com_offset",
        "servo_gain_scale",
        "action_latency",
        "observation_noise",
        "push_impulse",
        "push_interval",
    ];
    let mut r = RandomizationOptions::full();
    let amount = |n: &str, v: &Bound<'_, PyAny>| -> PyResult<f64> {
        if v.is_none() {
            Ok(0.0)
        } else {
            real(n, v)
        }
    };
    fields(path, v, &KNOWN, |key, n, v| {
        match key {
            "friction" => r.friction = range(n, v)?,
            "body_mass_scale" => r.body_mass_scale = range(n, v)?,
            "body_com_offset" => r.body_com_offset = amount(n, v)?,
            "servo_gain_scale" => r.servo_gain_scale = range(n, v)?,
            "action_latency" => r.action_latency = flag(n, v)?,
            "observation_noise" => r.observation_noise = amount(n, v)?,
            "push_impulse" => r.push_impulse = amount(n, v)?,
            _ => {
                r.push_interval =
                    range(n, v)?.ok_or_else(|| invalid(n, "must be a (lo, hi) pair"))?
            }
        }
        Ok(())
    })?;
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

/// A core error on a name, given `n`'s path.
fn renamed(e: Error, n: &str) -> PyErr {
    match e {
        Error::Invalid { reason, .. } => invalid(n, reason),
        other => to_py(other),
    }
}

fn gate(v: &Bound<'_, PyAny>) -> PyResult<LiftGate> {
    let (mut margin, mut wait_s) = (None, LiftGate::DEFAULT_WAIT_S);
    fields("gait.gate", v, &["margin", "wait_s"], |key, n, v| {
        match key {
            "margin" => margin = Some(real(n, v)?),
            _ => wait_s = optional_real(n, v)?,
        }
        Ok(())
    })?;
    let margin = required("gait.gate", "margin", margin)?;
    Ok(LiftGate { margin, wait_s })
}

fn guard(v: &Bound<'_, PyAny>) -> PyResult<ComGuard> {
    let (mut margin, mut next_triangle) = (None, false);
    fields(
        "gait.guard",
        v,
        &["margin", "next_triangle"],
        |key, n, v| {
            match key {
                "margin" => margin = Some(real(n, v)?),
                _ => next_triangle = flag(n, v)?,
            }
            Ok(())
        },
    )?;
    let margin = required("gait.guard", "margin", margin)?;
    Ok(ComGuard {
        margin,
        next_triangle,
    })
}

fn search(v: &Bound<'_, PyAny>) -> PyResult<TouchdownSearch> {
    let (mut speed, mut stance_placing) = (None, false);
    fields(
        "gait.search",
        v,
        &["speed", "stance_placing"],
        |key, n, v| {
            match key {
                "speed" => speed = Some(real(n, v)?),
                _ => stance_placing = flag(n, v)?,
            }
            Ok(())
        },
    )?;
    let speed = required("gait.search", "speed", speed)?;
    Ok(TouchdownSearch {
        speed,
        stance_placing,
    })
}

fn swing(v: &Bound<'_, PyAny>) -> PyResult<ReferenceSwing> {
    const KNOWN: [&str; 5] = [
        "stride",
        "foothold_search",
        "widening",
        "lengthening",
        "duration",
    ];
    let mut stride = None;
    let mut s = ReferenceSwing::new(0.0);
    fields("gait.swing", v, &KNOWN, |key, n, v| {
        match key {
            "stride" => stride = Some(real(n, v)?),
            "foothold_search" => s.foothold_search = optional_real(n, v)?,
            "widening" => s.widening = optional_real(n, v)?,
            "lengthening" => s.lengthening = optional_real(n, v)?,
            _ => s.duration = optional_real(n, v)?,
        }
        Ok(())
    })?;
    s.stride = required("gait.swing", "stride", stride)?;
    Ok(s)
}

fn push(v: &Bound<'_, PyAny>) -> PyResult<ComPush> {
    let mut speed = None;
    let mut p = ComPush::new(0.0);
    fields(
        "gait.com.push",
        v,
        &["speed", "waits", "lead"],
        |key, n, v| {
            match key {
                "speed" => speed = Some(real(n, v)?),
                "waits" => p.waits = flag(n, v)?,
                _ => p.lead = optional_real(n, v)?,
            }
            Ok(())
        },
    )?;
    p.speed = required("gait.com.push", "speed", speed)?;
    Ok(p)
}

fn com(v: &Bound<'_, PyAny>) -> PyResult<ReferenceCom> {
    let mut c = ReferenceCom::default();
    fields(
        "gait.com",
        v,
        &["centering", "height", "push"],
        |key, n, v| {
            match key {
                "centering" => c.centering = flag(n, v)?,
                "height" => c.height = optional_real(n, v)?,
                _ => c.push = optional(v, push)?,
            }
            Ok(())
        },
    )?;
    Ok(c)
}

/// An optional group: None, or its dict parsed by `parse`.
fn optional<T>(
    v: &Bound<'_, PyAny>,
    parse: impl Fn(&Bound<'_, PyAny>) -> PyResult<T>,
) -> PyResult<Option<T>> {
    if v.is_none() {
        Ok(None)
    } else {
        parse(v).map(Some)
    }
}

/// The gait's keys, in `GaitOptions`' order (but the scheduler's constants).
const GAIT_KEYS: [&str; 11] = [
    "shift_s",
    "lift_height",
    "gate",
    "guard",
    "capture_point",
    "search",
    "touchdown_force",
    "reach",
    "swing",
    "com",
    "load_compensation",
];

fn gait(v: &Bound<'_, PyAny>, g: &mut GaitOptions) -> PyResult<()> {
    fields("gait", v, &GAIT_KEYS, |key, n, v| {
        match key {
            "shift_s" => g.shift_s = real(n, v)?,
            "lift_height" => g.lift_height = real(n, v)?,
            "gate" => g.gate = optional(v, gate)?,
            "guard" => g.guard = optional(v, guard)?,
            "capture_point" => g.capture_point = flag(n, v)?,
            "search" => g.search = optional(v, search)?,
            "touchdown_force" => g.touchdown_force = optional_real(n, v)?,
            "reach" => {
                g.reach = if v.is_none() {
                    None
                } else {
                    Some(reals(n, v, "a (forward, sideways) pair or None")?)
                }
            }
            "swing" => g.swing = optional(v, swing)?,
            "com" => g.com = com(v)?,
            _ => g.load_compensation = flag(n, v)?,
        }
        Ok(())
    })
}

/// The top-level keywords (`mode` and those of `ENV_DEFAULTS`).
const KEYWORDS: [&str; 12] = [
    "mode",
    "controller",
    "physics",
    "reward",
    "gait",
    "terrain",
    "perception",
    "domain_randomization",
    "action_scale",
    "reset_noise_scale",
    "width",
    "height",
];

/// One top-level keyword into `o`/`r` (`render`: whether `width`/`height` are taken); the
/// action mode and controller are gathered into `mode`.
fn keyword(
    name: &str,
    v: &Bound<'_, PyAny>,
    o: &mut EnvOptions,
    r: &mut RenderOptions,
    mode: &mut (bool, Option<ControllerKind>),
    render: bool,
) -> PyResult<()> {
    match name {
        "mode" => {
            mode.0 = match text(name, v)?.as_str() {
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
        "controller" => mode.1 = Some(text(name, v)?.parse::<ControllerKind>().map_err(to_py)?),
        "physics" => physics(v, &mut o.sim)?,
        "reward" => reward(v, &mut o.reward)?,
        "gait" => gait(v, &mut o.gait)?,
        "terrain" => terrain(v, &mut o.terrain)?,
        "perception" => o.perception = flag(name, v)?,
        "domain_randomization" => o.randomization = randomization(v)?,
        "action_scale" => action_scale(v, &mut o.scale)?,
        "reset_noise_scale" => o.reset_noise_scale = real(name, v)?,
        "width" | "height" if render => {
            let px = u32::try_from(count(name, v)?).unwrap_or(u32::MAX);
            if name == "width" {
                r.width = px;
            } else {
                r.height = px;
            }
        }
        _ => {
            let known: Vec<&str> = KEYWORDS
                .iter()
                .copied()
                .filter(|k| render || !matches!(*k, "width" | "height"))
                .collect();
            return Err(invalid(
                name,
                format!("unknown argument; the arguments are {known:?}"),
            ));
        }
    }
    Ok(())
}

impl EnvArgs {
    /// Parses the keywords (`kwargs` may omit any; `render` whether `width`/`height` are
    /// accepted). Unknown names, wrong types and out-of-range values raise
    /// `littledog.InvalidArgument` naming the option's full path.
    pub fn parse(kwargs: Option<&Bound<'_, PyDict>>, render: bool) -> PyResult<EnvArgs> {
        let mut o = EnvOptions::default();
        let mut r = RenderOptions::default();
        let mut mode = (true, None);
        for (k, v) in kwargs.into_iter().flat_map(|d| d.iter()) {
            let key = text("keyword", &k)?;
            keyword(&key, &v, &mut o, &mut r, &mut mode, render)?;
        }
        o.mode = match mode {
            (true, c) => ActionMode::Task(c.unwrap_or(ControllerKind::Hybrid)),
            (false, None) => ActionMode::Joint,
            (false, Some(_)) => {
                return Err(invalid(
                    "controller",
                    "JointCrawl takes no controller (its actions are joints)",
                ))
            }
        };
        o.validate().map_err(renamed_core)?;
        if render {
            r.validate().map_err(renamed_core)?;
        }
        Ok(EnvArgs {
            options: o,
            render: r,
        })
    }
}

/// A core validation error with its option named by its Python path: the gait's, reward's,
/// action scales' and domain randomisation's names are already paths; the simulation's bare
/// names (shared with the `littledog` CLI) are `physics.`'s (and `control_dt` is given as the
/// control rate), the difficulty is `terrain.difficulty` and the render options' `render.`
/// prefix goes (the top-level `width` and `height`).
fn renamed_core(e: Error) -> PyErr {
    const SIM: [&str; 5] = [
        "physics_dt",
        "solver_iterations",
        "pgs_iterations",
        "friction",
        "mass_matrix",
    ];
    match e {
        Error::Invalid { what, reason } => {
            let path = if what == "control_dt" {
                return invalid("physics.control_hz", format!("1/control_hz {reason}"));
            } else if SIM.contains(&what.as_str()) {
                format!("physics.{what}")
            } else if what == "terrain_difficulty" {
                "terrain.difficulty".to_string()
            } else if let Some(rest) = what.strip_prefix("render.") {
                rest.to_string()
            } else {
                what
            };
            invalid(&path, reason)
        }
        other => to_py(other),
    }
}

fn physics_defaults<'py>(py: Python<'py>, o: &EnvOptions) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("control_hz", 1.0 / o.sim.control_dt)?;
    d.set_item("physics_dt", o.sim.physics_dt)?;
    d.set_item("solver_iterations", o.sim.solver_iterations)?;
    d.set_item("pgs_iterations", o.sim.pgs_iterations)?;
    d.set_item("mass_matrix", o.sim.mass_matrix.name())?;
    let friction = o.sim.friction.unwrap_or(Model::littledog().friction);
    d.set_item("friction", friction)?;
    Ok(d)
}

fn reward_defaults<'py>(py: Python<'py>, o: &EnvOptions) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let mut w = o.reward;
    for (k, v) in REWARD_KEYS.iter().zip(reward_fields(&mut w)) {
        d.set_item(*k, *v)?;
    }
    Ok(d)
}

fn gait_defaults<'py>(py: Python<'py>, g: &GaitOptions) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("shift_s", g.shift_s)?;
    d.set_item("lift_height", g.lift_height)?;
    d.set_item("gate", py.None())?;
    d.set_item("guard", py.None())?;
    d.set_item("capture_point", g.capture_point)?;
    d.set_item("search", py.None())?;
    d.set_item("touchdown_force", g.touchdown_force)?;
    d.set_item("reach", g.reach.map(|r| PyTuple::new(py, r)).transpose()?)?;
    d.set_item("swing", py.None())?;
    let com = PyDict::new(py);
    com.set_item("centering", g.com.centering)?;
    com.set_item("height", g.com.height)?;
    com.set_item("push", py.None())?;
    d.set_item("com", com)?;
    d.set_item("load_compensation", g.load_compensation)?;
    Ok(d)
}

/// `ENV_DEFAULTS`: every keyword but `mode` (`"task"`, Crawl with a `controller`, or
/// `"joint"`, JointCrawl without one) with the core's default, groups as dicts (optional
/// sub-groups None); [`EnvArgs::parse`] takes exactly these.
pub fn env_defaults(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let o = EnvOptions::default();
    let r = RenderOptions::default();
    let ActionMode::Task(controller) = o.mode else {
        unreachable!("the default mode is a task mode")
    };
    let d = PyDict::new(py);
    d.set_item("controller", controller.name())?;
    d.set_item("physics", physics_defaults(py, &o)?)?;
    d.set_item("reward", reward_defaults(py, &o)?)?;
    d.set_item("gait", gait_defaults(py, &o.gait)?)?;
    let t = PyDict::new(py);
    t.set_item("kind", o.terrain.kind.name())?;
    t.set_item("difficulty", o.terrain.difficulty)?;
    d.set_item("terrain", t)?;
    d.set_item("perception", o.perception)?;
    d.set_item("domain_randomization", o.randomization.any())?;
    let s = PyDict::new(py);
    s.set_item("com_velocity", PyTuple::new(py, o.scale.com_velocity)?)?;
    s.set_item("swing_velocity", PyTuple::new(py, o.scale.swing_velocity)?)?;
    d.set_item("action_scale", s)?;
    d.set_item("reset_noise_scale", o.reset_noise_scale)?;
    d.set_item("width", r.width)?;
    d.set_item("height", r.height)?;
    Ok(d)
}

/// `GROUP_DEFAULTS`: the defaults of the optional sub-groups' fields that have one (a group's
/// required field, such as `gait.swing.stride`, has none), by the group's path.
pub fn group_defaults(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    let gate = PyDict::new(py);
    gate.set_item("wait_s", LiftGate::DEFAULT_WAIT_S)?;
    d.set_item("gait.gate", gate)?;
    let guard = PyDict::new(py);
    guard.set_item("next_triangle", false)?;
    d.set_item("gait.guard", guard)?;
    let search = PyDict::new(py);
    search.set_item("stance_placing", false)?;
    d.set_item("gait.search", search)?;
    let s = ReferenceSwing::new(0.0);
    let swing = PyDict::new(py);
    swing.set_item("foothold_search", s.foothold_search)?;
    swing.set_item("widening", s.widening)?;
    swing.set_item("lengthening", s.lengthening)?;
    swing.set_item("duration", s.duration)?;
    d.set_item("gait.swing", swing)?;
    let p = ComPush::new(0.0);
    let push = PyDict::new(py);
    push.set_item("waits", p.waits)?;
    push.set_item("lead", p.lead)?;
    d.set_item("gait.com.push", push)?;
    Ok(d)
}
