"""training/compare.py end to end on a tiny budget: every configuration trained, evaluated and
tabled, and a rerun keeps what is finished."""

import csv
import json

import compare  # training/, on pytest's pythonpath (pyproject.toml)


def _rows(out):
    with (out / "table.csv").open(newline="") as f:
        return list(csv.DictReader(f))


def test_compare_crawl_suite_tables_the_goal_walk_and_gait_and_a_rerun_keeps_finished_runs(
    tmp_path,
):
    argv = [
        "--timesteps", "1024", "--seeds", "0", "--n-envs", "2", "--episodes", "1",
        "--checkpoint-freq", "512", "--goal-seeds", "70000,70001", "--goal-screen", "0",
        "--out", str(tmp_path),
    ]  # fmt: skip
    assert compare.main(argv) == 0
    rows = _rows(tmp_path)
    assert [r["configuration"] for r in rows] == [c[0] for c in compare.SUITES["crawl"]]
    runs = sorted((tmp_path / "runs").iterdir())
    assert len(runs) == 4
    for r in rows:
        assert float(r["wall_s_mean"]) > 0
        assert 0.0 <= float(r["grounded_swing_mean"]) <= 1.0
        assert float(r["duty_factor_mean"]) > 0.5  # the crawl stands on its feet
    for run in runs:
        goal = json.loads((run / "crawl_goal.json").read_text())
        # checkpoints at 512 and 1024 steps, each on both goal seeds, until one met the goal
        assert [c["steps"] for c in goal["checkpoints"]][0] == 512
        assert all(c["episodes"] == 2 for c in goal["checkpoints"])
        evaluation = json.loads((run / "eval-report" / "metrics.json").read_text())
        assert evaluation["seeds"] == [90000]
        assert not (run / "speed_eval.csv").exists()
    # 1024 steps of the hybrid residual: its reference crawl, not yet 11.2 cm/s
    hybrid = rows[0]
    assert hybrid["seeds_crawling"] == "0" and hybrid["steps_to_crawl"] == "-"
    stamps = [p.stat().st_mtime_ns for p in sorted((tmp_path / "runs").glob("*/*.json"))]
    assert compare.main(argv) == 0
    assert [p.stat().st_mtime_ns for p in sorted((tmp_path / "runs").glob("*/*.json"))] == stamps
    assert (tmp_path / "learning_curves.png").stat().st_size > 10_000
    table = (tmp_path / "table.md").read_text()
    assert "minutes to crawl" in table and "clearance (cm)" in table


def test_compare_v0_suite_keeps_its_walking_checks(tmp_path):
    argv = [
        "--suite", "v0", "--timesteps", "1024", "--seeds", "0", "--n-envs", "2",
        "--episodes", "1", "--checkpoint-freq", "512", "--speed-eval-freq", "512",
        "--speed-eval-episodes", "1", "--out", str(tmp_path),
    ]  # fmt: skip
    assert compare.main(argv) == 0
    rows = _rows(tmp_path)
    assert [r["configuration"] for r in rows] == [c[0] for c in compare.SUITES["v0"]]
    for r in rows:
        assert r["seeds_walking"] == "0" and r["steps_to_walk"] == "-"  # 1024 steps: nobody
    for run in (tmp_path / "runs").iterdir():
        assert (run / "speed_eval.csv").is_file()
        evaluation = json.loads((run / "eval-report" / "metrics.json").read_text())
        assert evaluation["seeds"] == [1000]
    assert "steps to walk" in (tmp_path / "table.md").read_text()
