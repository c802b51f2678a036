"""Trajectory hashes for checking determinism across processes.

Usage::

    python -m littledog.determinism --steps 10000 --seed 0

runs a seeded random policy for ``--steps`` steps through the single environment
(``gymnasium.make``), the vector environment (``gymnasium.make_vec``, 4 envs) and the SB3
adapter (4 envs), and prints one SHA-256 per path of every observation and reward. Run it twice
in fresh interpreters: the lines must be byte-identical.
"""

from __future__ import annotations

import argparse
import hashlib

import gymnasium as gym
import numpy as np

import littledog  # noqa: F401  (registers the environments)


def _update(h, *arrays) -> None:
    for a in arrays:
        h.update(np.ascontiguousarray(a).tobytes())


def single(steps: int, seed: int, env_id: str = "littledog/Crawl-v1") -> str:
    env = gym.make(env_id)
    rng = np.random.default_rng(seed)
    h = hashlib.sha256()
    obs, _ = env.reset(seed=seed)
    _update(h, obs)
    for _ in range(steps):
        obs, reward, term, trunc, _ = env.step(rng.uniform(-1, 1, env.action_space.shape))
        _update(h, obs, np.float64(reward), np.array([term, trunc]))
        if term or trunc:
            obs, _ = env.reset()
            _update(h, obs)
    return h.hexdigest()


def vector(steps: int, seed: int, num_envs: int = 4) -> str:
    venv = gym.make_vec("littledog/Crawl-v1", num_envs=num_envs)
    rng = np.random.default_rng(seed)
    h = hashlib.sha256()
    obs, _ = venv.reset(seed=seed)
    _update(h, obs)
    for _ in range(steps):
        obs, rewards, term, trunc, _ = venv.step(rng.uniform(-1, 1, venv.action_space.shape))
        _update(h, obs, rewards, term, trunc)
    return h.hexdigest()


def sb3(steps: int, seed: int, num_envs: int = 4) -> str:
    from littledog.sb3 import SB3CrawlVecEnv

    venv = SB3CrawlVecEnv(num_envs=num_envs, seed=seed)
    rng = np.random.default_rng(seed)
    h = hashlib.sha256()
    _update(h, venv.reset())
    for _ in range(steps):
        obs, rewards, dones, infos = venv.step(rng.uniform(-1, 1, (num_envs, 6)))
        _update(h, obs, rewards, dones)
        for info in infos:
            if "terminal_observation" in info:
                _update(h, info["terminal_observation"])
    return h.hexdigest()


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m littledog.determinism", description=__doc__)
    p.add_argument("--steps", type=int, default=10_000)
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args(argv)
    print(f"single {single(args.steps, args.seed)}")
    print(f"vector {vector(args.steps, args.seed)}")
    print(f"sb3    {sb3(args.steps, args.seed)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
