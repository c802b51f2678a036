"""A stable-baselines3 ``VecEnv`` over the native Rust batch.

SB3 does not accept Gymnasium vector environments; :class:`SB3CrawlVecEnv` speaks SB3's protocol
directly: same-step autoreset, ``infos[i]["terminal_observation"]`` holding the last
observation of an episode that ended, and ``infos[i]["TimeLimit.truncated"]`` set when it ended
by the step limit rather than by a fall. Use it like any VecEnv::

    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize
    from littledog.sb3 import SB3CrawlVecEnv

    venv = VecNormalize(VecMonitor(SB3CrawlVecEnv("littledog/Crawl-v1", num_envs=4, seed=0)))
    PPO("MlpPolicy", venv).learn(10_000)
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.vector import AutoresetMode
from stable_baselines3.common.vec_env.base_vec_env import VecEnv

from littledog._registration import ENV_IDS
from littledog.config import merge
from littledog.envs import MAX_EPISODE_STEPS

#: The environment ids the adapter takes (every registered littledog id).
ENVS = ENV_IDS


def vector_env(env_id: str, **kwargs: Any):
    """The registered vector environment of ``env_id`` with its registered arguments and
    ``kwargs`` (merged as :func:`littledog.config.merge` does: ``gait.swing.stride`` changes one
    field of the registered gait)."""
    if env_id not in ENVS:
        raise ValueError(f"env_id must be one of {sorted(ENVS)}, got {env_id!r}")
    spec = gym.spec(env_id)
    module, _, name = spec.vector_entry_point.partition(":")
    cls = getattr(__import__(module, fromlist=[name]), name)
    return cls(**merge(spec.kwargs, kwargs))


class SB3CrawlVecEnv(VecEnv):
    """``num_envs`` littledog environments as one SB3 ``VecEnv``.

    Arguments: ``env_id`` (a registered littledog id, ``"littledog/Crawl-v1"`` by default),
    ``num_envs``, ``seed`` (environment i gets seed + i at the first reset; later resets
    continue each environment's seed sequence), ``max_episode_steps`` (default 2000, 20 s),
    ``threads``, and any argument of :class:`littledog.envs.CrawlEnv` (``controller``,
    ``reward``, ``gait`` …; dotted keys such as ``"gait.swing.stride"`` change one field of the
    registered configuration).
    """

    def __init__(
        self,
        env_id: str = "littledog/Crawl-v1",
        num_envs: int = 1,
        seed: int | None = None,
        max_episode_steps: int | None = MAX_EPISODE_STEPS,
        threads: int | None = None,
        **kwargs: Any,
    ):
        self.env_id = env_id
        self._venv = vector_env(
            env_id,
            num_envs=num_envs,
            max_episode_steps=max_episode_steps,
            autoreset_mode=AutoresetMode.SAME_STEP,
            threads=threads,
            **kwargs,
        )
        self.render_mode = None
        super().__init__(
            num_envs, self._venv.single_observation_space, self._venv.single_action_space
        )
        self._actions: np.ndarray | None = None
        if seed is not None:
            self.seed(seed)

    def reset(self) -> np.ndarray:
        seeds = [None if s is None else int(s) for s in self._seeds]
        if all(s is None for s in seeds):
            seeds = None
        obs, _ = self._venv.reset(seed=seeds)
        self._reset_seeds()
        self._reset_options()
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions)

    def step_wait(self):
        if self._actions is None:
            raise RuntimeError("step_wait() without step_async()")
        actions = self._actions
        if actions.ndim == 1 and self.num_envs == 1:
            actions = actions[None, :]
        self._actions = None
        obs, rewards, terminated, truncated, infos = self._venv.step(actions)
        dones = terminated | truncated
        final = infos.get("final_obs")
        # One dict per environment, built column-wise: zip over the arrays gives each
        # environment's row (numpy scalars and arrays, as indexing would) without a per-key
        # Python lookup per environment (issue 40: this runs every PPO step).
        keys = [k for k in infos if not k.startswith("_") and k != "final_obs"]
        out_infos: list[dict[str, Any]] = [
            dict(zip(keys, row, strict=True)) for row in zip(*(infos[k] for k in keys), strict=True)
        ]
        for i in np.flatnonzero(dones):
            out_infos[i]["terminal_observation"] = final[i]
            out_infos[i]["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
        return obs, rewards.astype(np.float32), dones, out_infos

    def close(self) -> None:
        self._venv.close()

    def get_attr(self, attr_name: str, indices=None) -> list[Any]:
        return [getattr(self, attr_name) for _ in self._indices(indices)]

    def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
        raise AttributeError(
            f"SB3CrawlVecEnv has no settable per-environment attribute {attr_name!r}"
        )

    def env_method(
        self, method_name: str, *method_args, indices=None, **method_kwargs
    ) -> list[Any]:
        """Only ``set_terrain_difficulty(d)`` (a terrain curriculum's level, from each
        environment's next episode on): ``venv.env_method("set_terrain_difficulty", 0.5,
        indices=[i])`` through any SB3 wrappers."""
        if method_name != "set_terrain_difficulty":
            raise AttributeError(f"SB3CrawlVecEnv environments have no method {method_name!r}")
        return [
            self._venv.set_terrain_difficulty(i, *method_args, **method_kwargs)
            for i in self._indices(indices)
        ]

    def env_is_wrapped(self, wrapper_class, indices=None) -> list[bool]:
        return [False for _ in self._indices(indices)]

    def _indices(self, indices) -> Sequence[int]:
        if indices is None:
            return range(self.num_envs)
        if isinstance(indices, int):
            return [indices]
        return list(indices)
