"""The research analyses of a run's episodes, beyond the gait metrics: how far the COM walks
ahead of the feet, where the crawl's time and distance go by phase, how often a swing stands on
two feet, how far feet slide after touch-down, where swing feet land against the footholds the
foothold search chose, and how the falls went (``falls.py``). ``evaluate.py`` adds
:func:`research_metrics` to ``metrics.json``; ``docs/presets.md`` and the notebook read them.
"""

from __future__ import annotations

import numpy as np
from episodes import LEGS

import littledog
from littledog._core import FOOTHOLD_LEVEL, FOOTHOLD_PATCH
from research.falls import fall_anatomy


def research_metrics(episodes) -> dict:
    """Every analysis below of ``episodes`` (:func:`episodes.play`'s), as ``metrics.json``
    keys."""
    return {
        **touchdown_slide(episodes),
        **landing_error(episodes),
        **gait_phases(episodes),
        **stance_foot_off(episodes),
        **com_lead_spread(episodes),
        **fall_anatomy(episodes),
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
