"""Gymnasium environments of the LittleDog crawl, version 1: ``littledog/Crawl-v1`` (6-D task
action through the paper's whole-body IK) and ``littledog/JointCrawl-v1`` (12-D joint
targets), their learned-crawl variants (``CrawlBrisk-v1``, ``JointCrawlBrisk-v1``: a
reference crawl and a reward for a crawl's gait), their rough-terrain variants with perception
(``CrawlRough-v1``, ``JointCrawlRough-v1``), and the natively batched vector environments behind
``gymnasium.make_vec``. Their arguments are the typed groups of :mod:`littledog.config`.

The simulation, gait scheduler, controller, observation and reward live in Rust
(:mod:`littledog._core`); this module adds Gymnasium's spaces, the groups' conversion and the
vector-env protocol. :mod:`littledog.envs_v0` keeps version 0's flat keywords.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from littledog import _core, config, gaits
from littledog.config import ActionScale, Gait, Physics, Randomization, Reward, Terrain

#: Observation size, the bound of every entry (the Rust core clips to it) and the controller
#: names: the core's, as the binding exposes them.
OBS_DIM = _core.OBS_DIM
OBS_BOUND = _core.OBS_BOUND
#: Entries perception appends to the observation (``perception=True``).
PERCEPTION_DIM = _core.PERCEPTION_DIM
#: The terrain boards (``Terrain.kind``), the flat ground first.
TERRAINS = tuple(_core.TERRAINS)
#: What ``domain_randomization=True`` randomises, and over which ranges.
RANDOMIZATION_DEFAULTS = dict(_core.RANDOMIZATION_DEFAULTS)
CONTROLLERS = tuple(_core.CONTROLLERS)
#: The ``info`` keys of the reward terms and of the gait and body facts (the core's names).
REWARD_TERMS = tuple(_core.REWARD_TERMS)
INFO_KEYS = tuple(_core.INFO_KEYS)
#: What every invalid argument raises: a ``ValueError`` whose ``argument`` names it.
InvalidArgument = _core.InvalidArgument
#: The core's defaults (the groups' defaults come from here too).
_D = _core.ENV_DEFAULTS
#: The groups' defaults (immutable, so shared by every signature).
_REWARD, _PHYSICS, _TERRAIN, _SCALE = Reward(), Physics(), Terrain(), ActionScale()
#: Episode length at registration: 20 s at the default 100 Hz.
MAX_EPISODE_STEPS = 2000


def _int(name: str, value: Any, low: int, high: int | None = None) -> int:
    """An int (not a bool) in [low, high], or InvalidArgument naming the argument (for the
    vector environment's own arguments, which the core does not see)."""
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise _invalid(name, f"{name} must be an int, got {value!r}")
    if int(value) < low or (high is not None and int(value) > high):
        bounds = f"[{low}, {high}]" if high is not None else f">= {low}"
        raise _invalid(name, f"{name} must be an int {bounds}, got {value!r}")
    return int(value)


def _invalid(name: str, message: str) -> InvalidArgument:
    err = InvalidArgument(message)
    err.argument = name
    return err


def core_arguments(
    mode: str,
    controller: str | None,
    gait: Any,
    reward: Any,
    physics: Any,
    terrain: Any,
    perception: Any,
    domain_randomization: Any,
    action_scale: Any,
    reset_noise_scale: Any,
    width: Any = _D["width"],
    height: Any = _D["height"],
) -> dict[str, Any]:
    """The core's keywords for version 1's arguments, each group checked (names and types,
    InvalidArgument with the full path) and converted by :func:`littledog.config.core_kwargs`."""
    groups = {
        "gait": Gait.build(gait),
        "reward": Reward.build(reward),
        "physics": Physics.build(physics),
        "terrain": Terrain.build(terrain),
        "perception": config._Flag().check(perception, "perception"),
        "domain_randomization": config.randomization(domain_randomization),
        "action_scale": ActionScale.build(action_scale),
        "reset_noise_scale": config._Real().check(reset_noise_scale, "reset_noise_scale"),
    }
    if width is not None:
        groups["width"], groups["height"] = width, height
    if controller is not None:
        groups["controller"] = controller
    return {"mode": mode, **config.core_kwargs(groups)}


class _CoreEnv(gym.Env):
    """What both versions' single environments share: everything but the arguments."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 100}
    #: The core's action mode: task space (a controller maps the 6-D action to the joints).
    _mode = "task"

    def _setup(self, core: dict[str, Any], render_mode: str | None, rename=None) -> None:
        if render_mode not in (None, "rgb_array"):
            raise _invalid(
                "render_mode", f"render_mode must be None or 'rgb_array', got {render_mode!r}"
            )
        try:
            self._env = _core.CrawlEnv(**core)
        except InvalidArgument as err:
            raise (rename or (lambda e: e))(err) from None
        self._dim = self._env.action_dim
        self.action_space = spaces.Box(-1.0, 1.0, (self._dim,), np.float32)
        self.observation_space = spaces.Box(-OBS_BOUND, OBS_BOUND, (self._env.obs_dim,), np.float32)
        self.render_mode = render_mode
        self.width = int(core.get("width", _D["width"]))
        self.height = int(core.get("height", _D["height"]))
        self.metadata = {**type(self).metadata, "render_fps": int(round(1.0 / self.dt))}
        self._closed = False

    @property
    def dt(self) -> float:
        """Simulated seconds per environment step, 1/``control_hz`` (as MujocoEnv's ``dt``)."""
        return self._env.dt

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self._check_open()
        difficulty = _reset_difficulty(options)
        if seed is not None and (isinstance(seed, bool) or not 0 <= int(seed) < 2**64):
            raise _invalid("seed", f"seed must be an int in [0, 2**64), got {seed!r}")
        if difficulty is not None:
            self._env.set_terrain_difficulty(difficulty)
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

    def set_terrain_difficulty(self, difficulty: float) -> None:
        """Sets the terrain difficulty, in [0, 1], from the next reset on."""
        self._check_open()
        self._env.set_terrain_difficulty(_real("terrain_difficulty", difficulty))

    def physics_variation(self) -> dict:
        """This episode's drawn physics (domain randomisation): ``friction`` (None: not
        randomised), ``body_mass_scale``, ``body_com_offset`` (3,), ``kp_scale``,
        ``kd_scale``."""
        return self._env.physics_variation()

    def ground_height(self, x: float, y: float) -> float:
        """The ground's height at (x, y) this episode, m (0 on the flat ground)."""
        return self._env.ground_height(float(x), float(y))

    def terrain_map(self):
        """This episode's board as ``(heights, x0, y0, cell)``, ``heights[i, j]`` the ground at
        x = x0 + j·cell, y = y0 + i·cell (float64, m); None on the flat ground."""
        return self._env.terrain_map()

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        self._check_open()
        return self._env.render()

    def close(self):
        self._closed = True

    def _check_open(self):
        if self._closed:
            raise RuntimeError("the environment is closed")


class CrawlEnv(_CoreEnv):
    """LittleDog crawling forward on flat ground or a terrain board, commanded through
    whole-body IK.

    ## Description
    LittleDog is a 2.75 kg point-foot quadruped (Boston Dynamics). Each control step the
    agent commands the velocity of the whole robot's centre of mass (COM) and of the swing
    foot; one of the controllers of *Inverse Kinematics for a Point-Foot Quadruped Robot with
    Dynamic Redundancy Resolution* (the hybrid one by default) maps that 6-D command to the 12
    joints, whose position servos are simulated with rapier3d. A crawl gait scheduler
    decides which foot swings (order HR, FR, HL, FL, one at a time): a four-foot support
    phase of ``gait.shift_s`` (0.1 s) in which only the COM moves, then a swing that ends when
    the foot touches down (after at least 0.1 s) or after 0.8 s. The goal is to walk forward
    (+x) without falling.

    ``gait`` adds a reference crawl that the actions add to (a residual policy; with zero
    actions it crawls on its own): a lift-off, a lift-off gate and a COM guard for static
    stability, a reference swing to searched footholds, a reference COM shift, height and
    push (:class:`littledog.config.Gait`; named presets in :mod:`littledog.gaits`).
    ``terrain`` puts a board in the way, in the spirit of DARPA Learning Locomotion (7.2 cm/s
    over obstacles up to 10.7 cm): ``"rough"`` (rocks), ``"steps"``, ``"slope"``,
    ``"barrier"`` or ``"course"`` (the four in sequence), 1.2 m long after a flat start pad,
    its obstacles ``terrain.difficulty`` × 10.7 cm high, a new board every episode from its
    seed.

    ## Action Space
    ``Box(-1, 1, (6,), float32)``; any real array-like of shape (6,) is accepted and clipped
    to the box; NaN or infinite values raise ``ValueError``.

    | Num | Action | Scale at ±1 (``action_scale``) | Unit |
    |-----|--------|-------------|------|
    | 0 | COM velocity forward (body heading frame) | 0.15 | m/s |
    | 1 | COM velocity left | 0.10 | m/s |
    | 2 | COM velocity up | 0.05 | m/s |
    | 3 | swing-foot velocity forward (ignored during four-foot phases) | 1.0 | m/s |
    | 4 | swing-foot velocity left (ignored during four-foot phases) | 0.3 | m/s |
    | 5 | swing-foot velocity up (ignored during four-foot phases) | 0.5 | m/s |

    The desired COM and swing-foot positions integrate these velocities (added to the
    reference gait's, if any) and may lead the measured ones by at most 2 cm.

    ## Observation Space
    ``Box(-100, 100, (60,), float32)``, or ``(145,)`` with ``perception=True``; always
    finite (entries are clipped to ±100, which only a diverging simulation reaches).
    "Heading frame": the world turned by the body's yaw.

    | Num | Observation | Unit |
    |-----|-------------|------|
    | 0 | body height above the local ground (the mean ground height under the feet) | m |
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
    | 60-95 | perception: body height above the ground, 3 × 3 grid 4 cm apart at each foot | m |
    | 96-144 | perception: the same on x = 0, 5, …, 30 cm × y = −15, …, 15 cm ahead | m |

    ## Rewards
    ``reward = forward + survive + ctrl + tilt + stability + slip + swing_contact +
    action_rate + clearance + stance_off + contact_change``, each in ``info``
    (``reward_forward`` … ``reward_contact_change``, as Ant-v5 names its terms) and adding up
    to the reward exactly; the weights are :class:`littledog.config.Reward`'s:

    - ``forward``: ``forward_reward_weight`` × COM velocity along world +x (m/s), at most
      ``forward_speed_cap``;
    - ``survive``: ``healthy_reward`` per step that does not terminate;
    - ``ctrl``: −``ctrl_cost_weight`` × mean squared action;
    - ``tilt``: −``tilt_cost_weight`` × tilt² (rad², angle between body and world z);
    - ``stability``: ``stability_reward_weight`` × stability margin clipped to ±5 cm;
    - ``slip``: −``slip_cost_weight`` × the summed slip speed (m/s, ``info["foot_slip"]`` / Δt)
      of the feet on the ground at both ends of the step (off by default);
    - ``swing_contact``: −``swing_contact_cost_weight`` in a step whose swing foot touches the
      ground and goes on swinging (off by default);
    - ``action_rate``: −``action_rate_cost_weight`` × mean squared change of the (clipped)
      action from the step before (off by default);
    - ``clearance``: −``clearance_cost_weight`` × how far (m) the swing foot's lowest point is
      below ``clearance_target`` (3 cm) above the ground, in a step with a foot swinging (off
      by default);
    - ``stance_off``: −``stance_off_cost_weight`` per foot of the gait's stance (all four in a
      four-foot phase, the other three in a swing) without ground contact (off by default);
    - ``contact_change``: −``contact_change_cost_weight`` per foot that touched down or lifted
      off in the step (off by default).

    ## Info
    ``step`` returns, and ``reset`` returns all but the reward terms: the reward terms,
    ``swing_leg`` (``"FL"`` … ``"HR"``, swinging or next), ``swinging``, ``phase_progress``,
    ``steps_taken``, ``stability_margin`` (m), ``com_position`` (3,), ``x_position``,
    ``contacts`` (4,), ``time`` (s), ``mechanical_power`` (W), ``feet`` (4, 3),
    ``foot_slip`` (4,: how far each foot slipped at its ground contact in the step, m, the
    ball's rolling left out), ``limit_activations``, ``diverged``, ``fall_cause`` (below,
    else ``""``),
    ``swing_foothold`` (2,) and ``swing_foothold_chosen`` (the foothold search's choice);
    ``littledog.envs.INFO_KEYS`` lists them, ``docs/arguments.md`` says what each holds.

    ## Starting State
    The home standing pose plus uniform noise of ±``reset_noise_scale`` rad on every joint,
    level, facing +x at the origin (on a terrain, on the board's flat start pad), settled for
    50 ms; the gait starts in a four-foot phase before the HR swing.

    ## Episode End
    Terminates when the robot falls (tilt above 40°, body below 7 cm above the local ground,
    or the body or a knee touching the ground) or the simulation diverges;
    ``info["fall_cause"]`` says which: ``"contact"``, ``"tilt"``, ``"height"``, ``"ik"`` (the
    IK could not be solved) or ``"diverged"``. Truncates after ``max_episode_steps`` = 2000
    steps (20 s at 100 Hz) when made with ``gymnasium.make``.

    ## Arguments
    Each group is a frozen dataclass of :mod:`littledog.config` or a mapping of its fields;
    ``help()`` on the class, or ``docs/arguments.md``, lists every field with its default.

    | Argument | Default | Meaning |
    |---|---|---|
    | ``controller`` | ``"hybrid"`` | ``"single_leg"``, ``"workspace_centering"`` or ``"hybrid"`` |
    | ``gait`` | ``gaits.FREE`` | a :class:`~littledog.config.Gait` or a preset's name |
    | ``reward`` | ``Reward()`` | the reward's weights |
    | ``physics`` | ``Physics()`` | control rate, physics step, solver, friction |
    | ``terrain`` | ``Terrain()`` | ``kind`` (``"flat"``) and ``difficulty`` (0.4) |
    | ``perception`` | False | append the terrain heights to the observation |
    | ``domain_randomization`` | False | True (the full set) or a ``Randomization`` |
    | ``action_scale`` | ``ActionScale()`` | the velocity of actions 0–5 at ±1 |
    | ``reset_noise_scale`` | 0.02 | joint noise at reset, rad |
    | ``render_mode`` | None | ``"rgb_array"`` for frames |
    | ``width``, ``height`` | 480, 360 | frame size |

    A wrong name, type or range raises ``littledog.InvalidArgument`` (a ``ValueError``) whose
    ``argument`` is the option's full path (``gait.swing.stride``); nothing is made.
    ``reset(options={"terrain_difficulty": d})`` sets the difficulty from that episode on (a
    curriculum's level; ``set_terrain_difficulty(d)`` from the next reset). ``ground_height(x,
    y)`` and ``terrain_map()`` give the episode's ground. ``reset(seed=None)`` continues the
    environment's own seed sequence, so a run is reproducible from its first seed. ``dt`` is
    the simulated time per step, 1/``physics.control_hz`` s, as MujocoEnv's.

    ## Domain Randomisation
    Off by default. ``domain_randomization=True`` draws, each episode from its seed, the
    ground friction, the body's mass, inertia and COM offset and the servos' gains, and each
    step applies the action one control step late, adds noise to the observation and pushes
    the body now and then (:class:`littledog.config.Randomization` has the ranges; a field of
    None or 0 turns that part off). The controllers use the nominal model.
    ``physics_variation()`` gives the episode's draw.

    ## Version History
    - v1: the arguments grouped (:mod:`littledog.config`), gait presets
      (:mod:`littledog.gaits`) and the rough-terrain variants registered by name
      (``CrawlRough-v1``: ``terrain`` rough at 0.4, ``perception``, ``gait="long"``, the
      rough policies' reward), and the learned flat crawl's (``CrawlBrisk-v1``:
      ``gait="brisk"``, the crawl reward, the servo gains drawn within ±25 % per episode). The
      same configuration steps exactly as v0 did.
    - v0: the flat keywords (:mod:`littledog.envs_v0`); ``docs/versions.md`` has its history.
    """

    def __init__(
        self,
        controller: str = _D["controller"],
        gait: Gait | str | Mapping = gaits.FREE,
        reward: Reward | Mapping = _REWARD,
        physics: Physics | Mapping = _PHYSICS,
        terrain: Terrain | Mapping = _TERRAIN,
        perception: bool = _D["perception"],
        domain_randomization: bool | Randomization | Mapping = False,
        action_scale: ActionScale | Mapping = _SCALE,
        reset_noise_scale: float = _D["reset_noise_scale"],
        render_mode: str | None = None,
        width: int = _D["width"],
        height: int = _D["height"],
    ):
        core = core_arguments(
            self._mode,
            controller,
            gait,
            reward,
            physics,
            terrain,
            perception,
            domain_randomization,
            action_scale,
            reset_noise_scale,
            width,
            height,
        )
        self._setup(core, render_mode)


class JointCrawlEnv(CrawlEnv):
    """LittleDog crawling forward, commanded joint by joint.

    The same robot, gait scheduler, observation, reward, start and end as
    :class:`CrawlEnv` (see there), as the baseline that shows what the low-dimensional task
    action buys.

    ## Action Space
    ``Box(-1, 1, (12,), float32)``: joint position targets, ``home + 0.6 rad × action``
    (clipped to the joint limits), FL FR HL HR × (hip roll, hip pitch, knee). The servo
    targets move towards them at no more than the joint speed limits (7, 7 and 10 rad/s for
    hip roll, hip pitch and knee) and lead the measured angles by at most the servos'
    saturation error, as the task action's targets do. Any real array-like of shape (12,) is
    accepted and clipped; NaN or infinite values raise ``ValueError``.

    ## Arguments
    As :class:`CrawlEnv` but without ``controller``; ``action_scale`` and the reference parts
    of ``gait`` (swing, COM, guard) act on task actions only.

    ## Version History
    - v1: the arguments grouped, as :class:`CrawlEnv`'s (``JointCrawlRough-v1``: the
      rough-terrain twin of ``CrawlRough-v1``, without its gait; ``JointCrawlBrisk-v1``:
      ``CrawlBrisk-v1``'s reward and servo draws, without its reference gait).
    - v0: the flat keywords; its servo targets became rate-limited at the joint speed limits
      (``docs/versions.md``).
    """

    _mode = "joint"

    def __init__(self, **kwargs):
        if "controller" in kwargs:
            raise _invalid("controller", "JointCrawl takes no controller (its actions are joints)")
        super().__init__(controller=None, **kwargs)


def _real(name: str, value: Any) -> float:
    """A real number (not a bool), or InvalidArgument naming the argument."""
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise _invalid(name, f"{name} must be a real number, got {value!r}")
    return float(value)


def _reset_difficulty(options: dict | None) -> float | None:
    """The terrain difficulty ``reset(options=...)`` sets, if any; any other key raises."""
    if not options:
        return None
    unknown = sorted(set(options) - {"terrain_difficulty"})
    if unknown:
        raise _invalid(
            "options",
            f"options: the only reset option is 'terrain_difficulty', got {unknown}",
        )
    return _real("terrain_difficulty", options["terrain_difficulty"])


def _autoreset_mode(mode: Any) -> AutoresetMode:
    if isinstance(mode, AutoresetMode):
        return mode
    if isinstance(mode, str):
        key = mode.replace("_", "").replace("-", "").lower()
        for m in AutoresetMode:
            if key in (m.value.lower(), m.name.replace("_", "").lower()):
                return m
    raise _invalid(
        "autoreset_mode",
        "autoreset_mode must be AutoresetMode.NEXT_STEP or SAME_STEP (or their names), "
        f"got {mode!r}",
    )


class _CoreVectorEnv(VectorEnv):
    """What both versions' vector environments share: everything but the arguments."""

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def _setup(
        self,
        num_envs: Any,
        max_episode_steps: Any,
        autoreset_mode: Any,
        threads: Any,
        core: dict[str, Any],
        rename=None,
    ) -> None:
        num_envs = _int("num_envs", num_envs, 1)
        self._autoreset = _autoreset_mode(autoreset_mode)
        if self._autoreset not in (AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP):
            raise _invalid("autoreset_mode", f"autoreset_mode {self._autoreset} is not supported")
        if threads is None:
            threads = min(num_envs, os.cpu_count() or 1)
        threads = _int("threads", threads, 1)
        if max_episode_steps is not None:
            max_episode_steps = _int("max_episode_steps", max_episode_steps, 1)
        try:
            self._batch = _core.CrawlBatch(
                num_envs,
                self._autoreset == AutoresetMode.SAME_STEP,
                max_episode_steps,
                threads,
                **core,
            )
        except InvalidArgument as err:
            raise (rename or (lambda e: e))(err) from None
        self.num_envs = num_envs
        dim = self._batch.action_dim
        self.single_action_space = spaces.Box(-1.0, 1.0, (dim,), np.float32)
        self.single_observation_space = spaces.Box(
            -OBS_BOUND, OBS_BOUND, (self._batch.obs_dim,), np.float32
        )
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.metadata = {
            **type(self).metadata,
            "autoreset_mode": self._autoreset,
            "render_fps": int(round(1.0 / self._batch.dt)),
        }
        self._dim = dim
        self.render_mode = None
        self._closed = False

    def _infos(self, out: dict[str, Any], keys: tuple[str, ...]) -> dict[str, Any]:
        """Gymnasium's vector ``info``: each key's per-environment array and its ``_key`` mask."""
        infos: dict[str, Any] = {}
        every = np.ones(self.num_envs, dtype=bool)
        for key in keys:
            value = out[key]
            infos[key] = np.asarray(value) if key in ("swing_leg", "fall_cause") else value
            infos[f"_{key}"] = every.copy()
        return infos

    def reset(self, *, seed: int | list[int | None] | None = None, options: dict | None = None):
        super().reset(seed=seed if seed is None or isinstance(seed, int | np.integer) else None)
        if self._closed:
            raise RuntimeError("the environment is closed")
        difficulty = _reset_difficulty(options)
        if seed is None:
            seeds = [None] * self.num_envs
        elif isinstance(seed, int | np.integer) and not isinstance(seed, bool):
            seeds = [int(seed) + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise _invalid("seed", f"seed: expected {self.num_envs} seeds, got {len(seeds)}")
        if difficulty is not None:
            for i in range(self.num_envs):
                self._batch.set_terrain_difficulty(i, difficulty)
        obs, facts = self._batch.reset(seeds)
        return obs, self._infos(facts, INFO_KEYS)

    def step(self, actions):
        if self._closed:
            raise RuntimeError("the environment is closed")
        # The core takes any real array-like of shape (num_envs, dim), rejects other shapes,
        # complex, NaN or infinite values (InvalidArgument, nothing changes) and clips.
        out = self._batch.step(actions)
        infos = self._infos(out, REWARD_TERMS + INFO_KEYS)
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

    def set_terrain_difficulty(self, index: int, difficulty: float) -> None:
        """Sets environment ``index``'s terrain difficulty, in [0, 1], from its next reset on
        (a curriculum: an environment whose policy succeeds moves up)."""
        if self._closed:
            raise RuntimeError("the environment is closed")
        index = _int("index", index, 0, self.num_envs - 1)
        self._batch.set_terrain_difficulty(index, _real("terrain_difficulty", difficulty))

    def terrain_difficulties(self) -> list[float]:
        """Each environment's terrain difficulty (what its next reset uses)."""
        return self._batch.terrain_difficulties()

    def close_extras(self, **kwargs):
        self._closed = True


class CrawlVectorEnv(_CoreVectorEnv):
    """``num_envs`` crawl environments stepped in one Rust call on threads the batch owns.

    What ``gymnasium.make_vec("littledog/Crawl-v1", num_envs=N)`` returns. The arguments of
    :class:`CrawlEnv` (but ``render_mode``, ``width`` and ``height``), plus ``num_envs``,
    ``max_episode_steps`` (truncation; ``make_vec`` passes the registered 2000),
    ``autoreset_mode`` (NEXT_STEP, gymnasium's default, or SAME_STEP, whose
    ``info["final_obs"]`` holds the last observations of the episodes that ended) and
    ``threads`` (default: the CPU count, at most ``num_envs``). ``reset(seed=s)`` seeds the
    environments with s, s+1, …, s+N−1, so the vector env equals N single environments with
    those seeds.

    ``info`` has every key of :class:`CrawlEnv`'s, one array entry per environment (``feet``
    (N, 4, 3), ``com_position`` (N, 3), ``contacts`` (N, 4), ``swing_leg`` an array of str),
    each with gymnasium's ``_key`` mask (all True: every environment reports every key);
    ``reset`` gives the facts without the reward terms; ``reset(options={"terrain_difficulty":
    d})`` sets every environment's difficulty, ``set_terrain_difficulty(i, d)`` one's from its
    next reset. The facts are those of the step taken, like the rewards: in SAME_STEP mode, of
    the episode that ended (the observation is the new episode's); after a NEXT_STEP
    autoreset, of the new episode.
    """

    _mode = "task"

    def __init__(
        self,
        num_envs: int = 1,
        max_episode_steps: int | None = MAX_EPISODE_STEPS,
        autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP,
        threads: int | None = None,
        controller: str | None = _D["controller"],
        gait: Gait | str | Mapping = gaits.FREE,
        reward: Reward | Mapping = _REWARD,
        physics: Physics | Mapping = _PHYSICS,
        terrain: Terrain | Mapping = _TERRAIN,
        perception: bool = _D["perception"],
        domain_randomization: bool | Randomization | Mapping = False,
        action_scale: ActionScale | Mapping = _SCALE,
        reset_noise_scale: float = _D["reset_noise_scale"],
    ):
        if self._mode == "joint" and controller is not None:
            raise _invalid("controller", "JointCrawl takes no controller (its actions are joints)")
        core = core_arguments(
            self._mode,
            controller,
            gait,
            reward,
            physics,
            terrain,
            perception,
            domain_randomization,
            action_scale,
            reset_noise_scale,
            None,
            None,
        )
        self._setup(num_envs, max_episode_steps, autoreset_mode, threads, core)


class JointCrawlVectorEnv(CrawlVectorEnv):
    """The batched :class:`JointCrawlEnv`: ``make_vec("littledog/JointCrawl-v1", num_envs=N)``;
    the arguments of :class:`CrawlVectorEnv` but ``controller``."""

    _mode = "joint"

    def __init__(self, *args, controller: str | None = None, **kwargs):
        super().__init__(*args, controller=controller, **kwargs)
