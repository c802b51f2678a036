//! `littledog._core.CrawlEnv` and `littledog._core.CrawlBatch`: the Rust crawl environments
//! for the Python wrappers in `littledog.envs` and `littledog.sb3`. Conversions and errors only;
//! batched steps release the GIL.

use littledog::controller::ControllerKind;
use littledog::env::{
    ActionMode, AutoReset, CrawlBatch, CrawlEnv, EnvOptions, RewardTerms, OBS_DIM,
};
use littledog::model::Leg;
use littledog::render::{RenderOptions, Renderer};
use numpy::{PyArray1, PyArray2, PyArray3, PyArrayMethods};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::intern;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyDict;

use crate::convert::{real_array, to_py};

/// Options shared by the single and batched environments, from the constructor arguments.
fn env_options(args: &CtorArgs) -> PyResult<EnvOptions> {
    let (
        mode,
        physics_dt,
        control_dt,
        solver_iterations,
        pgs_iterations,
        friction,
        reset_noise,
        reward,
    ) = args.clone();
    let mode = if mode == "joint" {
        ActionMode::Joint
    } else {
        ActionMode::Task(mode.parse::<ControllerKind>().map_err(to_py)?)
    };
    let mut o = EnvOptions {
        mode,
        reset_noise,
        ..EnvOptions::default()
    };
    o.sim.physics_dt = physics_dt;
    o.sim.control_dt = control_dt;
    o.sim.solver_iterations = solver_iterations;
    o.sim.pgs_iterations = pgs_iterations;
    o.sim.friction = Some(friction);
    (
        o.reward.forward,
        o.reward.forward_cap,
        o.reward.alive,
        o.reward.control,
        o.reward.tilt,
        o.reward.stability,
    ) = reward;
    o.validate().map_err(to_py)?;
    Ok(o)
}

/// A dict with every key of a step's `info` (values None), made from the first step's `info`
/// and copied for each later step.
static STEP_INFO_TEMPLATE: PyOnceLock<Py<PyDict>> = PyOnceLock::new();

/// The array-valued entries of `info`: `com_position` (3,) and `feet` (4, 3) float64 in
/// metres, world frame, and `contacts` (4,) bool, FL FR HL HR. Arrays rather than lists: three
/// objects instead of seven lists and nineteen numbers per step.
struct InfoArrays<'py> {
    com: Bound<'py, PyArray1<f64>>,
    contacts: Bound<'py, PyArray1<bool>>,
    feet: Bound<'py, PyArray2<f64>>,
}

impl<'py> InfoArrays<'py> {
    fn new(py: Python<'py>) -> Self {
        InfoArrays {
            com: PyArray1::zeros(py, 3, false),
            contacts: PyArray1::from_slice(py, &[false; 4]),
            feet: PyArray2::zeros(py, [4, 3], false),
        }
    }
}

fn set_terms(d: &Bound<'_, PyDict>, t: &RewardTerms) -> PyResult<()> {
    let py = d.py();
    d.set_item(intern!(py, "reward_forward"), t.forward)?;
    d.set_item(intern!(py, "reward_alive"), t.alive)?;
    d.set_item(intern!(py, "reward_control"), t.control)?;
    d.set_item(intern!(py, "reward_tilt"), t.tilt)?;
    d.set_item(intern!(py, "reward_stability"), t.stability)?;
    Ok(())
}

/// The constructor's positional arguments (mode, physics_dt, control_dt, solver_iterations,
/// pgs_iterations, friction, reset_noise, reward weights: forward, forward_cap, alive, control,
/// tilt, stability).
type CtorArgs = (
    String,
    f64,
    f64,
    usize,
    usize,
    f64,
    f64,
    (f64, f64, f64, f64, f64, f64),
);
/// What `step` returns: (observation, reward, terminated, info).
type StepReturn<'py> = (Bound<'py, PyArray1<f32>>, f64, bool, Bound<'py, PyDict>);

