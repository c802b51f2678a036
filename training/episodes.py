"""Playing a run's episodes: a run's configuration with its environment's full arguments, its
policy (SB3 or RLlib, or one fixed action), and one deterministic episode per seed, recorded step
by step (``info`` and a few observed facts), in worker processes if asked. ``evaluate.py``,
``speed_eval.py`` and the research tools (``research/``) build on it.
"""

from __future__ import annotations

import multiprocessing
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import gymnasium as gym
import numpy as np
import torch
import yaml
from stable_baselines3 import PPO, SAC
from stable_baselines3.common.vec_env import VecNormalize

import littledog
from littledog.config import env_arguments
from littledog.sb3 import SB3CrawlVecEnv

#: The SB3 algorithms a run may use (``train.py --algo``).
ALGOS = {"ppo": PPO, "sac": SAC}
#: The legs in the order of ``info["feet"]`` and ``info["contacts"]``.
LEGS = ("FL", "FR", "HL", "HR")


def run_config(run: Path, overrides: dict | None = None) -> dict:
    """The run's ``config.yml`` with its environment's full arguments: the registered ones,
    the run's changes and ``overrides`` (dotted keys change one field, ``gait.swing.stride``).
    A registered id instead of a run folder (``littledog/CrawlRough-v1``) is a run of that
    environment as registered, with no policy (for ``--zero-actions`` and
    ``--constant-action``)."""
    path = Path(run) / "config.yml"
    if not path.is_file() and str(run) in gym.registry:
        config = {"env_id": str(run), "algo": None, "env_kwargs": {}}
    else:
        config = yaml.safe_load(path.read_text())
    config["env_kwargs"] = env_arguments(config["env_id"], config["env_kwargs"], overrides)
    return config


class FixedActions:
    """A policy that always sends the same action, and its (identity) observation normaliser:
    ``--zero-actions`` (zeros) evaluates the environment's own gait (its ``gait``'s reference,
    with no policy); ``--constant-action`` that gait under a steady command."""

    def __init__(self, action):
        self.action = np.asarray(action, np.float32)

    def predict(self, obs, deterministic: bool = True):
        return np.tile(self.action, (len(obs), 1)), None

    def normalize_obs(self, obs):
        return obs


def load_run(run: Path, overrides: dict | None = None, fixed_action=None):
    """(config, policy, observation normaliser) of an SB3 run (``train.py``) or an RLlib run
    (``rllib_train.py``, whose policy filters its own observations); with ``fixed_action``
    (one action, a list of floats), RUN needs only its ``config.yml`` and the policy is
    :class:`FixedActions`."""
    config = run_config(run, overrides)
    if config["algo"] is None and fixed_action is None:
        raise SystemExit(
            f"{run} is an environment, not a run: give --zero-actions or --constant-action"
        )
    if fixed_action is not None:
        policy = FixedActions(fixed_action)
        return config, policy, policy
    if config["algo"] == "rllib_ppo":
        from rllib_train import RLlibPolicy

        policy = RLlibPolicy(run)
        return config, policy, policy
    model = ALGOS[config["algo"]].load(run / "model.zip", device="cpu")
    render = ("render_mode", "width", "height")  # the single env's, not the batch's
    kwargs = {k: v for k, v in config["env_kwargs"].items() if k not in render}
    dummy = SB3CrawlVecEnv(config["env_id"], num_envs=1, **kwargs)
    norm = VecNormalize.load(str(run / "vecnormalize.pkl"), dummy)
    norm.training = False
    norm.norm_reward = False
    return config, model, norm


def run_episode(env, model, norm, seed: int, record: bool, max_steps: int):
    """One deterministic episode: its steps' ``info`` with, added, the clipped ``action``, the
    observed ``body_height`` and ``orientation`` (w, x, y, z), each foot's ``foot_gaps`` (its
    lowest point above the ground under its centre, m), in a swing, the swing foot's
    ``swing_gap``, and with a chosen foothold the ground's height there,
    ``swing_foothold_ground`` (m)."""
    obs, info = env.reset(seed=seed)
    terrain = env.unwrapped.terrain_map()
    foot_radius = littledog.Robot().foot_radius
    dt = env.unwrapped.dt
    rows, frames = [], []
    x0 = info["x_position"]
    fell = False
    for k in range(max_steps):
        action, _ = model.predict(norm.normalize_obs(obs[None, :]), deterministic=True)
        obs, _, terminated, truncated, info = env.step(action[0])
        info["action"] = np.clip(action[0], -1.0, 1.0)
        info["body_height"] = float(obs[0])
        info["orientation"] = obs[1:5].astype(np.float64)
        info["foot_gaps"] = np.array(
            [z - foot_radius - env.unwrapped.ground_height(x, y) for x, y, z in info["feet"]]
        )
        if info["swinging"]:
            info["swing_gap"] = info["foot_gaps"][LEGS.index(info["swing_leg"])]
        if info["swing_foothold_chosen"]:
            info["swing_foothold_ground"] = env.unwrapped.ground_height(*info["swing_foothold"])
        rows.append(info)
        if record and k % 4 == 0:
            frames.append(env.render())
        if terminated:
            fell = True
            break
        if truncated:
            break
    return {
        "rows": rows,
        "frames": frames,
        "fell": fell,
        "x0": x0,
        "dt": dt,
        "seed": seed,
        "terrain": terrain,
    }


def run_episodes(
    run: Path,
    overrides: dict,
    seeds: list[int],
    record_first: bool,
    max_steps: int,
    fixed_action=None,
) -> list[dict]:
    """Loads the run and plays one deterministic episode per seed (in a worker process when
    ``--workers`` > 1: every episode depends only on its seed, so the split changes nothing)."""
    torch.set_num_threads(1)
    config, model, norm = load_run(run, overrides, fixed_action)
    frame = {"width": 320, "height": 240}  # the GIF's, unless the run's arguments say
    env = gym.make(
        config["env_id"],
        render_mode="rgb_array",
        max_episode_steps=max_steps,
        **{**frame, **config["env_kwargs"]},
    )
    return [
        run_episode(env, model, norm, s, record=record_first and i == 0, max_steps=max_steps)
        for i, s in enumerate(seeds)
    ]


def play(
    run: Path,
    overrides: dict,
    seeds: list[int],
    max_steps: int,
    fixed_action=None,
    workers: int = 1,
    record_first: bool = False,
) -> list[dict]:
    """One deterministic episode per seed (:func:`run_episodes`), shared among ``workers``
    processes; the episodes come back in the seeds' order, the same for any ``workers``."""
    workers = max(1, min(workers, len(seeds)))
    if workers == 1:
        return run_episodes(run, overrides, seeds, record_first, max_steps, fixed_action)
    chunks = [[int(x) for x in c] for c in np.array_split(seeds, workers)]
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(workers, mp_context=ctx) as pool:
        parts = pool.map(
            run_episodes,
            [run] * workers,
            [overrides] * workers,
            chunks,
            [record_first] + [False] * (workers - 1),
            [max_steps] * workers,
            [fixed_action] * workers,
        )
        return [ep for part in parts for ep in part]
