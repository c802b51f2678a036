"""Evaluate a training run: gait metrics, plots and a GIF.

Usage::

    python training/evaluate.py runs/NAME --episodes 20 --seed 0 --out out/eval

RUN is a ``training/train.py`` run (stable-baselines3) or a ``training/rllib_train.py`` run (Ray
RLlib). Runs ``--episodes`` deterministic episodes (seeds S, S+1, …) of the run's environment for at
most 20 s each (``--max-seconds``), and reports, printed and in ``OUT/metrics.json``: episodes,
falls (and how many of each ``info["fall_cause"]``), mean forward speed (cm/s and body lengths per
second; body length 0.30 m), distance, duty factor, stride frequency, mean and minimum stability
margin, swing-foot clearance (mean and 90th percentile) and the fraction of swing steps whose foot
is on the ground, cost of transport (mechanical work Σ|τ·q̇| dt over m·g·distance), joint-limit
activations, contact changes (touch-downs and lift-offs per foot per second), stance slide
(horizontal travel of the feet while on the ground, per foot per metre of body travel), the
touch-down slide (how far a foot slides in the 0.2 s after it lands, median and 90th percentile),
where the swing feet land against the footholds the foothold search chose for them
(``landing_error_median_mm``, ``landing_error_p90_mm``, how far short along the heading,
``landing_short_median_mm``, for the front and hind feet too, and the share that land outside the
square the search found level, ``landing_far_share``, with how many of those land short and how
many on the foothold's own level), the mean change of the action from one step to the next, and
where the crawl's time and distance go: the share of the time spent, and of the forward distance
made, in four-foot phases, front-foot swings and hind-foot swings (``phase_time_share``,
``phase_advance_share``), how often a front or a hind swing stands on two feet instead of three
(``stance_foot_off_share``), how far the COM walks ahead of the feet's mean along the heading
(``com_lead_median_cm``, ``com_lead_p99_cm``, the first and, before a fall, the last second of each
episode left out), and what the falls say of the fall rate (:func:`fall_statistics`): its 95 %
Wilson interval, the chance that a block of ``GOAL_BLOCK`` episodes at that rate falls at most
``GOAL_FALLS`` times (the rough-terrain goal's test) and how many of the evaluation's own blocks
did; and how the falls went (``training/falls.py``'s ``fall_anatomy``): how many ended level (a knee
on a rock), rolled left or right or pitched forward or back (``fall_kinds``), how many began with a
stumbling swing foot, a stance foot above the ground under it or neither (``fall_onsets``), in which
swing (``fall_onset_swings``), and each fall's (``per_fall``). Draws ``OUT/com_path.png`` (top view
of the COM with the footholds, over the episode's height map on a terrain), ``OUT/gait.png`` (which
foot is down over time) and ``OUT/speed.png``, and writes ``OUT/episode.gif`` of the first episode.
``--seeds 20009,21000-21099`` plays those seeds instead of ``--episodes`` from ``--seed`` (a list
and ranges, in that order).

``--env-kwarg KEY=VALUE`` overrides an environment argument of the run's configuration (for
example ``physics_dt=0.001 solver_iterations=4 pgs_iterations=1 mass_matrix=substep`` to
evaluate at an earlier default physics);
the overrides are recorded in ``metrics.json``. ``--zero-actions`` sends zero actions instead
of the policy (RUN then needs only a ``config.yml``): it measures the environment's reference
gait (``swing_stride``) alone. ``--constant-action A0,…,A5`` sends that action every step
instead (a reference gait under a steady command, such as a forward COM push). ``--workers
N`` shares the episodes among N processes; every episode depends only on its seed, so the
figures are the same for any N.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
from collections import Counter
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import gymnasium as gym
import numpy as np
import torch
import train
import yaml
from falls import LEGS, fall_anatomy
from scipy import stats
from stable_baselines3.common.vec_env import VecNormalize

import littledog
from littledog._core import FOOTHOLD_LEVEL, FOOTHOLD_PATCH
from littledog.config import env_arguments
from littledog.sb3 import SB3CrawlVecEnv

BODY_LENGTH_M = 0.30

#: The rough-terrain goal's test (README, "Rough ground"): at most ``GOAL_FALLS`` falls in
#: ``GOAL_BLOCK`` episodes of 20 s.
GOAL_BLOCK = 20
GOAL_FALLS = 1


def run_config(run: Path, overrides: dict | None = None) -> dict:
    """The run's ``config.yml`` with its environment's full arguments: the registered ones,
    the run's changes and ``overrides`` (dotted keys change one field, ``gait.swing.stride``)."""
    config = yaml.safe_load((run / "config.yml").read_text())
    config["env_kwargs"] = env_arguments(config["env_id"], config["env_kwargs"], overrides)
    return config


