"""The benchmark and CLI entry points run (tiny budgets; the figures come from the full runs
documented in docs/PERFORMANCE.md)."""

import math
import subprocess
import sys

from littledog import _core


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
    assert "gymnasium.make Crawl-v1" in out and "Python overhead" in out


def test_python_bench_overhead_only_prints_each_layer():
    cmd = [sys.executable, "-m", "littledog.bench", "--steps", "30", "--overhead-only"]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    lines = out.splitlines()
    assert [line.split(":")[0] for line in lines] == ["default physics", "short physics step"]
    for line in lines:
        figures = [float(part.split()[-2]) for part in line.split(":", 1)[1].split(",")]
        assert len(figures) == 3, line
        if _core.PROFILE:
            assert all(f > 0 for f in figures), line
        else:
            # The installed step reads no clock: the binding's share is unknown (NaN) and the
            # layers above it are differences of medians (finite, noise may make them < 0).
            assert math.isnan(figures[0]) and all(math.isfinite(f) for f in figures[1:]), line
