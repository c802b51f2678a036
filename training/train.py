"""Train a littledog environment with stable-baselines3 on the native batch.

Usage::

    python training/train.py --env littledog/Crawl-v0 --algo ppo --controller hybrid \\
        --timesteps 200000 --seed 0 --name crawl-hybrid

Hyperparameters come from ``training/hyperparams/{algo}.yml`` (rl-baselines3-zoo's format);
``--timesteps`` and ``--n-envs`` override theirs. The run folder ``runs/NAME/`` receives the
final model (``model.zip``), the normalisation statistics (``vecnormalize.pkl``), the exact
configuration (``config.yml``), the episode log (``monitor.csv``), TensorBoard logs (``tb/``),
periodic evaluations (``eval/``) and checkpoints (``checkpoints/``). Same seed, same run.
``--init-from RUN`` continues training from another run's final model and statistics; if RUN's
observation is shorter (a blind policy for a ``perception=True`` environment), the new policy
starts as RUN's exactly, with zero weights on the new inputs (``transfer.py``).
"""

from __future__ import annotations

import argparse
import json
import pickle
import sys
import time
from pathlib import Path
from typing import Any

import curriculum  # siblings (a script's folder is first on sys.path)
import numpy as np
import speed_eval
import torch
import transfer
import yaml
from episodes import ALGOS
from run_args import add_env_arguments, env_kwargs, key_value, load_hyperparams
from stable_baselines3.common.callbacks import BaseCallback, CheckpointCallback, EvalCallback
from stable_baselines3.common.save_util import load_from_zip_file
from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

from littledog.config import merge
from littledog.sb3 import SB3CrawlVecEnv

HERE = Path(__file__).resolve().parent
#: Keys of a zoo entry that are not constructor arguments of the algorithm.
ZOO_ONLY = {"n_envs", "n_timesteps", "policy", "normalize"}


def _evaluate(expr: str) -> Any:
    """Evaluates a zoo-style string ("dict(net_arch=[64, 64])") with only safe names."""
    return eval(expr, {"__builtins__": {}}, {"dict": dict, "nn": torch.nn})  # noqa: S307


