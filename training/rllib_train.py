"""Train a littledog environment with Ray RLlib's PPO (new API stack), on one machine or a Ray
cluster.

Usage::

    # a local Ray instance on this machine
    python training/rllib_train.py --env littledog/Crawl-v1 --controller hybrid \\
        --num-env-runners 2 --iterations 100 --out runs/rllib-hybrid
    # an existing cluster (`ray start --head` on one node, `ray start --address=HEAD:PORT` on
    # the others); --runner-resource pins the env runners to nodes that offer that resource
    python training/rllib_train.py --address HEAD:6379 --num-env-runners 16 \\
        --runner-resource sim_node --iterations 500 --out runs/rllib-cluster

Each env runner steps one of littledog's Rust vector environments (RLlib's
``gym_env_vectorize_mode="vector_entry_point"``: ``gymnasium.make_vec`` of the registered
``CrawlVectorEnv``, one Rust batch of ``envs_per_env_runner`` robots, not one Python env per
robot); the learner runs in this process. Hyperparameters come from
``training/hyperparams/rllib_ppo.yml`` (``--set KEY=VALUE`` overrides one). The folder ``--out``
receives the configuration (``config.yml``), one row per iteration (``progress.csv``: sampled
env steps, their rate, returns), the checkpoint (``checkpoint/``, rewritten every
``--checkpoint-every`` iterations and at the end) and where every env runner ran
(``placement.json``). ``--init-from DIR`` continues from another run's checkpoint.
``python training/evaluate.py OUT`` evaluates the policy like an SB3 run.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import time
from pathlib import Path
from typing import Any

import run_args  # a sibling (training/)
import yaml
from run_args import load_hyperparams

from littledog.config import env_arguments, merge

HERE = Path(__file__).resolve().parent
#: Keys of an entry of rllib_ppo.yml that are not PPOConfig.training() arguments.
NOT_TRAINING = {
    "envs_per_env_runner",
    "rollout_fragment_length",
    "fcnet_hiddens",
    "fcnet_activation",
    "obs_filter",
}
#: What the env runner actors need of the custom resource named by --runner-resource: a small
#: share, so that one node can host many runners while only nodes offering it host any.
RUNNER_RESOURCE_SHARE = 0.01
#: Where, inside a checkpoint, RLlib keeps the policy module and the env-to-module connectors.
MODULE_PATH = Path("learner_group") / "learner" / "rl_module" / "default_policy"
CONNECTOR_PATH = Path("env_runner") / "env_to_module_connector"


def build_config(args: argparse.Namespace, hp: dict[str, Any], env_kwargs: dict[str, Any]):
    """The PPOConfig of this run."""
    import torch
    from ray.rllib.algorithms.ppo import PPOConfig
    from ray.rllib.connectors.env_to_module.mean_std_filter import MeanStdFilter
    from ray.rllib.core.rl_module.default_model_config import DefaultModelConfig

    torch.set_num_threads(1)
    envs = int(hp["envs_per_env_runner"])
    fragment = int(hp["rollout_fragment_length"])
    runners = max(1, args.num_env_runners)
    resources = {args.runner_resource: RUNNER_RESOURCE_SHARE} if args.runner_resource else {}
    obs_filter = hp.get("obs_filter")
    if obs_filter not in (None, "MeanStdFilter"):
        raise SystemExit(f"obs_filter must be MeanStdFilter or absent, got {obs_filter!r}")
    training = {k: v for k, v in hp.items() if k not in NOT_TRAINING}
    return (
        PPOConfig()
        # "module:id" makes every env runner import littledog, which registers the ids.
        .environment(f"littledog:{args.env}", env_config=env_kwargs)
        .env_runners(
            num_env_runners=args.num_env_runners,
            num_envs_per_env_runner=envs,
            gym_env_vectorize_mode="vector_entry_point",
            rollout_fragment_length=fragment,
            num_cpus_per_env_runner=args.cpus_per_env_runner,
            custom_resources_per_env_runner=resources,
            env_to_module_connector=(
                (lambda env, spaces, device: MeanStdFilter()) if obs_filter else None
            ),
        )
        .learners(num_learners=0)
        .training(train_batch_size_per_learner=fragment * envs * runners, **training)
        .rl_module(
            model_config=DefaultModelConfig(
                fcnet_hiddens=list(hp["fcnet_hiddens"]),
                fcnet_activation=hp["fcnet_activation"],
                vf_share_layers=False,
            )
        )
        .debugging(seed=args.seed)
    )


def _env_runner_node(runner) -> str:
    import ray

    return ray.get_runtime_context().get_node_id()


def placement(algo) -> dict[str, Any]:
    """The node of every remote env runner and the resources of every node."""
    import ray

    runners = algo.env_runner_group.foreach_env_runner(_env_runner_node, local_env_runner=False)
    nodes = {n["NodeID"]: n["Resources"] for n in ray.nodes() if n["Alive"]}
    return {
        "env_runner_nodes": list(runners),
        "driver_node": ray.get_runtime_context().get_node_id(),
        "nodes": nodes,
    }


def _get(result: dict, *keys: str, default: float = math.nan) -> float:
    for k in keys:
        result = result.get(k, {}) if isinstance(result, dict) else {}
    return float(result) if isinstance(result, int | float) else default


def progress_row(it: int, result: dict, wall: float, sampled: float, before: float) -> dict:
    """One row of progress.csv; ``sampled`` and ``before`` are the lifetime env steps after and
    before this iteration."""
    sample_s = _get(result, "timers", "env_runner_sampling_timer")
    steps = sampled - before
    return {
        "iteration": it,
        "env_steps_sampled": sampled,
        "env_steps_this_iteration": steps,
        "sampling_s": sample_s,
        "sampled_steps_per_s": steps / sample_s if sample_s > 0 else math.nan,
        "iteration_steps_per_s": steps / wall if wall > 0 else math.nan,
        "episode_return_mean": _get(result, "env_runners", "episode_return_mean"),
        "episode_len_mean": _get(result, "env_runners", "episode_len_mean"),
        "wall_s": wall,
    }


def train(args: argparse.Namespace) -> Path:
    import ray

    hp_path = args.hyperparams or HERE / "hyperparams" / "rllib_ppo.yml"
    hp = load_hyperparams(Path(hp_path), args.env)
    hp.update(dict(args.set or []))
    kwargs = merge(run_args.env_kwargs(args.env, args.controller), dict(args.env_kwarg or []))
    # The run's changes on top of the registered arguments (make_vec would replace a group).
    kwargs = {**env_arguments(args.env, kwargs), "max_episode_steps": args.max_episode_steps}
    # Each runner's Rust batch steps on as many threads as the runner has CPUs (not all of the
    # node's, which the runners beside it share).
    kwargs["threads"] = args.cpus_per_env_runner
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    config = {
        "env_id": args.env,
        "algo": "rllib_ppo",
        "seed": args.seed,
        "max_episode_steps": args.max_episode_steps,
        "env_kwargs": merge(
            run_args.env_kwargs(args.env, args.controller), dict(args.env_kwarg or [])
        ),
        "cpus_per_env_runner": args.cpus_per_env_runner,
        "hyperparams": hp,
        "num_env_runners": args.num_env_runners,
        "runner_resource": args.runner_resource,
        "address": args.address,
        "init_from": str(args.init_from) if args.init_from else None,
        "ray": ray.__version__,
        "command": " ".join([Path(sys.executable).name, *sys.argv]),
    }
    (out / "config.yml").write_text(yaml.safe_dump(config, sort_keys=False))
    ray.init(
        address=args.address,
        num_cpus=None if args.address else args.num_cpus,
        include_dashboard=False,
        log_to_driver=False,
    )
    try:
        algo = build_config(args, hp, kwargs).build_algo()
        if args.init_from:
            algo.restore_from_path(str(Path(args.init_from).resolve() / "checkpoint"))
        (out / "placement.json").write_text(json.dumps(placement(algo), indent=2))
        rows: list[dict[str, float]] = []
        # The lifetime step count (restored with a checkpoint).
        sampled = float(
            algo.metrics.peek(("env_runners", "num_env_steps_sampled_lifetime"), default=0.0)
        )
        for it in range(1, args.iterations + 1):
            t = time.perf_counter()
            result = algo.train()
            wall = time.perf_counter() - t
            before = sampled
            sampled = _get(result, "env_runners", "num_env_steps_sampled_lifetime", default=0.0)
            rows.append(progress_row(it, result, wall, sampled, before))
            r = rows[-1]
            print(
                f"iteration {it}: {int(sampled)} env steps, "
                f"{r['sampled_steps_per_s']:.0f} sampled steps/s, "
                f"{r['iteration_steps_per_s']:.0f} steps/s with learning, "
                f"return {r['episode_return_mean']:.2f}",
                flush=True,
            )
            if it % args.checkpoint_every == 0 or it == args.iterations:
                algo.save_to_path(str((out / "checkpoint").resolve()))
            if args.timesteps and sampled >= args.timesteps:
                break
        with (out / "progress.csv").open("w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
        algo.stop()
    finally:
        ray.shutdown()
    print(f"trained {int(sampled)} env steps; run folder {out}")
    return out


class RLlibPolicy:
    """A trained RLlib run's policy for ``training/evaluate.py``: ``predict`` as SB3's (the
    mean action, deterministic) on observations filtered as during training."""

    def __init__(self, run: Path):
        import torch
        from ray.rllib.core.rl_module.rl_module import RLModule

        torch.set_num_threads(1)
        checkpoint = run / "checkpoint"
        self.module = RLModule.from_checkpoint(str((checkpoint / MODULE_PATH).resolve()))
        self.filter = None
        connectors = checkpoint / CONNECTOR_PATH
        if connectors.exists():
            from ray.rllib.connectors.env_to_module.env_to_module_pipeline import (
                EnvToModulePipeline,
            )
            from ray.rllib.connectors.env_to_module.mean_std_filter import MeanStdFilter

            pipeline = EnvToModulePipeline.from_checkpoint(str(connectors.resolve()))
            for piece in pipeline.connectors:
                if isinstance(piece, MeanStdFilter) and piece._filters:
                    self.filter = next(iter(piece._filters.values()))

    def normalize_obs(self, obs):
        if self.filter is None:
            return obs
        return self.filter(obs, update=False)

    def predict(self, obs, deterministic: bool = True):
        import numpy as np
        import torch

        with torch.no_grad():
            out = self.module.forward_inference({"obs": torch.as_tensor(obs, dtype=torch.float32)})
        inputs = out["action_dist_inputs"].numpy()
        dim = inputs.shape[-1] // 2  # a diagonal Gaussian: means, then log standard deviations
        return np.asarray(inputs[..., :dim], dtype=np.float64), None


def parser() -> argparse.ArgumentParser:

    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    run_args.add_env_arguments(p)
    p.add_argument("--iterations", type=int, default=10)
    p.add_argument("--timesteps", type=float, default=None, help="stop once this many sampled")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", type=Path, required=True, help="the run folder")
    p.add_argument("--address", default=None, help="an existing cluster (default: start one)")
    p.add_argument("--num-cpus", type=int, default=None, help="CPUs of a local Ray instance")
    p.add_argument("--num-env-runners", type=int, default=1)
    p.add_argument(
        "--cpus-per-env-runner",
        type=int,
        default=1,
        help="CPUs Ray reserves for each env runner, and the threads of its Rust batch",
    )
    p.add_argument(
        "--runner-resource",
        default=None,
        help="a custom Ray resource the env runners need (pins them to the nodes offering it)",
    )
    p.add_argument("--max-episode-steps", type=int, default=2000)
    p.add_argument("--checkpoint-every", type=int, default=10)
    p.add_argument("--init-from", type=Path, default=None, help="a run folder to continue")
    p.add_argument("--hyperparams", type=Path, default=None)
    p.add_argument(
        "--set",
        action="append",
        type=run_args.key_value,
        metavar="KEY=VALUE",
        help="override one entry of the hyperparameters (YAML value)",
    )
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    if (
        args.num_env_runners < 0
        or args.cpus_per_env_runner < 1
        or args.iterations < 1
        or args.checkpoint_every < 1
    ):
        raise SystemExit(
            "--num-env-runners >= 0, --cpus-per-env-runner >= 1, --iterations >= 1, "
            "--checkpoint-every >= 1"
        )
    train(args)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
