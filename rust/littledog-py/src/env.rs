//! `littledog._core.CrawlEnv` and `littledog._core.CrawlBatch`: the Rust crawl environments
//! for the Python wrappers in `littledog.envs` and `littledog.sb3`. Conversions and errors only;
//! batched steps release the GIL.

use littledog::cases::FallCause;
use littledog::env::{AutoReset, CrawlBatch, CrawlEnv, RewardTerms, StepInfo};
use littledog::model::Leg;
use littledog::render::{RenderOptions, Renderer};
use numpy::{PyArray1, PyArray2, PyArray3, PyArrayMethods};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyString, PyTuple};

use crate::args::EnvArgs;
use crate::convert::{real_array, to_py};

/// The `info` keys, interned once: the reward terms' ([`RewardTerms::NAMES`]) and the gait and
/// body facts' ([`StepInfo::NAMES`]), which the core owns, and a step's `info` template, a dict
/// with every one of them (values None) that each step copies.
struct InfoKeys {
    terms: [Py<PyString>; RewardTerms::NAMES.len()],
    facts: [Py<PyString>; StepInfo::NAMES.len()],
    template: Py<PyDict>,
}

static INFO_KEYS: PyOnceLock<InfoKeys> = PyOnceLock::new();

fn info_keys(py: Python<'_>) -> &InfoKeys {
    INFO_KEYS.get_or_init(py, || {
        let terms = RewardTerms::NAMES.map(|k| PyString::intern(py, k).unbind());
        let facts = StepInfo::NAMES.map(|k| PyString::intern(py, k).unbind());
        let template = PyDict::new(py);
        for k in terms.iter().chain(facts.iter()) {
            template
                .set_item(k, py.None())
                .expect("a str key into a new dict");
        }
        InfoKeys {
            terms,
            facts,
            template: template.unbind(),
        }
    })
}

/// The array-valued entries of `info`: `com_position` (3,), `feet` (4, 3) and `foot_slip` (4,)
/// float64 in metres, world frame, `contacts` (4,) bool, FL FR HL HR, and `swing_foothold`
/// (2,). Arrays rather than lists: five objects instead of nine lists and 25 numbers per step.
struct InfoArrays<'py> {
    com: Bound<'py, PyArray1<f64>>,
    contacts: Bound<'py, PyArray1<bool>>,
    feet: Bound<'py, PyArray2<f64>>,
    slip: Bound<'py, PyArray1<f64>>,
    foothold: Bound<'py, PyArray1<f64>>,
}

impl<'py> InfoArrays<'py> {
    fn new(py: Python<'py>) -> Self {
        InfoArrays {
            com: PyArray1::zeros(py, 3, false),
            contacts: PyArray1::from_slice(py, &[false; 4]),
            feet: PyArray2::zeros(py, [4, 3], false),
            slip: PyArray1::zeros(py, 4, false),
            foothold: PyArray1::zeros(py, 2, false),
        }
    }
}

fn set_terms(d: &Bound<'_, PyDict>, t: &RewardTerms) -> PyResult<()> {
    let keys = info_keys(d.py());
    for (k, v) in keys.terms.iter().zip(t.values()) {
        d.set_item(k, v)?;
    }
    Ok(())
}

/// What `step` returns: (observation, reward, terminated, info).
type StepReturn<'py> = (Bound<'py, PyArray1<f32>>, f64, bool, Bound<'py, PyDict>);

/// One crawl environment (see `littledog.envs.CrawlEnv` for the documented wrapper).
#[pyclass(module = "littledog._core", name = "CrawlEnv")]
pub struct PyCrawlEnv {
    inner: CrawlEnv,
    /// The keywords it was made with (for pickling).
    kwargs: Py<PyDict>,
    render: RenderOptions,
    renderer: Option<Renderer>,
}

#[pymethods]
impl PyCrawlEnv {
    /// Keywords: `littledog._core.ENV_DEFAULTS`'s, plus `mode` (`"task"` or `"joint"`).
    #[new]
    #[pyo3(signature = (**kwargs))]
    fn new(py: Python<'_>, kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let args = EnvArgs::parse(kwargs, true)?;
        Ok(PyCrawlEnv {
            inner: CrawlEnv::new(args.options).map_err(to_py)?,
            kwargs: kwargs
                .map_or_else(|| Ok(PyDict::new(py)), |k| k.copy())?
                .unbind(),
            render: args.render,
            renderer: None,
        })
    }

