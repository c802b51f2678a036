"""The comparison behind the project's claim: the same training budget and seeds for Crawl-v0
with each of the paper's three controllers and for JointCrawl-v0.

Usage::

    python training/compare.py --timesteps 1000000 --seeds 0 1 2 --out out/compare \\
        [--env-kwarg physics_dt=0.002]

Trains every (configuration, seed) with ``train.py``'s settings into ``OUT/runs/``, evaluates
each final policy over ``--episodes`` deterministic episodes on seeds 1000 and up (not used in
training), and writes ``OUT/table.csv`` (one row per configuration: mean ± std over seeds of
forward speed, distance per episode, fall rate and final episode return, and the mean of the
gait's contact changes and stance slide (evaluate.py's); the steps at which
each seed's policy first walked, the target speed with no fall in ``--speed-eval-episodes``
deterministic episodes, from ``train.py --speed-eval-freq``'s checks; the training wall
time), ``OUT/table.md`` and ``OUT/learning_curves.png`` (episode return vs environment steps, a
running mean over ``SMOOTH_EPISODES`` episodes, then mean and min–max band over seeds).

Resumable: rerun the same command after an interruption and every run continues from its last
checkpoint (``train.py --resume``, every ``--checkpoint-freq`` steps); finished runs and their
evaluations are kept.
``--env-kwarg KEY=VALUE`` goes to every run (the same for all configurations). Report what it
shows, whatever it shows.
"""

from __future__ import annotations

import argparse
import csv
import json
from pathlib import Path

# evaluate, progress and train are siblings (a script's folder is first on sys.path).
import evaluate
import numpy as np
import progress
import speed_eval
import train

