"""train.py → evaluate.py end to end on a tiny budget, and the same seed giving the same run."""

import json
from pathlib import Path

import evaluate  # training/, on pytest's pythonpath (pyproject.toml)
import pytest
import train


def _train(runs: Path, name: str) -> Path:
    train.main(
        [
            "--env",
            "littledog/Crawl-v0",
            "--algo",
            "ppo",
            "--timesteps",
            "2048",
            "--n-envs",
            "2",
            "--seed",
            "3",
            "--name",
            name,
            "--runs-dir",
            str(runs),
            "--eval-freq",
            "512",
            "--checkpoint-freq",
            "1024",
            "--max-episode-steps",
            "200",
            "--set",
            "n_steps=256",
            "--set",
            "batch_size=128",
            "--set",
            "n_epochs=2",
            "--no-progress",
        ]
    )
    return runs / name


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("runs")
    return root, _train(root, "a"), _train(root, "b")


def test_run_folder_holds_model_statistics_and_configuration(runs):
    _, run, _ = runs
    for name in ("model.zip", "vecnormalize.pkl", "config.yml", "monitor.csv", "summary.json"):
        assert (run / name).is_file(), name
    assert any((run / "checkpoints").iterdir())
    assert (run / "tb").is_dir()


def test_evaluate_reports_metrics_plots_and_gif(runs, tmp_path):
    _, run, _ = runs
    out = tmp_path / "eval"
    evaluate.main(
        [str(run), "--episodes", "2", "--seed", "0", "--out", str(out), "--max-seconds", "1.5"]
    )
    m = json.loads((out / "metrics.json").read_text())
    assert {"episodes", "falls", "mean_forward_speed_cm_s"} <= set(m)
    assert m["episodes"] == 2
    for name in ("com_path.png", "gait.png", "speed.png", "episode.gif"):
        assert (out / name).stat().st_size > 1000, name


def test_same_seed_same_run(runs, tmp_path):
    _, a, b = runs
    outs = []
    for run in (a, b):
        out = tmp_path / run.name
        evaluate.main(
            [
                str(run),
                "--episodes",
                "1",
                "--seed",
                "1",
                "--out",
                str(out),
                "--max-seconds",
                "1",
                "--no-gif",
            ]
        )
        m = json.loads((out / "metrics.json").read_text())
        m.pop("run")
        outs.append(m)
    assert outs[0] == outs[1]


def test_evaluation_split_among_workers_gives_the_same_figures(runs, tmp_path):
    _, run, _ = runs
    figures = []
    for workers in (1, 2):
        out = tmp_path / f"w{workers}"
        evaluate.main(
            [str(run), "--episodes", "3", "--seed", "5", "--out", str(out), "--max-seconds", "1"]
            + ["--no-gif", "--workers", str(workers)]
        )
        m = json.loads((out / "metrics.json").read_text())
        figures.append(m)
    assert figures[0] == figures[1]


POLICY = Path(__file__).resolve().parents[1] / "policies" / "crawl-hybrid"


def test_committed_policy_walks_without_falling(tmp_path):
    """The committed hybrid policy at the default physics: 5 s from seed 0 without a fall, at
    more than the 7.2 cm/s target (the full 20 × 20 s evaluation is in the README)."""
    out = tmp_path / "policy"
    evaluate.main(
        [
            str(POLICY),
            "--episodes",
            "1",
            "--seed",
            "0",
            "--out",
            str(out),
            "--max-seconds",
            "5",
            "--no-gif",
        ]
    )
    m = json.loads((out / "metrics.json").read_text())
    assert m["falls"] == 0
    assert m["mean_forward_speed_cm_s"] > 7.2