    /// Action dimension.
    #[getter]
    fn action_dim(&self) -> usize {
        self.inner.action_dim()
    }

    /// Observation dimension (60, or 145 with perception).
    #[getter]
    fn obs_dim(&self) -> usize {
        self.inner.obs_dim()
    }

    /// Sets the terrain difficulty (in [0, 1]) from the next reset on.
    fn set_terrain_difficulty(&mut self, difficulty: f64) -> PyResult<()> {
        self.inner.set_terrain_difficulty(difficulty).map_err(to_py)
    }

    /// The terrain difficulty in the options (what the next reset uses).
    #[getter]
    fn terrain_difficulty(&self) -> f64 {
        self.inner.options().terrain.difficulty
    }

    /// This episode's physical variation (domain randomisation): friction (None: the
    /// options'), body_mass_scale, body_com_offset (3,), kp_scale, kd_scale.
    fn physics_variation<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let v = self.inner.physics_variation();
        let d = PyDict::new(py);
        d.set_item("friction", v.friction)?;
        d.set_item("body_mass_scale", v.body_mass_scale)?;
        d.set_item(
            "body_com_offset",
            PyArray1::from_slice(py, v.body_com_offset.as_slice()),
        )?;
        d.set_item("kp_scale", v.kp_scale)?;
        d.set_item("kd_scale", v.kd_scale)?;
        Ok(d)
    }

    /// The ground's height at (x, y), m (0 on the flat ground).
    fn ground_height(&self, x: f64, y: f64) -> f64 {
        self.inner.ground_height(x, y)
    }

    /// This episode's terrain as (heights (ny, nx) float64, x0, y0, cell): heights[i, j] at
    /// x = x0 + j·cell, y = y0 + i·cell; None on the flat ground.
    fn terrain_map<'py>(&self, py: Python<'py>) -> PyResult<Option<TerrainMap<'py>>> {
        let Some(map) = self.inner.terrain() else {
            return Ok(None);
        };
        let (nx, ny) = map.size();
        let heights: Vec<f64> = (0..ny)
            .flat_map(|i| (0..nx).map(move |j| map.height(i, j)))
            .collect();
        let [x0, y0, _] = map.vertex(0, 0);
        Ok(Some((
            PyArray1::from_vec(py, heights).reshape([ny, nx])?,
            x0,
            y0,
            map.cell(),
        )))
    }

    /// Simulated seconds per step (the control period).
    #[getter]
    fn dt(&self) -> f64 {
        self.inner.options().sim.control_dt
    }

    /// Starts an episode; returns the first observation (float32, fresh array).
    #[pyo3(signature = (seed=None))]
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        seed: Option<u64>,
    ) -> PyResult<Bound<'py, PyArray1<f32>>> {
        self.inner.reset(seed).map_err(to_py)?;
        Ok(self.observation(py))
    }

    /// The current observation (float32, fresh array).
    fn observation<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f32>> {
        let obs = PyArray1::<f32>::zeros(py, self.inner.obs_dim(), false);
        self.observe_into(&obs);
        obs
    }

    /// One step with a float64 action of length `action_dim` (clipped to [-1, 1]); returns
    /// (observation, reward, terminated, info). Raises ValueError and changes nothing on a
    /// wrong length, NaN or infinite values, or after the episode ended.
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        action: &Bound<'py, PyAny>,
    ) -> PyResult<StepReturn<'py>> {
        let a = real_array(action, "action", &[self.inner.action_dim()])?;
        // The observation array, the info dict and its arrays are allocated before the
        // physics step, right after the caller's Python code: interpreter and numpy work that
        // runs milliseconds after its last run is several times slower on a shared machine
        // (`littledog.bench`'s dict probe), so only values are written after the step. The
        // dict is a copy of a template that holds every key (one table, none of the resizes
        // of a dict grown key by key). If the step fails they are dropped; nothing changed.
        let obs = PyArray1::<f32>::zeros(py, self.inner.obs_dim(), false);
        let info = info_keys(py).template.bind(py).copy()?;
        let arrays = InfoArrays::new(py);
        let out = self.inner.step(&a).map_err(to_py)?;
        self.observe_into(&obs);
        set_terms(&info, &out.terms)?;
        self.fill_info(&info, arrays)?;
        Ok((obs, out.terms.total(), out.terminated, info))
    }

    /// Gait and body facts for `info` (also used after reset).
    fn info<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        self.fill_info(&d, InfoArrays::new(py))?;
        Ok(d)
    }

    /// A fresh (height, width, 3) uint8 frame of the current state (camera follows the body),
    /// of the `width` × `height` the environment was made with.
    fn render<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyArray3<u8>>> {
        if self.renderer.is_none() {
            self.renderer = Some(Renderer::new(self.render.clone()).map_err(to_py)?);
        }
        let renderer = self.renderer.as_mut().expect("renderer just built");
        let mut frame = Vec::new();
        renderer.render_into(
            self.inner.model(),
            self.inner.state(),
            self.inner.terrain(),
            &mut frame,
        );
        let (w, h) = (self.render.width as usize, self.render.height as usize);
        PyArray1::from_vec(py, frame).reshape([h, w, 3])
    }

    /// Wall time inside the Rust step since the last `reset_timings()`: a dict with `steps`,
    /// `physics`, `controller` and `total` (seconds). Only in a build with the `profile`
    /// feature (`littledog._core.PROFILE`).
    #[cfg(feature = "profile")]
    fn timings<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let t = self.inner.timings();
        let d = PyDict::new(py);
        d.set_item("steps", t.steps)?;
        d.set_item("physics", t.physics)?;
        d.set_item("controller", t.controller)?;
        d.set_item("total", t.total)?;
        Ok(d)
    }

    /// Zeroes the step timings (`profile` builds only).
    #[cfg(feature = "profile")]
    fn reset_timings(&mut self) {
        self.inner.reset_timings();
    }

    /// Pushes the body with a linear impulse (3,) in N·s, world frame, before the next step.
    fn push(&mut self, impulse: &Bound<'_, PyAny>) -> PyResult<()> {
        let v = crate::convert::vector3(impulse, "impulse")?;
        self.inner.push(&v).map_err(to_py)
    }

    /// Seed of the current episode and the actions since its reset (flattened float64).
    fn episode<'py>(&self, py: Python<'py>) -> (u64, Bound<'py, PyArray1<f64>>) {
        let (seed, actions) = self.inner.episode();
        (seed, PyArray1::from_slice(py, actions))
    }

    fn __getstate__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        let (seed, actions) = self.inner.episode();
        d.set_item("seed", seed)?;
        d.set_item("actions", actions.to_vec())?;
        d.set_item("done", self.inner.done())?;
        d.set_item(
            "terrain_difficulty",
            (
                self.inner.episode_terrain_difficulty(),
                self.inner.options().terrain.difficulty,
            ),
        )?;
        Ok(d)
    }

    /// Replays the pickled episode on this environment (made with the pickled keywords).
    fn __setstate__(&mut self, state: &Bound<'_, PyDict>) -> PyResult<()> {
        let get = |k: &str| {
            state
                .get_item(k)?
                .ok_or_else(|| PyValueError::new_err(format!("pickled CrawlEnv lacks {k:?}")))
        };
        let seed: u64 = get("seed")?.extract()?;
        let actions: Vec<f64> = get("actions")?.extract()?;
        let (episode, pending): (f64, f64) = get("terrain_difficulty")?.extract()?;
        self.inner.set_terrain_difficulty(episode).map_err(to_py)?;
        self.inner.replay(seed, &actions).map_err(to_py)?;
        self.inner.set_terrain_difficulty(pending).map_err(to_py)
    }

    fn __getnewargs_ex__<'py>(&self, py: Python<'py>) -> (Bound<'py, PyTuple>, Bound<'py, PyDict>) {
        (PyTuple::empty(py), self.kwargs.bind(py).clone())
    }
}

