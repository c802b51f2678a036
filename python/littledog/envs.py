"""Gymnasium environments of the LittleDog crawl: ``littledog/Crawl-v0`` (6-D task action
through the paper's whole-body IK) and ``littledog/JointCrawl-v0`` (12-D joint targets), and
the natively batched vector environment behind ``gymnasium.make_vec``.

The simulation, gait scheduler, controller, observation and reward live in Rust
(:mod:`littledog._core`); this module adds Gymnasium's spaces, argument checking and the
vector-env protocol.
"""

from __future__ import annotations

import inspect
import math
import os
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from littledog import _core

#: Observation size, the bound of every entry (the Rust core clips to it) and the controller
#: names: the core's, as the binding exposes them.
OBS_DIM = _core.OBS_DIM
OBS_BOUND = _core.OBS_BOUND
CONTROLLERS = tuple(_core.CONTROLLERS)
#: The simulation defaults the Rust core owns (physics_dt, control_hz, solver_iterations,
#: pgs_iterations); the environments' signatures take them from here.
_SIM = _core.SIM_DEFAULTS
_NO_CONTROLLER = "controller: JointCrawl-v0 takes no controller (its actions are joints)"
#: Episode length at registration: 20 s at the default 100 Hz.
MAX_EPISODE_STEPS = 2000

# Rust option names -> the Python arguments that set them, for error messages.
_ARG_NAMES = {
    "physics_dt": "physics_dt",
    "control_dt": "control_hz",
    "solver_iterations": "solver_iterations",
    "pgs_iterations": "pgs_iterations",
    "friction": "friction",
    "reset_noise": "reset_noise",
    "reward.forward": "forward_reward_weight",
    "reward.forward_cap": "forward_speed_cap",
    "reward.alive": "alive_reward",
    "reward.control": "ctrl_cost_weight",
    "reward.tilt": "tilt_cost_weight",
    "reward.stability": "stability_reward_weight",
    "num_envs": "num_envs",
    "threads": "threads",
    "max_episode_steps": "max_episode_steps",
}


def _int(name: str, value: Any, low: int, high: int | None = None) -> int:
    """An int (not a bool) in [low, high], or ValueError naming the argument."""
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise ValueError(f"{name} must be an int, got {value!r}")
    if int(value) < low or (high is not None and int(value) > high):
        bounds = f"[{low}, {high}]" if high is not None else f">= {low}"
        raise ValueError(f"{name} must be an int {bounds}, got {value!r}")
    return int(value)


def _real(name: str, value: Any, low: float | None = None, high: float | None = None) -> float:
    """A finite real number in [low, high], or ValueError naming the argument."""
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise ValueError(f"{name} must be a real number, got {value!r}")
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"{name} must be finite, got {value!r}")
    if (low is not None and x < low) or (high is not None and x > high):
        raise ValueError(f"{name} must be in [{low}, {high}], got {value!r}")
    return x


def _core_args(
    mode: str,
    control_hz: float,
    physics_dt: float,
    solver_iterations: int,
    pgs_iterations: int,
    friction: float,
    reset_noise: float,
    forward_reward_weight: float,
    forward_speed_cap: float,
    alive_reward: float,
    ctrl_cost_weight: float,
    tilt_cost_weight: float,
    stability_reward_weight: float,
) -> tuple:
    """Checks the arguments and returns the positional arguments of the Rust constructors.
    The defaults live in one place, :class:`CrawlEnv`'s signature (see ``_env_defaults``)."""
    control_hz = _real("control_hz", control_hz, 1.0, 1000.0)
    physics_dt = _real("physics_dt", physics_dt, 1e-5, 0.02)
    solver_iterations = _int("solver_iterations", solver_iterations, 1, 64)
    pgs_iterations = _int("pgs_iterations", pgs_iterations, 1, 64)
    control_dt = 1.0 / control_hz
    ratio = control_dt / physics_dt
    if abs(ratio - round(ratio)) > 1e-6 * ratio:
        raise ValueError(
            f"control_hz and physics_dt must fit: 1/control_hz = {control_dt} s is not a "
            f"whole multiple of physics_dt = {physics_dt} s"
        )
    weights = tuple(
        _real(n, v, -1e6, 1e6)
        for n, v in [
            ("forward_reward_weight", forward_reward_weight),
            ("forward_speed_cap", forward_speed_cap),
            ("alive_reward", alive_reward),
            ("ctrl_cost_weight", ctrl_cost_weight),
            ("tilt_cost_weight", tilt_cost_weight),
            ("stability_reward_weight", stability_reward_weight),
        ]
    )
    return (
        mode,
        physics_dt,
        control_dt,
        solver_iterations,
        pgs_iterations,
        _real("friction", friction, 0.0, 10.0),
        _real("reset_noise", reset_noise, 0.0, 0.2),
        weights,
    )


