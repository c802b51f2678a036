"""train.py → evaluate.py end to end on a tiny budget, and the same seed giving the same run."""

import argparse
import csv
import json
import math
import re
from pathlib import Path

import episodes  # training/, on pytest's pythonpath (pyproject.toml)
import evaluate
import gait_metrics
import numpy as np
import pytest
import train
from research import analyses

import littledog


def _train(runs: Path, name: str) -> Path:
    train.main(
        [
            "--env",
            "littledog/Crawl-v0",
            "--algo",
            "ppo",
            "--timesteps",
            "2048",
            "--n-envs",
            "2",
            "--seed",
            "3",
            "--name",
            name,
            "--runs-dir",
            str(runs),
            "--eval-freq",
            "512",
            "--checkpoint-freq",
            "1024",
            "--max-episode-steps",
            "200",
            "--set",
            "n_steps=256",
            "--set",
            "batch_size=128",
            "--set",
            "n_epochs=2",
            "--no-progress",
        ]
    )
    return runs / name


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("runs")
    return root, _train(root, "a"), _train(root, "b")


def test_run_folder_holds_model_statistics_and_configuration(runs):
    _, run, _ = runs
    for name in ("model.zip", "vecnormalize.pkl", "config.yml", "monitor.csv", "summary.json"):
        assert (run / name).is_file(), name
    assert any((run / "checkpoints").iterdir())
    assert (run / "tb").is_dir()


def test_evaluate_reports_metrics_plots_and_gif(runs, tmp_path):
    _, run, _ = runs
    out = tmp_path / "eval"
    evaluate.main(
        [str(run), "--episodes", "2", "--seed", "0", "--out", str(out), "--max-seconds", "1.5"]
    )
    m = json.loads((out / "metrics.json").read_text())
    assert {"episodes", "falls", "mean_forward_speed_cm_s"} <= set(m)
    assert m["episodes"] == 2
    for name in ("com_path.png", "gait.png", "speed.png", "episode.gif"):
        assert (out / name).stat().st_size > 1000, name


def test_action_change_is_the_mean_absolute_step_of_the_action():
    """0 for a constant command, 2 for one jumping between the box's ends every step, and a
    hand-computed value in between."""
    const = [{"action": np.full(6, 0.3)} for _ in range(5)]
    assert gait_metrics.action_change(const) == 0.0
    jumping = [{"action": np.full(6, (-1.0) ** k)} for k in range(5)]
    assert gait_metrics.action_change(jumping) == 2.0
    ramp = [{"action": np.array([0.0, 0.5])}, {"action": np.array([0.25, 0.0])}]
    assert gait_metrics.action_change(ramp) == 0.375


def test_stance_only_slide_leaves_out_a_dragged_swing_foot():
    """Three steps of a crawl whose FL swing foot is dragged 3 cm a step along the ground
    while the HR stance foot slips 1 cm a step and the others stay put, over 0.5 m of body
    travel: every foot on the ground slides (2 × 4 cm) / 4 feet / 0.5 m = 0.04 m per metre,
    the stance feet alone (2 × 1 cm) / 4 / 0.5 = 0.01; and the COM outside the support in one
    step of three."""

    def row(k):
        feet = np.zeros((4, 3))
        feet[0, 0] = 0.03 * k  # FL, swinging, on the ground
        feet[3, 0] = 0.01 * k  # HR, in stance, slipping
        margin = -0.01 if k == 1 else 0.02
        return {
            "feet": feet,
            "contacts": np.array([True, True, True, True]),
            "swinging": True,
            "swing_leg": "FL",
            "stability_margin": margin,
        }

    rows = [row(k) for k in range(3)]
    assert gait_metrics.stance_slide(rows, 0.5) == pytest.approx(0.04)
    assert gait_metrics.stance_slide(rows, 0.5, stance_only=True) == pytest.approx(0.01)
    assert gait_metrics.com_outside_support([{"rows": rows}]) == pytest.approx(1 / 3)


def test_fall_statistics_are_the_wilson_interval_and_the_binomial_chance_of_a_block():
    """``gait_metrics.fall_statistics`` against the Wilson score interval's closed form and the
    binomial probability of at most one fall in 20, worked out here without scipy."""
    fell = [False] * 100
    for i in (3, 17, 24, 58, 97):  # 5 falls in 100: blocks of 20 with 2, 1, 1, 0 and 1
        fell[i] = True
    m = gait_metrics.fall_statistics(fell)
    z, n, k = 1.959963984540054, 100, 5
    centre = (k + z * z / 2) / (n + z * z)
    half = z / (n + z * z) * math.sqrt(k * (n - k) / n + z * z / 4)
    assert m["fall_rate"] == 0.05
    assert m["fall_rate_ci95"] == pytest.approx([centre - half, centre + half], abs=1e-12)
    assert m["fall_rate_ci95"] == pytest.approx([0.0215, 0.1118], abs=1e-4)

    def within(p):
        return (1 - p) ** 20 + 20 * p * (1 - p) ** 19

    assert m["goal_block_chance"] == pytest.approx(within(0.05), abs=1e-12)
    assert m["goal_block_chance"] == pytest.approx(0.7358, abs=1e-4)
    low, high = m["fall_rate_ci95"]
    assert m["goal_block_chance_ci95"] == pytest.approx([within(high), within(low)], abs=1e-12)
    assert (m["goal_blocks"], m["goal_blocks_met"]) == (5, 4)
    # A shorter last block is left out; no fall at all still leaves the rate uncertain.
    m = gait_metrics.fall_statistics([False] * 30)
    assert (m["goal_blocks"], m["goal_blocks_met"], m["fall_rate"]) == (1, 1, 0.0)
    assert m["fall_rate_ci95"][0] == 0.0 and 0.1 < m["fall_rate_ci95"][1] < 0.12


def test_touchdown_slide_is_the_foot_travel_after_it_lands():
    """A foot that lands and then slides 3 cm, and one that stays put: median 1.5 cm, and
    the 90th percentile near the larger; a touch-down too close to the end is not counted,
    nor a swing that ends with the foot in the air."""

    def episode(slide: float, down: bool = True) -> dict:
        rows = []
        for k in range(30):
            feet = np.zeros((4, 3))
            feet[1, 0] = 0.0 if k <= 5 else slide  # FR lands at step 5, then slides
            contacts = np.array([True, k >= 5 and down, True, True])
            rows.append({"swinging": k < 5, "swing_leg": "FR", "feet": feet, "contacts": contacts})
        return {"rows": rows, "dt": 0.01}

    m = analyses.touchdown_slide([episode(0.03), episode(0.0)])
    assert m["touchdown_slide_m"] == pytest.approx(0.015)
    assert 0.015 < m["touchdown_slide_p90_m"] <= 0.03
    late = episode(0.03)
    late["rows"] = late["rows"][:20]  # fewer than 0.2 s after the touch-down
    none = {"touchdown_slide_m": 0.0, "touchdown_slide_p90_m": 0.0}
    assert analyses.touchdown_slide([late]) == none
    assert analyses.touchdown_slide([episode(0.03, down=False)]) == none


