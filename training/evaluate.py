"""Evaluate a training run: gait metrics, research analyses, plots and a GIF.

Usage::

    python training/evaluate.py runs/NAME --episodes 20 --seed 0 --out out/eval

RUN is a ``training/train.py`` run (stable-baselines3), a ``training/rllib_train.py`` run (Ray
RLlib), a committed policy, or with ``--zero-actions`` a registered id (the environment's own
gait: ``evaluate.py littledog/CrawlRough-v1 --zero-actions`` measures ``gaits.LONG``).
Plays ``--episodes`` deterministic episodes (seeds S, S+1, …; or
``--seeds 20009,21000-21099``, a list and ranges) of the run's environment for at most 20 s
each (``--max-seconds``; ``episodes.py``), and reports, printed and in ``OUT/metrics.json``:

- the gait metrics (``gait_metrics.py``): episodes, falls and their causes, mean forward speed
  (cm/s and body lengths per second), distance, duty factor, stride frequency, stability
  margins, swing clearance and grounded swing steps, cost of transport, joint-limit
  activations, contact changes, stance slide, action change, and what the falls say of the fall
  rate (its 95 % Wilson interval, the chance that a block of ``GOAL_BLOCK`` episodes falls at
  most ``GOAL_FALLS`` times, and how many of the evaluation's own blocks did);
- the research analyses (``research/analyses.py``): touch-down slide, where swing feet land
  against their searched footholds, where the time and distance go by phase, swings on two
  feet, how far the COM leads the feet, and how each fall went (``research/falls.py``).

Draws ``OUT/com_path.png`` (top view of the COM with the footholds, over the episode's height
map on a terrain), ``OUT/gait.png`` (which foot is down over time) and ``OUT/speed.png``, and
writes ``OUT/episode.gif`` of the first episode.

``--env-kwarg KEY=VALUE`` changes one argument of the run's environment (a dotted path such as
``terrain.difficulty=0.6`` or ``physics.physics_dt=0.001``; recorded in ``metrics.json``).
``--zero-actions`` sends zero actions instead of the policy (RUN then needs only a
``config.yml``): it measures the environment's reference gait alone; ``--constant-action
A0,…,A5`` sends that action every step. ``--workers N`` shares the episodes among N
processes; every episode depends only on its seed, so the figures are the same for any N.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import gymnasium as gym
import numpy as np
import run_args
import torch
from episodes import LEGS, play, run_config
from gait_metrics import metrics
from research.analyses import research_metrics

import littledog


def plots(ep, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows, dt = ep["rows"], ep["dt"]
    t = np.arange(len(rows)) * dt
    com = np.array([r["com_position"] for r in rows])
    contacts = np.array([r["contacts"] for r in rows], dtype=bool)
    feet = np.array([r["feet"] for r in rows])
    fig, ax = plt.subplots(figsize=(8, 3.5))
    if ep.get("terrain") is not None:
        heights, x0, y0, cell = ep["terrain"]
        ny, nx = heights.shape
        extent = (x0, x0 + (nx - 1) * cell, y0, y0 + (ny - 1) * cell)
        shown = ax.imshow(
            100 * heights, origin="lower", extent=extent, cmap="Greys", interpolation="nearest"
        )
        fig.colorbar(shown, ax=ax, label="ground height (cm)", shrink=0.8)
    ax.plot(com[:, 0], com[:, 1], color="tab:blue", label="COM")
    for i, leg in enumerate(LEGS):
        down = contacts[1:, i] & ~contacts[:-1, i]
        ax.scatter(feet[1:, i, 0][down], feet[1:, i, 1][down], s=12, label=f"{leg} footholds")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(fontsize=7, ncol=5)
    ax.set_title(
        "COM path and footholds (top view)"
        + (", over the episode's board" if ep.get("terrain") is not None else "")
    )
    fig.tight_layout()
    fig.savefig(out / "com_path.png", dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 2.2))
    for i in range(len(LEGS)):
        ax.fill_between(t, i - 0.4, i + 0.4, where=contacts[:, i], step="post", color="0.3")
    ax.set_yticks(range(4), LEGS)
    ax.set_xlabel("time (s)")
    ax.set_title("Gait diagram (dark: foot on the ground)")
    fig.tight_layout()
    fig.savefig(out / "gait.png", dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 2.5))
    if len(com) > 1:
        v = np.gradient(com[:, 0], dt)
        window = max(1, int(0.5 / dt))
        ax.plot(t, 100 * np.convolve(v, np.ones(window) / window, mode="same"))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("forward speed (cm/s)")
    ax.set_title("COM forward speed (0.5 s moving average)")
    fig.tight_layout()
    fig.savefig(out / "speed.png", dpi=110)
    plt.close(fig)


def seed_list(text: str) -> list[int]:
    """``--seeds``' value: comma-separated seeds and inclusive ranges ``A-B`` (non-negative,
    each range ascending), in the order given, e.g. ``"7,20000-20002"`` → 7, 20000, 20001,
    20002. A seed given twice, a malformed entry or an empty list is an error."""
    seeds: list[int] = []
    for part in text.split(","):
        lo, sep, hi = part.strip().partition("-")
        if not lo.isdigit() or (sep and not hi.isdigit()):
            raise argparse.ArgumentTypeError(f"not a seed or a range A-B of seeds: {part!r}")
        a, b = int(lo), int(hi) if sep else int(lo)
        if b < a:
            raise argparse.ArgumentTypeError(f"range {part!r} runs backwards")
        seeds.extend(range(a, b + 1))
    if len(set(seeds)) != len(seeds):
        raise argparse.ArgumentTypeError(f"a seed appears twice in {text!r}")
    return seeds


def add_override_arguments(p: argparse.ArgumentParser) -> None:
    """``--env-kwarg KEY=VALUE`` (repeatable): the run's environment arguments overridden, a
    list of (KEY, VALUE) pairs for ``run_config``'s ``overrides`` (``dict(args.env_kwarg)``)."""
    p.add_argument(
        "--env-kwarg",
        action="append",
        type=run_args.key_value,
        default=[],
        metavar="KEY=VALUE",
        help="override an environment argument of the run (repeatable)",
    )


