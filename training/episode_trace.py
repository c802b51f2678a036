"""Trace one episode of a training run step by step: what the gait, the feet and the body did
before it ended (the last seconds before a fall, say).

Usage::

    python training/episode_trace.py RUN --seed 1005 --env-kwarg terrain_difficulty=0.1 --last 1.0

RUN is what ``training/evaluate.py`` takes (a ``train.py`` run or a committed policy). Plays the
episode of ``--seed`` with deterministic actions, as ``evaluate.py`` does, and prints a table of
its last ``--last`` seconds, every ``--every`` steps: time; the gait's leg (``*`` while it
swings); which feet are down (FL FR HL HR); the stability margin over the stance feet (m,
negative outside the support polygon); the body height above the local ground (m); roll and
pitch (degrees); each foot's height above the ground under it (cm, the foot's lowest point);
how far the COM is ahead of the feet's mean (cm, ``com_lead_cm``, ``evaluate.com_lead``, in
the CSV only); and the joints the limit task held. After a fall a line says how it began
(:func:`fall_onset`: when the body began to tilt, and which feet stumbled on a rock's side or
stood above the ground under them before). ``--csv FILE`` writes every step of the episode
instead. ``--zero-actions`` and ``--constant-action A0,…,A5`` play the run's configuration
without its policy, as in ``evaluate.py`` (RUN then needs only a ``config.yml``).
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import evaluate
import gymnasium as gym
import numpy as np
import torch


def roll_pitch(q) -> tuple[float, float]:
    """Roll and pitch (degrees) of the quaternion (w, x, y, z)."""
    w, x, y, z = (float(v) for v in q)
    roll = np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = np.arcsin(np.clip(2 * (w * y - z * x), -1.0, 1.0))
    return float(np.degrees(roll)), float(np.degrees(pitch))


#: How :func:`fall_onset` reads a fall (project choices, from the traced falls of
#: ``docs/timed-swing-training.md``): the tilt (larger of |roll| and |pitch|, degrees) past
#: which the body has begun to fall, the time before that onset it looks back over (s), the
#: gap (cm) above which a swing foot in contact is on a rock's side (a stumble), and the gap
#: (cm) above which a stance foot stands above the ground under it (off it, or on an edge).
ONSET_TILT_DEG = 5.0
ONSET_WINDOW_S = 0.5
STUMBLE_GAP_CM = 1.0
STANCE_OFF_GAP_CM = 1.5


def fall_onset(rows: list[dict]) -> dict:
    """How a fall began, from :func:`trace`'s rows of an episode that fell: ``onset_t``, the
    start of the last stretch with the tilt above :data:`ONSET_TILT_DEG`; ``stumble``, the
    legs whose swing foot touched the ground more than :data:`STUMBLE_GAP_CM` above it in the
    :data:`ONSET_WINDOW_S` before (and at) the onset; ``stance_off``, the legs whose foot,
    not swinging, was more than :data:`STANCE_OFF_GAP_CM` above the ground under it then: off
    the ground, or resting on a rock's edge over lower ground (the gap is measured under the
    foot's centre, so the two read the same)."""
    k = len(rows) - 1
    while k > 0 and max(abs(rows[k]["roll_deg"]), abs(rows[k]["pitch_deg"])) > ONSET_TILT_DEG:
        k -= 1
    t0 = rows[k]["t"]
    stumble, off = set(), set()
    for r in rows[: k + 1]:
        if r["t"] < t0 - ONSET_WINDOW_S - 1e-9:
            continue
        for i, leg in enumerate(evaluate.LEGS):
            gap, down = r[f"{leg}_gap_cm"], r["contacts"][i] == "1"
            if r["swinging"] and r["leg"] == leg:
                if down and gap > STUMBLE_GAP_CM:
                    stumble.add(leg)
            elif gap > STANCE_OFF_GAP_CM:
                off.add(leg)
    order = evaluate.LEGS.index
    return {
        "onset_t": t0,
        "stumble": sorted(stumble, key=order),
        "stance_off": sorted(off, key=order),
    }


def trace(
    run: Path, seed: int, overrides: dict, fixed_action=None, env=None
) -> tuple[list[dict], bool]:
    """Every step of the episode of ``seed`` (``evaluate.run_episode``'s): the table's
    entries, and whether it fell. ``fixed_action``: this action every step instead of the
    run's policy (``evaluate.load_run``'s); ``env``: the run's environment with
    ``overrides``, if the caller has made it already."""
    torch.set_num_threads(1)
    config, model, norm = evaluate.load_run(run, overrides, fixed_action)
    if env is None:
        env = gym.make(config["env_id"], **config["env_kwargs"])
    ep = evaluate.run_episode(
        env, model, norm, seed, record=False, max_steps=env.spec.max_episode_steps or 2000
    )
    rows = []
    for info in ep["rows"]:
        roll, pitch = roll_pitch(info["orientation"])
        rows.append(
            {
                "t": info["time"],
                "leg": info["swing_leg"],
                "swinging": bool(info["swinging"]),
                "contacts": "".join("1" if c else "0" for c in info["contacts"]),
                "margin_m": info["stability_margin"],
                "height_m": info["body_height"],
                "roll_deg": roll,
                "pitch_deg": pitch,
                **{
                    f"{leg}_gap_cm": 100 * g
                    for leg, g in zip(evaluate.LEGS, info["foot_gaps"], strict=True)
                },
                "com_lead_cm": 100 * evaluate.com_lead(info),
                "limited": info["limit_activations"],
                "fall_cause": info["fall_cause"],
            }
        )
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
    config = evaluate.run_config(args.run, overrides)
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
        print(
            f"onset {o['onset_t']:.2f} s (tilt past {ONSET_TILT_DEG:g} deg); in the "
            f"{ONSET_WINDOW_S:g} s before it, stumbling swing foot: {stumble}; "
            f"stance foot off the ground: {off}"
        )
    print("    t  leg  feet  margin  height  roll pitch   FL    FR    HL    HR  limited")
    for r in rows[:: args.every]:
        if r["t"] < end - args.last:
            continue
        gaps = " ".join(f"{r[f'{leg}_gap_cm']:5.1f}" for leg in evaluate.LEGS)
        print(
            f"{r['t']:5.2f}  {r['leg']}{'*' if r['swinging'] else ' '} {r['contacts']} "
            f"{r['margin_m']:+.3f}  {r['height_m']:.3f} {r['roll_deg']:5.0f} {r['pitch_deg']:5.0f}"
            f" {gaps}  {r['limited']}"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