def test_gait_phases_split_the_time_and_the_distance_by_the_foot_in_the_air():
    """Two episodes, hand-counted: 10 steps of shift moving 1 cm, 10 of an FR swing standing
    still, 20 of an HL swing moving 3 cm; then 20 steps of shift moving 4 cm (a start at
    x0 = 0.5). Time: 30/60, 10/60, 20/60; distance: 5/8, 0, 3/8."""

    def rows(spec, x0):
        out, x = [], x0
        for n, swinging, leg, travel in spec:
            for _ in range(n):
                x += travel / n
                out.append({"swinging": swinging, "swing_leg": leg, "x_position": x})
        return out

    first = rows([(10, False, "FR", 0.01), (10, True, "FR", 0.0), (20, True, "HL", 0.03)], 0.0)
    second = rows([(20, False, "HR", 0.04)], 0.5)
    m = analyses.gait_phases([{"rows": first, "x0": 0.0}, {"rows": second, "x0": 0.5}])
    time, advance = m["phase_time_share"], m["phase_advance_share"]
    assert time == pytest.approx({"shift": 0.5, "front_swing": 1 / 6, "hind_swing": 1 / 3})
    assert advance == pytest.approx({"shift": 0.625, "front_swing": 0.0, "hind_swing": 0.375})
    assert analyses.gait_phases([{"rows": rows([(5, False, "FL", 0.0)], 0.0), "x0": 0.0}])[
        "phase_advance_share"
    ] == dict.fromkeys(analyses.PHASES, 0.0)


def test_stance_foot_off_counts_the_swings_that_stand_on_two_feet():
    """A hand-made episode: 4 front-swing steps, one with the opposite hind foot off; 5 hind
    swing steps, two with a stance foot off (the swinging foot's own contact does not count);
    shifts with a foot off do not count at all."""

    def row(leg, swinging, contacts):
        return {"swing_leg": leg, "swinging": swinging, "contacts": contacts}

    rows = [row("FL", True, [False, True, True, True])] * 3
    rows += [row("FL", True, [True, True, True, False])]
    rows += [row("HR", True, [True, True, True, True])] * 3
    rows += [row("HR", True, [False, True, True, False])]
    rows += [row("HR", True, [True, True, False, True])]
    rows += [row("FR", False, [True, False, True, True])] * 4
    m = analyses.stance_foot_off([{"rows": rows}])["stance_foot_off_share"]
    assert m == pytest.approx({"front": 0.25, "hind": 0.4})
    assert analyses.stance_foot_off([{"rows": rows[-4:]}])["stance_foot_off_share"] == {
        "front": 0.0,
        "hind": 0.0,
    }


def test_trace_follows_an_episode_to_its_fall():
    """The flat policy on rocks of 4.3 cm falls (as the README's table says): the trace ends
    with that fall, its steps 10 ms apart. On flat ground it walks the whole 20 s, and every
    foot the trace reports down has its lowest point within a few millimetres of the ground:
    a height the environment does not use to decide contact."""
    from research import episode_trace  # training/research/episode_trace.py

    policy = Path(__file__).resolve().parents[1] / "policies" / "crawl-hybrid"
    rows, fell = episode_trace.trace(
        policy, 1000, {"terrain": {"kind": "rough", "difficulty": 0.4}}
    )
    assert fell and len(rows) < 2000
    assert rows[-1]["fall_cause"] in ("contact", "tilt", "height")
    assert all(r["fall_cause"] == "" for r in rows[:-1])
    assert np.allclose(np.diff([r["t"] for r in rows]), 0.01)
    rows, fell = episode_trace.trace(policy, 0, {})
    assert not fell and len(rows) == 2000
    gaps = [
        r[f"{leg}_gap_cm"]
        for r in rows
        for leg, down in zip(["FL", "FR", "HL", "HR"], r["contacts"], strict=True)
        if down == "1"
    ]
    assert -0.5 < min(gaps) and max(gaps) < 0.5


def test_fall_onset_names_the_feet_that_stumbled_or_came_off_before_the_tilt():
    """``falls.fall_onset`` on a hand-made fall, 10 ms steps: level for 2 s, then tilted 6°
    and 1° more each step. The onset is the last level step (2.00 s), in the FR swing. In the
    half second before it the FR swing foot touches a rock 2 cm up (a stumble) and the HL
    stance foot is 2 cm up; earlier, at 1.2 s, the HR foot was 3 cm up and FL swung on a rock,
    both outside the window; after the onset everything is left out; a swing foot 3 cm up in
    the air (no contact) is neither."""
    from research import falls  # training/research/falls.py

    def row(t, tilt, leg="FR", swinging=True, contacts="1011", **gaps):
        return {
            "t": t,
            "leg": leg,
            "swinging": swinging,
            "contacts": contacts,
            "roll_deg": 0.0,
            "pitch_deg": tilt,
            **{f"{g}_gap_cm": gaps.get(g, 0.0) for g in ["FL", "FR", "HL", "HR"]},
        }

    rows = [row(k / 100, 0.0, FR=3.0, contacts="1011") for k in range(201)]
    rows[120] = row(1.2, 0.0, leg="FL", contacts="1111", FL=2.0, HR=3.0)
    rows[170] = row(1.7, 0.0, contacts="1111", FR=2.0)
    rows[180] = row(1.8, 0.0, contacts="1001", HL=2.0, FR=3.0)
    rows += [row(2.0 + k / 100, 5.0 + k, HR=4.0, contacts="1111", FL=4.0) for k in range(1, 40)]
    onset = falls.fall_onset(rows)
    assert onset["onset_t"] == pytest.approx(2.0) and onset["swing"] == "FR"
    assert onset["stumble"] == ["FR"] and onset["stance_off"] == ["HL"]
    # Five degrees is still level: a tilt of exactly 5 leaves the onset where it is.
    rows[201]["pitch_deg"] = 5.0
    assert falls.fall_onset(rows)["onset_t"] == pytest.approx(2.01)
    # The same fall with the onset in a four-foot phase.
    rows[201]["swinging"] = False
    assert falls.fall_onset(rows)["swing"] is None


def _wxyz(rotation) -> list[float]:
    x, y, z, w = rotation.as_quat()
    return [w, x, y, z]