class FixedActions:
    """A policy that always sends the same action, and its (identity) observation normaliser:
    ``--zero-actions`` (zeros) evaluates the environment's own gait, the reference swing
    (``swing_stride``) under the gate and guard, with no policy; ``--constant-action`` that
    gait under a steady command."""

    def __init__(self, action):
        self.action = np.asarray(action, np.float32)

    def predict(self, obs, deterministic: bool = True):
        return np.tile(self.action, (len(obs), 1)), None

    def normalize_obs(self, obs):
        return obs


def load_run(run: Path, overrides: dict | None = None, fixed_action=None):
    """(config, policy, observation normaliser) of an SB3 run (``train.py``) or an RLlib run
    (``rllib_train.py``, whose policy filters its own observations); with ``fixed_action``
    (one action, a list of floats), RUN needs only its ``config.yml`` and the policy is
    :class:`FixedActions`."""
    config = run_config(run, overrides)
    if fixed_action is not None:
        policy = FixedActions(fixed_action)
        return config, policy, policy
    if config["algo"] == "rllib_ppo":
        from rllib_train import RLlibPolicy

        policy = RLlibPolicy(run)
        return config, policy, policy
    model = train.ALGOS[config["algo"]].load(run / "model.zip", device="cpu")
    render = ("render_mode", "width", "height")  # the single env's, not the batch's
    kwargs = {k: v for k, v in config["env_kwargs"].items() if k not in render}
    dummy = SB3CrawlVecEnv(config["env_id"], num_envs=1, **kwargs)
    norm = VecNormalize.load(str(run / "vecnormalize.pkl"), dummy)
    norm.training = False
    norm.norm_reward = False
    return config, model, norm


def run_episode(env, model, norm, seed: int, record: bool, max_steps: int):
    """One deterministic episode: its steps' ``info`` with, added, the clipped ``action``, the
    observed ``body_height`` and ``orientation`` (w, x, y, z), each foot's ``foot_gaps`` (its
    lowest point above the ground under its centre, m), in a swing, the swing foot's
    ``swing_gap``, and with a chosen foothold the ground's height there,
    ``swing_foothold_ground`` (m)."""
    obs, info = env.reset(seed=seed)
    terrain = env.unwrapped.terrain_map()
    foot_radius = littledog.Robot().foot_radius
    dt = env.unwrapped.dt
    rows, frames = [], []
    x0 = info["x_position"]
    fell = False
    for k in range(max_steps):
        action, _ = model.predict(norm.normalize_obs(obs[None, :]), deterministic=True)
        obs, _, terminated, truncated, info = env.step(action[0])
        info["action"] = np.clip(action[0], -1.0, 1.0)
        info["body_height"] = float(obs[0])
        info["orientation"] = obs[1:5].astype(np.float64)
        info["foot_gaps"] = np.array(
            [z - foot_radius - env.unwrapped.ground_height(x, y) for x, y, z in info["feet"]]
        )
        if info["swinging"]:
            info["swing_gap"] = info["foot_gaps"][LEGS.index(info["swing_leg"])]
        if info["swing_foothold_chosen"]:
            info["swing_foothold_ground"] = env.unwrapped.ground_height(*info["swing_foothold"])
        rows.append(info)
        if record and k % 4 == 0:
            frames.append(env.render())
        if terminated:
            fell = True
            break
        if truncated:
            break
    return {
        "rows": rows,
        "frames": frames,
        "fell": fell,
        "x0": x0,
        "dt": dt,
        "seed": seed,
        "terrain": terrain,
    }


def run_episodes(
    run: Path,
    overrides: dict,
    seeds: list[int],
    record_first: bool,
    max_steps: int,
    fixed_action=None,
) -> list[dict]:
    """Loads the run and plays one deterministic episode per seed (in a worker process when
    ``--workers`` > 1: every episode depends only on its seed, so the split changes nothing)."""
    torch.set_num_threads(1)
    config, model, norm = load_run(run, overrides, fixed_action)
    frame = {"width": 320, "height": 240}  # the GIF's, unless the run's arguments say
    env = gym.make(
        config["env_id"],
        render_mode="rgb_array",
        max_episode_steps=max_steps,
        **{**frame, **config["env_kwargs"]},
    )
    return [
        run_episode(env, model, norm, s, record=record_first and i == 0, max_steps=max_steps)
        for i, s in enumerate(seeds)
    ]


