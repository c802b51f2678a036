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