def test_fall_kind_reads_which_way_the_body_went():
    """``falls.fall_kind`` on orientations built by scipy's ``Rotation`` (not the module's own
    formula): a body whose left side (+y) scipy's rotation lowers rolled left, one whose nose
    (+x) it lowers pitched forward; the opposite rotations the other ways; below 10° the fall
    ended level, and the larger of roll and pitch decides."""
    from research import falls  # training/research/falls.py
    from scipy.spatial.transform import Rotation

    def kind(axes: str, degrees) -> str:
        roll, pitch = falls.roll_pitch(_wxyz(Rotation.from_euler(axes, degrees, degrees=True)))
        return falls.fall_kind({"roll_deg": roll, "pitch_deg": pitch})

    left = Rotation.from_euler("x", -30, degrees=True)
    assert left.apply([0.0, 1.0, 0.0])[2] < 0  # the left side is down
    nose_down = Rotation.from_euler("y", 30, degrees=True)
    assert nose_down.apply([1.0, 0.0, 0.0])[2] < 0  # the nose is down
    assert kind("x", -30) == "roll_left" and kind("x", 30) == "roll_right"
    assert kind("y", 30) == "pitch_forward" and kind("y", -30) == "pitch_back"
    assert kind("xy", [8, -9]) == "level"
    assert kind("xy", [-25, 12]) == "roll_left" and kind("xy", [12, 25]) == "pitch_forward"
    kinds = {"level", "roll_left", "roll_right", "pitch_forward", "pitch_back"}
    assert set(falls.FALL_KINDS) == kinds


def test_fall_anatomy_counts_the_falls_by_kind_and_onset():
    """``falls.fall_anatomy`` over hand-made episodes in ``episodes.run_episode``'s row format
    (10 ms steps): one rolls onto its left side after an HR swing in which FL stood 2 cm above
    the ground; one pitches forward after a stumble of its FR swing foot; one ends level (a
    knee on a rock) in a four-foot phase; one walks to the end and is not counted."""
    from research import falls  # training/research/falls.py
    from scipy.spatial.transform import Rotation

    def info(t, leg, swinging, degrees=(0.0, 0.0), contacts=(1, 1, 1, 1), gaps=(0, 0, 0, 0)):
        return {
            "time": t,
            "swing_leg": leg,
            "swinging": swinging,
            "contacts": [bool(c) for c in contacts],
            "stability_margin": 0.01,
            "body_height": 0.12,
            "orientation": _wxyz(Rotation.from_euler("xy", degrees, degrees=True)),
            "foot_gaps": np.array(gaps, dtype=float),
            "limit_activations": 0,
            "fall_cause": "",
        }

    def episode(seed, fell, walk, fall):
        rows = [info(k / 100, *walk) for k in range(100)]
        rows += [info(1.0 + k / 100, walk[0], walk[1], d) for k, d in enumerate(fall, 1)]
        return {"seed": seed, "fell": fell, "rows": rows}

    roll = [(-6.0 - 4 * k, 0.0) for k in range(10)]
    pitch = [(0.0, 6.0 + 4 * k) for k in range(10)]
    eps = [
        episode(3, True, ("HR", True, (0.0, 0.0), (1, 1, 1, 0), (0.02, 0, 0, 0.03)), roll),
        episode(5, True, ("FR", True, (0.0, 0.0), (1, 1, 1, 1), (0, 0.02, 0, 0)), pitch),
        episode(8, True, ("HL", False, (0.0, 0.0)), [(1.0, -2.0)]),
        episode(9, False, ("HL", True, (0.0, 0.0)), roll),
    ]
    m = falls.fall_anatomy(eps)
    assert m["fall_kinds"] == {
        "level": 1,
        "roll_left": 1,
        "roll_right": 0,
        "pitch_forward": 1,
        "pitch_back": 0,
    }
    assert m["fall_onsets"] == {"stumble": 1, "stance_off": 1, "neither": 1}
    assert m["fall_onset_swings"] == {"FL": 0, "FR": 1, "HL": 0, "HR": 1, "shift": 1}
    assert [(f["seed"], f["kind"]) for f in m["per_fall"]] == [
        (3, "roll_left"),
        (5, "pitch_forward"),
        (8, "level"),
    ]
    assert m["per_fall"][0]["stance_off"] == ["FL"] and m["per_fall"][1]["stumble"] == ["FR"]
    assert m["per_fall"][0]["onset_t"] == pytest.approx(0.99)  # the last level step


def test_landing_error_measures_each_landing_against_its_foothold():
    """``analyses.landing_error`` on hand-made swings, the body turned 90° (heading +y): a
    foot aimed at (1, 2) that lands at (1.003, 1.996) is 5 mm off and 4 mm short; one that
    lands 1 mm past (1, 2) along +y is 1 mm off and −1 mm short; a swing that ends in the
    air and one without a foothold are not counted. Median, 90th percentile (linear, 4.6 mm)
    and median shortfall follow; with no foothold anywhere (``swing_foothold_chosen`` false)
    all of them are ``None``. Then two landings farther than ``FOOTHOLD_PATCH`` (15 mm): a
    hind foot 20 mm short on the foothold's own level (the ground 2 cm up there, the foot's
    lowest point 1 mm above it) and a front foot 20 mm past it on a rock 4 cm higher: half
    of the four landings are far, at a median 20 mm, half of those short, half on the
    foothold's level."""
    turned = [np.cos(np.pi / 4), 0.0, 0.0, np.sin(np.pi / 4)]
    nan = np.array([np.nan, np.nan])
    radius = littledog.Robot().foot_radius

    def swing(aim, land, down=True, leg="HR", ground=0.0, z=None):
        i = episodes.LEGS.index(leg)
        feet = np.zeros((4, 3))
        feet[i, :2] = land
        feet[i, 2] = radius + ground if z is None else z
        chosen = bool(np.isfinite(aim).all())
        during = {
            "swinging": True,
            "swing_leg": leg,
            "swing_foothold": np.nan_to_num(np.array(aim)),
            "swing_foothold_chosen": chosen,
            "swing_foothold_ground": ground,
        }
        after = {
            "swinging": False,
            "swing_leg": "FR",
            "swing_foothold": np.zeros(2),
            "swing_foothold_chosen": False,
            "contacts": [i != j or down for j in range(4)],
            "feet": feet,
            "orientation": turned,
        }
        return [during, after]

    near = swing([1.0, 2.0], [1.003, 1.996]) + swing([1.0, 2.0], [1.0, 2.001])
    rows = near + swing([1.0, 2.0], [1.05, 2.0], down=False) + swing(nan, [1.05, 2.0])
    m = analyses.landing_error([{"rows": rows}])
    assert m["landing_swings"] == 2
    assert m["landing_error_median_mm"] == pytest.approx(3.0)
    assert m["landing_error_p90_mm"] == pytest.approx(4.6)
    assert m["landing_short_median_mm"] == pytest.approx(1.5)
    assert m["landing_short_hind_median_mm"] == pytest.approx(1.5)
    assert m["landing_short_front_median_mm"] is None
    assert m["landing_far_share"] == 0.0 and m["landing_far_short_share"] is None
    none = analyses.landing_error([{"rows": swing(nan, [1.0, 2.0])}])
    assert none["landing_swings"] == 0 and none["landing_error_median_mm"] is None
    assert none["landing_far_share"] is None and none["landing_short_hind_median_mm"] is None

    far_short = swing([1.0, 2.0], [1.0, 1.98], ground=0.02, z=0.021 + radius)
    far_past = swing([1.0, 2.0], [1.0, 2.02], leg="FL", ground=0.0, z=0.04 + radius)
    m = analyses.landing_error([{"rows": near + far_short + far_past}])
    assert m["landing_swings"] == 4
    assert m["landing_error_median_mm"] == pytest.approx(12.5)
    assert m["landing_short_hind_median_mm"] == pytest.approx(4.0)
    assert m["landing_short_front_median_mm"] == pytest.approx(-20.0)
    assert m["landing_far_share"] == pytest.approx(0.5)
    assert m["landing_far_median_mm"] == pytest.approx(20.0)
    assert m["landing_far_short_share"] == pytest.approx(0.5)
    assert m["landing_far_level_share"] == pytest.approx(0.5)