CONFIGS = [
    ("Crawl-v0 hybrid", "littledog/Crawl-v0", "hybrid"),
    ("Crawl-v0 single_leg", "littledog/Crawl-v0", "single_leg"),
    ("Crawl-v0 workspace_centering", "littledog/Crawl-v0", "workspace_centering"),
    ("JointCrawl-v0", "littledog/JointCrawl-v0", None),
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
    p.add_argument("--timesteps", type=int, default=1_000_000)
    p.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    p.add_argument("--n-envs", type=int, default=None)
    p.add_argument("--episodes", type=int, default=20)
    p.add_argument(
        "--workers", type=int, default=1, help="processes for each final evaluation (evaluate.py)"
    )
    p.add_argument("--checkpoint-freq", type=int, default=100_000)
    p.add_argument(
        "--speed-eval-freq",
        type=int,
        default=50_000,
        help="steps between walking checks during training (train.py --speed-eval-freq)",
    )
    p.add_argument("--speed-eval-episodes", type=int, default=5)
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
        default=10**9,
        help="train.py's periodic evaluation (default: none; each run is evaluated at its end)",
    )
    args = p.parse_args(argv)
    runs_dir = args.out / "runs"
    grid = np.linspace(0, args.timesteps, 50)

    def run_name(env_id: str, controller: str | None, seed: int) -> str:
        return f"{env_id.split('/')[-1]}-{controller or 'joint'}-{seed}"

    # Training first, seed by seed over the configurations, so that an interrupted comparison
    # has every configuration at its first seeds.
    for seed in args.seeds:
        for _, env_id, controller in CONFIGS:
            name = run_name(env_id, controller, seed)
            if (runs_dir / name / "summary.json").is_file():
                continue
            targs = [
                "--env",
                env_id,
                "--timesteps",
                str(args.timesteps),
                "--seed",
                str(seed),
                "--name",
                name,
                "--runs-dir",
                str(runs_dir),
                "--eval-freq",
                str(args.eval_freq),
                "--checkpoint-freq",
                str(args.checkpoint_freq),
                "--speed-eval-freq",
                str(args.speed_eval_freq),
                "--speed-eval-episodes",
                str(args.speed_eval_episodes),
                "--resume",
                "--no-progress",
            ]
            for kv in args.env_kwarg:
                targs += ["--env-kwarg", kv]
            if controller:
                targs += ["--controller", controller]
            if args.n_envs:
                targs += ["--n-envs", str(args.n_envs)]
            train.main(targs)

    table, curves = [], {}
    for label, env_id, controller in CONFIGS:
        speeds, falls, finals, curve, distances, walked, walls = [], [], [], [], [], [], []
        changes, slides = [], []
        for seed in args.seeds:
            name = run_name(env_id, controller, seed)
            run = runs_dir / name
            out = run / "eval-report"
            summary = json.loads((run / "summary.json").read_text())
            if not (out / "metrics.json").is_file():
                evaluate.main(
                    [
                        str(run),
                        "--episodes",
                        str(args.episodes),
                        "--seed",
                        "1000",
                        "--out",
                        str(out),
                        "--no-gif",
                        "--workers",
                        str(args.workers),
                    ]
                )
            m = json.loads((out / "metrics.json").read_text())
            speeds.append(m["mean_forward_speed_cm_s"])
            falls.append(m["falls"] / m["episodes"])
            distances.append(m["mean_distance_m"])
            changes.append(m["contact_changes_hz"])
            slides.append(m["stance_slide_per_m"])
            c = learning_curve(run, grid)
            curve.append(c)
            finals.append(float(c[-1]))
            walked.append(speed_eval.first_walk(run / "speed_eval.csv", WALKING_CM_S))
            walls.append(float(summary.get("wall_s", float("nan"))))
        curves[label] = np.array(curve)
        table.append(
            {
                "configuration": label,
                "seeds": len(args.seeds),
                "timesteps": args.timesteps,
                "speed_cm_s_mean": float(np.mean(speeds)),
                "speed_cm_s_std": float(np.std(speeds)),
                "fall_rate_mean": float(np.mean(falls)),
                "fall_rate_std": float(np.std(falls)),
                "distance_m_mean": float(np.mean(distances)),
                "distance_m_std": float(np.std(distances)),
                "final_return_mean": float(np.mean(finals)),
                "final_return_std": float(np.std(finals)),
                "seeds_walking": sum(w is not None for w in walked),
                "steps_to_walk": " ".join("-" if w is None else str(w) for w in walked),
                "wall_s_mean": float(np.mean(walls)),
                "contact_changes_hz_mean": float(np.mean(changes)),
                "stance_slide_per_m_mean": float(np.mean(slides)),
            }
        )
    args.out.mkdir(parents=True, exist_ok=True)
    with (args.out / "table.csv").open("w", newline="") as f:
        w = csv.DictWriter(f, list(table[0]))
        w.writeheader()
        w.writerows(table)
    lines = [
        "| configuration | speed (cm/s) | distance per episode (m) | fall rate | final return "
        f"| steps to walk ({WALKING_CM_S} cm/s, no fall), per seed | training wall time (min) "
        "| contact changes (per foot per s) | stance slide (m per m) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in table:
        lines.append(
            f"| {r['configuration']} | {r['speed_cm_s_mean']:.2f} ± {r['speed_cm_s_std']:.2f} "
            f"| {r['distance_m_mean']:.3f} ± {r['distance_m_std']:.3f} "
            f"| {r['fall_rate_mean']:.2f} ± {r['fall_rate_std']:.2f} "
            f"| {r['final_return_mean']:.1f} ± {r['final_return_std']:.1f} "
            f"| {r['steps_to_walk']} | {r['wall_s_mean'] / 60:.1f} "
            f"| {r['contact_changes_hz_mean']:.1f} | {r['stance_slide_per_m_mean']:.2f} |"
        )
    (args.out / "table.md").write_text("\n".join(lines) + "\n")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for label, c in curves.items():
        ax.plot(grid, np.nanmean(c, axis=0), label=label)
        ax.fill_between(grid, np.nanmin(c, axis=0), np.nanmax(c, axis=0), alpha=0.2)
    ax.set_xlabel("environment steps")
    ax.set_ylabel("episode return")
    ax.set_title(f"Learning curves: PPO, {len(args.seeds)} seeds (mean, min–max)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out / "learning_curves.png", dpi=110)
    print("\n".join(lines))
    print(f"wrote {args.out}/table.csv, table.md, learning_curves.png")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
