"""Soak run: many random-policy steps across a batch (or, with ``--single``, one environment
through ``gymnasium.make``, ``info`` and all), with resident memory sampled.

Usage::

    python -m littledog.soak --steps 1000000 --num-envs 4 [--physics-dt 0.005 --pgs-iterations 1]
    python -m littledog.soak --single --steps 300000 --every 25000 [--physics-dt ...]

The physics options default to the environment's. Prints the resident set size (from
/proc/self/statm) every ``--every`` batched steps and the growth between the first sample
after warm-up and the last; checks every observation and reward for non-finite values. Exits
non-zero on a non-finite value or when memory grew by more than ``--max-growth-mib``.
"""

from __future__ import annotations

import argparse
import os
import time

import gymnasium as gym
import numpy as np

from littledog.envs import CrawlVectorEnv


def rss_mib() -> float:
    """Resident set size of this process, MiB (Linux)."""
    with open("/proc/self/statm") as f:
        pages = int(f.read().split()[1])
    return pages * os.sysconf("SC_PAGE_SIZE") / 2**20


class _Single:
    """``gymnasium.make("littledog/Crawl-v0")`` stepped like a vector env of one (resetting
    when an episode ends), so the soak covers the single env's observation and info."""

    def __init__(self, physics: dict):
        self.env = gym.make("littledog/Crawl-v1", physics=physics)

    def reset(self, seed: int):
        return self.env.reset(seed=seed)

    def step(self, actions: np.ndarray):
        obs, reward, term, trunc, info = self.env.step(actions[0])
        if term or trunc:
            self.env.reset()
        return obs, np.array([reward]), np.array([term]), np.array([trunc]), info


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m littledog.soak", description=__doc__)
    p.add_argument("--steps", type=int, default=1_000_000, help="environment steps in all")
    p.add_argument("--num-envs", type=int, default=4)
    p.add_argument("--physics-dt", type=float, help="default: the environment's")
    p.add_argument("--solver-iterations", type=int, help="default: the environment's")
    p.add_argument("--pgs-iterations", type=int, help="default: the environment's")
    p.add_argument("--every", type=int, default=2_000, help="batched steps between samples")
    p.add_argument("--max-growth-mib", type=float, default=8.0)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument(
        "--single",
        action="store_true",
        help="one environment through gymnasium.make instead of the vector env",
    )
    args = p.parse_args(argv)
    physics = {
        k: v
        for k in ("physics_dt", "solver_iterations", "pgs_iterations")
        if (v := getattr(args, k)) is not None
    }
    if args.single:
        args.num_envs = 1
        venv = _Single(physics)
    else:
        venv = CrawlVectorEnv(num_envs=args.num_envs, physics=physics)
    venv.reset(seed=args.seed)
    rng = np.random.default_rng(args.seed)
    batched = args.steps // args.num_envs
    samples: list[tuple[int, float]] = []
    episodes = 0
    start = time.perf_counter()
    for k in range(1, batched + 1):
        obs, rewards, term, trunc, _ = venv.step(rng.uniform(-1, 1, (args.num_envs, 6)))
        if not (np.isfinite(obs).all() and np.isfinite(rewards).all()):
            print(f"non-finite value at batched step {k}")
            return 1
        episodes += int(term.sum() + trunc.sum())
        if k % args.every == 0 or k == batched:
            samples.append((k * args.num_envs, rss_mib()))
            print(f"steps {samples[-1][0]:>9}  rss {samples[-1][1]:8.1f} MiB  episodes {episodes}")
    wall = time.perf_counter() - start
    warm = samples[min(1, len(samples) - 1)][1]
    growth = samples[-1][1] - warm
    total = batched * args.num_envs
    print(
        f"{total} steps in {wall:.0f} s ({total / wall:.0f}/s), "
        f"{episodes} episodes ended, RSS growth after warm-up {growth:+.1f} MiB"
    )
    return 0 if growth <= args.max_growth_mib else 2


if __name__ == "__main__":
    raise SystemExit(main())