def test_seed_list_takes_seeds_and_ranges_and_refuses_the_rest():
    """``evaluate.py --seeds``: seeds and inclusive ranges in the order given; a range that
    runs backwards, a repeated seed, a negative or malformed entry are argparse errors."""
    assert evaluate.seed_list("7,20000-20002") == [7, 20000, 20001, 20002]
    assert evaluate.seed_list("5") == [5]
    for bad in ("5-3", "1,1", "0-2,2", "-3", "a", "", "1,,2", "1-"):
        with pytest.raises(argparse.ArgumentTypeError):
            evaluate.seed_list(bad)


def test_evaluate_tallies_the_falls_of_the_seeds_it_is_given(tmp_path):
    """The flat policy on rocks of 4.3 cm, the seeds given as a list: ``metrics.json`` plays
    exactly those, in that order, and each of its falls is counted once by kind and once by
    onset, with its seed in ``per_fall``."""
    out = tmp_path / "rocks"
    evaluate.main(
        [str(POLICY), "--seeds", "1000,1003-1004", "--out", str(out), "--no-gif"]
        + ["--env-kwarg", "terrain.kind=rough", "--env-kwarg", "terrain.difficulty=0.4"]
    )
    m = json.loads((out / "metrics.json").read_text())
    assert m["seeds"] == [1000, 1003, 1004] and m["episodes"] == 3
    assert [e["seed"] for e in m["per_episode"]] == [1000, 1003, 1004]
    fell = [e["seed"] for e in m["per_episode"] if e["fell"]]
    assert 1000 in fell and m["falls"] == len(fell)
    assert sum(m["fall_kinds"].values()) == sum(m["fall_onsets"].values()) == len(fell)
    assert sum(m["fall_onset_swings"].values()) == len(fell)
    assert [f["seed"] for f in m["per_fall"]] == fell


def test_com_lead_is_the_coms_way_ahead_of_the_feet_along_the_heading():
    """``analyses.com_lead``: a 20 × 14 cm stance about (1, 2), the body turned 90° (its
    heading +y): a COM 3 cm along +y and 5 cm along −x of the feet's mean is 3 cm ahead;
    unturned, the same COM is 5 cm behind. ``com_lead_spread`` leaves out each episode's
    first second and, in one that fell, its last: of a walk at 1 cm then a fall at 9 cm it
    reports the 1 cm alone."""
    feet = [[1.07, 2.1, 0.03], [0.93, 2.1, 0.03], [1.07, 1.9, 0.0], [0.93, 1.9, 0.0]]
    turned = [np.cos(np.pi / 4), 0.0, 0.0, np.sin(np.pi / 4)]
    info = {"orientation": turned, "com_position": [0.95, 2.03, 0.14], "feet": feet}
    assert analyses.com_lead(info) == pytest.approx(0.03, abs=1e-12)
    info["orientation"] = [1.0, 0.0, 0.0, 0.0]
    assert analyses.com_lead(info) == pytest.approx(-0.05, abs=1e-12)

    def at(lead):
        return {
            "orientation": [1.0, 0.0, 0.0, 0.0],
            "com_position": [lead, 0.0],
            "feet": [[0.0] * 3] * 4,
        }

    start, walk, fall = [at(0.5)] * 10, [at(0.01)] * 30, [at(0.09)] * 10
    episode = {"dt": 0.1, "fell": True, "rows": start + walk + fall}
    m = analyses.com_lead_spread([episode])
    assert m["com_lead_median_cm"] == pytest.approx(1.0) and m["com_lead_p99_cm"] == pytest.approx(
        1.0
    )
    assert analyses.com_lead_spread([{**episode, "rows": start}])["com_lead_p99_cm"] == 0.0


def test_trace_plays_a_config_under_a_constant_action(tmp_path, timed_reference):
    """``episode_trace.py --constant-action`` plays a run's configuration without its policy,
    as ``evaluate.py`` does: the timed reference crawl on the flat board stands through its
    20 s with zero actions and with a forward push of 0.2, and the push moves the stance
    feet at other times than zero actions do (a different episode, not the same one
    relabelled); an action of the wrong length exits with status 2 before anything runs."""
    from research import episode_trace  # training/research/episode_trace.py

    flat = {"terrain": "flat"}
    zero, fell_zero = episode_trace.trace(timed_reference, 0, flat, [0.0] * 6)
    out = tmp_path / "pushed.csv"
    args = [str(timed_reference), "--seed", "0", "--env-kwarg", "terrain=flat", "--csv", str(out)]
    assert episode_trace.main([*args, "--constant-action", "0.2,0,0,0,0,0"]) == 0
    with out.open() as f:
        pushed = list(csv.DictReader(f))
    assert not fell_zero and len(zero) == len(pushed) == 2000
    assert [r["contacts"] for r in zero] != [r["contacts"] for r in pushed]
    with pytest.raises(SystemExit) as e:
        episode_trace.main([*args, "--constant-action", "0.2,0"])
    assert e.value.code == 2


def test_same_seed_same_run(runs, tmp_path):
    _, a, b = runs
    outs = []
    for run in (a, b):
        out = tmp_path / run.name
        evaluate.main(
            [
                str(run),
                "--episodes",
                "1",
                "--seed",
                "1",
                "--out",
                str(out),
                "--max-seconds",
                "1",
                "--no-gif",
            ]
        )
        m = json.loads((out / "metrics.json").read_text())
        m.pop("run")
        outs.append(m)
    assert outs[0] == outs[1]


