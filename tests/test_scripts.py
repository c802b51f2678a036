"""The benchmark and CLI entry points run (tiny budgets; the figures come from the full runs
documented in docs/PERFORMANCE.md)."""

import subprocess
import sys


def test_python_bench_runs():
    cmd = [
        sys.executable,
        "-m",
        "littledog.bench",
        "--steps",
        "60",
        "--num-envs",
        "2",
        "--repeats",
        "1",
    ]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    assert "gymnasium.make Crawl-v0" in out and "Python overhead" in out


def test_python_bench_overhead_only_prints_each_layer():
    cmd = [sys.executable, "-m", "littledog.bench", "--steps", "30", "--overhead-only"]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    lines = out.splitlines()
    assert [line.split(":")[0] for line in lines] == ["default physics", "short physics step"]
    for line in lines:
        figures = [float(part.split()[-2]) for part in line.split(":", 1)[1].split(",")]
        assert len(figures) == 3 and all(f > 0 for f in figures), line
