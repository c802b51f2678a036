"""The comparison behind the project's claim: the same training recipe and seeds for each of
the paper's three controllers and for the joint-space baseline.

Usage::

    python training/compare.py --seeds 0 1 2 3 4 --out out/compare-crawl --workers 2
    python training/compare.py --suite v0 --timesteps 1000000 --seeds 0 1 2 --out out/compare-1m

``--suite crawl`` (the default; issue 40): ``littledog/CrawlBrisk-v1`` with each controller and
``littledog/JointCrawlBrisk-v1``, whose reward asks for a crawl too (the same clearance, slip,
stance-off and contact-change terms), with their ``ppo.yml`` recipe. For each run it walks the
checkpoints with ``crawl_goal.py`` (seeds ``--goal-seeds``, unseen by training) for when the
run first met the crawl goal ("time to crawl": steps and training wall time), then evaluates
the final policy on ``--episodes`` seeds from ``--eval-seed`` (90000: unseen by training and by
the goal's walk). ``--suite v0``: ``Crawl-v0`` with each controller and ``JointCrawl-v0`` at
their older settings, with walking checks during training (``train.py --speed-eval-freq``:
"steps to walk", the target speed with no fall in ``--speed-eval-episodes`` episodes) and the
final evaluation on seeds 1000 and up (``docs/compare/v0/``).

Trains every (configuration, seed) with ``train.py``'s settings into ``OUT/runs/`` and writes
``OUT/table.csv`` (one row per configuration: mean ± std over seeds of forward speed,
distance per episode, fall rate and final episode return; the means of the gait figures,
evaluate.py's; per seed, when it first walked or crawled; the training wall time),
``OUT/table.md`` and ``OUT/learning_curves.png`` (episode return vs environment steps, a
running mean over ``SMOOTH_EPISODES`` episodes, then mean and min–max band over seeds).

Resumable: rerun the same command after an interruption and every run continues from its last
checkpoint (``train.py --resume``, every ``--checkpoint-freq`` steps); finished runs, their
goal walks and their evaluations are kept.
``--env-kwarg KEY=VALUE`` goes to every run (the same for all configurations). Report what it
shows, whatever it shows.
"""

from __future__ import annotations

import argparse
import csv
import json
from pathlib import Path

# evaluate, progress and train are siblings (a script's folder is first on sys.path).
import crawl_goal
import evaluate
import numpy as np
import progress
import speed_eval
import train
import yaml

#: Each suite's (label, environment id, controller or None for joint actions).
SUITES = {
    "crawl": [
        ("CrawlBrisk-v1 hybrid", "littledog/CrawlBrisk-v1", "hybrid"),
        ("CrawlBrisk-v1 single_leg", "littledog/CrawlBrisk-v1", "single_leg"),
        ("CrawlBrisk-v1 workspace_centering", "littledog/CrawlBrisk-v1", "workspace_centering"),
        ("JointCrawlBrisk-v1", "littledog/JointCrawlBrisk-v1", None),
    ],
    "v0": [
        ("Crawl-v0 hybrid", "littledog/Crawl-v0", "hybrid"),
        ("Crawl-v0 single_leg", "littledog/Crawl-v0", "single_leg"),
        ("Crawl-v0 workspace_centering", "littledog/Crawl-v0", "workspace_centering"),
        ("JointCrawl-v0", "littledog/JointCrawl-v0", None),
    ],
}
CONFIGS = SUITES["crawl"]

#: Each suite's defaults: training budget (None: the ppo.yml entry's), walking checks during
#: training, and the first seed of the final evaluation.
SUITE_DEFAULTS = {
    "crawl": {"timesteps": None, "speed_eval_freq": 0, "eval_seed": 90000},
    "v0": {"timesteps": 1_000_000, "speed_eval_freq": 50_000, "eval_seed": 1000},
}

#: The gait figures in the table: (metrics key, column heading, format).
GAIT_COLUMNS = [
    ("swing_clearance_m", "clearance (cm)", lambda v: f"{100 * v:.1f}"),
    ("grounded_swing", "grounded swing (%)", lambda v: f"{100 * v:.1f}"),
    ("stance_slip_per_m", "stance slip (m/m)", lambda v: f"{v:.3f}"),
    ("duty_factor", "duty", lambda v: f"{v:.2f}"),
    ("com_outside_support_share", "COM outside (%)", lambda v: f"{100 * v:.2f}"),
    ("contact_changes_hz", "contact changes (/foot/s)", lambda v: f"{v:.1f}"),
]


#: Episodes in the running mean of a learning curve (episode returns are noisy).
SMOOTH_EPISODES = 20


#: The speed at which a policy counts as walking, cm/s (DARPA Learning Locomotion's 7.2).
WALKING_CM_S = 7.2