def test_evaluation_split_among_workers_gives_the_same_figures(runs, tmp_path):
    _, run, _ = runs
    figures = []
    for workers in (1, 2):
        out = tmp_path / f"w{workers}"
        evaluate.main(
            [str(run), "--episodes", "3", "--seed", "5", "--out", str(out), "--max-seconds", "1"]
            + ["--no-gif", "--workers", str(workers)]
        )
        m = json.loads((out / "metrics.json").read_text())
        figures.append(m)
    assert figures[0] == figures[1]


@pytest.fixture(scope="module")
def timed_reference(tmp_path_factory):
    """A run folder of the timed reference crawl's version 0 configuration (what
    ``docs/timed-reference-crawl/`` held; ``evaluate.py``, ``episode_trace.py`` and
    ``search_gait.py`` take it with ``--zero-actions``, ``--constant-action`` or alone)."""
    import yaml

    from crawl_configs import CRAWLS

    run = tmp_path_factory.mktemp("timed-reference-crawl")
    config = {"env_id": "littledog/Crawl-v0", "algo": "ppo"}
    config["env_kwargs"] = CRAWLS["timed-reference"]
    (run / "config.yml").write_text(yaml.safe_dump(config, sort_keys=False))
    return run


def test_a_constant_forward_push_carries_the_reference_crawl_farther(tmp_path, timed_reference):
    """``--constant-action`` sends one action every step: on the timed reference crawl a
    forward COM push of 0.2 (3 cm/s more COM command at the config's scale, 15 cm in 5 s if
    the steps kept up) goes more than 4 cm farther than zero actions in the same 5 s (it
    goes 7.6 cm farther on seeds 0 and 1); an action of the wrong length is refused before
    anything runs."""
    distances = []
    for fixed in (["--zero-actions"], ["--constant-action", "0.2,0,0,0,0,0"]):
        out = tmp_path / fixed[0].strip("-")
        evaluate.main(
            [str(timed_reference), *fixed, "--episodes", "2", "--seed", "0", "--out", str(out)]
            + ["--max-seconds", "5", "--no-gif"]
        )
        m = json.loads((out / "metrics.json").read_text())
        assert m["falls"] == 0
        distances.append(m["mean_distance_m"])
    assert distances[1] > distances[0] + 0.04, distances
    assert m["constant_action"] == [0.2, 0.0, 0.0, 0.0, 0.0, 0.0]
    with pytest.raises(SystemExit) as e:
        evaluate.main([str(timed_reference), "--constant-action", "0.2,0", "--out", str(tmp_path)])
    assert e.value.code == 2


POLICY = Path(__file__).resolve().parents[1] / "policies" / "crawl-hybrid"


def test_committed_policy_walks_without_falling(tmp_path):
    """The committed hybrid policy at the default physics: 5 s from seed 0 without a fall, at
    more than the 7.2 cm/s target (the full 100 × 20 s evaluation is in its REPRODUCE.md)."""
    out = tmp_path / "policy"
    evaluate.main(
        [
            str(POLICY),
            "--episodes",
            "1",
            "--seed",
            "0",
            "--out",
            str(out),
            "--max-seconds",
            "5",
            "--no-gif",
        ]
    )
    m = json.loads((out / "metrics.json").read_text())
    assert m["falls"] == 0
    assert m["mean_forward_speed_cm_s"] > 7.2


def test_committed_policy_is_faster_than_its_reference_crawl_on_every_seed(tmp_path):
    """The committed policy against its environment's own reference crawl (``gaits.BRISK``,
    zero actions) on the same 8 unseen seeds, 10 s each: better on every one, standing and
    faster, or standing where the reference fell (a one-sided sign test gives p = 2^-8 =
    0.004; REPRODUCE.md has the 100-seed tests), and a crawl: swing feet lifted by more than
    2 cm, stance feet slipping less than 5 cm per metre."""
    common = ["--seeds", "81000-81007", "--max-seconds", "10", "--no-gif", "--workers", "2"]
    evaluate.main([str(POLICY), *common, "--out", str(tmp_path / "policy")])
    evaluate.main([str(POLICY), "--zero-actions", *common, "--out", str(tmp_path / "zero")])
    a = json.loads((tmp_path / "policy" / "metrics.json").read_text())
    b = json.loads((tmp_path / "zero" / "metrics.json").read_text())
    from research import paired_episodes  # training/research/paired_episodes.py

    paired = paired_episodes.compare(a, b)
    assert paired["episodes"] == 8 and paired["falls_a"] == 0
    # standing and faster, or standing where the reference fell (it may dive forward faster)
    assert paired["a_better_share"] == 1.0
    assert a["swing_clearance_m"] > 0.02 and a["stance_slip_per_m"] < 0.05


ROUGH_POLICY = Path(__file__).resolve().parents[1] / "policies" / "crawl-rough"


def test_committed_rough_policy_crosses_the_rocks_at_the_programs_speed(tmp_path):
    """The committed rough-terrain policy on the rocks at difficulty 0.4 (up to 4.3 cm), its
    config's terrain: two whole 20 s episodes on seeds it was not evaluated on, without a fall
    and at more than the program's 7.2 cm/s (the 20-episode and 1200-episode evaluations are
    in its REPRODUCE.md); perception is on, so the observation holds the terrain heights."""
    config = episodes.run_config(ROUGH_POLICY, {})
    assert config["env_id"] == "littledog/CrawlRough-v1"
    assert config["env_kwargs"]["perception"]
    assert config["env_kwargs"]["terrain"] == {"kind": "rough", "difficulty": 0.4}
    out = tmp_path / "rough"
    evaluate.main([str(ROUGH_POLICY), "--seeds", "24009,24010", "--out", str(out), "--no-gif"])
    m = json.loads((out / "metrics.json").read_text())
    assert m["episodes"] == 2 and m["falls"] == 0
    assert m["mean_forward_speed_cm_s"] > 7.2