/// One crawl environment (see `littledog.envs.CrawlEnv` for the documented wrapper).
#[pyclass(module = "littledog._core", name = "CrawlEnv")]
pub struct PyCrawlEnv {
    inner: CrawlEnv,
    args: CtorArgs,
    renderer: Option<Renderer>,
}

#[pymethods]
impl PyCrawlEnv {
    #[new]
    #[pyo3(signature = (mode, physics_dt, control_dt, solver_iterations, pgs_iterations, friction, reset_noise, reward))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        mode: String,
        physics_dt: f64,
        control_dt: f64,
        solver_iterations: usize,
        pgs_iterations: usize,
        friction: f64,
        reset_noise: f64,
        reward: (f64, f64, f64, f64, f64, f64),
    ) -> PyResult<Self> {
        PyCrawlEnv::from_args((
            mode,
            physics_dt,
            control_dt,
            solver_iterations,
            pgs_iterations,
            friction,
            reset_noise,
            reward,
        ))
    }
    /// Action dimension.
    #[getter]
    fn action_dim(&self) -> usize {
        self.inner.action_dim()
    }

    /// Observation dimension.
    #[getter]
    fn obs_dim(&self) -> usize {
        OBS_DIM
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
        let obs = PyArray1::<f32>::zeros(py, OBS_DIM, false);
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
        // of a dict grown key by key; the first step grows one and leaves the template). If
        // the step fails they are dropped; nothing changed.
        let obs = PyArray1::<f32>::zeros(py, OBS_DIM, false);
        let template = STEP_INFO_TEMPLATE.get(py);
        let info = match template {
            Some(t) => t.bind(py).copy()?,
            None => PyDict::new(py),
        };
        let arrays = InfoArrays::new(py);
        let out = self.inner.step(&a).map_err(to_py)?;
        self.observe_into(&obs);
        set_terms(&info, &out.terms)?;
        info.set_item(intern!(py, "diverged"), out.diverged)?;
        info.set_item(intern!(py, "limit_activations"), out.limit_activations)?;
        self.fill_info(&info, arrays)?;
        if template.is_none() {
            let keys = PyDict::new(py);
            for k in info.keys() {
                keys.set_item(k, py.None())?;
            }
            // Another environment may have set it first: same keys either way.
            let _ = STEP_INFO_TEMPLATE.set(py, keys.unbind());
        }
        Ok((obs, out.terms.total(), out.terminated, info))
    }

    /// Gait and body facts for `info` (also used after reset).
    fn info<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        self.fill_info(&d, InfoArrays::new(py))?;
        Ok(d)
    }

    /// A fresh (height, width, 3) uint8 frame of the current state (camera follows the body).
    fn render<'py>(
        &mut self,
        py: Python<'py>,
        width: u32,
        height: u32,
    ) -> PyResult<Bound<'py, PyArray3<u8>>> {
        let stale = self
            .renderer
            .as_ref()
            .is_none_or(|r| r.options().width != width || r.options().height != height);
        if stale {
            let options = RenderOptions {
                width,
                height,
                ..RenderOptions::default()
            };
            self.renderer = Some(Renderer::new(options).map_err(to_py)?);
        }
        let renderer = self.renderer.as_mut().expect("renderer just built");
        let frame = renderer.render(self.inner.model(), self.inner.state());
        PyArray1::from_vec(py, frame).reshape([height as usize, width as usize, 3])
    }

    /// Wall time inside the Rust step since the last `reset_timings()`: a dict with `steps`,
    /// `physics`, `controller` and `total` (seconds).
    fn timings<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let t = self.inner.timings();
        let d = PyDict::new(py);
        d.set_item("steps", t.steps)?;
        d.set_item("physics", t.physics)?;
        d.set_item("controller", t.controller)?;
        d.set_item("total", t.total)?;
        Ok(d)
    }

    /// Zeroes the step timings.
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
        d.set_item("args", self.args.clone())?;
        let (seed, actions) = self.inner.episode();
        d.set_item("seed", seed)?;
        d.set_item("actions", actions.to_vec())?;
        d.set_item("done", self.inner.done())?;
        Ok(d)
    }

    fn __setstate__(&mut self, state: &Bound<'_, PyDict>) -> PyResult<()> {
        let get = |k: &str| {
            state
                .get_item(k)?
                .ok_or_else(|| PyValueError::new_err(format!("pickled CrawlEnv lacks {k:?}")))
        };
        let args: CtorArgs = get("args")?.extract()?;
        let mut fresh = PyCrawlEnv::from_args(args)?;
        let seed: u64 = get("seed")?.extract()?;
        let actions: Vec<f64> = get("actions")?.extract()?;
        fresh.inner.replay(seed, &actions).map_err(to_py)?;
        *self = fresh;
        Ok(())
    }

    fn __getnewargs__(&self) -> CtorArgs {
        self.args.clone()
    }
}