def play(
    run: Path,
    overrides: dict,
    seeds: list[int],
    max_steps: int,
    fixed_action=None,
    workers: int = 1,
    record_first: bool = False,
) -> list[dict]:
    """One deterministic episode per seed (:func:`run_episodes`), shared among ``workers``
    processes; the episodes come back in the seeds' order, the same for any ``workers``."""
    workers = max(1, min(workers, len(seeds)))
    if workers == 1:
        return run_episodes(run, overrides, seeds, record_first, max_steps, fixed_action)
    chunks = [[int(x) for x in c] for c in np.array_split(seeds, workers)]
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(workers, mp_context=ctx) as pool:
        parts = pool.map(
            run_episodes,
            [run] * workers,
            [overrides] * workers,
            chunks,
            [record_first] + [False] * (workers - 1),
            [max_steps] * workers,
            [fixed_action] * workers,
        )
        return [ep for part in parts for ep in part]


def metrics(episodes, mass_kg: float) -> dict:
    speeds, distances, duty, strides, margins, min_margins, cots, limits = (
        [],
        [],
        [],
        [],
        [],
        [],
        [],
        [],
    )
    changes, slides, jumps = [], [], []
    falls = 0
    for ep in episodes:
        rows, dt = ep["rows"], ep["dt"]
        duration = len(rows) * dt
        distance = rows[-1]["x_position"] - ep["x0"] if rows else 0.0
        falls += int(ep["fell"])
        speeds.append(distance / duration if duration > 0 else 0.0)
        distances.append(distance)
        contacts = np.array([r["contacts"] for r in rows], dtype=float)
        duty.append(float(contacts.mean()) if len(rows) else 0.0)
        steps_taken = rows[-1]["steps_taken"] if rows else 0
        strides.append(steps_taken / 4 / duration if duration > 0 else 0.0)
        m = np.array([r["stability_margin"] for r in rows])
        margins.append(float(m.mean()) if len(m) else 0.0)
        min_margins.append(float(m.min()) if len(m) else 0.0)
        work = sum(r["mechanical_power"] for r in rows) * dt
        cots.append(work / (mass_kg * 9.81 * distance) if distance > 1e-3 else float("inf"))
        limits.append(sum(r["limit_activations"] for r in rows if "limit_activations" in r))
        changes.append(contact_changes_hz(rows, dt))
        slides.append(stance_slide(rows, distance))
        jumps.append(action_change(rows))
    speed = float(np.mean(speeds))
    return {
        "episodes": len(episodes),
        "falls": falls,
        "fall_causes": dict(
            sorted(Counter(ep["rows"][-1]["fall_cause"] for ep in episodes if ep["fell"]).items())
        ),
        "mean_forward_speed_cm_s": 100 * speed,
        "mean_forward_speed_body_lengths_s": speed / BODY_LENGTH_M,
        "mean_distance_m": float(np.mean(distances)),
        "duty_factor": float(np.mean(duty)),
        "stride_frequency_hz": float(np.mean(strides)),
        "mean_stability_margin_m": float(np.mean(margins)),
        "min_stability_margin_m": float(np.min(min_margins)),
        "cost_of_transport": float(np.median(cots)),
        "joint_limit_activations": int(np.sum(limits)),
        "contact_changes_hz": float(np.mean(changes)),
        "stance_slide_per_m": float(np.median(slides)),
        "mean_action_change": float(np.mean(jumps)),
        **swing_clearance(episodes),
        **touchdown_slide(episodes),
        **landing_error(episodes),
        **gait_phases(episodes),
        **stance_foot_off(episodes),
        **com_lead_spread(episodes),
        **fall_statistics([ep["fell"] for ep in sorted(episodes, key=lambda ep: ep["seed"])]),
        **fall_anatomy(episodes),
        "per_episode": [
            {
                "seed": ep["seed"],
                "fell": ep["fell"],
                "fall_cause": ep["rows"][-1]["fall_cause"],
                "seconds": len(ep["rows"]) * ep["dt"],
                "forward_speed_cm_s": 100 * v,
            }
            for ep, v in zip(episodes, speeds, strict=True)
        ],
    }