def test_an_interrupted_run_resumes_from_its_last_checkpoint(tmp_path):
    # A run cut off after its 1024-step checkpoint (its final files never written), then the
    # same command with --resume and a larger budget: it continues from the checkpoint's
    # step count, logs its episodes in a file of its own, and ends at the budget.
    import numpy as np
    import progress
    import speed_eval
    import torch

    def args(timesteps, *extra):
        return [
            "--env", "littledog/Crawl-v0", "--timesteps", str(timesteps), "--n-envs", "2",
            "--seed", "5", "--name", "r", "--runs-dir", str(tmp_path), "--eval-freq", "100000",
            "--checkpoint-freq", "1024", "--max-episode-steps", "100", "--set", "n_steps=256",
            "--set", "batch_size=128", "--set", "n_epochs=1", "--speed-eval-freq", "1024",
            "--speed-eval-episodes", "1", "--no-progress", *extra,
        ]  # fmt: skip

    train.main(args(1024))
    run = tmp_path / "r"
    # The interrupted process had also run a check past its checkpoint: the resumed run
    # trains those steps again, and its check replaces that one.
    with (run / "speed_eval.csv").open("a") as f:
        f.write("1536,1,0,99.0,0.1\n")
    checkpoint = train.latest_checkpoint(run)
    assert checkpoint is not None and checkpoint[2] == 1024
    for f in ("model.zip", "vecnormalize.pkl", "summary.json"):
        (run / f).unlink()
    before = train.ALGOS["ppo"].load(str(checkpoint[0]), device="cpu")
    train.main(args(2048, "--resume"))
    summary = json.loads((run / "summary.json").read_text())
    assert summary["resumed_from"] == 1024
    assert summary["timesteps"] >= 2048 and summary["wall_s"] > 0
    after = train.ALGOS["ppo"].load(str(run / "model.zip"), device="cpu")
    # It trained on: the parameters moved from the checkpoint's.
    p0 = torch.nn.utils.parameters_to_vector(before.policy.parameters())
    p1 = torch.nn.utils.parameters_to_vector(after.policy.parameters())
    assert not torch.equal(p0, p1)
    # Episodes: the first process's up to the checkpoint, then the resumed one's.
    assert (run / "resumed-1024.monitor.csv").is_file()
    _, first = progress.read_monitor(run / "monitor.csv")
    _, joined = progress.read_monitors(run)
    kept = int((np.cumsum(first) <= 1024).sum())
    _, second = progress.read_monitor(run / "resumed-1024.monitor.csv")
    assert len(joined) == kept + len(second)
    # The walking checks ran in both processes, one row per 1024 steps.
    with (run / "speed_eval.csv").open() as f:
        rows = f.read().splitlines()
    assert rows[0] == ",".join(speed_eval.COLUMNS) and len(rows) == 3
    assert [int(r.split(",")[0]) for r in rows[1:]] == [1024, 2048]
    # A finished run is left as it is.
    train.main(args(4096, "--resume"))
    assert json.loads((run / "summary.json").read_text()) == summary


def test_first_walk_is_the_first_check_at_speed_without_a_fall(tmp_path):
    import speed_eval

    path = tmp_path / "speed_eval.csv"
    path.write_text(
        "timesteps,episodes,falls,speed_cm_s,wall_s\n"
        "50000,5,0,3.0,1\n100000,5,1,9.0,1\n150000,5,0,7.2,1\n200000,5,0,11.0,1\n"
    )
    assert speed_eval.first_walk(path) == 150000
    assert speed_eval.first_walk(path, 12.0) is None
    assert speed_eval.first_walk(tmp_path / "missing.csv") is None


def test_a_perception_policy_starts_as_the_blind_policy_it_widens(tmp_path):
    """transfer.widen: before any update the new policy's actions and values are the old one's
    on the old entries, whatever the new entries hold, and the new entries' statistics are
    measured, not left at 0 and 1; train.py --init-from takes that path for a perception
    environment."""
    import pickle

    import numpy as np
    import torch
    import transfer
    from stable_baselines3 import PPO
    from stable_baselines3.common.save_util import load_from_zip_file
    from stable_baselines3.common.vec_env import VecNormalize

    from littledog.sb3 import SB3CrawlVecEnv

    venv = VecNormalize(
        SB3CrawlVecEnv("littledog/Crawl-v0", num_envs=1, seed=0, terrain="rough", perception=True)
    )
    arch = {"net_arch": {"pi": [128, 128], "vf": [128, 128]}}
    new = PPO("MlpPolicy", venv, policy_kwargs=arch, device="cpu", seed=0)
    _, params, _ = load_from_zip_file(str(POLICY / "model.zip"), device="cpu")
    old_norm = pickle.loads((POLICY / "vecnormalize.pkl").read_bytes())
    transfer.widen(new, params, old_norm, venv)
    _, old, old_norm = episodes.load_run(POLICY)
    assert transfer.obs_dim(venv) == 145 and transfer.obs_dim(old_norm) == 60
    np.testing.assert_array_equal(venv.obs_rms.mean[:60], old_norm.obs_rms.mean)
    heights = venv.obs_rms.mean[60:]
    assert np.all((heights > 0.1) & (heights < 0.2)), "the body's height above the ground"
    assert np.all(venv.obs_rms.var[60:] < 0.01)
    venv.training = False
    rng = np.random.default_rng(0)
    for _ in range(20):
        raw = old_norm.obs_rms.mean + rng.normal(size=60) * np.sqrt(old_norm.obs_rms.var)
        full = np.concatenate([raw, rng.normal(0.14, 0.05, size=85)])[None]
        a_old, _ = old.predict(old_norm.normalize_obs(raw[None]), deterministic=True)
        a_new, _ = new.predict(venv.normalize_obs(full), deterministic=True)
        np.testing.assert_allclose(a_new, a_old, atol=1e-6)
        with torch.no_grad():
            v_old = old.policy.predict_values(torch.as_tensor(old_norm.normalize_obs(raw[None])))
            v_new = new.policy.predict_values(torch.as_tensor(venv.normalize_obs(full)))
        np.testing.assert_allclose(v_new.numpy(), v_old.numpy(), atol=1e-5)
    # The training script takes the same path.
    train.main(
        ["--env-kwarg", "terrain.kind=rough", "--env-kwarg", "perception=true"]
        + ["--init-from", str(POLICY), "--timesteps", "8", "--n-envs", "1"]
        + ["--set", "n_steps=8", "--set", "batch_size=8", "--set", "n_epochs=1"]
        + ["--name", "widened", "--runs-dir", str(tmp_path), "--eval-freq", "1000000000"]
        + ["--no-progress"]
    )
    _, trained, norm = episodes.load_run(tmp_path / "widened")
    assert transfer.obs_dim(norm) == 145
    assert trained.policy.mlp_extractor.policy_net[0].weight.shape == (128, 145)


