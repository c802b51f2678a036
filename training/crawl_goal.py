"""The flat crawl's goal (issue 40) as one table of thresholds on ``gait_metrics.metrics``, and
the walk over a training run's checkpoints that finds when each run first meets it.

Usage::

    python training/crawl_goal.py RUN [RUN ...] --seeds 70000-70099 --workers 2

For each run, in step order, evaluates its checkpoints (``train.py``'s ``checkpoints/``,
then the final model) on ``--seeds`` (seeds that neither training nor selection used) and
stops at the first that meets every row of :data:`GOAL`; prints and writes
``RUN/crawl_goal.json``: each checkpoint's figures, which rows failed, and the steps and wall
time (``monitor.csv``'s clock: seconds since training started, when the checkpoint's step
count was reached) of the first that met the goal. ``--screen N`` plays the first N seeds
first and skips a checkpoint that already fails there (it cannot meet the goal on all of
them when it falls more than once, or is slower by more than a margin).
"""

from __future__ import annotations

import argparse
import csv
import json
import re
import shutil
import tempfile
from pathlib import Path

import episodes
import gait_metrics
import numpy as np
import yaml
from evaluate import seed_list

from littledog import Robot

#: How far below the goal's speed a checkpoint may be on the screening seeds and still be
#: played on all of them, cm/s (project choice: room for the 20 seeds' mean to fall below
#: the 100 seeds').
SCREEN_SPEED_MARGIN = 0.3

#: (metrics key, comparison, threshold): a crawl that goes at the program's IHMC speed
#: without falling, lifts its feet and keeps the stance feet and the COM where a static crawl
#: keeps them. ``falls`` is out of 100 episodes (scaled to the evaluation's episode count);
#: ``com_outside_support_share`` allows 1 % of steps (a COM on the support's edge at a
#: touch-down reads a few steps outside).
GOAL = (
    ("mean_forward_speed_cm_s", ">=", 11.2),
    ("falls_per_100", "<=", 1.0),
    ("swing_clearance_m", ">=", 0.02),
    ("grounded_swing", "<=", 0.05),
    ("stance_slip_per_m", "<=", 0.05),
    ("duty_factor", ">=", 0.75),
    ("com_outside_support_share", "<=", 0.01),
)


def failures(m: dict) -> list[str]:
    """The rows of :data:`GOAL` that metrics ``m`` fail, as text ("duty_factor 0.73 < 0.75")."""
    m = {**m, "falls_per_100": 100.0 * m["falls"] / max(1, m["episodes"])}
    out = []
    for key, op, threshold in GOAL:
        ok = m[key] >= threshold if op == ">=" else m[key] <= threshold
        if not ok:
            out.append(f"{key} {m[key]:.4g} {'<' if op == '>=' else '>'} {threshold}")
    return out


def checkpoints(run: Path) -> list[tuple[int, Path, Path]]:
    """(steps, model, normalisation statistics) of each checkpoint, in step order, and the
    final model at the run's step count."""
    found = []
    for model in (run / "checkpoints").glob("rl_model_*_steps.zip"):
        steps = int(re.fullmatch(r"rl_model_(\d+)_steps\.zip", model.name).group(1))
        stats = model.with_name(f"rl_model_vecnormalize_{steps}_steps.pkl")
        found.append((steps, model, stats))
    found.sort()
    if (run / "model.zip").is_file():
        summary = run / "summary.json"
        steps = json.loads(summary.read_text())["timesteps"] if summary.is_file() else None
        if steps is not None and all(s < steps for s, _, _ in found):
            found.append((steps, run / "model.zip", run / "vecnormalize.pkl"))
    return found


def wall_seconds_at(run: Path, steps: int) -> float | None:
    """Seconds from the start of training until ``steps`` environment steps had been taken,
    from the episode log (each finished episode's length and time; the batch's envs finish
    in turn, so this is within one episode of the truth); past the log's last finished
    episode, the run's whole training time (``wall_s.txt``), or None without one."""
    with (run / "monitor.csv").open() as f:
        next(f)
        rows = list(csv.DictReader(f))
    taken = np.cumsum([int(r["l"]) for r in rows])
    i = int(np.searchsorted(taken, steps))
    if i < len(rows):
        return float(rows[i]["t"])
    clock = run / "wall_s.txt"
    return float(clock.read_text()) if clock.is_file() else None