def learning_curve(run: Path, grid: np.ndarray) -> np.ndarray:
    """Running mean (over ``SMOOTH_EPISODES`` episodes) of the episode return, interpolated on
    `grid` (environment steps) from the run's VecMonitor logs."""
    returns, lengths = progress.read_monitors(run)
    if len(returns) == 0:
        return np.full_like(grid, np.nan, dtype=float)
    return np.interp(grid, np.cumsum(lengths), progress.running_mean(returns, SMOOTH_EPISODES))


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--suite", choices=sorted(SUITES), default="crawl")
    p.add_argument("--timesteps", type=int, default=None, help="default: the suite's")
    p.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    p.add_argument("--n-envs", type=int, default=None)
    p.add_argument("--episodes", type=int, default=20)
    p.add_argument("--eval-seed", type=int, default=None, help="default: the suite's")
    p.add_argument(
        "--workers", type=int, default=1, help="processes for each evaluation (evaluate.py)"
    )
    p.add_argument("--checkpoint-freq", type=int, default=100_000)
    p.add_argument(
        "--speed-eval-freq",
        type=int,
        default=None,
        help="steps between walking checks during training (train.py --speed-eval-freq; "
        "default: the suite's, 0 for crawl)",
    )
    p.add_argument("--speed-eval-episodes", type=int, default=5)
    p.add_argument(
        "--goal-seeds",
        type=evaluate.seed_list,
        default=evaluate.seed_list("70000-70099"),
        help="crawl suite: the seeds of crawl_goal.py's walk over each run's checkpoints",
    )
    p.add_argument("--goal-screen", type=int, default=20, help="crawl_goal.py --screen")
    p.add_argument("--out", type=Path, default=Path("out/compare"))
    p.add_argument(
        "--env-kwarg",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="an environment argument for every run (repeatable)",
    )
    p.add_argument(
        "--eval-freq",
        type=int,
        default=0,
        help="train.py's periodic evaluation (default: none; each run is evaluated at its end)",
    )
    args = p.parse_args(argv)
    configs = SUITES[args.suite]
    defaults = SUITE_DEFAULTS[args.suite]
    timesteps = args.timesteps or defaults["timesteps"]
    speed_eval_freq = (
        defaults["speed_eval_freq"] if args.speed_eval_freq is None else args.speed_eval_freq
    )
    eval_seed = defaults["eval_seed"] if args.eval_seed is None else args.eval_seed
    crawl = args.suite == "crawl"
    runs_dir = args.out / "runs"

    def run_name(env_id: str, controller: str | None, seed: int) -> str:
        return f"{env_id.split('/')[-1]}-{controller or 'joint'}-{seed}"

    # Training first, seed by seed over the configurations, so that an interrupted comparison
    # has every configuration at its first seeds.
    for seed in args.seeds:
        for _, env_id, controller in configs:
            name = run_name(env_id, controller, seed)
            if (runs_dir / name / "summary.json").is_file():
                continue
            targs = [
                "--env", env_id, "--seed", str(seed), "--name", name,
                "--runs-dir", str(runs_dir), "--eval-freq", str(args.eval_freq),
                "--checkpoint-freq", str(args.checkpoint_freq),
                "--speed-eval-freq", str(speed_eval_freq),
                "--speed-eval-episodes", str(args.speed_eval_episodes),
                "--resume", "--no-progress",
            ]  # fmt: skip
            if timesteps:
                targs += ["--timesteps", str(timesteps)]
            for kv in args.env_kwarg:
                targs += ["--env-kwarg", kv]
            if controller:
                targs += ["--controller", controller]
            if args.n_envs:
                targs += ["--n-envs", str(args.n_envs)]
            train.main(targs)

    table, curves = [], {}
    for label, env_id, controller in configs:
        seeds_rows = []
        for seed in args.seeds:
            run = runs_dir / run_name(env_id, controller, seed)
            seeds_rows.append(_seed_figures(run, args, eval_seed, crawl))
        budget = int(yaml.safe_load((run / "config.yml").read_text())["timesteps"])
        grid = np.linspace(0, budget, 50)
        curve = np.array([learning_curve(r["run"], grid) for r in seeds_rows])
        curves[label] = (grid, curve)
        table.append(_config_row(label, seeds_rows, curve[:, -1], budget, crawl))
    args.out.mkdir(parents=True, exist_ok=True)
    with (args.out / "table.csv").open("w", newline="") as f:
        w = csv.DictWriter(f, list(table[0]))
        w.writeheader()
        w.writerows(table)
    lines = _markdown(table, crawl)
    (args.out / "table.md").write_text("\n".join(lines) + "\n")
    _plot(curves, len(args.seeds), args.out / "learning_curves.png")
    print("\n".join(lines))
    print(f"wrote {args.out}/table.csv, table.md, learning_curves.png")
    return 0