def test_the_terrain_curriculum_moves_levels_by_the_episodes_outcome(tmp_path):
    """curriculum.TerrainCurriculum on a fake training loop: crossing the board moves an
    environment up, falling before its middle moves it down, anything else keeps it; the
    levels reach the environments and survive a resume."""
    import curriculum

    class FakeVenv:
        num_envs = 3

        def __init__(self):
            self.set = {}

        def env_method(self, name, value, indices):
            assert name == "set_terrain_difficulty"
            self.set[indices[0]] = value

    def model(venv):
        return type("Model", (), {"get_env": lambda self: venv, "num_timesteps": 0})()

    venv = FakeVenv()
    cb = curriculum.TerrainCurriculum(tmp_path, 0.2, 0.1, 0.3, resume=False)
    cb.init_callback(model(venv))
    cb._on_training_start()
    assert venv.set == {0: 0.2, 1: 0.2, 2: 0.2}
    crossed = {"x_position": 1.6, "TimeLimit.truncated": True}
    fell_early = {"x_position": 0.5, "TimeLimit.truncated": False}
    slow = {"x_position": 1.0, "TimeLimit.truncated": True}
    for _ in range(2):  # twice: the second crossing is capped at MAX
        cb.locals = {"dones": [True, True, True], "infos": [crossed, fell_early, slow]}
        cb._on_step()
    assert np.allclose(cb.levels, [0.3, 0.0, 0.2]) and venv.set[0] == pytest.approx(0.3)
    cb.locals = {"dones": [False, True, False], "infos": [crossed, crossed, fell_early]}
    cb._on_step()
    assert np.allclose(cb.levels, [0.3, 0.1, 0.2])
    cb._on_rollout_end()
    again = curriculum.TerrainCurriculum(tmp_path, 0.2, 0.1, 0.3, resume=True)
    again.init_callback(model(FakeVenv()))
    again._on_training_start()
    assert np.allclose(again.levels, [0.3, 0.1, 0.2])
    assert (tmp_path / "curriculum.csv").read_text().count("\n") == 2
    with pytest.raises(ValueError):
        curriculum.parse("0.5:0.1:0.2")
    # With promote_x, walking past it without a fall moves up too; a fall past it does not.
    walker = curriculum.TerrainCurriculum(tmp_path, 0.2, 0.1, 0.3, resume=False, promote_x=0.9)
    walker.init_callback(model(FakeVenv()))
    walker._on_training_start()
    fell_late = {"x_position": 1.2, "TimeLimit.truncated": False}
    walker.locals = {"dones": [True, True, True], "infos": [slow, fell_late, fell_early]}
    walker._on_step()
    assert np.allclose(walker.levels, [0.3, 0.2, 0.1])


def test_sb3_env_method_sets_each_environments_difficulty():
    from littledog.sb3 import SB3CrawlVecEnv

    venv = SB3CrawlVecEnv("littledog/Crawl-v0", num_envs=2, seed=0, terrain="steps")
    venv.env_method("set_terrain_difficulty", 1.0, indices=[1])
    assert venv._venv.terrain_difficulties() == [0.4, 1.0]
    with pytest.raises(AttributeError):
        venv.env_method("reset")


def test_gait_search_sets_version_1_paths_on_a_preset():
    """On a version 1 environment the search's keys are paths (a version 0 keyword maps to
    its path), set on the preset the configuration names, field by field; on version 0 they
    stay flat keywords."""
    from research import search_gait  # training/research/search_gait.py

    from littledog import gaits
    from littledog.config import Gait

    kwargs, env = {"controller": "hybrid", "gait": "timed"}, "littledog/Crawl-v1"
    space = {"swing_stride": (0.0, 1.0), "gait.reach[0]": (0.0, 1.0)}
    assert search_gait.current_values(kwargs, space, env) == {
        "swing_stride": 0.1,
        "gait.reach[0]": 0.06,
    }
    out = search_gait.with_values(kwargs, {"swing_stride": 0.12, "swing_reach[0]": 0.07}, env)
    assert Gait.build(out["gait"]) == gaits.TIMED.replace(
        swing={"stride": 0.12}, reach=(0.07, 0.04)
    )
    assert kwargs["gait"] == "timed"  # a copy
    flat = search_gait.with_values(
        {"swing_stride": 0.1}, {"swing_stride": 0.12}, "littledog/Crawl-v0"
    )
    assert flat == {"swing_stride": 0.12}


