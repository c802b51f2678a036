"""Training throughput against the batch's own step rate (issue 40: the learner should cost at
most a fifth of the wall time): the native batch stepped with random actions and no learner,
beside ``train.py``'s PPO on the same batch with a hyperparameter entry, in one process, one
after the other, alternating, so that both meet the same machine.

Usage::

    python training/research/learner_throughput.py --env littledog/CrawlBrisk-v1 --repeats 3
    python training/research/learner_throughput.py --n-envs 32 --set n_steps=64

``--n-envs`` and ``--set KEY=VALUE`` change the entry as ``train.py``'s options do (the batch
alone then has the same number of environments).

For each repeat: the batch alone for ``--batch-steps`` steps (env steps/s: ``n_envs`` per
step), then PPO's ``learn`` for ``--train-steps`` (env steps/s over rollouts and updates, the
rate ``train.py`` trains at, split into the batch's own ``step``, the rest of the rollout and
the updates); prints each and the medians, and their ratio.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # training/, for its siblings

import argparse
import statistics
import time

import numpy as np
import torch
from run_args import key_value, load_hyperparams
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import VecMonitor, VecNormalize
from train import zoo_arguments

from littledog.sb3 import SB3CrawlVecEnv

HERE = Path(__file__).resolve().parents[1]


def batch_rate(env_id: str, n_envs: int, steps: int, seed: int) -> float:
    """Env steps/s of the batch alone, random actions in the box."""
    venv = SB3CrawlVecEnv(env_id, num_envs=n_envs, seed=seed)
    venv.reset()
    rng = np.random.default_rng(seed)
    actions = rng.uniform(-1, 1, (steps, n_envs, venv.action_space.shape[0])).astype(np.float32)
    start = time.perf_counter()
    for a in actions:
        venv.step(a)
    rate = steps * n_envs / (time.perf_counter() - start)
    venv.close()
    return rate


class _Timed:
    """Wall seconds spent inside one method of an object, the method replaced by a timed one
    (``_TimedBatch`` for the core's batch, whose methods cannot be replaced)."""

    def __init__(self, obj, name: str):
        self.seconds = 0.0
        inner = getattr(obj, name)

        def timed(*args, **kwargs):
            start = time.perf_counter()
            try:
                return inner(*args, **kwargs)
            finally:
                self.seconds += time.perf_counter() - start

        setattr(obj, name, timed)


class _TimedBatch:
    """The core's batch with its ``step`` timed; everything else passed through."""

    def __init__(self, batch):
        self._inner = batch
        self.seconds = 0.0

    def step(self, actions):
        start = time.perf_counter()
        try:
            return self._inner.step(actions)
        finally:
            self.seconds += time.perf_counter() - start

    def __getattr__(self, name):
        return getattr(self._inner, name)


def train_rate(
    env_id: str, hp: dict, steps: int, seed: int, overrides: dict
) -> tuple[float, dict[str, float]]:
    """Env steps/s of PPO learning on the batch with the entry's settings (``train.py``'s), and
    where the time went, µs per env step: the batch's own ``step`` (the physics and the core),
    the rest of the rollout (policy, wrappers, buffer) and the updates."""
    algo_kwargs, normalize = zoo_arguments(hp)
    algo_kwargs.update(overrides)
    inner = SB3CrawlVecEnv(env_id, num_envs=int(hp["n_envs"]), seed=seed)
    venv = VecNormalize(VecMonitor(inner), **normalize)
    model = PPO(hp.get("policy", "MlpPolicy"), venv, seed=seed, device="cpu", **algo_kwargs)
    core = inner._venv._batch = _TimedBatch(inner._venv._batch)
    rollout, update = _Timed(model, "collect_rollouts"), _Timed(model, "train")
    start = time.perf_counter()
    model.learn(steps)
    n = model.num_timesteps
    rate = n / (time.perf_counter() - start)
    venv.close()
    split = {
        "batch step": 1e6 * core.seconds / n,
        "rest of rollout": 1e6 * (rollout.seconds - core.seconds) / n,
        "updates": 1e6 * update.seconds / n,
    }
    return rate, split


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--env", default="littledog/CrawlBrisk-v1")
    p.add_argument("--hyperparams", type=Path, default=HERE / "hyperparams" / "ppo.yml")
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--batch-steps", type=int, default=4000, help="batch steps (× n_envs env steps)")
    p.add_argument("--train-steps", type=int, default=40960, help="env steps of learning")
    p.add_argument("--n-envs", type=int, default=None, help="override n_envs")
    p.add_argument("--torch-threads", type=int, default=1, help="train.py uses 1")
    p.add_argument(
        "--set", type=key_value, action="append", default=[], help="KEY=VALUE (YAML value)"
    )
    args = p.parse_args(argv)
    torch.set_num_threads(args.torch_threads)
    hp = load_hyperparams(args.hyperparams, args.env)
    if args.n_envs:
        hp["n_envs"] = args.n_envs
    n_envs = int(hp["n_envs"])
    overrides = dict(args.set)
    batch, train = [], []
    for r in range(args.repeats):
        batch.append(batch_rate(args.env, n_envs, args.batch_steps, seed=r))
        rate, split = train_rate(args.env, hp, args.train_steps, seed=r, overrides=overrides)
        train.append(rate)
        where = ", ".join(f"{k} {v:.0f}" for k, v in split.items())
        print(
            f"repeat {r}: batch {batch[-1]:.0f} env steps/s, PPO {rate:.0f} env steps/s "
            f"(µs per env step: {where})"
        )
    b, t = statistics.median(batch), statistics.median(train)
    print(f"median: batch {b:.0f}, PPO {t:.0f} env steps/s; PPO / batch = {t / b:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
