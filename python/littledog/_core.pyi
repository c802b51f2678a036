"""Type stubs of the compiled core, littledog._core."""

from collections.abc import Sequence
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

__version__: str

LegName = Literal["FL", "FR", "HL", "HR"]
ControllerName = Literal["single_leg", "workspace_centering", "hybrid"]

#: The blind observation's length, and the entries perception appends.
OBS_DIM: int
PERCEPTION_DIM: int
OBS_BOUND: float
#: The terrain names (``terrain=``), the flat ground first.
TERRAINS: tuple[str, ...]
#: The controller names, in the paper's order (ControllerName lists the same for type checkers).
CONTROLLERS: tuple[str, str, str]
#: Every keyword of CrawlEnv/CrawlBatch but ``mode``, with the core's default (groups as
#: dicts of their fields, optional sub-groups None).
ENV_DEFAULTS: dict[str, object]
#: The defaults of the optional sub-groups' fields, by the group's path ("gait.swing", ...).
GROUP_DEFAULTS: dict[str, dict[str, object]]
#: The reward terms' info keys and the gait and body facts' info keys.
REWARD_TERMS: tuple[str, ...]
INFO_KEYS: tuple[str, ...]
#: Whether this build times its steps (the ``profile`` feature: CrawlEnv.timings()).
PROFILE: bool

class InvalidArgument(ValueError):
    """An argument out of its documented domain; ``argument`` names it."""

    argument: str

class Robot:
    """The LittleDog robot model: parameters, URDF, body-frame kinematics."""

    def __init__(self) -> None: ...
    def urdf(self) -> str: ...
    def home_pose(self) -> NDArray[np.float64]: ...
    def joint_names(self) -> list[str]: ...
    def joint_limits(self) -> dict[str, NDArray[np.float64]]: ...
    @property
    def total_mass(self) -> float: ...
    @property
    def foot_radius(self) -> float: ...
    def foot_positions(self, q: ArrayLike) -> NDArray[np.float64]: ...
    def com(self, q: ArrayLike) -> NDArray[np.float64]: ...
    def com_jacobian(self, q: ArrayLike) -> NDArray[np.float64]: ...
    def leg_jacobians(self, q: ArrayLike) -> NDArray[np.float64]: ...
    def leg_ik(
        self, leg: LegName | int, foot_position: ArrayLike, seed: ArrayLike | None = None
    ) -> NDArray[np.float64]: ...

def whole_body_jacobians(
    q: ArrayLike,
    base_position: ArrayLike,
    base_quaternion_wxyz: ArrayLike,
    stance: Sequence[bool],
) -> dict[str, NDArray[np.float64]]: ...

class Controller:
    """One of the paper's IK controllers."""

    def __init__(
        self,
        kind: ControllerName = "hybrid",
        *,
        com_gain: float | None = None,
        swing_gain: float | None = None,
        orientation_gain: float | None = None,
        centering_gain: float | None = None,
        position_limits: bool | None = None,
        limit_margin: float | None = None,
        limit_gain: float | None = None,
        speed_limits: bool | None = None,
        pinv_max_joint_rate: float | None = None,
        consistent_motions: bool | None = None,
    ) -> None: ...
    @property
    def kind(self) -> ControllerName: ...
    def solve(
        self,
        q: ArrayLike,
        base_position: ArrayLike,
        base_quaternion_wxyz: ArrayLike,
        stance: Sequence[bool],
        com_position: ArrayLike,
        com_velocity: ArrayLike,
        swing_position: ArrayLike | None = None,
        swing_velocity: ArrayLike | None = None,
        body_yaw: float = 0.0,
    ) -> dict[str, object]: ...

class CrawlEnv:
    """One Rust crawl environment (wrapped by littledog.envs.CrawlEnv)."""

    def __init__(self, **kwargs: float | int | str | bool) -> None:
        """Keywords: ``mode`` ("task" or "joint") and those of ENV_DEFAULTS."""
    @property
    def dt(self) -> float: ...
    @property
    def action_dim(self) -> int: ...
    @property
    def obs_dim(self) -> int: ...
    def reset(self, seed: int | None = None) -> NDArray[np.float32]: ...
    def observation(self) -> NDArray[np.float32]: ...
    def step(self, action: ArrayLike) -> tuple[NDArray[np.float32], float, bool, dict]: ...
    def info(self) -> dict: ...
    def render(self) -> NDArray[np.uint8]: ...
    def episode(self) -> tuple[int, NDArray[np.float64]]: ...
    def push(self, impulse: ArrayLike) -> None: ...
    def set_terrain_difficulty(self, difficulty: float) -> None: ...
    @property
    def terrain_difficulty(self) -> float: ...
    def ground_height(self, x: float, y: float) -> float: ...
    def terrain_map(self) -> tuple[NDArray[np.float64], float, float, float] | None: ...
    def timings(self) -> dict[str, float]:
        """Only when PROFILE."""
    def reset_timings(self) -> None:
        """Only when PROFILE."""

class CrawlBatch:
    """Many Rust crawl environments stepped in one call (wrapped by littledog.envs)."""

    def __init__(
        self,
        num_envs: int,
        same_step_autoreset: bool,
        max_episode_steps: int | None,
        threads: int,
        **kwargs: float | int | str | bool,
    ) -> None:
        """Keywords: as CrawlEnv's, without width and height."""
    @property
    def dt(self) -> float: ...
    @property
    def num_envs(self) -> int: ...
    @property
    def action_dim(self) -> int: ...
    @property
    def obs_dim(self) -> int: ...
    def set_terrain_difficulty(self, index: int, difficulty: float) -> None: ...
    def terrain_difficulties(self) -> list[float]: ...
    def reset(self, seeds: list[int | None]) -> tuple[NDArray[np.float32], dict]: ...
    def step(self, actions: ArrayLike) -> dict[str, NDArray]: ...
    def push(self, index: int, impulse: ArrayLike) -> None: ...
