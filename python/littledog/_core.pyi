"""Type stubs of the compiled core, littledog._core."""

from collections.abc import Sequence
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

__version__: str

LegName = Literal["FL", "FR", "HL", "HR"]
ControllerName = Literal["single_leg", "workspace_centering", "hybrid"]

OBS_DIM: int
OBS_BOUND: float
#: The controller names, in the paper's order (ControllerName lists the same for type checkers).
CONTROLLERS: tuple[str, str, str]
#: physics_dt, control_hz, solver_iterations, pgs_iterations
SIM_DEFAULTS: dict[str, float | int]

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
        pinv_threshold: float | None = None,
        pinv_damping: float | None = None,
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

    def __init__(
        self,
        mode: str,
        physics_dt: float,
        control_dt: float,
        solver_iterations: int,
        pgs_iterations: int,
        friction: float,
        reset_noise: float,
        reward: tuple[float, float, float, float, float, float],
    ) -> None: ...
    @property
    def action_dim(self) -> int: ...
    @property
    def obs_dim(self) -> int: ...
    def reset(self, seed: int | None = None) -> NDArray[np.float32]: ...
    def observation(self) -> NDArray[np.float32]: ...
    def step(self, action: ArrayLike) -> tuple[NDArray[np.float32], float, bool, dict]: ...
    def info(self) -> dict: ...
    def render(self, width: int, height: int) -> NDArray[np.uint8]: ...
    def episode(self) -> tuple[int, NDArray[np.float64]]: ...
    def push(self, impulse: ArrayLike) -> None: ...
    def timings(self) -> dict[str, float]: ...
    def reset_timings(self) -> None: ...

class CrawlBatch:
    """Many Rust crawl environments stepped in one call (wrapped by littledog.envs)."""

    def __init__(
        self,
        num_envs: int,
        mode: str,
        physics_dt: float,
        control_dt: float,
        solver_iterations: int,
        pgs_iterations: int,
        friction: float,
        reset_noise: float,
        reward: tuple[float, float, float, float, float, float],
        same_step_autoreset: bool,
        max_episode_steps: int | None,
        threads: int,
    ) -> None: ...
    @property
    def num_envs(self) -> int: ...
    @property
    def action_dim(self) -> int: ...
    def reset(self, seeds: list[int | None]) -> NDArray[np.float32]: ...
    def step(self, actions: ArrayLike) -> dict[str, NDArray]: ...
    def push(self, index: int, impulse: ArrayLike) -> None: ...
