"""How a training run improved: episode return and length over the run, from its monitor log.

Usage::

    python training/progress.py runs/NAME [--chunks 5] [--out DIR]

Splits the run's episodes (``RUN/monitor.csv``, written by ``train.py``) into ``--chunks``
consecutive groups and prints, for each, the environment steps reached (summed over the
finished episodes), the episodes, and the
mean episode return and length (steps; 2000 is a full 20 s episode without a fall); then the
change from the first group to the last. Draws ``OUT/learning_curve.png`` (default ``RUN``):
the return of every episode and its running mean.
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import numpy as np


def read_monitor(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """Episode returns and lengths, in the order the episodes ended."""
    with path.open() as f:
        next(f)  # the JSON header line
        rows = list(csv.DictReader(f))
    return np.array([float(r["r"]) for r in rows]), np.array([int(r["l"]) for r in rows])


def read_monitors(run: Path) -> tuple[np.ndarray, np.ndarray]:
    """Episode returns and lengths of a run that may have been resumed (``train.py
    --resume``): ``monitor.csv``, then each ``resumed-N.monitor.csv`` in order of N, each log cut
    where the next one starts (the episodes an interrupted process logged after its last
    checkpoint were trained again)."""
    parts = [(0, run / "monitor.csv")]
    for f in run.glob("resumed-*.monitor.csv"):
        parts.append((int(f.name.removeprefix("resumed-").removesuffix(".monitor.csv")), f))
    parts.sort()
    returns, lengths = [], []
    for k, (start, path) in enumerate(parts):
        r, n = read_monitor(path)
        if k + 1 < len(parts):
            keep = np.cumsum(n) <= parts[k + 1][0] - start
            r, n = r[keep], n[keep]
        returns.append(r)
        lengths.append(n)
    return np.concatenate(returns), np.concatenate(lengths)


def running_mean(values: np.ndarray, window: int) -> np.ndarray:
    """Mean of each value and the up to ``window - 1`` before it (defined from the first one)."""
    csum = np.concatenate([[0.0], np.cumsum(values)])
    k = np.arange(1, len(values) + 1)
    lo = np.maximum(0, k - window)
    return (csum[k] - csum[lo]) / (k - lo)


def summary(returns: np.ndarray, lengths: np.ndarray, chunks: int) -> list[dict]:
    """Per group of consecutive episodes: steps reached, episodes, mean return and length."""
    steps = np.cumsum(lengths)
    out = []
    for idx in np.array_split(np.arange(len(returns)), chunks):
        if len(idx) == 0:
            continue
        out.append(
            {
                "steps": int(steps[idx[-1]]),
                "episodes": len(idx),
                "mean_return": float(returns[idx].mean()),
                "mean_length": float(lengths[idx].mean()),
            }
        )
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("run", type=Path)
    p.add_argument("--chunks", type=int, default=5)
    p.add_argument("--out", type=Path, default=None, help="default: RUN")
    args = p.parse_args(argv)
    returns, lengths = read_monitors(args.run)
    if len(returns) == 0:
        raise SystemExit(f"{args.run}/monitor.csv has no finished episode yet")
    rows = summary(returns, lengths, max(1, args.chunks))
    print(f"{'steps':>9} {'episodes':>9} {'mean return':>12} {'mean length':>12}")
    for r in rows:
        print(
            f"{r['steps']:9d} {r['episodes']:9d} {r['mean_return']:12.1f} {r['mean_length']:12.1f}"
        )
    first, last = rows[0], rows[-1]
    print(
        f"first to last group: return {first['mean_return']:.1f} -> {last['mean_return']:.1f}, "
        f"episode length {first['mean_length']:.0f} -> {last['mean_length']:.0f} steps"
    )
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = args.out or args.run
    out.mkdir(parents=True, exist_ok=True)
    steps = np.cumsum(lengths)
    window = 20
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(steps, returns, ".", ms=3, alpha=0.4, label="episode return")
    ax.plot(steps, running_mean(returns, window), label=f"running mean ({window} episodes)")
    ax.set_xlabel("environment steps")
    ax.set_ylabel("episode return")
    ax.set_title(f"Training progress: {args.run.name}")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "learning_curve.png", dpi=110)
    plt.close(fig)
    print(f"wrote {out}/learning_curve.png")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
