"""RLlib PPO on littledog across a real two-node Ray cluster (``conftest.ray_cluster``): the env
runners run on the worker node and step littledog's Rust vector env, training reports finite
results, a run continues from its checkpoint, and ``training/evaluate.py`` evaluates it like an
SB3 run. Run by ``make test-distributed`` in ``.venv-ray`` (Ray's gymnasium pin, 1.2.2)."""

from __future__ import annotations

import csv
import json
import math
import subprocess
import sys
from pathlib import Path

import gymnasium
import pytest

ROOT = Path(__file__).resolve().parents[2]
TRAIN = ROOT / "training" / "rllib_train.py"
EVALUATE = ROOT / "training" / "evaluate.py"
#: A tiny PPO: 64 steps × 4 environments per iteration, one epoch.
TINY = [
    "--set",
    "rollout_fragment_length=64",
    "--set",
    "num_epochs=1",
    "--set",
    "minibatch_size=64",
]


def _run(args: list[str]) -> str:
    out = subprocess.run(
        [sys.executable, *args], capture_output=True, text=True, timeout=600, cwd=ROOT
    )
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    return out.stdout


def _progress(run: Path) -> list[dict[str, float]]:
    with (run / "progress.csv").open() as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def test_this_environment_has_rays_gymnasium():
    """The distributed suite is where littledog runs on the oldest gymnasium it supports."""
    assert gymnasium.__version__ == "1.2.2"


@pytest.fixture(scope="module")
def cluster_run(ray_cluster, tmp_path_factory) -> Path:
    run = tmp_path_factory.mktemp("rllib") / "run"
    _run(
        [
            str(TRAIN),
            "--address",
            ray_cluster["address"],
            "--num-env-runners",
            "1",
            "--runner-resource",
            "sim_node",
            "--iterations",
            "2",
            "--controller",
            "hybrid",
            "--out",
            str(run),
            *TINY,
        ]
    )
    return run


def test_env_runners_run_on_the_worker_node(cluster_run):
    placement = json.loads((cluster_run / "placement.json").read_text())
    nodes = placement["nodes"]
    assert len(nodes) == 2, "a head and a worker node"
    sim = [n for n, res in nodes.items() if "sim_node" in res]
    head = [n for n, res in nodes.items() if "head_node" in res]
    assert len(sim) == 1 and len(head) == 1 and sim != head
    assert placement["env_runner_nodes"] == sim, "the env runner ran on the worker node"
    assert placement["driver_node"] == head[0], "the learner (the driver) on the head"


def test_training_reports_finite_results(cluster_run):
    rows = _progress(cluster_run)
    assert [r["iteration"] for r in rows] == [1.0, 2.0]
    # 64 steps of 4 environments per iteration (RLlib may sample a few more to end on a
    # whole vector step).
    assert rows[0]["env_steps_this_iteration"] >= 256
    assert rows[1]["env_steps_sampled"] >= 512
    for r in rows:
        assert math.isfinite(r["sampled_steps_per_s"]) and r["sampled_steps_per_s"] > 0
    assert any(math.isfinite(r["episode_return_mean"]) for r in rows)


def test_a_run_continues_from_its_checkpoint(ray_cluster, cluster_run, tmp_path):
    more = tmp_path / "more"
    _run(
        [
            str(TRAIN),
            "--address",
            ray_cluster["address"],
            "--runner-resource",
            "sim_node",
            "--iterations",
            "1",
            "--init-from",
            str(cluster_run),
            "--out",
            str(more),
            *TINY,
        ]
    )
    before = _progress(cluster_run)[-1]["env_steps_sampled"]
    after = _progress(more)[-1]["env_steps_sampled"]
    assert after >= before + 256, "the lifetime step count continued from the checkpoint"


def test_evaluate_reads_an_rllib_run(cluster_run, tmp_path):
    out = tmp_path / "eval"
    _run(
        [
            str(EVALUATE),
            str(cluster_run),
            "--episodes",
            "2",
            "--max-seconds",
            "1",
            "--no-gif",
            "--out",
            str(out),
        ]
    )
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["episodes"] == 2
    assert [e["seed"] for e in metrics["per_episode"]] == [0, 1]
    for key in ("falls", "mean_forward_speed_cm_s", "duty_factor", "cost_of_transport"):
        assert key in metrics
    assert all(0.0 < e["seconds"] <= 1.0 + 1e-9 for e in metrics["per_episode"])