def add_fixed_action_arguments(p: argparse.ArgumentParser) -> None:
    """``--zero-actions`` and ``--constant-action``: a run's configuration played without its
    policy (``fixed_action_of`` reads them)."""
    p.add_argument(
        "--zero-actions",
        action="store_true",
        help="send zero actions instead of the run's policy (RUN needs only config.yml): the "
        "environment's reference gait alone",
    )
    p.add_argument(
        "--constant-action",
        type=lambda s: [float(x) for x in s.split(",")],
        metavar="A0,...,A5",
        help="send this action every step instead of the run's policy (RUN needs only config.yml)",
    )


def fixed_action_of(p: argparse.ArgumentParser, args, env) -> list[float] | None:
    """The action ``add_fixed_action_arguments``' options ask for in ``env`` (``None``: the
    run's policy); exits through ``p.error`` (status 2) on both options together, a wrong
    length, or a value that is not finite or beyond ±1."""
    if args.zero_actions and args.constant_action is not None:
        p.error("--zero-actions and --constant-action exclude each other")
    dim = env.action_space.shape[0]
    if args.constant_action is not None and (
        len(args.constant_action) != dim
        or not all(np.isfinite(x) and abs(x) <= 1.0 for x in args.constant_action)
    ):
        p.error(f"--constant-action needs {dim} values in [-1, 1], got {args.constant_action}")
    return [0.0] * dim if args.zero_actions else args.constant_action


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("run", type=Path)
    p.add_argument("--episodes", type=int, default=20)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument(
        "--seeds",
        type=seed_list,
        default=None,
        metavar="S,A-B,...",
        help="play these seeds (a list and inclusive ranges) instead of --episodes from --seed",
    )
    p.add_argument("--out", type=Path, default=None, help="default: RUN/eval-report")
    p.add_argument("--max-seconds", type=float, default=20.0)
    p.add_argument("--no-gif", dest="gif", action="store_false")
    p.add_argument(
        "--workers",
        type=int,
        default=1,
        help="processes sharing the episodes (same results for any number)",
    )
    add_override_arguments(p)
    add_fixed_action_arguments(p)
    args = p.parse_args(argv)
    torch.set_num_threads(1)
    default = args.run if args.run.is_dir() else Path("out") / args.run.name
    out = args.out or default / "eval-report"
    out.mkdir(parents=True, exist_ok=True)
    overrides = dict(args.env_kwarg)
    config = run_config(args.run, overrides)
    kwargs = config["env_kwargs"]
    env = gym.make(config["env_id"], render_mode="rgb_array", **kwargs)
    max_steps = int(round(args.max_seconds / env.unwrapped.dt))
    fixed = fixed_action_of(p, args, env)
    seeds = args.seeds or [args.seed + i for i in range(args.episodes)]
    episodes = play(args.run, overrides, seeds, max_steps, fixed, args.workers, args.gif)
    result = {**metrics(episodes, littledog.Robot().total_mass), **research_metrics(episodes)}
    result.update(
        {
            "run": str(args.run),
            "seed": seeds[0],
            "seeds": seeds,
            "max_seconds": args.max_seconds,
            "env_kwargs": kwargs,
            "env_overrides": overrides,
            "zero_actions": args.zero_actions,
            "constant_action": args.constant_action,
        }
    )
    (out / "metrics.json").write_text(json.dumps(result, indent=2))
    plots(episodes[0], out)
    if args.gif and episodes[0]["frames"]:
        import imageio.v3 as iio

        fps = env.metadata["render_fps"] / 4
        iio.imwrite(
            out / "episode.gif", np.stack(episodes[0]["frames"]), duration=1000 / fps, loop=0
        )
    for k, v in result.items():
        if k not in ("per_episode", "per_fall", "seeds"):
            print(f"{k:36s} {v}")
    fell = [e["seed"] for e in result["per_episode"] if e["fell"]]
    print(f"{'seeds of the episodes that fell':36s} {fell or 'none'}")
    print(
        f"wrote {out}/metrics.json, com_path.png, gait.png, speed.png"
        + (", episode.gif" if args.gif else "")
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
