"""The gait metrics of a run's episodes (``evaluate.py`` prints them and writes them to
``metrics.json``): falls and their causes, speed and distance, duty factor, stride frequency,
stability margins (and the share of steps with the COM outside the support), cost of
transport, joint-limit activations, contact changes, stance slide (every foot on the ground,
and the stance feet alone, without a dragged swing foot), stance slip (the stance feet's slip
at the contact, without the rolling of the ball feet), action change, swing clearance and
what the falls say of the fall rate. The research analyses
(where feet land, where the time goes, how the falls began) are ``research/analyses.py``'s.
"""

from __future__ import annotations

from collections import Counter

import numpy as np
from episodes import LEGS
from scipy import stats

BODY_LENGTH_M = 0.30

#: The rough-terrain goal's test (``policies/crawl-rough/REPRODUCE.md``): at most
#: ``GOAL_FALLS`` falls in ``GOAL_BLOCK`` episodes of 20 s.
GOAL_BLOCK = 20
GOAL_FALLS = 1


def metrics(episodes, mass_kg: float) -> dict:
    """The gait metrics of ``episodes`` (:func:`episodes.play`'s) of a robot of ``mass_kg``."""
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
    changes, slides, stance_slides, slips, jumps = [], [], [], [], []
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
        stance_slides.append(stance_slide(rows, distance, stance_only=True))
        slips.append(stance_slip(rows, distance))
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
        "stance_only_slide_per_m": float(np.median(stance_slides)),
        "stance_slip_per_m": float(np.median(slips)),
        "com_outside_support_share": com_outside_support(episodes),
        "mean_action_change": float(np.mean(jumps)),
        **swing_clearance(episodes),
        **fall_statistics([ep["fell"] for ep in sorted(episodes, key=lambda ep: ep["seed"])]),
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


def stance_slide(rows, distance: float, stance_only: bool = False) -> float:
    """How far the feet move horizontally while on the ground (on two consecutive steps), per
    foot and per metre the body travels: 0 for feet that stay where they land. With
    ``stance_only``, a swing foot dragged along the ground does not count: only feet in the
    stance at both steps (the three the gait does not swing, or all four in a shift)."""
    if len(rows) < 2 or distance <= 1e-3:
        return float("inf") if len(rows) >= 2 else 0.0
    feet = np.array([r["feet"] for r in rows])[:, :, :2]
    c = stance_mask(rows) if stance_only else np.array([r["contacts"] for r in rows], dtype=bool)
    moved = np.linalg.norm(np.diff(feet, axis=0), axis=2) * (c[1:] & c[:-1])
    return float(moved.sum() / feet.shape[1] / distance)


def stance_mask(rows) -> np.ndarray:
    """(steps, 4) bool: the feet on the ground that the gait does not swing (all four in a
    shift)."""
    c = np.array([r["contacts"] for r in rows], dtype=bool)
    swinging = np.array([[r["swinging"] and r["swing_leg"] == leg for leg in LEGS] for r in rows])
    return c & ~swinging


def stance_slip(rows, distance: float) -> float:
    """How far the stance feet slip at their ground contacts (``info["foot_slip"]``: the
    point of the ball that touched the ground, not its centre, which moves as the ball rolls
    over a planted foot), per foot and per metre the body travels, counting the steps whose
    foot is in the stance at both ends."""
    if len(rows) < 2 or distance <= 1e-3:
        return float("inf") if len(rows) >= 2 else 0.0
    stance = stance_mask(rows)
    slip = np.array([r["foot_slip"] for r in rows])[1:] * (stance[1:] & stance[:-1])
    return float(slip.sum() / stance.shape[1] / distance)


def com_outside_support(episodes) -> float:
    """The share of steps whose COM is outside the support polygon of the stance feet (a
    negative static stability margin): 0 for a statically stable crawl."""
    margins = [r["stability_margin"] for ep in episodes for r in ep["rows"]]
    return float(np.mean(np.array(margins) < 0.0)) if margins else 0.0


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
