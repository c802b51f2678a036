"""How an episode fell: the body's roll and pitch, the trace's per-step row, how the fall began
(:func:`fall_onset`), which way it went (:func:`fall_kind`), and their tally over the falls
of an evaluation (:func:`fall_anatomy`, in ``training/evaluate.py``'s ``metrics.json``).

``training/episode_trace.py`` prints one episode's rows and onset; ``evaluate.py`` counts the
onsets and kinds of all its falls, so that a crawl's falls can be read by kind without
tracing each (``docs/presets.md`` names the record of the lowered crawl's).
"""

from __future__ import annotations

from collections import Counter

import numpy as np
from episodes import LEGS  # the legs in the environment's order (training/)

#: How :func:`fall_onset` reads a fall (project choices, from the traced falls of
#: ``docs/presets.md``): the tilt (larger of |roll| and |pitch|, degrees) past
#: which the body has begun to fall, the time before that onset it looks back over (s), the
#: gap (cm) above which a swing foot in contact is on a rock's side (a stumble), and the gap
#: (cm) above which a stance foot stands above the ground under it (off it, or on an edge).
ONSET_TILT_DEG = 5.0
ONSET_WINDOW_S = 0.5
STUMBLE_GAP_CM = 1.0
STANCE_OFF_GAP_CM = 1.5

#: The tilt (degrees, larger of |roll| and |pitch|) below which an episode that ended in a
#: fall ended level (:func:`fall_kind`): a knee or the body box touched the ground without the
#: body tipping, as a knee on a rock's top does. Project choice: the lowered crawl's other
#: falls end past 14° (most past 20°), its walking stays within 5°.
LEVEL_FALL_TILT_DEG = 10.0

#: :func:`fall_kind`'s names.
FALL_KINDS = ("level", "roll_left", "roll_right", "pitch_forward", "pitch_back")
#: :func:`fall_anatomy`'s onset classes: a stumbling swing foot (whatever else), else a stance
#: foot above the ground under it, else neither.
ONSET_CLASSES = ("stumble", "stance_off", "neither")


def roll_pitch(q) -> tuple[float, float]:
    """Roll and pitch (degrees) of the quaternion (w, x, y, z): roll about the body's x axis,
    negative with the left side (+y) down; pitch about y, positive with the nose down."""
    w, x, y, z = (float(v) for v in q)
    roll = np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = np.arcsin(np.clip(2 * (w * y - z * x), -1.0, 1.0))
    return float(np.degrees(roll)), float(np.degrees(pitch))


def trace_row(info: dict) -> dict:
    """One step of ``evaluate.run_episode``'s rows (its ``info`` with ``orientation``,
    ``body_height`` and ``foot_gaps`` added) as the trace reads it: time, the gait's leg and
    whether it swings, which feet are down (``"1011"``, FL FR HL HR), the stability margin (m),
    the body height (m), roll and pitch (degrees), each foot's gap above the ground under it
    (cm), the limit task's activations and the fall cause."""
    roll, pitch = roll_pitch(info["orientation"])
    return {
        "t": info["time"],
        "leg": info["swing_leg"],
        "swinging": bool(info["swinging"]),
        "contacts": "".join("1" if c else "0" for c in info["contacts"]),
        "margin_m": info["stability_margin"],
        "height_m": info["body_height"],
        "roll_deg": roll,
        "pitch_deg": pitch,
        **{f"{leg}_gap_cm": 100 * g for leg, g in zip(LEGS, info["foot_gaps"], strict=True)},
        "limited": info["limit_activations"],
        "fall_cause": info["fall_cause"],
    }


def fall_onset(rows: list[dict]) -> dict:
    """How a fall began, from :func:`trace_row`'s rows of an episode that fell: ``onset_t``,
    the start of the last stretch with the tilt above :data:`ONSET_TILT_DEG`; ``swing``, the
    leg swinging then (``None`` in a four-foot phase); ``stumble``, the legs whose swing foot
    touched the ground more than :data:`STUMBLE_GAP_CM` above it in the
    :data:`ONSET_WINDOW_S` before (and at) the onset; ``stance_off``, the legs whose foot, not
    swinging, was more than :data:`STANCE_OFF_GAP_CM` above the ground under it then: off the
    ground, or resting on a rock's edge over lower ground (the gap is measured under the
    foot's centre, so the two read the same)."""
    k = len(rows) - 1
    while k > 0 and max(abs(rows[k]["roll_deg"]), abs(rows[k]["pitch_deg"])) > ONSET_TILT_DEG:
        k -= 1
    t0 = rows[k]["t"]
    stumble, off = set(), set()
    for r in rows[: k + 1]:
        if r["t"] < t0 - ONSET_WINDOW_S - 1e-9:
            continue
        for i, leg in enumerate(LEGS):
            gap, down = r[f"{leg}_gap_cm"], r["contacts"][i] == "1"
            if r["swinging"] and r["leg"] == leg:
                if down and gap > STUMBLE_GAP_CM:
                    stumble.add(leg)
            elif gap > STANCE_OFF_GAP_CM:
                off.add(leg)
    return {
        "onset_t": t0,
        "swing": rows[k]["leg"] if rows[k]["swinging"] else None,
        "stumble": sorted(stumble, key=LEGS.index),
        "stance_off": sorted(off, key=LEGS.index),
    }


def fall_kind(row: dict) -> str:
    """Which way a fall went, from its last row (:func:`trace_row`'s): ``"level"`` below
    :data:`LEVEL_FALL_TILT_DEG` of tilt; else along the larger of roll and pitch,
    ``"roll_left"`` (left side down), ``"roll_right"``, ``"pitch_forward"`` (nose down) or
    ``"pitch_back"``."""
    roll, pitch = row["roll_deg"], row["pitch_deg"]
    if max(abs(roll), abs(pitch)) < LEVEL_FALL_TILT_DEG:
        return "level"
    if abs(roll) >= abs(pitch):
        return "roll_left" if roll < 0 else "roll_right"
    return "pitch_forward" if pitch > 0 else "pitch_back"


def fall_anatomy(episodes) -> dict:
    """The falls of ``evaluate.run_episode``'s episodes by kind and by onset: ``fall_kinds``
    (:func:`fall_kind`, every kind counted, 0 where none), ``fall_onsets`` (the first of
    :data:`ONSET_CLASSES` that :func:`fall_onset` finds) and ``fall_onset_swings`` (the leg
    swinging at the onset, ``"shift"`` in a four-foot phase); and ``per_fall``, each fall's
    seed, kind, onset time, swing and the legs that stumbled or stood off."""
    kinds, onsets, swings, per_fall = Counter(), Counter(), Counter(), []
    for ep in episodes:
        if not ep["fell"] or not ep["rows"]:
            continue
        rows = [trace_row(info) for info in ep["rows"]]
        kind, onset = fall_kind(rows[-1]), fall_onset(rows)
        how = "stumble" if onset["stumble"] else "stance_off" if onset["stance_off"] else "neither"
        kinds[kind] += 1
        onsets[how] += 1
        swings[onset["swing"] or "shift"] += 1
        per_fall.append({"seed": ep["seed"], "kind": kind, **onset})
    return {
        "fall_kinds": {k: kinds[k] for k in FALL_KINDS},
        "fall_onsets": {k: onsets[k] for k in ONSET_CLASSES},
        "fall_onset_swings": {k: swings[k] for k in (*LEGS, "shift")},
        "per_fall": per_fall,
    }