def fall_statistics(fell: list[bool]) -> dict:
    """What the falls of these episodes (in seed order) say of the fall rate: the rate and its
    95 % Wilson score interval (``scipy.stats.binomtest``); the chance that a block of
    :data:`GOAL_BLOCK` episodes falls at most :data:`GOAL_FALLS` times, at that rate and at
    the interval's ends (binomial: each episode falls or not on its own seed); and how many of
    the consecutive blocks of :data:`GOAL_BLOCK` episodes here (a shorter last one left out)
    fell at most :data:`GOAL_FALLS` times. A crawl that falls in 5 % of its episodes meets "at
    most 1 fall in 20" in 74 % of its blocks; 95 % of them takes a rate of at most 1.8 %."""
    n, k = len(fell), int(sum(fell))
    blocks = [fell[i : i + GOAL_BLOCK] for i in range(0, n - GOAL_BLOCK + 1, GOAL_BLOCK)]
    ci = stats.binomtest(k, n).proportion_ci(confidence_level=0.95, method="wilson")
    rate, low, high = k / n, float(ci.low), float(ci.high)

    def within(p: float) -> float:
        return float(stats.binom.cdf(GOAL_FALLS, GOAL_BLOCK, p))

    return {
        "fall_rate": rate,
        "fall_rate_ci95": [low, high],
        "goal_block_chance": within(rate),
        "goal_block_chance_ci95": [within(high), within(low)],
        "goal_blocks": len(blocks),
        "goal_blocks_met": sum(sum(b) <= GOAL_FALLS for b in blocks),
    }


def contact_changes_hz(rows, dt: float) -> float:
    """Touch-downs plus lift-offs per foot per second: about 2 strides/s in a crawl, far more
    when the feet chatter on the ground."""
    if len(rows) < 2:
        return 0.0
    c = np.array([r["contacts"] for r in rows], dtype=int)
    return float(np.abs(np.diff(c, axis=0)).sum() / c.shape[1] / (len(rows) * dt))


def action_change(rows) -> float:
    """Mean absolute change of the (clipped) action from one step to the next, over every
    entry: 0 for a constant command, up to 2 for one that jumps between the box's ends."""
    if len(rows) < 2:
        return 0.0
    a = np.array([r["action"] for r in rows])
    return float(np.abs(np.diff(a, axis=0)).mean())


def stance_slide(rows, distance: float) -> float:
    """How far the feet move horizontally while on the ground (on two consecutive steps), per
    foot and per metre the body travels: 0 for feet that stay where they land."""
    if len(rows) < 2 or distance <= 1e-3:
        return float("inf") if len(rows) >= 2 else 0.0
    feet = np.array([r["feet"] for r in rows])[:, :, :2]
    c = np.array([r["contacts"] for r in rows], dtype=bool)
    moved = np.linalg.norm(np.diff(feet, axis=0), axis=2) * (c[1:] & c[:-1])
    return float(moved.sum() / feet.shape[1] / distance)


def swing_clearance(episodes) -> dict:
    """How the swing foot travels, over every swing step of every episode: its mean and 90th
    percentile height of the foot's lowest point above the ground under its centre, and the
    fraction of swing steps in which it is on the ground (a foot dragged along, not lifted)."""
    rows = [r for ep in episodes for r in ep["rows"] if r["swinging"]]
    if not rows:
        return {"swing_clearance_m": 0.0, "swing_clearance_p90_m": 0.0, "grounded_swing": 0.0}
    gap = np.array([r["swing_gap"] for r in rows])
    down = [r["contacts"][LEGS.index(r["swing_leg"])] for r in rows]
    return {
        "swing_clearance_m": float(gap.mean()),
        "swing_clearance_p90_m": float(np.percentile(gap, 90)),
        "grounded_swing": float(np.mean(down)),
    }


def com_lead(info) -> float:
    """How far the COM is ahead of the mean of the four feet along the body's heading, m (what
    the environment's ``com_speed_lead`` limits), from a step's ``info``."""
    way = np.asarray(info["com_position"][:2]) - np.mean(np.asarray(info["feet"])[:, :2], axis=0)
    return float(np.dot(way, heading(info)))