impl PyCrawlEnv {
    fn from_args(args: CtorArgs) -> PyResult<Self> {
        let o = env_options(&args)?;
        Ok(PyCrawlEnv {
            inner: CrawlEnv::new(o).map_err(to_py)?,
            args,
            renderer: None,
        })
    }

    /// Writes the current observation in place into `obs`, a 1-D float32 array of `OBS_DIM`
    /// this binding has just created (no Rust Vec and no owner object behind it).
    fn observe_into(&self, obs: &Bound<'_, PyArray1<f32>>) {
        // SAFETY: callers pass an array they created and have not shared yet; a new 1-D
        // array is contiguous.
        let buf = unsafe { obs.as_slice_mut() }.expect("a new 1-D array is contiguous");
        self.inner.observe(buf);
    }

    /// Writes the gait and body facts of `info` into `d`; the array-valued ones go into
    /// `arrays` (allocated by the caller, before the physics step when stepping).
    fn fill_info(&self, d: &Bound<'_, PyDict>, arrays: InfoArrays<'_>) -> PyResult<()> {
        let py = d.py();
        let s = self.inner.state();
        let g = self.inner.gait();
        let leg = match g.leg() {
            Leg::FL => intern!(py, "FL"),
            Leg::FR => intern!(py, "FR"),
            Leg::HL => intern!(py, "HL"),
            Leg::HR => intern!(py, "HR"),
        };
        d.set_item(intern!(py, "swing_leg"), leg)?;
        d.set_item(intern!(py, "swinging"), g.swinging())?;
        d.set_item(intern!(py, "phase_progress"), g.progress())?;
        d.set_item(intern!(py, "steps_taken"), g.steps_taken())?;
        d.set_item(
            intern!(py, "stability_margin"),
            self.inner.stability_margin(),
        )?;
        d.set_item(intern!(py, "x_position"), s.com.x)?;
        d.set_item(intern!(py, "time"), s.time)?;
        let power: f64 = s
            .torques
            .iter()
            .zip(s.qdot.iter())
            .map(|(t, w)| (t * w).abs())
            .sum();
        d.set_item(intern!(py, "mechanical_power"), power)?;
        // SAFETY: the arrays were created by `InfoArrays::new`, are contiguous, and nothing
        // else refers to them yet.
        unsafe {
            let com = arrays.com.as_slice_mut().expect("contiguous");
            com.copy_from_slice(s.com.as_slice());
            let contacts = arrays.contacts.as_slice_mut().expect("contiguous");
            contacts.copy_from_slice(&s.contacts);
            let feet = arrays.feet.as_slice_mut().expect("contiguous");
            for (row, f) in feet.chunks_exact_mut(3).zip(&s.feet) {
                row.copy_from_slice(f.as_slice());
            }
        }
        d.set_item(intern!(py, "com_position"), arrays.com)?;
        d.set_item(intern!(py, "contacts"), arrays.contacts)?;
        d.set_item(intern!(py, "feet"), arrays.feet)?;
        Ok(())
    }