impl PyCrawlEnv {
    /// Writes the current observation in place into `obs`, a 1-D float32 array of `obs_dim`
    /// this binding has just created (no Rust Vec and no owner object behind it).
    fn observe_into(&self, obs: &Bound<'_, PyArray1<f32>>) {
        // SAFETY: callers pass an array they created and have not shared yet; a new 1-D
        // array is contiguous.
        let buf = unsafe { obs.as_slice_mut() }.expect("a new 1-D array is contiguous");
        self.inner.observe(buf);
    }

    /// Writes the gait and body facts of `info` ([`StepInfo`]) into `d`; the array-valued
    /// ones go into `arrays` (allocated by the caller, before the physics step when stepping).
    fn fill_info(&self, d: &Bound<'_, PyDict>, arrays: InfoArrays<'_>) -> PyResult<()> {
        let py = d.py();
        let i = self.inner.info();
        let [swing_leg, swinging, progress, steps_taken, margin, com, x, contacts, time, power, feet, slip, limits, diverged, fall_cause, foothold, chosen] =
            &info_keys(py).facts;
        d.set_item(swing_leg, leg_name(py, i.swing_leg))?;
        d.set_item(swinging, i.swinging)?;
        d.set_item(progress, i.phase_progress)?;
        d.set_item(steps_taken, i.steps_taken)?;
        d.set_item(margin, i.stability_margin)?;
        d.set_item(x, i.com_position.x)?;
        d.set_item(time, i.time)?;
        d.set_item(power, i.mechanical_power)?;
        d.set_item(limits, i.limit_activations)?;
        d.set_item(diverged, i.diverged)?;
        d.set_item(fall_cause, fall_name(i.fall_cause))?;
        d.set_item(chosen, i.swing_foothold.is_some())?;
        // SAFETY: the arrays were created by `InfoArrays::new`, are contiguous, and nothing
        // else refers to them yet.
        unsafe {
            let c = arrays.com.as_slice_mut().expect("contiguous");
            c.copy_from_slice(i.com_position.as_slice());
            let f = arrays.contacts.as_slice_mut().expect("contiguous");
            f.copy_from_slice(&i.contacts);
            let p = arrays.feet.as_slice_mut().expect("contiguous");
            for (row, foot) in p.chunks_exact_mut(3).zip(&i.feet) {
                row.copy_from_slice(foot.as_slice());
            }
            let s = arrays.slip.as_slice_mut().expect("contiguous");
            s.copy_from_slice(&i.foot_slip);
            let h = arrays.foothold.as_slice_mut().expect("contiguous");
            h.copy_from_slice(&foothold_xy(i.swing_foothold));
        }
        d.set_item(com, arrays.com)?;
        d.set_item(contacts, arrays.contacts)?;
        d.set_item(feet, arrays.feet)?;
        d.set_item(slip, arrays.slip)?;
        d.set_item(foothold, arrays.foothold)?;
        Ok(())
    }

