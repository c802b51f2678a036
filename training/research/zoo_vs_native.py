"""What rl-baselines3-zoo's vectorisation costs against train.py's native batch.

Usage::

    python training/research/zoo_vs_native.py [--env littledog/Crawl-v1] [--n-envs 4] \\
        [--repeats 3] [--steps 1000] [--threads N] [--zoo-vec-env dummy|subproc] [--mode step ppo]

The zoo (``python -m rl_zoo3.train``) builds its training environment as
``make_vec_env(gym.spec(env_id).make, n_envs, vec_env_cls=DummyVecEnv)``: ``n_envs``
separate ``gymnasium.make`` environments (each in its ``TimeLimit``, checker and ``Monitor``
wrappers) stepped one after the other from Python. ``training/train.py`` steps the same
environments as one Rust batch (``littledog.sb3.SB3CrawlVecEnv`` under ``VecMonitor``), on
``--threads`` threads (default: the adapter's, ``min(n_envs, cpu_count)``). This script
builds both exactly so, in one process, and measures in alternating runs (the order flips
every repeat), printing the medians over ``--repeats``:

- ``step``: environment steps per second of the bare vector environment under random actions
  (the same seeded actions for both), ``--steps`` steps of each of the ``n_envs`` environments
  per run, episodes ending and resetting as they do in training;
- ``ppo``: one PPO iteration with ``training/hyperparams/ppo.yml``'s entry for ``--env``
  (``n_steps`` × ``n_envs`` steps, its network and ``VecNormalize``): the collection phase
  (``collect_rollouts``: policy forward pass, environment step, normalisation, buffer) in
  environment steps per second, then the update (``train``: ``n_epochs`` passes over the
  rollout) in seconds, and the whole iteration in environment steps per second.

``speed-up`` is the native batch's (above 1: native faster), the median of the per-repeat
ratios (rates native/zoo, times zoo/native). Neither the zoo nor a
GPU is needed (SB3 on the CPU, one torch thread, as train.py).
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # training/, for its siblings

import argparse
import os
import statistics
import time
from typing import Any

import gymnasium as gym
import numpy as np

# train is a sibling (a script's folder is first on sys.path).
import run_args
import torch
import train
from stable_baselines3 import PPO
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.utils import set_random_seed
from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecMonitor, VecNormalize

from littledog.sb3 import SB3CrawlVecEnv

HP_PATH = train.HERE / "hyperparams" / "ppo.yml"


def zoo_venv(env_id: str, n_envs: int, seed: int, vec_env: str = "dummy"):
    """The zoo's training environment (rl_zoo3.exp_manager.ExperimentManager.create_envs)."""
    spec = gym.spec(env_id)

    def make_env(**kwargs) -> gym.Env:
        return spec.make(**kwargs)

    cls = {"dummy": DummyVecEnv, "subproc": SubprocVecEnv}[vec_env]
    return make_vec_env(make_env, n_envs=n_envs, seed=seed, vec_env_cls=cls)


def native_venv(env_id: str, n_envs: int, seed: int, threads: int | None = None):
    """train.py's training environment: one Rust batch."""
    return VecMonitor(SB3CrawlVecEnv(env_id, num_envs=n_envs, seed=seed, threads=threads))


def step_rate(venv, steps: int, seed: int) -> float:
    """Environment steps per second of ``steps`` random vector steps (after the reset)."""
    rng = np.random.default_rng(seed)
    shape = (steps, venv.num_envs, *venv.action_space.shape)
    actions = rng.uniform(-1.0, 1.0, shape).astype(np.float32)
    venv.reset()
    t = time.perf_counter()
    for a in actions:
        venv.step(a)
    elapsed = time.perf_counter() - t
    venv.close()
    return steps * venv.num_envs / elapsed