def zoo_arguments(hp: dict[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    """A zoo entry's algorithm arguments (its strings such as ``policy_kwargs`` evaluated, the
    zoo-only keys left out) and its ``VecNormalize`` arguments (``{}`` without ``normalize``)."""
    algo = {k: v for k, v in hp.items() if k not in ZOO_ONLY}
    if isinstance(algo.get("policy_kwargs"), str):
        algo["policy_kwargs"] = _evaluate(algo["policy_kwargs"])
    normalize = _evaluate(hp["normalize"]) if "normalize" in hp else {}
    return algo, normalize


def make_venv(env_id, n_envs, seed, kwargs, max_episode_steps):
    return VecMonitor(
        SB3CrawlVecEnv(
            env_id, num_envs=n_envs, seed=seed, max_episode_steps=max_episode_steps, **kwargs
        )
    )


def train(args: argparse.Namespace) -> Path:
    torch.set_num_threads(1)
    hp_path = args.hyperparams or HERE / "hyperparams" / f"{args.algo}.yml"
    hp = load_hyperparams(Path(hp_path), args.env)
    n_envs = args.n_envs or int(hp.get("n_envs", 1))
    timesteps = int(args.timesteps or hp.get("n_timesteps", 1e5))
    algo_kwargs, normalize = zoo_arguments(hp)
    for k, v in (args.set or {}).items():
        algo_kwargs[k] = v
    kwargs = env_kwargs(args.env, args.controller)
    kwargs = merge(kwargs, dict(args.env_kwarg or []))

    run = Path(args.runs_dir) / args.name
    run.mkdir(parents=True, exist_ok=True)
    if args.resume and (run / "summary.json").is_file():
        print(f"{run} is finished; nothing to resume")
        return run
    resume = latest_checkpoint(run) if args.resume else None
    config = {
        "env_id": args.env,
        "algo": args.algo,
        "seed": args.seed,
        "timesteps": timesteps,
        "n_envs": n_envs,
        "max_episode_steps": args.max_episode_steps,
        "env_kwargs": kwargs,
        "normalize": normalize,
        "policy": hp.get("policy", "MlpPolicy"),
        "algo_kwargs": {
            k: (repr(v) if k == "policy_kwargs" else v) for k, v in algo_kwargs.items()
        },
        "init_from": str(args.init_from) if args.init_from else None,
        "log_std": args.log_std,
        "terrain_curriculum": list(args.terrain_curriculum) if args.terrain_curriculum else None,
        "curriculum_promote_x": args.curriculum_promote_x,
        "command": " ".join([Path(sys.executable).name, *sys.argv]),
    }
    if resume is None:
        (run / "config.yml").write_text(yaml.safe_dump(config, sort_keys=False))
    # A resumed run logs its episodes from the checkpoint on in a file of their own
    # (progress.read_monitors joins them).
    monitor = run / (f"resumed-{resume[2]}.monitor.csv" if resume else "monitor.csv")

    venv = VecMonitor(
        SB3CrawlVecEnv(
            args.env,
            num_envs=n_envs,
            seed=args.seed,
            max_episode_steps=args.max_episode_steps,
            **kwargs,
        ),
        filename=str(monitor),
    )
    init = init_files(args.init_from) if args.init_from else None
    old_stats = pickle.loads(init[1].read_bytes()) if init else None
    widening = bool(
        init and transfer.obs_dim(old_stats) < int(np.prod(venv.observation_space.shape))
    )
    if resume:
        # The checkpoint's normalisation statistics, as they were (still being updated).
        venv = VecNormalize.load(str(resume[1]), venv)
        venv.training = True
    elif init and widening:
        # A policy on a longer observation (perception) from a blind one: transfer.widen.
        venv = VecNormalize(venv, **normalize)
    elif init:
        # Continue from another run: its policy, value function and normalisation statistics.
        venv = VecNormalize.load(str(init[1]), venv)
        venv.training = True
        venv.norm_reward = normalize.get("norm_reward", True)
    else:
        venv = VecNormalize(venv, **normalize)
    if resume:
        # The checkpoint's policy, value function, optimiser state and step count; the
        # environments restart from fresh episodes (seeded from the step count), so a resumed
        # run is not bit for bit the uninterrupted one.
        model = ALGOS[args.algo].load(
            str(resume[0]), env=venv, device="cpu", tensorboard_log=str(run / "tb")
        )
        model.set_random_seed(args.seed + int(resume[2]))
        venv.seed(args.seed + int(resume[2]))
    else:
        model = ALGOS[args.algo](
            hp.get("policy", "MlpPolicy"),
            venv,
            seed=args.seed,
            device="cpu",
            verbose=0,
            tensorboard_log=str(run / "tb"),
            **algo_kwargs,
        )
    if init and not resume and widening:
        _, params, _ = load_from_zip_file(str(init[0]), device="cpu")
        transfer.widen(model, params, old_stats, venv)
    elif init and not resume:
        model.set_parameters(str(init[0]), device="cpu")
    if args.log_std is not None and not resume:
        # The policy's action noise (a state-independent log standard deviation per action).
        with torch.no_grad():
            model.policy.log_std.fill_(args.log_std)
    callbacks = [
        CheckpointCallback(
            save_freq=max(1, args.checkpoint_freq // n_envs),
            save_path=str(run / "checkpoints"),
            save_vecnormalize=True,
        ),
    ]
    if args.eval_freq > 0:
        eval_env = VecNormalize(
            make_venv(args.env, 1, args.seed + 10_000, kwargs, args.max_episode_steps),
            training=False,
            norm_reward=False,
            norm_obs=normalize.get("norm_obs", True),
        )
        callbacks.append(
            EvalCallback(
                eval_env,
                n_eval_episodes=args.eval_episodes,
                eval_freq=max(1, args.eval_freq // n_envs),
                log_path=str(run / "eval"),
                best_model_save_path=str(run / "eval"),
                deterministic=True,
                verbose=0,
            )
        )
    if args.speed_eval_freq:
        if resume:
            speed_eval.truncate(run / "speed_eval.csv", int(resume[2]))
        callbacks.append(
            speed_eval.SpeedEvalCallback(
                run / "speed_eval.csv",
                args.env,
                kwargs,
                freq=args.speed_eval_freq,
                episodes=args.speed_eval_episodes,
                max_steps=args.max_episode_steps,
            )
        )
    if args.terrain_curriculum:
        callbacks.append(
            curriculum.TerrainCurriculum(
                run,
                *args.terrain_curriculum,
                resume=resume is not None,
                promote_x=args.curriculum_promote_x,
            )
        )
    callbacks.append(WallClock(run / "wall_s.txt", carry_over=resume is not None))
    done = model.num_timesteps if resume else 0
    model.learn(
        total_timesteps=timesteps - done,
        callback=callbacks,
        progress_bar=args.progress,
        reset_num_timesteps=not resume,
    )
    model.save(run / "model.zip")
    venv.save(str(run / "vecnormalize.pkl"))
    summary = {
        "timesteps": int(model.num_timesteps),
        "run": str(run),
        "wall_s": float((run / "wall_s.txt").read_text()),
        "resumed_from": int(resume[2]) if resume else None,
    }
    (run / "summary.json").write_text(json.dumps(summary, indent=2))
    print(f"trained {model.num_timesteps} steps; run folder {run}")
    return run


class WallClock(BaseCallback):
    """Keeps ``path`` at the wall time the run has trained for, s: with ``carry_over`` (a
    resumed run) what earlier, interrupted processes recorded plus this one's, rewritten after
    every rollout and at the end."""

    def __init__(self, path: Path, carry_over: bool):
        super().__init__(verbose=0)
        self.path = path
        self.earlier = float(path.read_text()) if carry_over and path.is_file() else 0.0
        self.started = time.perf_counter()

    def _write(self) -> None:
        self.path.write_text(f"{self.earlier + time.perf_counter() - self.started:.1f}")

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        self._write()

    def _on_training_end(self) -> None:
        self._write()


def latest_checkpoint(run: Path) -> tuple[Path, Path, int] | None:
    """(model, normalisation statistics, timesteps) of the run's last checkpoint with both
    files, or None."""
    best = None
    for f in (run / "checkpoints").glob("rl_model_*_steps.zip"):
        try:
            n = int(f.stem.removeprefix("rl_model_").removesuffix("_steps"))
        except ValueError:
            continue
        stats = f.with_name(f"rl_model_vecnormalize_{n}_steps.pkl")
        if stats.is_file() and (best is None or n > best[2]):
            best = (f, stats, n)
    return best


def init_files(source: str) -> tuple[Path, Path]:
    """(model, normalisation statistics) of a run folder (``model.zip``, ``vecnormalize.pkl``)
    or of a checkpoint (``checkpoints/rl_model_N_steps.zip`` and the
    ``rl_model_vecnormalize_N_steps.pkl`` beside it)."""
    path = Path(source)
    if path.is_dir():
        model, stats = path / "model.zip", path / "vecnormalize.pkl"
    else:
        model = path
        stats = path.with_name(
            path.name.replace("rl_model_", "rl_model_vecnormalize_", 1).replace(".zip", ".pkl")
        )
    for f in (model, stats):
        if not f.is_file():
            raise SystemExit(f"--init-from {source}: {f} not found")
    return model, stats


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    add_env_arguments(p)
    p.add_argument("--algo", default="ppo", choices=sorted(ALGOS))
    p.add_argument("--timesteps", type=float, default=None, help="override n_timesteps")
    p.add_argument("--n-envs", type=int, default=None, help="override n_envs")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--name", default=None, help="run folder name (default ENV-ALGO-SEED)")
    p.add_argument("--runs-dir", default="runs")
    p.add_argument("--hyperparams", default=None, help="zoo-format YAML")
    p.add_argument("--max-episode-steps", type=int, default=2000)
    p.add_argument(
        "--eval-freq", type=int, default=20_000, help="env steps between evaluations (0: none)"
    )
    p.add_argument("--eval-episodes", type=int, default=2)
    p.add_argument("--checkpoint-freq", type=int, default=100_000)
    p.add_argument(
        "--set",
        type=key_value,
        action="append",
        default=None,
        help="override one algorithm argument, KEY=VALUE (YAML value)",
    )
    p.add_argument(
        "--init-from",
        default=None,
        help="start from the model and normalisation statistics of a run folder or of a "
        "checkpoint .zip (same algorithm and environment); the new run is its own folder",
    )
    p.add_argument(
        "--log-std",
        type=float,
        default=None,
        help="set the PPO policy's log standard deviation before training (after --init-from), "
        "e.g. to fine-tune with less exploration noise so that the deterministic policy is "
        "the one trained",
    )
    p.add_argument(
        "--resume",
        action="store_true",
        help="continue RUNS_DIR/NAME from its last checkpoint (policy, optimiser, statistics, "
        "step count) up to --timesteps; a finished run is left as it is",
    )
    p.add_argument(
        "--terrain-curriculum",
        type=curriculum.parse,
        default=None,
        metavar="START:STEP:MAX",
        help="a terrain curriculum (curriculum.py): each environment starts at difficulty START "
        "and moves up or down by STEP, at most MAX",
    )
    p.add_argument(
        "--curriculum-promote-x",
        type=float,
        default=None,
        metavar="X",
        help="with --terrain-curriculum, an episode that ends without a fall with the COM past "
        "x = X m also moves up (default: only crossing the board's end, x = 1.5 m, does)",
    )
    p.add_argument(
        "--speed-eval-freq",
        type=int,
        default=0,
        help="every this many steps, deterministic episodes of the policy; their speed and "
        "falls go to RUN/speed_eval.csv (0: none)",
    )
    p.add_argument("--speed-eval-episodes", type=int, default=5)
    p.add_argument("--no-progress", dest="progress", action="store_false")
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    if args.set:
        args.set = dict(args.set)
    if args.name is None:
        ctrl = f"-{args.controller}" if args.controller else ""
        args.name = f"{args.env.split('/')[-1]}{ctrl}-{args.algo}-{args.seed}"
    train(args)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