def heading(info) -> np.ndarray:
    """The body's heading in the ground plane (a unit x, y vector), from the yaw of a step's
    ``info["orientation"]`` (w, x, y, z)."""
    w, x, y, z = (float(v) for v in info["orientation"])
    yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return np.array([np.cos(yaw), np.sin(yaw)])


#: The steps :func:`com_lead_spread` leaves out at an episode's start (the crawl's first shift
#: from the home pose) and before a fall (the fall itself), s. Project choice: a crawl step.
LEAD_SKIP_S = 1.0


def com_lead_spread(episodes) -> dict:
    """The COM's lead over the feet (:func:`com_lead`) while the crawl walks: its median and
    99th percentile (cm) over every step but each episode's first :data:`LEAD_SKIP_S` and, in
    an episode that fell, its last :data:`LEAD_SKIP_S`; zeros when no step is left."""
    leads = []
    for ep in episodes:
        skip = int(round(LEAD_SKIP_S / ep["dt"]))
        rows = ep["rows"][skip : len(ep["rows"]) - skip if ep["fell"] else None]
        leads += [com_lead(r) for r in rows]
    if not leads:
        return {"com_lead_median_cm": 0.0, "com_lead_p99_cm": 0.0}
    return {
        "com_lead_median_cm": 100 * float(np.median(leads)),
        "com_lead_p99_cm": 100 * float(np.percentile(leads, 99)),
    }


#: The phases :func:`gait_phases` tells apart, by the foot in the air.
PHASES = ("shift", "front_swing", "hind_swing")


def gait_phases(episodes) -> dict:
    """Where a crawl's time and forward distance go, over every step of every episode: the
    share of the steps in each of :data:`PHASES` (four feet down, a front foot swinging, a
    hind foot swinging), and the share of the COM's forward travel made in those steps (a
    step's travel counts for the phase it ended in; shares of a net backward travel may fall
    outside [0, 1]). Zero shares when nothing moved."""
    time = dict.fromkeys(PHASES, 0)
    advance = dict.fromkeys(PHASES, 0.0)
    for ep in episodes:
        x = ep["x0"]
        for r in ep["rows"]:
            if not r["swinging"]:
                phase = "shift"
            else:
                phase = "front_swing" if r["swing_leg"] in ("FL", "FR") else "hind_swing"
            time[phase] += 1
            advance[phase] += r["x_position"] - x
            x = r["x_position"]
    steps, travel = sum(time.values()), sum(advance.values())
    return {
        "phase_time_share": {p: time[p] / steps if steps else 0.0 for p in PHASES},
        "phase_advance_share": {
            p: advance[p] / travel if abs(travel) > 1e-9 else 0.0 for p in PHASES
        },
    }


def stance_foot_off(episodes) -> dict:
    """How often a crawl's swing stands on fewer than its three stance feet: the share of the
    steps with a front foot swinging, and of those with a hind foot swinging, in which one of
    the other three feet has no contact (the body balancing on a diagonal pair, the third
    stance foot lifted off by its tipping or put down elsewhere; 0 when no foot swung)."""
    off = {"front": [0, 0], "hind": [0, 0]}
    for ep in episodes:
        for r in ep["rows"]:
            if r["swinging"]:
                leg = LEGS.index(r["swing_leg"])
                kind = off["front" if leg < 2 else "hind"]
                kind[0] += int(not all(c for i, c in enumerate(r["contacts"]) if i != leg))
                kind[1] += 1
    return {"stance_foot_off_share": {k: n / m if m else 0.0 for k, (n, m) in off.items()}}


#: How long after a touch-down the foot's slide is measured, s: one four-foot phase and the
#: start of the next swing, while the foot that landed is a stance foot.
TOUCHDOWN_WINDOW_S = 0.2


def touchdowns(rows):
    """The touch-downs that ended a swing in an episode's rows: ``(k, i)`` for every step
    ``k`` whose gait update ended the swing of leg ``i`` (``rows[k - 1]`` still swings,
    ``rows[k]`` does not) with that foot on the ground; a swing that timed out with the foot
    in the air is not one."""
    for k in range(1, len(rows)):
        if rows[k - 1]["swinging"] and not rows[k]["swinging"]:
            i = LEGS.index(rows[k - 1]["swing_leg"])
            if rows[k]["contacts"][i]:
                yield k, i