def evaluate(run: Path, model: Path, stats: Path, seeds: list[int], workers: int) -> dict:
    """The gait metrics of the checkpoint on ``seeds`` (a run folder made for it: the run's
    configuration with the checkpoint's model and statistics)."""
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        shutil.copy(run / "config.yml", d / "config.yml")
        shutil.copy(model, d / "model.zip")
        shutil.copy(stats, d / "vecnormalize.pkl")
        eps = episodes.play(d, {}, seeds, max_steps=2000, workers=workers)
        return gait_metrics.metrics(eps, Robot().total_mass)


def walk(run: Path, seeds: list[int], workers: int, screen: int) -> dict:
    """Evaluates ``run``'s checkpoints in order until one meets :data:`GOAL` (module doc)."""
    report = {"run": str(run), "seeds": [seeds[0], seeds[-1], len(seeds)], "checkpoints": []}
    for steps, model, stats in checkpoints(run):
        row = {"steps": steps, "wall_s": wall_seconds_at(run, steps)}
        if screen and screen < len(seeds):
            m = evaluate(run, model, stats, seeds[:screen], workers)
            speed = dict((k, t) for k, _, t in GOAL)["mean_forward_speed_cm_s"]
            if m["falls"] > 1 or m["mean_forward_speed_cm_s"] < speed - SCREEN_SPEED_MARGIN:
                row.update(screened_out=True, failed=failures(m), **_brief(m))
                report["checkpoints"].append(row)
                print(json.dumps(row))
                continue
        m = evaluate(run, model, stats, seeds, workers)
        row.update(failed=failures(m), **_brief(m))
        report["checkpoints"].append(row)
        print(json.dumps(row))
        if not row["failed"]:
            report["first_met"] = {"steps": steps, "wall_s": row["wall_s"]}
            break
    return report


def _brief(m: dict) -> dict:
    keys = ["episodes", "falls"] + [k for k, _, _ in GOAL if k != "falls_per_100"]
    return {k: m[k] for k in keys}


def table(runs: list[Path]) -> list[str]:
    """A markdown table of the runs' walks (``RUN/crawl_goal.json``, and ``RUN/summary.json``
    for the training time): per run its seed, when it first met the goal and with what
    figures, and what failed at the checkpoints before; then the median time to the goal."""
    lines = [
        "| seed | training wall time | first checkpoint meeting the goal | its wall time "
        "| its figures (falls, cm/s, clearance cm, grounded %, slip m/m, duty, COM outside %) "
        "| checkpoints before it: what failed |",
        "|---|---|---|---|---|---|",
    ]
    times = []
    for run in runs:
        report = json.loads((run / "crawl_goal.json").read_text())
        summary = json.loads((run / "summary.json").read_text())
        seed = yaml.safe_load((run / "config.yml").read_text())["seed"]
        rows = report["checkpoints"]
        before = "; ".join(
            f"{r['steps'] // 1000} k: "
            + ", ".join(f.replace("mean_forward_speed_cm_s", "speed") for f in r["failed"])
            for r in rows
            if r["failed"]
        )
        met = report.get("first_met")
        if met is None:
            last = rows[-1]["steps"] // 1000 if rows else 0
            lines.append(
                f"| {seed} | {summary['wall_s']:.0f} s | none by {last} k | | | {before} |"
            )
            continue
        m = next(r for r in rows if not r["failed"])
        figures = (
            f"{m['falls']}, {m['mean_forward_speed_cm_s']:.2f}, "
            f"{100 * m['swing_clearance_m']:.1f}, "
            f"{100 * m['grounded_swing']:.1f}, {m['stance_slip_per_m']:.3f}, "
            f"{m['duty_factor']:.3f}, {100 * m['com_outside_support_share']:.2f}"
        )
        times.append(met["wall_s"])
        lines.append(
            f"| {seed} | {summary['wall_s']:.0f} s | {met['steps'] // 1000} k "
            f"| {met['wall_s']:.0f} s | {figures} | {before or '–'} |"
        )
    if times:
        lines.append("")
        lines.append(
            f"{len(times)} of {len(runs)} runs met the goal; median time to it "
            f"{float(np.median(times)):.0f} s."
        )
    return lines


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("runs", type=Path, nargs="+")
    p.add_argument("--seeds", type=seed_list, default=seed_list("70000-70099"))
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--screen", type=int, default=20, help="seeds of the quick first pass (0: none)")
    p.add_argument(
        "--table",
        action="store_true",
        help="print the runs' walks (their crawl_goal.json) as a markdown table; no evaluation",
    )
    args = p.parse_args(argv)
    if args.table:
        print("\n".join(table(args.runs)))
        return 0
    for run in args.runs:
        report = walk(run, args.seeds, args.workers, args.screen)
        (run / "crawl_goal.json").write_text(json.dumps(report, indent=1))
        print(run, "first met the goal:", report.get("first_met"))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