def _seed_figures(run: Path, args, eval_seed: int, crawl: bool) -> dict:
    """One run's final evaluation (``RUN/eval-report``) and, for the crawl suite, its walk to
    the crawl goal (``RUN/crawl_goal.json``); each is computed once and kept."""
    summary = json.loads((run / "summary.json").read_text())
    out = run / "eval-report"
    if not (out / "metrics.json").is_file():
        evaluate.main(
            [
                str(run),
                "--episodes",
                str(args.episodes),
                "--seed",
                str(eval_seed),
                "--out",
                str(out),
                "--no-gif",
                "--workers",
                str(args.workers),
            ]  # fmt: skip
        )
    m = json.loads((out / "metrics.json").read_text())
    row = {"run": run, "metrics": m, "wall_s": float(summary.get("wall_s", float("nan")))}
    if crawl:
        goal = run / "crawl_goal.json"
        if not goal.is_file():
            report = crawl_goal.walk(run, args.goal_seeds, args.workers, args.goal_screen)
            goal.write_text(json.dumps(report, indent=1))
        row["crawled"] = json.loads(goal.read_text()).get("first_met")
    else:
        row["walked"] = speed_eval.first_walk(run / "speed_eval.csv", WALKING_CM_S)
    return row


def _config_row(label: str, rows: list[dict], finals, budget: int, crawl: bool) -> dict:
    ms = [r["metrics"] for r in rows]

    def stat(key, f=lambda m, k: m[k]):
        v = [f(m, key) for m in ms]
        return float(np.mean(v)), float(np.std(v))

    speed, fall, dist = (
        stat("mean_forward_speed_cm_s"),
        stat("falls", _fall_rate),
        stat("mean_distance_m"),
    )
    row = {
        "configuration": label,
        "seeds": len(rows),
        "timesteps": budget,
        "speed_cm_s_mean": speed[0],
        "speed_cm_s_std": speed[1],
        "fall_rate_mean": fall[0],
        "fall_rate_std": fall[1],
        "distance_m_mean": dist[0],
        "distance_m_std": dist[1],
        "final_return_mean": float(np.mean(finals)),
        "final_return_std": float(np.std(finals)),
        "wall_s_mean": float(np.mean([r["wall_s"] for r in rows])),
    }
    if crawl:
        met = [r["crawled"] for r in rows]
        row["seeds_crawling"] = sum(c is not None for c in met)
        row["steps_to_crawl"] = " ".join("-" if c is None else str(c["steps"]) for c in met)
        row["minutes_to_crawl"] = " ".join(
            "-" if c is None or c["wall_s"] is None else f"{c['wall_s'] / 60:.1f}" for c in met
        )
    else:
        walked = [r["walked"] for r in rows]
        row["seeds_walking"] = sum(w is not None for w in walked)
        row["steps_to_walk"] = " ".join("-" if w is None else str(w) for w in walked)
    for key, _, _ in GAIT_COLUMNS + [("stance_slide_per_m", None, None)]:
        row[f"{key}_mean"] = float(np.mean([m[key] for m in ms]))
    return row


def _fall_rate(m: dict, _key: str) -> float:
    return m["falls"] / m["episodes"]


def _markdown(table: list[dict], crawl: bool) -> list[str]:
    first = (
        "| configuration | seeds crawling | steps to crawl, per seed | minutes to crawl, per seed "
        if crawl
        else f"| configuration | steps to walk ({WALKING_CM_S} cm/s, no fall), per seed "
    )
    heads = [
        "speed (cm/s)",
        "fall rate",
        "distance per episode (m)",
        "final return",
        "training wall time (min)",
    ]
    heads += [h for _, h, _ in GAIT_COLUMNS] + ([] if crawl else ["stance slide (m per m)"])
    lines = [first + "| " + " | ".join(heads) + " |"]
    lines.append("|" + "---|" * (lines[0].count("|") - 1))
    for r in table:
        cells = [r["configuration"]]
        if crawl:
            n = r["seeds"]
            cells += [f"{r['seeds_crawling']} of {n}", r["steps_to_crawl"], r["minutes_to_crawl"]]
        else:
            cells.append(r["steps_to_walk"])
        cells += [
            f"{r['speed_cm_s_mean']:.2f} ± {r['speed_cm_s_std']:.2f}",
            f"{r['fall_rate_mean']:.2f} ± {r['fall_rate_std']:.2f}",
            f"{r['distance_m_mean']:.3f} ± {r['distance_m_std']:.3f}",
            f"{r['final_return_mean']:.1f} ± {r['final_return_std']:.1f}",
            f"{r['wall_s_mean'] / 60:.1f}",
        ]
        cells += [fmt(r[f"{key}_mean"]) for key, _, fmt in GAIT_COLUMNS]
        if not crawl:
            cells.append(f"{r['stance_slide_per_m_mean']:.2f}")
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def _plot(curves: dict, n_seeds: int, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for label, (grid, c) in curves.items():
        ax.plot(grid, np.nanmean(c, axis=0), label=label)
        ax.fill_between(grid, np.nanmin(c, axis=0), np.nanmax(c, axis=0), alpha=0.2)
    ax.set_xlabel("environment steps")
    ax.set_ylabel("episode return")
    ax.set_title(f"Learning curves: PPO, {n_seeds} seeds (mean, min–max)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    raise SystemExit(main())
