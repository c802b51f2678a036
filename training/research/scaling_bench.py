"""Sampling throughput of the two trainers on this machine: RLlib PPO with 1 and 2 env runners
(``training/rllib_train.py``, a local Ray instance) beside stable-baselines3 PPO on the native
batch (``training/train.py``'s setup: ``SB3CrawlVecEnv`` of 4 environments), both with the
hyperparameters in ``training/hyperparams`` (4 environments, 512-step rollouts).

Usage (in ``.venv-ray``, which has both)::

    .venv-ray/bin/python training/research/scaling_bench.py --iterations 4

RLlib runs with 1 CPU (and one batch thread) per env runner, and once with 1 runner of 2 CPUs.
For each trainer it prints env steps/s while sampling (policy inference and env steps) and over
whole iterations (sampling and learning), the medians over the iterations after the first.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # training/, for its siblings

import argparse
import csv
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parents[1]  # training/


def rllib_rates(
    runners: int, iterations: int, cpus: int, cpus_per_runner: int = 1
) -> tuple[float, float]:
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [
            sys.executable,
            str(HERE / "rllib_train.py"),
            "--num-env-runners",
            str(runners),
            "--num-cpus",
            str(cpus),
            "--cpus-per-env-runner",
            str(cpus_per_runner),
            "--iterations",
            str(iterations),
            "--checkpoint-every",
            str(10 * iterations),
            "--out",
            str(Path(tmp) / "run"),
        ]
        subprocess.run(cmd, check=True, capture_output=True, text=True)
        with (Path(tmp) / "run" / "progress.csv").open() as f:
            rows = list(csv.DictReader(f))[1:]
    sampled = statistics.median(float(r["sampled_steps_per_s"]) for r in rows)
    whole = statistics.median(float(r["iteration_steps_per_s"]) for r in rows)
    return sampled, whole


def sb3_rates(iterations: int) -> tuple[float, float]:
    import run_args
    import torch
    import train
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    torch.set_num_threads(1)
    hp = run_args.load_hyperparams(HERE / "hyperparams" / "ppo.yml", "littledog/Crawl-v1")
    n_envs = int(hp["n_envs"])
    kwargs, _ = train.zoo_arguments(hp)
    venv = VecNormalize(VecMonitor(train.SB3CrawlVecEnv(num_envs=n_envs, seed=0)))

    class Timer(BaseCallback):
        def __init__(self):
            super().__init__()
            self.rollouts: list[float] = []
            self.iterations: list[float] = []
            self._start = self._iteration = 0.0

        def _on_rollout_start(self) -> None:
            now = time.perf_counter()
            if self._iteration:
                self.iterations.append(now - self._iteration)
            self._start = self._iteration = now

        def _on_rollout_end(self) -> None:
            self.rollouts.append(time.perf_counter() - self._start)

        def _on_step(self) -> bool:
            return True

    timer = Timer()
    model = train.PPO(hp["policy"], venv, seed=0, device="cpu", verbose=0, **kwargs)
    per_iteration = kwargs["n_steps"] * n_envs
    model.learn(total_timesteps=per_iteration * (iterations + 1), callback=timer)
    sampled = statistics.median(per_iteration / t for t in timer.rollouts[1:])
    whole = statistics.median(per_iteration / t for t in timer.iterations[1:])
    return sampled, whole


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--iterations", type=int, default=4)
    p.add_argument("--cpus", type=int, default=2, help="CPUs of the local Ray instance")
    args = p.parse_args(argv)
    rows = [
        ("SB3 PPO, native batch of 4", *sb3_rates(args.iterations)),
        ("RLlib PPO, 1 env runner x 4", *rllib_rates(1, args.iterations + 1, args.cpus)),
        (
            "RLlib PPO, 1 env runner x 4, 2 CPUs",
            *rllib_rates(1, args.iterations + 1, args.cpus, 2),
        ),
        ("RLlib PPO, 2 env runners x 4", *rllib_rates(2, args.iterations + 1, args.cpus)),
    ]
    print(f"{'':38s} {'sampling':>10s} {'with learning':>14s}   (env steps/s, medians)")
    for name, sampled, whole in rows:
        print(f"{name:38s} {sampled:10.0f} {whole:14.0f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
