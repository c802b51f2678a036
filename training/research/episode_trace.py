"""Trace one episode of a training run step by step: what the gait, the feet and the body did
before it ended (the last seconds before a fall, say).

Usage::

    python training/research/episode_trace.py RUN --seed 1005 --env-kwarg terrain.difficulty=0.1 \\
        --last 1.0

RUN is what ``training/evaluate.py`` takes (a ``train.py`` run or a committed policy). Plays the
episode of ``--seed`` with deterministic actions, as ``evaluate.py`` does, and prints a table of
its last ``--last`` seconds, every ``--every`` steps: time; the gait's leg (``*`` while it
swings); which feet are down (FL FR HL HR); the stability margin over the stance feet (m,
negative outside the support polygon); the body height above the local ground (m); roll and
pitch (degrees); each foot's height above the ground under it (cm, the foot's lowest point);
how far the COM is ahead of the feet's mean (cm, ``com_lead_cm``, ``analyses.com_lead``, in
the CSV only); and the joints the limit task held. After a fall a line says how it began
(``training/falls.py``'s ``fall_onset``: when the body began to tilt, in which swing, and
which feet stumbled on a rock's side or stood above the ground under them before). ``--csv
FILE`` writes every step of the episode instead. ``--zero-actions`` and ``--constant-action
A0,…,A5`` play the run's configuration without its policy, as in ``evaluate.py`` (RUN then
needs only a ``config.yml``).
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # training/, for its siblings

import argparse
import csv
from pathlib import Path

import episodes
import evaluate
import gymnasium as gym
import torch

from research import analyses
from research.falls import ONSET_TILT_DEG, ONSET_WINDOW_S, fall_onset, trace_row


def trace(
    run: Path, seed: int, overrides: dict, fixed_action=None, env=None
) -> tuple[list[dict], bool]:
    """Every step of the episode of ``seed`` (``episodes.run_episode``'s): the table's
    entries, and whether it fell. ``fixed_action``: this action every step instead of the
    run's policy (``episodes.load_run``'s); ``env``: the run's environment with
    ``overrides``, if the caller has made it already."""
    torch.set_num_threads(1)
    config, model, norm = episodes.load_run(run, overrides, fixed_action)
    if env is None:
        env = gym.make(config["env_id"], **config["env_kwargs"])
    ep = episodes.run_episode(
        env, model, norm, seed, record=False, max_steps=env.spec.max_episode_steps or 2000
    )
    rows = []
    for info in ep["rows"]:
        row = trace_row(info)
        limited, cause = row.pop("limited"), row.pop("fall_cause")
        row.update(com_lead_cm=100 * analyses.com_lead(info), limited=limited, fall_cause=cause)
        rows.append(row)
    return rows, ep["fell"]


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("run", type=Path)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--last", type=float, default=1.0, help="seconds before the end shown")
    p.add_argument("--every", type=int, default=3, help="show every N-th step")
    p.add_argument("--csv", type=Path, default=None, help="write every step here instead")
    evaluate.add_override_arguments(p)
    evaluate.add_fixed_action_arguments(p)
    args = p.parse_args(argv)
    overrides = dict(args.env_kwarg)
    config = episodes.run_config(args.run, overrides)
    env = gym.make(config["env_id"], **config["env_kwargs"])
    fixed = evaluate.fixed_action_of(p, args, env)
    rows, fell = trace(args.run, args.seed, overrides, fixed, env)
    if args.csv:
        with args.csv.open("w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        print(f"wrote {len(rows)} steps to {args.csv}")
        return 0
    end = rows[-1]["t"]
    how = f"fell ({rows[-1]['fall_cause']})" if fell else "did not fall"
    print(f"seed {args.seed}: {how} at {end:.2f} s")
    if fell:
        o = fall_onset(rows)
        stumble, off = ",".join(o["stumble"]) or "none", ",".join(o["stance_off"]) or "none"
        during = f"the {o['swing']} swing" if o["swing"] else "a four-foot phase"
        print(
            f"onset {o['onset_t']:.2f} s (tilt past {ONSET_TILT_DEG:g} deg, in {during}); in the "
            f"{ONSET_WINDOW_S:g} s before it, stumbling swing foot: {stumble}; "
            f"stance foot off the ground: {off}"
        )
    print("    t  leg  feet  margin  height  roll pitch   FL    FR    HL    HR  limited")
    for r in rows[:: args.every]:
        if r["t"] < end - args.last:
            continue
        gaps = " ".join(f"{r[f'{leg}_gap_cm']:5.1f}" for leg in episodes.LEGS)
        print(
            f"{r['t']:5.2f}  {r['leg']}{'*' if r['swinging'] else ' '} {r['contacts']} "
            f"{r['margin_m']:+.3f}  {r['height_m']:.3f} {r['roll_deg']:5.0f} {r['pitch_deg']:5.0f}"
            f" {gaps}  {r['limited']}"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