def ppo_iteration(venv, hp: dict[str, Any], seed: int) -> dict[str, float]:
    """Times one PPO collection phase and one update with ``hp`` (a zoo entry)."""
    algo_kwargs, normalize = train.zoo_arguments(hp)
    if normalize:
        # As the zoo does: VecNormalize discounts rewards with the algorithm's gamma.
        venv = VecNormalize(venv, gamma=algo_kwargs.get("gamma", 0.99), **normalize)
    model = PPO(hp.get("policy", "MlpPolicy"), venv, seed=seed, device="cpu", **algo_kwargs)
    n = model.n_steps * venv.num_envs
    _, callback = model._setup_learn(n, callback=None)
    callback.on_training_start(locals(), globals())
    t0 = time.perf_counter()
    model.collect_rollouts(model.env, callback, model.rollout_buffer, model.n_steps)
    t1 = time.perf_counter()
    model.train()
    t2 = time.perf_counter()
    venv.close()
    return {
        "collect steps/s": n / (t1 - t0),
        "update s": t2 - t1,
        "iteration steps/s": n / (t2 - t0),
    }


def measure(args: argparse.Namespace) -> dict[str, dict[str, list[float]]]:
    """{mode figure: {"zoo": [per repeat], "native": [...]}} over alternating runs."""
    hp = run_args.load_hyperparams(HP_PATH, args.env)
    results: dict[str, dict[str, list[float]]] = {}

    def build(kind: str, seed: int):
        if kind == "zoo":
            return zoo_venv(args.env, args.n_envs, seed, args.zoo_vec_env)
        return native_venv(args.env, args.n_envs, seed, args.threads)

    for rep in range(args.repeats):
        order = ("zoo", "native") if rep % 2 == 0 else ("native", "zoo")
        for kind in order:
            seed = args.seed + rep
            set_random_seed(seed)
            figures: dict[str, float] = {}
            if "step" in args.mode:
                figures["step steps/s"] = step_rate(build(kind, seed), args.steps, seed)
            if "ppo" in args.mode:
                figures.update(ppo_iteration(build(kind, seed), hp, seed))
            for name, value in figures.items():
                results.setdefault(name, {"zoo": [], "native": []})[kind].append(value)
    return results


def report(results: dict[str, dict[str, list[float]]], args: argparse.Namespace) -> str:
    threads = args.threads or min(args.n_envs, os.cpu_count() or 1)
    lines = [
        f"{args.env}, n_envs={args.n_envs}, zoo: {args.zoo_vec_env} VecEnv of gym.make, "
        f"native: SB3CrawlVecEnv on {threads} thread(s); {os.cpu_count()} CPUs; "
        f"medians of {args.repeats} alternating runs",
        f"{'':22}{'zoo':>12}{'native':>12}{'speed-up':>12}",
    ]
    for name, by in results.items():
        zoo, native = statistics.median(by["zoo"]), statistics.median(by["native"])
        # Native speed-up (> 1: native faster): a ratio of rates, or the inverse one of times.
        pairs = zip(by["native"], by["zoo"], strict=True)
        if name.endswith(" s"):
            speedup = statistics.median(z / n for n, z in pairs)
        else:
            speedup = statistics.median(n / z for n, z in pairs)
        lines.append(f"{name:22}{zoo:12.2f}{native:12.2f}{speedup:12.2f}")
    return "\n".join(lines)


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--env", default="littledog/Crawl-v1", choices=sorted(run_args.env_ids()))
    p.add_argument("--n-envs", type=int, default=4)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--steps", type=int, default=1000, help="vector steps per 'step' run")
    p.add_argument("--threads", type=int, default=None, help="native batch threads")
    p.add_argument("--zoo-vec-env", default="dummy", choices=["dummy", "subproc"])
    p.add_argument("--mode", nargs="+", default=["step", "ppo"], choices=["step", "ppo"])
    p.add_argument("--seed", type=int, default=0)
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    torch.set_num_threads(1)
    print(report(measure(args), args))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
