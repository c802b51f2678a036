"""training/compare.py end to end on a tiny budget: every configuration trained, evaluated and
tabled, and a rerun keeps what is finished."""

import csv

import compare  # training/, on pytest's pythonpath (pyproject.toml)


def test_compare_tables_every_configuration_and_a_rerun_keeps_finished_runs(tmp_path):
    argv = [
        "--timesteps", "1024", "--seeds", "0", "--n-envs", "2", "--episodes", "2",
        "--checkpoint-freq", "512", "--speed-eval-freq", "512", "--speed-eval-episodes", "1",
        "--out", str(tmp_path),
    ]  # fmt: skip
    assert compare.main(argv) == 0
    with (tmp_path / "table.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    assert [r["configuration"] for r in rows] == [c[0] for c in compare.CONFIGS]
    for r in rows:
        assert r["seeds_walking"] == "0" and r["steps_to_walk"] == "-"  # 1024 steps: nobody
        assert float(r["wall_s_mean"]) > 0
    models = sorted((tmp_path / "runs").glob("*/model.zip"))
    assert len(models) == len(compare.CONFIGS)
    stamps = [m.stat().st_mtime_ns for m in models]
    assert compare.main(argv) == 0
    assert [m.stat().st_mtime_ns for m in models] == stamps
    assert (tmp_path / "learning_curves.png").stat().st_size > 10_000
    assert "steps to walk" in (tmp_path / "table.md").read_text()