    /// The wrapped Rust environment (for the renderer).
    pub fn env(&self) -> &CrawlEnv {
        &self.inner
    }
}

/// A terrain as Python sees it: heights (ny, nx), x0, y0, cell.
type TerrainMap<'py> = (Bound<'py, PyArray2<f64>>, f64, f64, f64);

/// A leg's name as an interned Python string.
fn leg_name(py: Python<'_>, leg: Leg) -> &Bound<'_, PyString> {
    static NAMES: PyOnceLock<[Py<PyString>; 4]> = PyOnceLock::new();
    NAMES.get_or_init(py, || {
        Leg::ALL.map(|l| PyString::intern(py, l.name()).unbind())
    })[leg.index()]
    .bind(py)
}

/// Many crawl environments stepped in one call on threads the batch owns (GIL released).
#[pyclass(module = "littledog._core", name = "CrawlBatch")]
pub struct PyCrawlBatch {
    inner: CrawlBatch,
}

fn flags<'py>(py: Python<'py>, v: &[bool]) -> Bound<'py, PyArray1<bool>> {
    PyArray1::from_slice(py, v)
}

#[pymethods]
impl PyCrawlBatch {
    /// `num_envs` environments made with the keywords of `CrawlEnv` (`width` and `height`
    /// excepted), autoreset in the same step or the next, truncated after
    /// `max_episode_steps`, stepped on `threads` threads.
    #[new]
    #[pyo3(signature = (num_envs, same_step_autoreset, max_episode_steps, threads, **kwargs))]
    fn new(
        num_envs: usize,
        same_step_autoreset: bool,
        max_episode_steps: Option<u64>,
        threads: usize,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let o = EnvArgs::parse(kwargs, false)?.options;
        let auto = if same_step_autoreset {
            AutoReset::SameStep
        } else {
            AutoReset::NextStep
        };
        Ok(PyCrawlBatch {
            inner: CrawlBatch::new(num_envs, o, auto, max_episode_steps, threads).map_err(to_py)?,
        })
    }