def test_gait_search_starts_from_the_config_and_its_best_replays(tmp_path, timed_reference):
    """``search_gait.py`` plays the configuration as it is first, then options drawn within
    the space's ranges, scores each trial by its speed less the fall cost per fall, writes
    the best trial's configuration so that ``evaluate.py`` plays the same episodes again, and
    gives the same trials on the same arguments; a range upside down or an option the
    environment does not have exits with status 2."""
    from research import search_gait  # training/research/search_gait.py

    space = ["--space", "swing_stride=0.08:0.14", "--space", "swing_reach[0]=0.05:0.08"]
    common = [str(timed_reference), "--trials", "4", "--episodes", "2", "--max-seconds", "3"]
    common += ["--env-kwarg", "terrain=flat", *space]
    tables = []
    for name in ("a", "b"):
        assert search_gait.main([*common, "--out", str(tmp_path / name)]) == 0
        tables.append((tmp_path / name / "trials.csv").read_text())
    assert tables[0] == tables[1]
    with (tmp_path / "a" / "trials.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 4
    assert float(rows[0]["swing_stride"]) == 0.1 and float(rows[0]["swing_reach[0]"]) == 0.06
    for r in rows[1:]:
        assert 0.08 <= float(r["swing_stride"]) <= 0.14
        assert 0.05 <= float(r["swing_reach[0]"]) <= 0.08
    for r in rows:
        expected = float(r["speed_cm_s"]) - search_gait.FALL_COST_CM_S * int(r["falls"])
        assert float(r["score"]) == pytest.approx(expected, abs=1e-3)
    assert len({r["swing_stride"] for r in rows}) == 4
    best = max(rows, key=lambda r: float(r["score"]))
    out = tmp_path / "replay"
    replay = [str(tmp_path / "a" / "best"), "--zero-actions", "--episodes", "2", "--seed", "1000"]
    assert evaluate.main([*replay, "--max-seconds", "3", "--no-gif", "--out", str(out)]) == 0
    m = json.loads((out / "metrics.json").read_text())
    assert m["env_kwargs"]["swing_reach"][0] == pytest.approx(float(best["swing_reach[0]"]))
    assert m["mean_forward_speed_cm_s"] == pytest.approx(float(best["speed_cm_s"]), abs=1e-4)
    assert m["falls"] == int(best["falls"])
    for bad in ("swing_stride=0.14:0.08", "no_such_option=0:1"):
        with pytest.raises(SystemExit) as e:
            search_gait.main([*common[:-4], "--space", bad, "--out", str(tmp_path / "bad")])
        assert e.value.code == 2


def test_crawl_goal_names_each_row_a_crawl_fails():
    """``crawl_goal.failures``: none for figures that meet every row; each figure moved just
    past its threshold fails exactly its row, falls counted per 100 episodes."""
    import crawl_goal

    good = {
        "episodes": 100,
        "falls": 1,
        "mean_forward_speed_cm_s": 11.3,
        "swing_clearance_m": 0.021,
        "grounded_swing": 0.04,
        "stance_slip_per_m": 0.049,
        "duty_factor": 0.76,
        "com_outside_support_share": 0.0,
    }
    assert crawl_goal.failures(good) == []
    bad = {
        "mean_forward_speed_cm_s": 11.19,
        "swing_clearance_m": 0.0199,
        "grounded_swing": 0.051,
        "stance_slip_per_m": 0.0501,
        "duty_factor": 0.749,
        "com_outside_support_share": 0.011,
    }
    for key, value in bad.items():
        failed = crawl_goal.failures({**good, key: value})
        assert len(failed) == 1 and failed[0].startswith(key), (key, failed)
    assert crawl_goal.failures({**good, "falls": 2})[0].startswith("falls_per_100")
    # One fall in 20 episodes is five in 100.
    assert crawl_goal.failures({**good, "episodes": 20})[0].startswith("falls_per_100")


def test_crawl_goal_reads_checkpoints_in_step_order_and_their_wall_time(tmp_path):
    """Checkpoints sorted by their step counts (not their names' text), the final model at
    the run's step count, and the wall time of a step count from the episode log: the end of
    the first episode that reached it."""
    import crawl_goal

    (tmp_path / "checkpoints").mkdir()
    for steps in (900_000, 100_000, 1_000_000):
        (tmp_path / "checkpoints" / f"rl_model_{steps}_steps.zip").write_bytes(b"")
    (tmp_path / "model.zip").write_bytes(b"")
    (tmp_path / "summary.json").write_text(json.dumps({"timesteps": 1_001_472}))
    rows = "\n".join(f"1.0,2000,{10.0 * (k + 1)}" for k in range(600))
    (tmp_path / "monitor.csv").write_text('#{"t_start": 0}\nr,l,t\n' + rows + "\n")
    found = crawl_goal.checkpoints(tmp_path)
    assert [s for s, _, _ in found] == [100_000, 900_000, 1_000_000, 1_001_472]
    assert found[-1][1] == tmp_path / "model.zip"
    # 100 000 steps are reached at the end of the 50th episode of 2000 steps.
    assert crawl_goal.wall_seconds_at(tmp_path, 100_000) == 500.0
    assert crawl_goal.wall_seconds_at(tmp_path, 100_001) == 510.0
    assert crawl_goal.wall_seconds_at(tmp_path, 2_000_000) is None
    # Past the last finished episode: the run's training time.
    (tmp_path / "wall_s.txt").write_text("6012.5")
    assert crawl_goal.wall_seconds_at(tmp_path, 1_200_001) == 6012.5


def test_crawl_goal_table_reports_each_run_and_the_median_time(tmp_path, capsys):
    """``crawl_goal.py --table``: one row per run with its seed, the first checkpoint that met
    the goal, its wall time and figures, the failures before it; a run that never met it says
    so; the median is over the runs that met it."""
    import crawl_goal

    good = {
        "episodes": 100, "falls": 0, "mean_forward_speed_cm_s": 11.3, "swing_clearance_m": 0.023,
        "grounded_swing": 0.04, "stance_slip_per_m": 0.01, "duty_factor": 0.8,
        "com_outside_support_share": 0.0,
    }  # fmt: skip
    runs = []
    for seed, first in [(0, 600_000), (1, 800_000), (2, 400_000), (3, None)]:
        run = tmp_path / f"run-{seed}"
        run.mkdir()
        (run / "config.yml").write_text(f"seed: {seed}\n")
        (run / "summary.json").write_text(json.dumps({"wall_s": 700.0 + seed}))
        checkpoints = [{"steps": 200_000, "wall_s": 100.0, "failed": ["speed 10.1 < 11.2"]}]
        report = {"checkpoints": checkpoints}
        if first:
            checkpoints.append({"steps": first, "wall_s": first / 1000, "failed": [], **good})
            report["first_met"] = {"steps": first, "wall_s": first / 1000}
        (run / "crawl_goal.json").write_text(json.dumps(report))
        runs.append(str(run))
    assert crawl_goal.main([*runs, "--table"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[2].startswith("| 0 | 700 s | 600 k | 600 s | 0, 11.30, 2.3, 4.0, 0.010, 0.800, 0.00")
    assert out[2].endswith("| 200 k: speed 10.1 < 11.2 |")
    assert out[5].startswith("| 3 | 703 s | none by 200 k |")
    assert out[-1] == "3 of 4 runs met the goal; median time to it 600 s."


def test_paired_episodes_pairs_by_seed_and_tests_the_differences():
    """Seeds in any order are paired; a policy faster on every seed by 1 cm/s gives Wilcoxon's
    smallest p for 12 pairs (2 / 2¹²: every sign the same), and different seed sets are an
    error."""
    from research import paired_episodes

    def evaluation(speeds, falls=()):
        return {
            "per_episode": [
                {"seed": s, "forward_speed_cm_s": v, "fell": s in falls} for s, v in speeds.items()
            ]
        }

    base = {s: 10.0 + 0.1 * s for s in range(12)}
    faster = {s: v + 1.0 + 0.01 * s for s, v in reversed(base.items())}
    r = paired_episodes.compare(evaluation(faster), evaluation(base, falls={3}))
    assert r["episodes"] == 12 and r["a_faster_share"] == 1.0
    assert r["wilcoxon_p"] == pytest.approx(2 / 2**12)
    assert (r["falls_a"], r["falls_b"]) == (0, 1) and r["fisher_p"] == 1.0
    # Better: standing and faster, or standing where the other fell, even if slower there.
    slower_where_b_fell = {**faster, 3: 0.5}
    r = paired_episodes.compare(evaluation(slower_where_b_fell), evaluation(base, falls={3}))
    assert r["a_faster_share"] == 11 / 12 and r["a_better_share"] == 1.0
    r = paired_episodes.compare(evaluation(faster, falls={5}), evaluation(base))
    assert r["a_better_share"] == 11 / 12
    with pytest.raises(SystemExit):
        paired_episodes.compare(evaluation({0: 1.0}), evaluation({1: 1.0}))


def test_learner_throughput_measures_both_rates_with_the_overrides(capsys):
    """research/learner_throughput.py on a tiny budget with train.py's overrides: both rates
    printed and positive, PPO no faster than the batch it steps (it adds the learner)."""
    from research import learner_throughput

    argv = [
        "--repeats", "1", "--batch-steps", "50", "--train-steps", "512",
        "--n-envs", "2", "--set", "n_steps=256", "--set", "batch_size=128",
    ]  # fmt: skip
    assert learner_throughput.main(argv) == 0
    out = capsys.readouterr().out.strip().splitlines()
    batch, ppo = (float(v) for v in re.findall(r"batch (\d+), PPO (\d+)", out[-1])[0])
    assert batch > 0 and 0 < ppo < batch
    # The split of PPO's time: each part positive, together within its whole time per step.
    parts = re.findall(r"batch step (\d+), rest of rollout (\d+), updates (\d+)", out[0])[0]
    parts = [float(v) for v in parts]
    assert all(v > 0 for v in parts) and sum(parts) <= 1e6 / ppo + 3  # rounding