def touchdown_slide(episodes) -> dict:
    """How far a foot slides horizontally in the :data:`TOUCHDOWN_WINDOW_S` after the
    touch-down that ended its swing (median and 90th percentile over every touch-down followed
    by that long an episode; a swing that timed out with the foot in the air is not one): 0
    for a foot that stays where it lands."""
    slides = []
    for ep in episodes:
        rows, window = ep["rows"], int(round(TOUCHDOWN_WINDOW_S / ep["dt"]))
        for k, i in touchdowns(rows):
            if k < len(rows) - window:
                moved = rows[k + window]["feet"][i][:2] - rows[k]["feet"][i][:2]
                slides.append(float(np.linalg.norm(moved)))
    if not slides:
        return {"touchdown_slide_m": 0.0, "touchdown_slide_p90_m": 0.0}
    return {
        "touchdown_slide_m": float(np.median(slides)),
        "touchdown_slide_p90_m": float(np.percentile(slides, 90)),
    }


def landing_error(episodes) -> dict:
    """Where the swing feet land against the footholds they aimed at (``info["swing_foothold"]``,
    chosen by the foothold search): over every swing that ended with its foot on the ground,
    the horizontal distance from the foothold to the landed foot's centre (median and 90th
    percentile, mm) and the median shortfall along the body's heading (mm, positive where the
    foot landed short of it, behind it), for all feet and for the front and the hind ones; and
    the landings farther from their foothold than the square the search found level
    (``FOOTHOLD_PATCH``, the core's): their share of all, their median distance (mm), the
    share of them that landed short, and the share of them whose foot came down on the
    foothold's own level (its lowest point within ``FOOTHOLD_LEVEL`` of the ground's height
    at the foothold, ``swing_foothold_ground``) rather than on a rock in the way or below an
    edge. ``None`` for all but the count, 0 swings, where no swing had a foothold (no search,
    or the flat board); the far landings' shares are ``None`` where none landed far."""
    radius = littledog.Robot().foot_radius
    errors, short, front, far, far_short, far_level = [], [], [], [], [], []
    for ep in episodes:
        rows = ep["rows"]
        for k, i in touchdowns(rows):
            before, after = rows[k - 1], rows[k]
            if not before["swing_foothold_chosen"]:
                continue
            aim = np.asarray(before["swing_foothold"], dtype=float)
            foot = np.asarray(after["feet"][i], dtype=float)
            d = foot[:2] - aim
            error, behind = float(np.linalg.norm(d)), -float(np.dot(d, heading(after)))
            errors.append(error)
            short.append(behind)
            front.append(LEGS[i].startswith("F"))
            if error > FOOTHOLD_PATCH:
                far.append(error)
                far_short.append(behind > 0.0)
                drop = foot[2] - radius - before["swing_foothold_ground"]
                far_level.append(abs(drop) <= FOOTHOLD_LEVEL)
    short, front = np.array(short), np.array(front, dtype=bool)

    def median_mm(values):
        return 1000 * float(np.median(values)) if len(values) else None

    def share(flags):
        return float(np.mean(flags)) if len(flags) else None

    return {
        "landing_swings": len(errors),
        "landing_error_median_mm": median_mm(errors),
        "landing_error_p90_mm": 1000 * float(np.percentile(errors, 90)) if errors else None,
        "landing_short_median_mm": median_mm(short),
        "landing_short_front_median_mm": median_mm(short[front]),
        "landing_short_hind_median_mm": median_mm(short[~front]),
        "landing_far_share": share([e > FOOTHOLD_PATCH for e in errors]),
        "landing_far_median_mm": median_mm(far),
        "landing_far_short_share": share(far_short),
        "landing_far_level_share": share(far_level),
    }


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
        type=train.key_value,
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
    out = args.out or args.run / "eval-report"
    out.mkdir(parents=True, exist_ok=True)
    overrides = dict(args.env_kwarg)
    config = run_config(args.run, overrides)
    kwargs = config["env_kwargs"]
    env = gym.make(config["env_id"], render_mode="rgb_array", **kwargs)
    max_steps = int(round(args.max_seconds / env.unwrapped.dt))
    fixed = fixed_action_of(p, args, env)
    seeds = args.seeds or [args.seed + i for i in range(args.episodes)]
    episodes = play(args.run, overrides, seeds, max_steps, fixed, args.workers, args.gif)
    result = metrics(episodes, littledog.Robot().total_mass)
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