    /// Number of environments.
    #[getter]
    fn num_envs(&self) -> usize {
        self.inner.len()
    }

    /// Simulated seconds per step (the control period).
    #[getter]
    fn dt(&self) -> f64 {
        self.inner.envs()[0].options().sim.control_dt
    }

    /// Action dimension.
    #[getter]
    fn action_dim(&self) -> usize {
        self.inner.action_dim()
    }

    /// Observation dimension of each environment.
    #[getter]
    fn obs_dim(&self) -> usize {
        self.inner.obs_dim()
    }

    /// Sets environment `index`'s terrain difficulty (in [0, 1]) from its next reset on.
    fn set_terrain_difficulty(&mut self, index: usize, difficulty: f64) -> PyResult<()> {
        self.inner
            .set_terrain_difficulty(index, difficulty)
            .map_err(to_py)
    }

    /// Each environment's terrain difficulty in its options (what its next reset uses).
    fn terrain_difficulties(&self) -> Vec<f64> {
        self.inner
            .envs()
            .iter()
            .map(|e| e.options().terrain.difficulty)
            .collect()
    }

    /// Pushes environment `index` with a linear impulse (3,) in N·s, world frame.
    fn push(&mut self, index: usize, impulse: &Bound<'_, PyAny>) -> PyResult<()> {
        let v = crate::convert::vector3(impulse, "impulse")?;
        self.inner.push(index, &v).map_err(to_py)
    }

    /// Resets all; `seeds` a list of `num_envs` ints or Nones. Returns the observations,
    /// (num_envs, obs_dim) float32, and a dict of the gait and body facts, one array per key.
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        seeds: Vec<Option<u64>>,
    ) -> PyResult<(Bound<'py, PyArray2<f32>>, Bound<'py, PyDict>)> {
        let obs = self.inner.reset(&seeds).map_err(to_py)?;
        let n = self.inner.len();
        let d = PyDict::new(py);
        set_infos(&d, &self.inner.infos())?;
        Ok((
            PyArray1::from_vec(py, obs).reshape([n, self.inner.obs_dim()])?,
            d,
        ))
    }

    /// One step of every environment with `actions` (num_envs, action_dim). Returns a dict of
    /// fresh arrays: obs, rewards, terminated, truncated, reset, final_obs, the
    /// reward terms and the gait and body facts (`swing_leg` a list of str).
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        actions: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let n = self.inner.len();
        let a = real_array(actions, "actions", &[n, self.inner.action_dim()])?;
        let inner = &mut self.inner;
        let out = py.detach(|| inner.step(&a)).map_err(|e| match e {
            littledog::Error::Invalid { .. } => to_py(e),
            other => PyRuntimeError::new_err(other.to_string()),
        })?;
        let d = PyDict::new(py);
        d.set_item(
            "obs",
            PyArray1::from_vec(py, out.obs).reshape([n, self.inner.obs_dim()])?,
        )?;
        d.set_item("rewards", PyArray1::from_vec(py, out.rewards))?;
        d.set_item("terminated", flags(py, &out.terminated))?;
        d.set_item("truncated", flags(py, &out.truncated))?;
        d.set_item("reset", flags(py, &out.reset))?;
        d.set_item(
            "final_obs",
            PyArray1::from_vec(py, out.final_obs).reshape([n, self.inner.obs_dim()])?,
        )?;
        for (k, name) in RewardTerms::NAMES.iter().enumerate() {
            let v: Vec<f64> = out.terms.iter().map(|t| t.values()[k]).collect();
            d.set_item(name, PyArray1::from_vec(py, v))?;
        }
        set_infos(&d, &out.info)?;
        Ok(d)
    }
}