    /// The wrapped Rust environment (for the renderer).
    pub fn env(&self) -> &CrawlEnv {
        &self.inner
    }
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
    #[new]
    #[pyo3(signature = (num_envs, mode, physics_dt, control_dt, solver_iterations, pgs_iterations, friction, reset_noise, reward,
        same_step_autoreset, max_episode_steps, threads))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        num_envs: usize,
        mode: String,
        physics_dt: f64,
        control_dt: f64,
        solver_iterations: usize,
        pgs_iterations: usize,
        friction: f64,
        reset_noise: f64,
        reward: (f64, f64, f64, f64, f64, f64),
        same_step_autoreset: bool,
        max_episode_steps: Option<u64>,
        threads: usize,
    ) -> PyResult<Self> {
        let o = env_options(&(
            mode,
            physics_dt,
            control_dt,
            solver_iterations,
            pgs_iterations,
            friction,
            reset_noise,
            reward,
        ))?;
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

    /// Action dimension.
    #[getter]
    fn action_dim(&self) -> usize {
        self.inner.action_dim()
    }

    /// Pushes environment `index` with a linear impulse (3,) in N·s, world frame.
    fn push(&mut self, index: usize, impulse: &Bound<'_, PyAny>) -> PyResult<()> {
        let v = crate::convert::vector3(impulse, "impulse")?;
        self.inner.push(index, &v).map_err(to_py)
    }

    /// Resets all; `seeds` a list of `num_envs` ints or Nones. Returns (num_envs, 60) float32.
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        seeds: Vec<Option<u64>>,
    ) -> PyResult<Bound<'py, PyArray2<f32>>> {
        let obs = self.inner.reset(&seeds).map_err(to_py)?;
        let n = self.inner.len();
        PyArray1::from_vec(py, obs).reshape([n, OBS_DIM])
    }

    /// One step of every environment with `actions` (num_envs, action_dim). Returns a dict of
    /// fresh arrays: obs, rewards, terminated, truncated, diverged, reset, final_obs, and the
    /// reward terms.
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
            PyArray1::from_vec(py, out.obs).reshape([n, OBS_DIM])?,
        )?;
        d.set_item("rewards", PyArray1::from_vec(py, out.rewards))?;
        d.set_item("terminated", flags(py, &out.terminated))?;
        d.set_item("truncated", flags(py, &out.truncated))?;
        d.set_item("diverged", flags(py, &out.diverged))?;
        d.set_item("reset", flags(py, &out.reset))?;
        d.set_item(
            "final_obs",
            PyArray1::from_vec(py, out.final_obs).reshape([n, OBS_DIM])?,
        )?;
        for (name, f) in [
            (
                "reward_forward",
                (|t: &RewardTerms| t.forward) as fn(&RewardTerms) -> f64,
            ),
            ("reward_alive", |t| t.alive),
            ("reward_control", |t| t.control),
            ("reward_tilt", |t| t.tilt),
            ("reward_stability", |t| t.stability),
        ] {
            d.set_item(
                name,
                PyArray1::from_vec(py, out.terms.iter().map(f).collect()),
            )?;
        }
        Ok(d)
    }
}

/// The simulation's defaults (`littledog::sim::SimOptions::default()`), which the Python
/// environments' signatures take: `physics_dt` (s), `control_hz`, `solver_iterations`,
/// `pgs_iterations`.
pub fn sim_defaults(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let o = littledog::sim::SimOptions::default();
    let d = PyDict::new(py);
    d.set_item("physics_dt", o.physics_dt)?;
    d.set_item("control_hz", 1.0 / o.control_dt)?;
    d.set_item("solver_iterations", o.solver_iterations)?;
    d.set_item("pgs_iterations", o.pgs_iterations)?;
    Ok(d)
}