def _renamed(err: ValueError) -> ValueError:
    """A core ValueError with the Rust option name replaced by the Python argument's."""
    msg = str(err)
    for rust, py in _ARG_NAMES.items():
        if msg.startswith(f"invalid {rust}:"):
            return ValueError(msg.replace(f"invalid {rust}:", f"invalid {py}:", 1))
    return ValueError(msg)


class CrawlEnv(gym.Env):
    """LittleDog crawling forward on flat ground, commanded through whole-body IK.

    ## Description
    LittleDog is a 2.75 kg point-foot quadruped (Boston Dynamics). Each control step the
    agent commands the velocity of the whole robot's centre of mass (COM) and of the swing
    foot; one of the controllers of *Inverse Kinematics for a Point-Foot Quadruped Robot with
    Dynamic Redundancy Resolution* (the hybrid one by default) maps that 6-D command to the 12
    joints, whose position servos are simulated with rapier3d. A crawl gait scheduler
    decides which foot swings (order HR, FR, HL, FL, one at a time): a four-foot support
    phase of 0.1 s in which only the COM moves, then a swing that ends when the foot touches
    down (after at least 0.1 s) or after 0.8 s. The goal is to walk forward (+x) without
    falling.

    ## Action Space
    ``Box(-1, 1, (6,), float32)``; any real array-like of shape (6,) is accepted and clipped
    to the box; NaN or infinite values raise ``ValueError``.

    | Num | Action | Scale at ±1 | Unit |
    |-----|--------|-------------|------|
    | 0 | COM velocity forward (body heading frame) | 0.15 | m/s |
    | 1 | COM velocity left | 0.10 | m/s |
    | 2 | COM velocity up | 0.05 | m/s |
    | 3 | swing-foot velocity forward (ignored during four-foot phases) | 1.0 | m/s |
    | 4 | swing-foot velocity left (ignored during four-foot phases) | 0.3 | m/s |
    | 5 | swing-foot velocity up (ignored during four-foot phases) | 0.5 | m/s |

    The desired COM and swing-foot positions integrate these velocities and may lead the
    measured ones by at most 2 cm.

    ## Observation Space
    ``Box(-100, 100, (60,), float32)``; always finite (entries are clipped to ±100, which
    only a diverging simulation reaches). "Heading frame": the world turned by
    the body's yaw.

    | Num | Observation | Unit |
    |-----|-------------|------|
    | 0 | body height above the ground | m |
    | 1-4 | body orientation quaternion (w, x, y, z), w ≥ 0 | |
    | 5-7 | body linear velocity, body frame | m/s |
    | 8-10 | body angular velocity, body frame | rad/s |
    | 11-22 | joint angles, FL FR HL HR × (hip roll, hip pitch, knee) | rad |
    | 23-34 | joint rates | rad/s |
    | 35-46 | foot centres relative to the COM, heading frame, FL FR HL HR × (x, y, z) | m |
    | 47-50 | foot contact flags | |
    | 51-54 | gait leg one-hot (the swing foot, or the next one during a four-foot phase) | |
    | 55 | 1 while a foot swings, 0 in a four-foot phase | |
    | 56 | phase progress in [0, 1] | |
    | 57-58 | COM relative to the stance feet's centroid, heading frame (x, y) | m |
    | 59 | static stability margin of the COM over the stance feet | m |

    ## Rewards
    ``reward = forward + alive + control + tilt + stability``, each in ``info``
    (``reward_forward`` …) and adding up to the reward exactly:

    - ``forward``: ``forward_reward_weight`` × COM velocity along world +x (m/s), at most
      ``forward_speed_cap`` (a fall forward earns no more than walking at that speed);
    - ``alive``: ``alive_reward`` per step that does not terminate;
    - ``control``: −``ctrl_cost_weight`` × mean squared action;
    - ``tilt``: −``tilt_cost_weight`` × tilt² (rad², angle between body and world z);
    - ``stability``: ``stability_reward_weight`` × stability margin clipped to ±5 cm.

    ## Info
    ``step`` returns, and ``reset`` returns the entries from ``swing_leg`` on:

    | Key | Type | Meaning |
    |---|---|---|
    | ``reward_forward`` … ``reward_stability`` | float | the reward terms above |
    | ``diverged`` | bool | the simulation blew up (the episode ends) |
    | ``limit_activations`` | int | joints whose position-limit task was active this step |
    | ``swing_leg`` | str | ``"FL"``, ``"FR"``, ``"HL"`` or ``"HR"``: swinging or next |
    | ``swinging`` | bool | a foot is in the air (not a four-foot phase) |
    | ``phase_progress`` | float | progress of the current phase in [0, 1] |
    | ``steps_taken`` | int | swings completed this episode |
    | ``stability_margin`` | float | static stability margin over the stance feet, m |
    | ``com_position`` | ndarray (3,) float64 | COM, world frame, m |
    | ``x_position`` | float | COM x, m |
    | ``contacts`` | ndarray (4,) bool | foot contact flags, FL FR HL HR |
    | ``time`` | float | simulated time since reset, s |
    | ``mechanical_power`` | float | sum over the 12 joints of abs(torque × joint rate), W |
    | ``feet`` | ndarray (4, 3) float64 | foot positions, world frame, m |

    ## Starting State
    The home standing pose plus uniform noise of ±``reset_noise`` rad on every joint, level,
    facing +x at the origin, settled for 50 ms; the gait starts in a four-foot phase before
    the HR swing.

    ## Episode End
    Terminates when the robot falls (tilt above 40°, body below 7 cm, or the body or a knee
    touching the ground) or the simulation diverges (``info["diverged"]``). Truncates after
    ``max_episode_steps`` = 2000 steps (20 s at 100 Hz) when made with ``gymnasium.make``.

    ## Arguments
    | Argument | Default | Meaning |
    |---|---|---|
    | ``controller`` | ``"hybrid"`` | ``"single_leg"``, ``"workspace_centering"`` or ``"hybrid"`` |
    | ``control_hz`` | 100.0 | control rate (LittleDog's host ran about 100 Hz) |
    | ``physics_dt`` | 0.001 | physics step, s (1/control_hz must be a multiple) |
    | ``solver_iterations`` | 1 | rapier solver iterations (substeps per physics step) |
    | ``pgs_iterations`` | 4 | PGS sweeps over the constraints inside each substep |
    | ``friction`` | 1.0 | foot-ground friction coefficient |
    | ``reset_noise`` | 0.02 | joint noise at reset, rad |
    | ``forward_reward_weight`` | 10.0 | per m/s forward |
    | ``forward_speed_cap`` | 0.15 | largest rewarded forward speed, m/s (> 0) |
    | ``alive_reward`` | 0.5 | per step |
    | ``ctrl_cost_weight`` | 0.02 | per mean squared action |
    | ``tilt_cost_weight`` | 2.0 | per rad² of tilt |
    | ``stability_reward_weight`` | 5.0 | per m of margin |
    | ``render_mode`` | None | ``"rgb_array"`` for frames |
    | ``width``, ``height`` | 480, 360 | frame size |

    Invalid values raise ``ValueError`` naming the argument. ``reset(options=...)`` takes no
    options (``None`` or ``{}``); any key raises ``ValueError``. ``reset(seed=None)`` continues
    the environment's own seed sequence, so a run is reproducible from its first seed. The
    ``dt`` property is the simulated time per step, 1/``control_hz`` s, as MujocoEnv's.

    ## Version History
    - v0: initial version. Before the first release its reward was revised (forward speed
      capped at 0.15 m/s, alive bonus 0.1 → 0.5, stability weight 2 → 5) because the first
      weights made falling forward the best return, and its gait sped up (four-foot phases
      0.4 s → 0.1 s, swing-foot scale (0.6, 0.3, 0.4) → (1.0, 0.3, 0.5) m/s) because a
      0.4 s phase capped a crawl below the 7.2 cm/s target. Later its default physics became
      one substep of 4 PGS sweeps per 1 ms step (was 4 substeps of 1 sweep: the same case
      table, about 3× faster; ``solver_iterations=4, pgs_iterations=1`` gives the old
      dynamics), and rapier's multibody became tree-sparse (the same dynamics to f32
      rounding).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 100}
    _mode_arg = "controller"

    def __init__(
        self,
        controller: str = "hybrid",
        control_hz: float = _SIM["control_hz"],
        physics_dt: float = _SIM["physics_dt"],
        solver_iterations: int = _SIM["solver_iterations"],
        pgs_iterations: int = _SIM["pgs_iterations"],
        friction: float = 1.0,
        reset_noise: float = 0.02,
        forward_reward_weight: float = 10.0,
        forward_speed_cap: float = 0.15,
        alive_reward: float = 0.5,
        ctrl_cost_weight: float = 0.02,
        tilt_cost_weight: float = 2.0,
        stability_reward_weight: float = 5.0,
        render_mode: str | None = None,
        width: int = 480,
        height: int = 360,
    ):
        mode = self._mode(controller)
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        width, height = _int("width", width, 16, 4096), _int("height", height, 16, 4096)
        self._args = _core_args(
            mode,
            control_hz,
            physics_dt,
            solver_iterations,
            pgs_iterations,
            friction,
            reset_noise,
            forward_reward_weight,
            forward_speed_cap,
            alive_reward,
            ctrl_cost_weight,
            tilt_cost_weight,
            stability_reward_weight,
        )
        try:
            self._env = _core.CrawlEnv(*self._args)
        except ValueError as e:
            raise _renamed(e) from None
        self._dim = self._env.action_dim
        self.action_space = spaces.Box(-1.0, 1.0, (self._dim,), np.float32)
        self.observation_space = spaces.Box(-OBS_BOUND, OBS_BOUND, (OBS_DIM,), np.float32)
        self.render_mode = render_mode
        self.width, self.height = width, height
        self.metadata = {**type(self).metadata, "render_fps": int(round(float(control_hz)))}
        self._closed = False

    @property
    def dt(self) -> float:
        """Simulated seconds per environment step, 1/``control_hz`` (as MujocoEnv's ``dt``)."""
        return self._args[2]

    @classmethod
    def _mode(cls, controller: str) -> str:
        if controller not in CONTROLLERS:
            raise ValueError(f"controller must be one of {CONTROLLERS}, got {controller!r}")
        return controller

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self._check_open()
        if options:
            raise ValueError(f"options: no reset options are accepted, got {sorted(options)}")
        if seed is not None and (isinstance(seed, bool) or not 0 <= int(seed) < 2**64):
            raise ValueError(f"seed must be an int in [0, 2**64), got {seed!r}")
        obs = self._env.reset(None if seed is None else int(seed))
        return obs, self._env.info()

    def step(self, action):
        if self._closed:
            raise RuntimeError("the environment is closed")
        # The core takes any real array-like of shape (dim,) (float32/float64 arrays without
        # a conversion), rejects other shapes, complex, NaN or infinite values (ValueError,
        # nothing changes) and clips to [-1, 1]; it returns a float reward and a bool.
        obs, reward, terminated, info = self._env.step(action)
        return obs, reward, terminated, False, info

    def push(self, impulse) -> None:
        """Pushes the body with a linear impulse (3,) in N·s, world frame, before the next
        step (a disturbance for robustness tests; not replayed when pickling)."""
        self._check_open()
        self._env.push(np.asarray(impulse, dtype=np.float64))

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        self._check_open()
        return self._env.render(self.width, self.height)

    def close(self):
        self._closed = True

    def _check_open(self):
        if self._closed:
            raise RuntimeError("the environment is closed")


class JointCrawlEnv(CrawlEnv):
    """LittleDog crawling forward on flat ground, commanded joint by joint.

    The same robot, gait scheduler, observation, reward, start and end as
    :class:`CrawlEnv` (see there), as the baseline that shows what the low-dimensional task
    action buys.

    ## Action Space
    ``Box(-1, 1, (12,), float32)``: joint position targets, ``home + 0.6 rad × action``
    (clipped to the joint limits), FL FR HL HR × (hip roll, hip pitch, knee). Any real
    array-like of shape (12,) is accepted and clipped; NaN or infinite values raise
    ``ValueError``.

    ## Arguments
    As :class:`CrawlEnv` but without ``controller``.

    ## Version History
    - v0: initial version; its default physics changed with :class:`CrawlEnv`'s (see there).
    """

    def __init__(self, **kwargs):
        if "controller" in kwargs:
            raise ValueError(
                "controller: JointCrawl-v0 takes no controller (its actions are joints)"
            )
        super().__init__(controller="joint", **kwargs)

    @classmethod
    def _mode(cls, controller: str) -> str:
        return "joint"


def _env_defaults() -> dict[str, Any]:
    """The simulation and reward arguments of :class:`CrawlEnv` with their defaults."""
    params = inspect.signature(CrawlEnv.__init__).parameters
    core = list(inspect.signature(_core_args).parameters)[1:]
    return {name: params[name].default for name in core}


def _autoreset_mode(mode: Any) -> AutoresetMode:
    if isinstance(mode, AutoresetMode):
        return mode
    if isinstance(mode, str):
        key = mode.replace("_", "").replace("-", "").lower()
        for m in AutoresetMode:
            if key in (m.value.lower(), m.name.replace("_", "").lower()):
                return m
    raise ValueError(
        "autoreset_mode must be AutoresetMode.NEXT_STEP or SAME_STEP (or their names), "
        f"got {mode!r}"
    )


class CrawlVectorEnv(VectorEnv):
    """``num_envs`` crawl environments stepped in one Rust call on threads the batch owns.

    What ``gymnasium.make_vec("littledog/Crawl-v0", num_envs=N)`` returns. Same arguments as
    :class:`CrawlEnv` (``render_mode`` excepted), plus ``num_envs``, ``max_episode_steps``
    (truncation; ``make_vec`` passes the registered 2000), ``autoreset_mode`` (NEXT_STEP,
    gymnasium's default, or SAME_STEP, whose ``info["final_obs"]`` holds the last observations
    of the episodes that ended) and ``threads`` (default: the CPU count, at most ``num_envs``).
    ``reset(seed=s)`` seeds the environments with s, s+1, …, s+N−1, so the vector env equals
    N single environments with those seeds.
    """

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}
    _single = CrawlEnv

    def __init__(
        self,
        num_envs: int = 1,
        max_episode_steps: int | None = MAX_EPISODE_STEPS,
        autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP,
        threads: int | None = None,
        controller: str = "hybrid",
        **kwargs,
    ):
        num_envs = _int("num_envs", num_envs, 1)
        if kwargs.get("render_mode") is not None:
            raise ValueError("render_mode: the vector environment does not render")
        kwargs.pop("render_mode", None)
        mode = self._single._mode(controller)
        self._autoreset = _autoreset_mode(autoreset_mode)
        if self._autoreset not in (AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP):
            raise ValueError(f"autoreset_mode {self._autoreset} is not supported")
        if threads is None:
            threads = min(int(num_envs), os.cpu_count() or 1)
        threads = _int("threads", threads, 1)
        if max_episode_steps is not None and (
            isinstance(max_episode_steps, bool) or int(max_episode_steps) < 1
        ):
            raise ValueError(
                f"max_episode_steps must be a positive int or None, got {max_episode_steps!r}"
            )
        defaults = _env_defaults()
        unknown = set(kwargs) - set(defaults) - {"width", "height"}
        if unknown:
            raise ValueError(f"unknown arguments: {sorted(unknown)}")
        settings = {**defaults, **{k: v for k, v in kwargs.items() if k in defaults}}
        control_hz = settings["control_hz"]
        args = _core_args(mode, **settings)
        try:
            self._batch = _core.CrawlBatch(
                int(num_envs),
                *args,
                self._autoreset == AutoresetMode.SAME_STEP,
                None if max_episode_steps is None else int(max_episode_steps),
                int(threads),
            )
        except ValueError as e:
            raise _renamed(e) from None
        self.num_envs = int(num_envs)
        dim = self._batch.action_dim
        self.single_action_space = spaces.Box(-1.0, 1.0, (dim,), np.float32)
        self.single_observation_space = spaces.Box(-OBS_BOUND, OBS_BOUND, (OBS_DIM,), np.float32)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.metadata = {
            **type(self).metadata,
            "autoreset_mode": self._autoreset,
            "render_fps": int(round(float(control_hz))),
        }
        self._dim = dim
        self.render_mode = None
        self._closed = False

    def reset(self, *, seed: int | list[int | None] | None = None, options: dict | None = None):
        super().reset(seed=seed if seed is None or isinstance(seed, int | np.integer) else None)
        if self._closed:
            raise RuntimeError("the environment is closed")
        if options:
            raise ValueError(f"options: no reset options are accepted, got {sorted(options)}")
        if seed is None:
            seeds = [None] * self.num_envs
        elif isinstance(seed, int | np.integer) and not isinstance(seed, bool):
            seeds = [int(seed) + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"seed: expected {self.num_envs} seeds, got {len(seeds)}")
        return self._batch.reset(seeds), {}

    def step(self, actions):
        if self._closed:
            raise RuntimeError("the environment is closed")
        a = actions
        if not (
            type(a) is np.ndarray and a.dtype.char in "fd" and a.shape == (self.num_envs, self._dim)
        ):
            if np.iscomplexobj(actions):
                raise ValueError("actions must be real-valued, got complex values")
            try:
                a = np.asarray(actions, dtype=np.float64)
            except (TypeError, ValueError) as e:
                raise ValueError(f"actions must be a real-valued array: {e}") from e
            if a.shape != (self.num_envs, self._dim):
                raise ValueError(
                    f"actions must have shape ({self.num_envs}, {self._dim}), got {a.shape}"
                )
        # The core rejects NaN or infinite values (ValueError, nothing changes) and clips.
        out = self._batch.step(a)
        infos: dict[str, Any] = {}
        for key in (
            "reward_forward",
            "reward_alive",
            "reward_control",
            "reward_tilt",
            "reward_stability",
            "diverged",
        ):
            infos[key] = out[key]
            infos[f"_{key}"] = np.ones(self.num_envs, dtype=bool)
        if self._autoreset == AutoresetMode.SAME_STEP:
            ended = out["terminated"] | out["truncated"]
            if ended.any():
                final = np.empty(self.num_envs, dtype=object)
                for i in range(self.num_envs):
                    final[i] = out["final_obs"][i].copy() if ended[i] else None
                infos["final_obs"] = final
                infos["_final_obs"] = ended.copy()
        return out["obs"], out["rewards"], out["terminated"], out["truncated"], infos

    def push(self, index: int, impulse) -> None:
        """Pushes environment ``index`` with a linear impulse (3,) in N·s, world frame."""
        if self._closed:
            raise RuntimeError("the environment is closed")
        index = _int("index", index, 0, self.num_envs - 1)
        self._batch.push(index, np.asarray(impulse, dtype=np.float64))

    def close_extras(self, **kwargs):
        self._closed = True


class JointCrawlVectorEnv(CrawlVectorEnv):
    """The batched :class:`JointCrawlEnv`: ``make_vec("littledog/JointCrawl-v0", num_envs=N)``."""

    _single = JointCrawlEnv

    def __init__(self, num_envs: int = 1, **kwargs):
        if "controller" in kwargs:
            raise ValueError(
                "controller: JointCrawl-v0 takes no controller (its actions are joints)"
            )
        super().__init__(num_envs=num_envs, controller="joint", **kwargs)