/// The gait and body facts of every environment into `d`, one array (or list, for
/// `swing_leg` and `fall_cause`) per [`StepInfo::NAMES`] key.
fn set_infos(d: &Bound<'_, PyDict>, infos: &[StepInfo]) -> PyResult<()> {
    let py = d.py();
    let n = infos.len();
    let reals = |f: fn(&StepInfo) -> f64| PyArray1::from_vec(py, infos.iter().map(f).collect());
    let [swing_leg, swinging, progress, steps_taken, margin, com, x, contacts, time, power, feet, slip, limits, diverged, fall_cause, foothold, chosen] =
        StepInfo::NAMES;
    let legs: Vec<&str> = infos.iter().map(|i| i.swing_leg.name()).collect();
    d.set_item(swing_leg, legs)?;
    let swings: Vec<bool> = infos.iter().map(|i| i.swinging).collect();
    d.set_item(swinging, flags(py, &swings))?;
    d.set_item(progress, reals(|i| i.phase_progress))?;
    let taken: Vec<u64> = infos.iter().map(|i| i.steps_taken).collect();
    d.set_item(steps_taken, PyArray1::from_vec(py, taken))?;
    d.set_item(margin, reals(|i| i.stability_margin))?;
    let c: Vec<f64> = infos
        .iter()
        .flat_map(|i| i.com_position.iter().copied())
        .collect();
    d.set_item(com, PyArray1::from_vec(py, c).reshape([n, 3])?)?;
    d.set_item(x, reals(|i| i.com_position.x))?;
    let touch: Vec<bool> = infos.iter().flat_map(|i| i.contacts).collect();
    d.set_item(contacts, PyArray1::from_vec(py, touch).reshape([n, 4])?)?;
    d.set_item(time, reals(|i| i.time))?;
    d.set_item(power, reals(|i| i.mechanical_power))?;
    let f: Vec<f64> = infos
        .iter()
        .flat_map(|i| i.feet.iter().flat_map(|p| p.iter().copied()))
        .collect();
    d.set_item(feet, PyArray1::from_vec(py, f).reshape([n, 4, 3])?)?;
    let s: Vec<f64> = infos.iter().flat_map(|i| i.foot_slip).collect();
    d.set_item(slip, PyArray1::from_vec(py, s).reshape([n, 4])?)?;
    let l: Vec<u64> = infos.iter().map(|i| i.limit_activations as u64).collect();
    d.set_item(limits, PyArray1::from_vec(py, l))?;
    let dv: Vec<bool> = infos.iter().map(|i| i.diverged).collect();
    d.set_item(diverged, flags(py, &dv))?;
    let causes: Vec<&str> = infos.iter().map(|i| fall_name(i.fall_cause)).collect();
    d.set_item(fall_cause, causes)?;
    let h: Vec<f64> = infos
        .iter()
        .flat_map(|i| foothold_xy(i.swing_foothold))
        .collect();
    d.set_item(foothold, PyArray1::from_vec(py, h).reshape([n, 2])?)?;
    let c: Vec<bool> = infos.iter().map(|i| i.swing_foothold.is_some()).collect();
    d.set_item(chosen, flags(py, &c))?;
    Ok(())
}

/// `info["swing_foothold"]`: the foothold's x, y, or zeros without one
/// (`info["swing_foothold_chosen"]` says which).
fn foothold_xy(foothold: Option<nalgebra::Vector2<f64>>) -> [f64; 2] {
    foothold.map_or([0.0; 2], |h| [h.x, h.y])
}

/// `info["fall_cause"]`: the cause's name, or "" while the episode goes on.
fn fall_name(cause: Option<FallCause>) -> &'static str {
    cause.map_or("", FallCause::name)
}
