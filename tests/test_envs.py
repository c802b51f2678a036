"""The Gymnasium environments: checkers, determinism, vector = singles, bad input, pickling,
rendering, and long random runs. The checks that take no arguments run on every registered id;
those that configure an environment use version 0's flat keywords (``littledog.envs_v0``;
``tests/test_config.py`` shows version 1 steps the same configuration alike)."""

import pickle
import re
import warnings
from pathlib import Path

import cloudpickle
import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from gymnasium.vector import AutoresetMode

import littledog  # registers the environments
from crawl_configs import CRAWLS
from littledog.envs_v0 import CrawlEnv, CrawlVectorEnv, JointCrawlEnv

#: Every registered id (the tests below with flat keywords are version 0's classes).
IDS = list(littledog._registration.ENV_IDS)


def random_actions(env, n, seed=0):
    rng = np.random.default_rng(seed)
    return rng.uniform(-1, 1, (n, env.action_space.shape[-1]))


@pytest.mark.parametrize("env_id", IDS)
def test_gymnasium_check_env_passes_without_warnings(env_id):
    env = gym.make(env_id, render_mode="rgb_array", width=64, height=48).unwrapped
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env, skip_render_check=False)


@pytest.mark.parametrize("cls", [CrawlEnv, JointCrawlEnv])
def test_sb3_check_env_passes_without_warnings(cls):
    from stable_baselines3.common.env_checker import check_env as sb3_check

    env = cls()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sb3_check(env, warn=True)


def test_make_from_a_fresh_interpreter_string():
    env = gym.make("littledog:littledog/Crawl-v0")
    assert env.spec.max_episode_steps == 2000
    obs, info = env.reset(seed=1)
    assert obs.shape == (60,) and obs.dtype == np.float32
    assert {"swing_leg", "stability_margin", "x_position"} <= set(info)


def test_info_holds_the_documented_entries_and_agrees_with_the_observation():
    env = CrawlEnv()
    obs, info = env.reset(seed=4)
    keys_after_reset = set(info)
    history = []
    for k in range(40):
        obs, _, _, _, info = env.step(np.full(6, 0.3))
        assert set(info) == keys_after_reset | {
            "reward_forward",
            "reward_survive",
            "reward_ctrl",
            "reward_tilt",
            "reward_stability",
            "reward_slip",
            "reward_swing_contact",
            "reward_action_rate",
            "reward_clearance",
            "reward_stance_off",
            "reward_contact_change",
        }
        assert info["com_position"].shape == (3,) and info["com_position"].dtype == np.float64
        assert info["feet"].shape == (4, 3) and info["feet"].dtype == np.float64
        assert info["contacts"].shape == (4,) and info["contacts"].dtype == bool
        assert info["com_position"][0] == info["x_position"]
        # The observation's feet relative to the COM, in the heading frame (the world turned
        # by the body's yaw, from the observed quaternion), match the world positions in info.
        w, x, y, z = obs[1:5].astype(np.float64)
        yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
        c, s = np.cos(yaw), np.sin(yaw)
        d = info["feet"] - info["com_position"]
        rel = np.column_stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1], d[:, 2]])
        np.testing.assert_allclose(obs[35:47], rel.ravel(), atol=1e-5)
        np.testing.assert_array_equal(obs[47:51], info["contacts"].astype(np.float32))
        history.append({k: np.copy(v) for k, v in info.items() if isinstance(v, np.ndarray)})
        history[-1]["live"] = info
    # Every step's arrays are its own: later steps did not write into earlier ones.
    for h in history:
        for key in ("com_position", "feet", "contacts"):
            np.testing.assert_array_equal(h["live"][key], h[key])
    assert history[0]["live"]["feet"] is not history[1]["live"]["feet"]


def test_fall_cause_names_the_criterion_the_state_fails():
    """``info["fall_cause"]`` is "" on every step that goes on (whose observed tilt and height
    must then pass), and on the step that ends an episode the first criterion the state fails
    in the documented order: "contact" (the body or a knee on the ground, which the
    observation does not show), else the tilt (from the observed quaternion) above 0.7 rad,
    else the body (observation 0) below 7 cm. Full-speed COM pushes topple the robot."""
    causes = []
    for seed, push in enumerate([[1, 1, 0], [-1, -1, -1], [1, -1, 1], [0, 1, -1]]):
        env = CrawlEnv()
        obs, info = env.reset(seed=seed)
        assert info["fall_cause"] == ""
        for _ in range(600):
            obs, _, term, _, info = env.step(np.array(push + [0, 0, 0], dtype=float))
            w, x, y, z = obs[1:5].astype(np.float64)
            tilt = np.arccos(np.clip(1 - 2 * (x * x + y * y), -1, 1))
            low = obs[0] < 0.07
            if not term:
                assert info["fall_cause"] == "" and tilt <= 0.7 + 1e-6 and not low
                continue
            cause = info["fall_cause"]
            if cause == "tilt":
                assert tilt > 0.7 - 1e-6
            elif cause == "height":
                assert low and tilt <= 0.7 + 1e-6
            else:
                assert cause == "contact", cause
            causes.append(cause)
            break
    assert len(causes) >= 3, causes


@pytest.mark.parametrize("env_id", IDS)
def test_same_seed_same_actions_same_run(env_id):
    a, b = gym.make(env_id), gym.make(env_id)
    actions = random_actions(a, 1000, seed=3)
    runs = []
    for env in (a, b):
        obs, _ = env.reset(seed=42)
        trace = [obs]
        for act in actions:
            obs, r, term, trunc, info = env.step(act)
            trace.append((obs, r, term, trunc))
            if term or trunc:
                obs, _ = env.reset()
                trace.append(obs)
        runs.append(trace)
    assert len(runs[0]) == len(runs[1])
    for x, y in zip(runs[0], runs[1], strict=True):
        if isinstance(x, tuple):
            np.testing.assert_array_equal(x[0], y[0])
            assert x[1:] == y[1:]
        else:
            np.testing.assert_array_equal(x, y)


def test_reward_terms_add_up_exactly():
    env = gym.make("littledog/Crawl-v0")
    env.reset(seed=0)
    for act in random_actions(env, 50):
        _, r, term, trunc, info = env.step(act)
        terms = [
            "reward_forward",
            "reward_survive",
            "reward_ctrl",
            "reward_tilt",
            "reward_stability",
            "reward_slip",
            "reward_swing_contact",
            "reward_action_rate",
            "reward_clearance",
            "reward_stance_off",
            "reward_contact_change",
        ]
        total = 0.0
        for k in terms:
            total += info[k]
        assert r == total
        if term:
            break


def test_forward_reward_is_the_com_velocity_capped():
    """The forward term recomputed from the COM positions in ``info`` (an independent
    computation): w · min(Δx/Δt, cap); a forward push makes the cap bind."""
    w, cap, dt = 10.0, 0.15, 0.01
    env = CrawlEnv(forward_reward_weight=w, forward_speed_cap=cap)
    _, info = env.reset(seed=0)
    x, capped = info["x_position"], 0
    for k in range(80):
        if k == 10:
            env.push([1.0, 0.0, 0.0])  # N·s: about 0.36 m/s for the 2.75 kg robot
        _, _, term, _, info = env.step(np.zeros(6))
        v = (info["x_position"] - x) / dt
        assert info["reward_forward"] == pytest.approx(w * min(v, cap), rel=1e-9, abs=1e-12)
        capped += v > cap
        x = info["x_position"]
        if term:
            break
    assert capped > 0


def test_slip_cost_is_the_grounded_feet_slip_speed():
    """The slip term recomputed from the slips and contacts in ``info``: −w · Σ slip / Δt
    over the feet on the ground before and after the step; it is off (exactly 0) by default
    and costs something on a crawl whose feet slide. ``tests/foot_slip.rs`` checks the slip
    itself against rolling and sliding feet."""
    w, dt = 0.3, 0.01
    env = CrawlEnv(slip_cost_weight=w)
    _, info = env.reset(seed=0)
    rng = np.random.default_rng(1)
    costs = []
    for _ in range(200):
        contacts = info["contacts"].copy()
        _, _, term, _, info = env.step(rng.uniform(-1, 1, 6))
        on = contacts & info["contacts"]
        speed = info["foot_slip"][on].sum() / dt
        assert info["reward_slip"] == pytest.approx(-w * speed, rel=1e-9, abs=1e-12)
        costs.append(info["reward_slip"])
        if term:
            break
    assert min(costs) < 0


def test_swing_contact_cost_charges_a_grounded_swing_foot():
    """−w exactly in the steps after which the gait still swings a foot that is on the
    ground (read from ``info``), 0 otherwise; off by default."""
    w = 0.7
    env = CrawlEnv(swing_contact_cost_weight=w)
    env.reset(seed=0)
    rng = np.random.default_rng(2)
    charged = 0
    for _ in range(300):
        _, _, term, _, info = env.step(rng.uniform(-1, 1, 6))
        leg = ["FL", "FR", "HL", "HR"].index(info["swing_leg"])
        grounded = info["swinging"] and info["contacts"][leg]
        assert info["reward_swing_contact"] == (-w if grounded else 0.0)
        charged += grounded
        if term:
            break
    assert charged > 0


def test_the_rough_ground_costs_are_off_by_default():
    """Without their weights the slip and grounded-swing terms are exactly 0, also in the
    steps where a foot slides or a swing foot is on the ground."""
    env = CrawlEnv()
    env.reset(seed=0)
    rng = np.random.default_rng(2)
    for _ in range(100):
        _, _, term, _, info = env.step(rng.uniform(-1, 1, 6))
        assert info["reward_slip"] == 0.0 and info["reward_swing_contact"] == 0.0
        assert info["reward_action_rate"] == 0.0
        assert info["reward_clearance"] == 0.0 and info["reward_stance_off"] == 0.0
        assert info["reward_contact_change"] == 0.0
        if term:
            break


def test_clearance_and_stance_off_costs_recomputed_from_info():
    """The clearance cost is −w × max(0, target − the swing foot's lowest point above the
    ground) in the steps after which a foot swings, 0 otherwise, from ``info["feet"]`` and
    the foot's radius; the stance-off cost −w per foot of the gait's stance (all four in a
    shift) without contact; the contact-change cost −w per foot whose contact flag changed.
    All three charge something on a reference crawl that lifts its feet
    (episodes on the flat ground, where the ground is at z = 0)."""
    from littledog.envs import CrawlEnv as CrawlEnvV1

    wc, target, ws, wx = 3.0, 0.04, 0.25, 0.125
    reward = {"clearance_cost_weight": wc, "clearance_target": target}
    reward |= {"stance_off_cost_weight": ws, "contact_change_cost_weight": wx}
    env = CrawlEnvV1(gait="timed", reward=reward)
    _, info = env.reset(seed=3)
    r = littledog.Robot().foot_radius
    legs = ["FL", "FR", "HL", "HR"]
    rng = np.random.default_rng(4)
    charged = [0, 0, 0]
    for _ in range(400):
        contacts = info["contacts"].copy()
        _, _, term, _, info = env.step(rng.uniform(-0.3, 0.3, 6))
        swing = legs.index(info["swing_leg"]) if info["swinging"] else None
        want = 0.0
        if swing is not None:
            want = -wc * max(0.0, target - (info["feet"][swing][2] - r))
        assert info["reward_clearance"] == pytest.approx(want, rel=1e-9, abs=1e-12)
        off = sum(1 for i in range(4) if i != swing and not info["contacts"][i])
        assert info["reward_stance_off"] == -ws * off
        changed = int((contacts != info["contacts"]).sum())
        assert info["reward_contact_change"] == -wx * changed
        charged[0] += want < 0
        charged[1] += off > 0
        charged[2] += changed > 0
        if term:
            break
    assert min(charged) > 0, charged


def test_action_rate_cost_charges_the_change_of_the_clipped_action():
    """−w × the mean squared change of the clipped action from the step before (zero before
    the first step), recomputed from the actions given; a reset starts from zero again."""
    w = 0.4
    env = CrawlEnv(action_rate_cost_weight=w)
    rng = np.random.default_rng(5)
    for episode in range(2):
        env.reset(seed=episode)
        previous = np.zeros(6)
        for _ in range(30):
            action = rng.uniform(-1.5, 1.5, 6)  # some entries beyond the box, clipped
            _, _, term, _, info = env.step(action)
            clipped = np.clip(action, -1, 1)
            want = -w * np.mean((clipped - previous) ** 2)
            assert info["reward_action_rate"] == pytest.approx(want, rel=1e-12, abs=1e-15)
            previous = clipped
            if term:
                break


def test_swing_lift_off_raises_the_foot_against_the_action():
    """With ``swing_lift_height`` the swing foot leaves the ground in the swing's first 0.1 s
    although the action pushes it down; without it the same actions keep it on the ground."""

    def height_after_lift_off(**kwargs) -> float:
        env = CrawlEnv(**kwargs)
        _, info = env.reset(seed=3)
        swing_steps = 0
        while swing_steps < 10:  # 0.1 s of the first swing
            # COM still, swing foot forward and pushed down as far as the action allows.
            _, _, term, _, info = env.step(np.array([0, 0, 0, 0.3, 0, -1.0]))
            assert not term
            swing_steps += info["swinging"]
        leg = ["FL", "FR", "HL", "HR"].index(info["swing_leg"])
        return info["feet"][leg][2] - littledog.Robot().foot_radius

    # The servos lag their targets, so the foot reaches about half the lift-off height.
    assert height_after_lift_off(swing_lift_height=0.04) > 0.015
    assert height_after_lift_off() < 0.003


def test_touch_down_search_lowers_a_hovering_swing_foot_onto_the_ground():
    """A policy that shifts the COM into the coming triangle, lifts the swing foot and then
    leaves it where it is: without ``swing_touchdown_speed`` its swing ends at the 0.8 s
    timeout with the foot still about 3 cm up (its height from ``info["feet"]`` over the
    flat ground z = 0); with a search at 0.2 m/s the swing goes on past 0.8 s and ends within
    the search's 0.4 s with the foot on the ground, having come down from its highest point
    at about the search speed."""
    radius = littledog.Robot().foot_radius

    def first_swing(**kwargs):
        env = CrawlEnv(swing_lift_height=0.04, swing_lift_margin=0.02, **kwargs)
        _, info = env.reset(seed=3)
        while not info["swinging"]:
            # COM forward and left, away from HR, the first swing foot.
            _, _, term, _, info = env.step(np.array([0.4, 0.6, 0, 0, 0, 0]))
        leg = ["FL", "FR", "HL", "HR"].index(info["swing_leg"])
        heights = []
        while info["swinging"]:
            _, _, term, _, info = env.step(np.zeros(6))
            assert not term
            heights.append(info["feet"][leg][2] - radius)
        return len(heights) * env.unwrapped.dt, np.array(heights)

    t_off, h_off = first_swing()
    assert t_off == pytest.approx(0.8)
    assert h_off[-1] > 0.02
    t_on, h_on = first_swing(swing_touchdown_speed=0.2)
    assert 0.8 < t_on <= 0.8 + 0.4 + 1e-9
    assert h_on[-1] < 0.003
    # Until the timeout the two swings are the same; in the search the foot comes down.
    np.testing.assert_array_equal(h_on[:80], h_off)
    top = 80 + int(np.argmax(h_on[80:]))
    speed = (h_on[top] - h_on[-1]) / ((len(h_on) - 1 - top) * 0.01)
    assert 0.1 < speed < 0.3, speed


def test_com_velocity_scale_sets_the_com_speed_of_a_full_action():
    """A full sideways COM action moves the COM at about the scale given (measured from
    ``info["com_position"]`` over a four-foot phase held by the lift-off gate)."""

    def lateral_speed(**kwargs):
        env = CrawlEnv(swing_lift_margin=0.1, **kwargs)
        _, info = env.reset(seed=0)
        y0 = info["com_position"][1]
        for _ in range(20):
            _, _, term, _, info = env.step(np.array([0, 1.0, 0, 0, 0, 0]))
            assert not term and not info["swinging"]
        return (info["com_position"][1] - y0) / (20 * env.unwrapped.dt)

    slow, fast = lateral_speed(), lateral_speed(com_velocity_scale=(0.15, 0.2, 0.05))
    assert slow == pytest.approx(0.10, rel=0.3)
    assert fast == pytest.approx(0.20, rel=0.3)


def test_swing_velocity_scale_sets_the_swing_speed_of_a_full_action():
    """A full forward swing action moves the swing foot at the scale given, give or take the
    body's own sway: measured from ``info["feet"]`` over the first 0.1 s of the first swing,
    the foot's forward speeds at scales 0.2 and 0.4 m/s differ by about 0.2 m/s."""

    def forward_speed(**kwargs):
        env = CrawlEnv(swing_lift_height=0.02, **kwargs)
        _, info = env.reset(seed=0)
        while not info["swinging"]:
            _, _, _, _, info = env.step(np.zeros(6))
        x0 = info["feet"][3][0]
        for _ in range(10):
            _, _, term, _, info = env.step(np.array([0, 0, 0, 1.0, 0, 0]))
            assert not term and info["swing_leg"] == "HR"
        return (info["feet"][3][0] - x0) / (10 * env.unwrapped.dt)

    slow = forward_speed(swing_velocity_scale=(0.2, 0.3, 0.5))
    fast = forward_speed(swing_velocity_scale=(0.4, 0.3, 0.5))
    assert fast - slow == pytest.approx(0.2, rel=0.2), (slow, fast)
    assert forward_speed() > fast + 0.2


def test_a_timed_reference_swing_lands_on_its_target_in_its_duration():
    """With ``swing_duration`` = 0.25 s (and ``swing_stride`` = 0.12, zero actions, the flat
    ground), the first swing (HR) lifts its foot about 2 cm, lands within 1.5 cm of its target
    (the nominal foothold from ``littledog.Robot`` 6 cm ahead of the COM at the swing's
    start) and touches down 0.2-0.3 s after the lift-off; with 0.4 s, 0.35-0.45 s after it."""
    robot = littledog.Robot()
    home = robot.home_pose()
    nominal = robot.foot_positions(home)[3, :2] - robot.com(home)[:2]

    def first_swing(**kwargs):
        env = CrawlEnv(swing_stride=0.12, swing_touchdown_speed=0.2, **kwargs)
        _, info = env.reset(seed=0)
        while not info["swinging"]:
            _, _, _, _, info = env.step(np.zeros(6))
        target = info["com_position"][:2] + nominal + [0.06, 0.0]
        z0, top, steps = info["feet"][3][2], 0.0, 0
        while info["swinging"]:
            _, _, term, _, info = env.step(np.zeros(6))
            assert not term
            top, steps = max(top, info["feet"][3][2]), steps + 1
        return np.linalg.norm(info["feet"][3][:2] - target), top - z0, steps * env.unwrapped.dt

    miss, lift, duration = first_swing(swing_duration=0.25)
    assert miss < 0.015 and 0.015 < lift < 0.03 and 0.2 <= duration <= 0.3, (miss, lift, duration)
    miss, lift, slower = first_swing(swing_duration=0.4)
    assert miss < 0.015 and 0.015 < lift < 0.03 and 0.35 <= slower <= 0.45, (miss, lift, slower)


def _triangle_margin(points: np.ndarray, p: np.ndarray) -> float:
    """Signed distance of p inside the triangle (positive inside), from its three edges."""
    centre = points.mean(axis=0)
    distances = []
    for a, b in ((points[0], points[1]), (points[1], points[2]), (points[2], points[0])):
        normal = np.array([b[1] - a[1], a[0] - b[0]]) / np.linalg.norm(b - a)
        if normal @ (centre - a) < 0:
            normal = -normal  # inward
        distances.append(normal @ (p - a))
    return min(distances)


def test_lift_off_gate_lifts_a_foot_only_over_a_stable_triangle():
    """With ``swing_lift_margin`` = m, every lift-off either has the COM at least m inside
    the three feet that stay down (recomputed from ``info``) or comes after the longest wait
    (0.1 s + 0.8 s); with a COM that shifts, some lift-offs pass the gate early."""
    m = 0.01
    env = CrawlEnv(swing_lift_margin=m, swing_lift_height=0.03)
    _, info = env.reset(seed=0)
    legs = ["FL", "FR", "HL", "HR"]
    rng = np.random.default_rng(4)
    shift_steps, early = 0, 0
    for _ in range(600):
        was_swinging = info["swinging"]
        _, _, term, _, info = env.step(rng.uniform(-1, 1, 6))
        if term:
            break
        if info["swinging"] and not was_swinging:
            stay = [i for i in range(4) if legs[i] != info["swing_leg"]]
            margin = _triangle_margin(info["feet"][stay, :2], info["com_position"][:2])
            assert margin >= m - 1e-9 or shift_steps >= 89, (margin, shift_steps)
            early += shift_steps < 89
            shift_steps = 0
        elif not info["swinging"]:
            shift_steps += 1
    assert early > 0


def test_lift_off_gate_without_a_wait_limit_lifts_only_over_three_grounded_feet():
    """With ``swing_lift_wait=None`` every lift-off has the COM at least m inside the three
    feet that stay down (recomputed from ``info``) and those three feet on the ground, however
    long the wait; a COM left where it stands never lifts a foot. With
    ``com_guard_next_triangle`` the guard itself brings the COM into the coming triangle, and
    with ``swing_touchdown_speed`` a foot of that triangle the sway lifted is put back down,
    so the same zero actions step through two crawl cycles in 6 s, every lift-off passing
    the gate."""
    m = 0.01
    legs = ["FL", "FR", "HL", "HR"]

    def lift_offs(actions, **kwargs):
        env = CrawlEnv(swing_lift_margin=m, swing_lift_wait=None, swing_lift_height=0.03, **kwargs)
        _, info = env.reset(seed=0)
        found = []
        for a in actions:
            was_swinging = info["swinging"]
            _, _, term, _, info = env.step(a)
            if term:
                break
            if info["swinging"] and not was_swinging:
                stay = [i for i in range(4) if legs[i] != info["swing_leg"]]
                margin = _triangle_margin(info["feet"][stay, :2], info["com_position"][:2])
                found.append((margin, bool(info["contacts"][stay].all())))
        return found

    rng = np.random.default_rng(4)
    random = lift_offs(rng.uniform(-1, 1, (600, 6)))
    assert random and all(mg >= m - 1e-9 and down for mg, down in random), random
    assert lift_offs(np.zeros((200, 6))) == []
    guard = {"com_guard_margin": m, "com_guard_next_triangle": True}
    guided = lift_offs(np.zeros((600, 6)), swing_touchdown_speed=0.2, **guard)
    assert len(guided) >= 8 and all(mg >= m - 1e-9 and down for mg, down in guided), guided
    # Without the touch-down speed, a foot the sway lifted is not put back down, and the
    # gate waits for it for good after the first swing.
    assert len(lift_offs(np.zeros((600, 6)), **guard)) == 1


def test_capture_point_gate_lifts_a_foot_only_with_the_extrapolated_com_inside():
    """With ``capture_point=True`` and the strict gate (a guard at m/2 bringing the COM into
    the coming triangle), every lift-off has the extrapolated
    COM, ξ = COM + v·√(h/g) (v: the COM's change over the last step from ``info``, h: its
    height over the flat ground), at least m inside the three feet that stay down; the same
    random actions without it lift feet with ξ nearer than m to the triangle's edge (while
    the COM itself passes the gate)."""
    m, legs, g = 0.01, ["FL", "FR", "HL", "HR"], 9.81

    def xcom_margins(**kwargs):
        env = CrawlEnv(
            swing_lift_margin=m,
            swing_lift_wait=None,
            swing_lift_height=0.03,
            swing_touchdown_speed=0.2,
            com_guard_margin=m / 2,
            com_guard_next_triangle=True,
            **kwargs,
        )
        _, info = env.reset(seed=0)
        dt = env.unwrapped.dt
        rng = np.random.default_rng(7)
        found = []
        for _ in range(1500):
            was_swinging, com0 = info["swinging"], np.array(info["com_position"])
            _, _, term, _, info = env.step(rng.uniform(-1, 1, 6))
            if term:
                break
            if info["swinging"] and not was_swinging:
                com = np.array(info["com_position"])
                xi = com[:2] + (com[:2] - com0[:2]) / dt * np.sqrt(com[2] / g)
                stay = [i for i in range(4) if legs[i] != info["swing_leg"]]
                found.append(_triangle_margin(info["feet"][stay, :2], xi))
        return found

    with_cp, without = xcom_margins(capture_point=True), xcom_margins()
    assert len(with_cp) >= 3 and min(with_cp) >= m - 1e-9, with_cp
    assert without and min(without) < m - 1e-3, without


#: A statically stable crawl's gait options: the robot stands on three feet while a test
#: moves its swing foot.
_STATIC_CRAWL = {
    "swing_lift_margin": 0.02,
    "swing_lift_wait": None,
    "com_guard_margin": 0.02,
    "com_guard_next_triangle": True,
    "swing_touchdown_speed": 0.2,
}


def _reach_offsets(swing_actions, **kwargs):
    """The first swing's swing-foot offsets from its nominal foothold (the home pose's foot
    less the home pose's COM, from ``littledog.Robot``), heading frame, m, step by step: zero
    actions until the gate lifts the first foot, then ``swing_actions`` one per step."""
    robot = littledog.Robot()
    home = robot.home_pose()
    nominal = robot.foot_positions(home)[:, :2] - robot.com(home)[:2]
    env = CrawlEnv(swing_lift_height=0.03, **_STATIC_CRAWL, **kwargs)
    obs, info = env.reset(seed=0)
    legs, out, first, k = ["FL", "FR", "HL", "HR"], [], None, 0
    while k < len(swing_actions):
        obs, _, term, _, info = env.step(swing_actions[k] if first else np.zeros(6))
        assert not term and env.unwrapped.dt * len(out) < 5.0
        if info["swinging"]:
            first, k = first or info["swing_leg"], k + 1
            if info["swing_leg"] != first:
                break
            i = legs.index(first)
            w, x, y, z = obs[1:5]
            yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
            c, s_ = np.cos(yaw), np.sin(yaw)
            d = info["feet"][i][:2] - info["com_position"][:2]
            out.append(np.array([c * d[0] + s_ * d[1], -s_ * d[0] + c * d[1]]) - nominal[i])
        elif first:
            break
    return np.array(out)


def test_swing_reach_keeps_the_swing_foot_in_its_box():
    """With ``swing_reach=(0.04, 0.02)``, a first swing (HR, the COM guarded 2 cm inside the
    other three feet) pushed at full speed forward and outward for 0.35 s, then back and
    inward, keeps its foot within the box about its nominal foothold (within 5 mm of the
    servos' lag) and reaches the box's front and back; without the box the same actions take
    the foot 2 cm beyond its front and 1 cm beyond its side."""
    reach = (0.04, 0.02)
    out_fwd = np.tile([0, 0, 0, 1.0, -1.0, 0], (35, 1))  # HR: outward is -y
    back_in = np.tile([0, 0, 0, -1.0, 1.0, 0], (35, 1))
    actions = np.concatenate([out_fwd, back_in])
    boxed = _reach_offsets(actions, swing_reach=reach)
    free = _reach_offsets(actions)
    assert len(boxed) > 50 and len(free) > 50
    limit = np.array(reach) + 0.005
    assert (np.abs(boxed) <= limit).all(), np.abs(boxed).max(axis=0)
    assert boxed[:, 0].max() > reach[0] - 0.005 and boxed[:, 0].min() < -reach[0] + 0.01
    assert np.abs(free).max(axis=0)[0] > reach[0] + 0.02, np.abs(free).max(axis=0)
    assert np.abs(free).max(axis=0)[1] > reach[1] + 0.01, np.abs(free).max(axis=0)


def test_swing_stride_makes_zero_actions_crawl_forward():
    """With ``swing_stride`` = 0.08 and the static crawl's gate and guard (1 cm), zero actions crawl
    forward without a fall (more than 10 cm in 8 s), each swing landing within 2 cm of its
    target, the nominal foothold (from ``littledog.Robot``) 4 cm ahead of where it is about
    the COM; without it the same zero actions step in place (the COM sways within 5 cm of its
    start as the guard moves it into each coming triangle)."""
    robot = littledog.Robot()
    home = robot.home_pose()
    nominal = robot.foot_positions(home)[:, :2] - robot.com(home)[:2]
    legs = ["FL", "FR", "HL", "HR"]
    margins = {"swing_lift_margin": 0.01, "com_guard_margin": 0.01}

    def crawl(**kwargs):
        env = CrawlEnv(swing_lift_height=0.05, **{**_STATIC_CRAWL, **margins}, **kwargs)
        _, info = env.reset(seed=0)
        x0, misses = info["com_position"][0], []
        for _ in range(800):
            was, leg = info["swinging"], info["swing_leg"]
            _, _, term, _, info = env.step(np.zeros(6))
            assert not term
            if was and not info["swinging"]:
                i = legs.index(leg)
                target = info["com_position"][:2] + nominal[i] + [0.04, 0.0]
                misses.append(np.linalg.norm(info["feet"][i][:2] - target))
        return info["com_position"][0] - x0, np.array(misses)

    walked, misses = crawl(swing_stride=0.08)
    assert walked > 0.1 and len(misses) >= 6 and misses.max() < 0.02, (walked, misses)
    in_place, _ = crawl()
    assert abs(in_place) < 0.05, in_place


def test_com_centering_speeds_up_the_reference_crawl():
    """The reference crawl of ``CRAWLS["reference"]`` on the flat ground with zero
    actions, 10 s on two seeds: with ``com_centering`` the COM heads into each coming triangle
    instead of waiting for the guard, and the crawl goes at least 15 % further without a
    fall (about a quarter)."""

    config = dict(CRAWLS["reference"])
    for name in ("terrain", "terrain_difficulty", "foothold_search"):
        config.pop(name)

    def walked(seed, **kwargs):
        env = CrawlEnv(**config, **kwargs)
        _, info = env.reset(seed=seed)
        x0 = info["com_position"][0]
        for _ in range(1000):
            _, _, term, _, info = env.step(np.zeros(6))
            assert not term, (seed, kwargs)
        return info["com_position"][0] - x0

    for seed in (0, 1):
        plain, centred = walked(seed), walked(seed, com_centering=True)
        assert plain > 0.1 and centred > 1.15 * plain, (seed, plain, centred)


def test_com_height_holds_the_timed_reference_crawl_up_and_it_walks():
    """The reference crawl of ``CRAWLS["reference"]`` on the flat ground with the
    timed swing (``swing_duration=0.25``, ``swing_stride=0.12``, no lift-off height) and
    ``com_centering``, zero actions, 12 s: with ``com_height`` at the home pose's COM height
    above its feet (0.130 m, from ``littledog.Robot``) it walks more than 25 cm without a fall,
    its COM within 1.5 cm of that height above the stance feet's mean throughout; without it
    the COM ends more than 2 cm lower, or the body has sunk to a fall."""

    robot = littledog.Robot()
    home = robot.home_pose()
    standing = robot.com(home)[2] - robot.foot_positions(home)[:, 2].mean()
    assert standing == pytest.approx(0.130, abs=1e-3)
    config = dict(CRAWLS["reference"])
    for name in ("terrain", "terrain_difficulty", "foothold_search"):
        config.pop(name)
    config.update(swing_duration=0.25, swing_stride=0.12, swing_lift_height=0.0, com_centering=True)

    def crawl(**kwargs):
        env = CrawlEnv(**config, **kwargs)
        _, info = env.reset(seed=0)
        x0, heights = info["com_position"][0], []
        for _ in range(1200):
            _, _, term, _, info = env.step(np.zeros(6))
            if term:
                return None, heights
            down = [i for i, c in enumerate(info["contacts"]) if c]
            if len(down) >= 3 and not info["swinging"]:
                feet = np.asarray(info["feet"])[down]
                heights.append(info["com_position"][2] - feet[:, 2].mean())
        return info["com_position"][0] - x0, np.array(heights)

    walked, held = crawl(com_height=standing)
    assert walked is not None and walked > 0.25, walked
    assert np.abs(held[50:] - standing).max() < 0.015, np.abs(held[50:] - standing).max()
    walked, sagged = crawl()
    assert walked is None or sagged[-1] < standing - 0.02, (walked, sagged[-1])


def test_stance_placing_puts_stance_feet_without_a_contact_back_down():
    """The timed reference crawl (``CRAWLS["timed-reference"]``) on the flat
    ground, zero actions, a 0.4 N·s sideways push at 0.3 s, then 1.7 s: the steps in which a
    stance foot (one the gait has on the ground) has no contact are fewer with
    ``stance_placing`` on every one of six seeds, and a quarter fewer in all (measured: 46
    against 74)."""

    config = {"env_kwargs": dict(CRAWLS["timed-reference"])}
    config = {**config["env_kwargs"], "terrain": "flat"}

    def unsupported(seed, **kwargs):
        env = CrawlEnv(**config, **kwargs)
        env.reset(seed=seed)
        count = 0
        for k in range(200):
            if k == 30:
                env.push([0.0, 0.4, 0.0])
            _, _, term, _, info = env.step(np.zeros(6))
            assert not term
            if k >= 30:
                swing = info["swing_leg"] if info["swinging"] else None
                count += sum(
                    leg != swing and not down
                    for leg, down in zip(("FL", "FR", "HL", "HR"), info["contacts"], strict=True)
                )
        return count

    held = [unsupported(seed) for seed in range(6)]
    placed = [unsupported(seed, stance_placing=True) for seed in range(6)]
    assert all(p < h for p, h in zip(placed, held, strict=True)), (placed, held)
    assert sum(placed) < 0.75 * sum(held), (placed, held)


def test_com_speed_is_a_steady_forward_push_the_forward_action_adds_to():
    """The timed reference crawl (``CRAWLS["timed-reference"]``) on the flat
    ground for 4 s: zero actions with ``com_speed=0.0375`` step exactly as the forward action
    0.25 at its scale of 0.15 m/s without it (observations equal bit for bit: the reference
    is the same command, not another controller), and carry the COM more than 3 cm farther
    than zero actions alone (measured: 17.3 cm against 10.9 cm)."""

    config = {"env_kwargs": dict(CRAWLS["timed-reference"])}
    config = {**config["env_kwargs"], "terrain": "flat", "com_velocity_scale": (0.15, 0.2, 0.05)}

    def crawl(action, **kwargs):
        env = CrawlEnv(**config, **kwargs)
        env.reset(seed=2)
        observations = []
        for _ in range(400):
            obs, _, term, _, info = env.step(np.asarray(action, dtype=float))
            assert not term
            observations.append(obs)
        return np.array(observations), info["x_position"]

    referenced, x_referenced = crawl([0.0] * 6, com_speed=0.0375)
    pushed, _ = crawl([0.25, 0.0, 0.0, 0.0, 0.0, 0.0])
    _, x_zero = crawl([0.0] * 6)
    assert np.array_equal(referenced, pushed)
    assert x_referenced > x_zero + 0.03, (x_referenced, x_zero)


def test_swing_touchdown_force_ends_a_swing_only_once_its_foot_bears_that_load():
    """The timed reference crawl (``CRAWLS["timed-reference"]``) on the flat
    ground, zero actions: with ``swing_touchdown_force`` = 30 N, more than the robot's weight
    (27 N) puts on one foot standing, the first swing never touches down (the gait counts no
    step while the swing presses the foot on, until the robot falls), where without it every
    swing ends within 0.45 s; with 5 N the crawl goes on, and each of its first four swings
    lasts at least as long as at the first contact (a load comes no earlier than a touch)."""

    config = {"env_kwargs": dict(CRAWLS["timed-reference"])}
    config = {**config["env_kwargs"], "terrain": "flat"}

    def swings(**kwargs):
        env = CrawlEnv(**config, **kwargs)
        env.reset(seed=3)
        lengths, start, before, steps = [], None, False, 0
        for _ in range(400):
            _, _, term, _, info = env.step(np.zeros(6))
            if info["swinging"] and not before:
                start = info["time"]
            if before and not info["swinging"]:
                lengths.append(info["time"] - start)
            before, steps = info["swinging"], info["steps_taken"]
            if term:
                return lengths, steps, True
        return lengths, steps, False

    first_contact, steps, fell = swings()
    assert not fell and steps >= 6 and max(first_contact) < 0.45, first_contact
    loaded, steps, fell = swings(swing_touchdown_force=5.0)
    assert not fell and steps >= 6, (loaded, steps)
    assert all(b >= a - 1e-9 for a, b in zip(first_contact[:4], loaded[:4], strict=True))
    never, steps, fell = swings(swing_touchdown_force=30.0)
    assert never == [] and steps == 0 and fell


def test_load_compensation_keeps_the_body_level_through_the_lift_offs():
    """The searched crawl (``CRAWLS["searched"]``) on the flat ground, 5 s of zero
    actions: with ``load_compensation`` the stance legs' servos are pre-deflected by their
    loads, so the body rolls less towards each lifted corner (mean |roll| measured 0.45°
    against 0.84°) and pitches less at the hind lift-offs; both crawls step on."""
    from research.falls import roll_pitch  # training/research/falls.py

    config = {"env_kwargs": dict(CRAWLS["searched"])}
    config = {**config["env_kwargs"], "terrain": "flat"}

    def tilts(**kwargs):
        env = CrawlEnv(**config, **kwargs)
        env.reset(seed=3)
        tilt = []
        for _ in range(500):
            obs, _, term, _, info = env.step(np.zeros(6))
            assert not term
            tilt.append(np.abs(roll_pitch(obs[1:5])))
        assert info["steps_taken"] >= 8
        roll, pitch = np.array(tilt).T
        return np.mean(roll), np.max(pitch)

    roll, pitch = tilts()
    roll_lc, pitch_lc = tilts(load_compensation=True)
    assert roll_lc < 2 / 3 * roll, (roll_lc, roll)
    assert pitch_lc < 0.8 * pitch, (pitch_lc, pitch)


def test_the_searched_crawl_crosses_the_rocks_faster_than_the_timed_reference_crawl():
    """``CRAWLS["searched"]`` (``training/research/search_gait.py``'s best, selected on
    seeds 1000–1039) against the timed reference crawl with the same steady push and
    ``stance_placing``, zero actions, 10 s on the rocks at difficulty 0.4 on seeds it was not
    selected on: neither falls, and the searched one goes at least 10 % further on each
    (measured: 17–25 %; 5.8 against 5.0 cm/s over 40 episodes, docs/presets.md)."""
    searched = dict(CRAWLS["searched"])
    timed = dict(CRAWLS["timed-reference"])
    timed.update(stance_placing=True, com_speed=0.045)

    def walked(config, seed):
        env = CrawlEnv(**config)
        _, info = env.reset(seed=seed)
        x0 = info["com_position"][0]
        for _ in range(1000):
            _, _, term, _, info = env.step(np.zeros(6))
            assert not term, (seed, info["fall_cause"])
        return info["com_position"][0] - x0

    for seed in range(2000, 2004):
        base, found = walked(timed, seed), walked(searched, seed)
        assert found > 1.1 * base, (seed, base, found)


def _zero_action_walk(config, seed):
    """20 s of zero actions of ``CrawlEnv(**config)`` from ``reset(seed)``: (the COM's
    forward distance at 10 s, at 20 s or None after a fall, whether it fell)."""
    env = CrawlEnv(**config)
    _, info = env.reset(seed=seed)
    x0, at_10 = info["com_position"][0], None
    for k in range(2000):
        _, _, term, _, info = env.step(np.zeros(6))
        if k == 999:
            at_10 = info["com_position"][0] - x0
        if term:
            return at_10, None, True
    return at_10, info["com_position"][0] - x0, False


def test_the_compensated_crawl_stands_on_the_rocks_only_with_its_load_compensation():
    """``CRAWLS["compensated"]`` (``training/research/search_gait.py``'s best with
    ``load_compensation``, selected on seeds 1000–1039), zero actions, 20 s on the rocks at
    difficulty 0.4 on seeds it was not selected on: it does not fall, and it has gone at
    least 4 % further than the searched crawl by 10 s (measured: 6–15 %); the same gait
    without the compensation falls on each of them (over 40 episodes: 14 falls against 3,
    docs/presets.md)."""
    compensated = dict(CRAWLS["compensated"])
    searched = dict(CRAWLS["searched"])
    for seed in range(2003, 2006):
        far, _, fell = _zero_action_walk(compensated, seed)
        assert not fell, seed
        near, _, _ = _zero_action_walk(searched, seed)
        assert far > 1.04 * near, (seed, near, far)
        assert _zero_action_walk({**compensated, "load_compensation": False}, seed)[2], seed


def test_com_speed_waits_lets_the_compensated_crawl_out_of_a_waiting_gate():
    """``CRAWLS["compensated"]``, zero actions on the rocks at difficulty 0.4, on
    the two seeds of 2000–2019 where it fell at the lift-off gate (seeds it was not selected
    on): under the steady push the gate held a four-foot phase for over a second, the COM
    pinned against the coming triangle's front edge, and the body pitched over its front
    feet by 12 s (measured: phases of 1.1 and 2.3 s, falls at 10.5 s); with
    ``com_speed_waits`` the push pauses while the gate waits, the COM shift takes the COM in,
    and the crawl walks on for the 12 s (its longest phases 0.4 and 1.3 s)."""
    config = dict(CRAWLS["compensated"])

    def walk(seed, waits):
        """(the longest four-foot phase in s, whether it fell within 12 s)."""
        env = CrawlEnv(**config, com_speed_waits=waits)
        env.reset(seed=seed)
        longest = run = 0
        for _ in range(1200):
            _, _, term, _, info = env.step(np.zeros(6))
            run = 0 if info["swinging"] else run + 1
            longest = max(longest, run)
            if term:
                return longest * env.dt, True
        return longest * env.dt, False

    for seed in (2009, 2014):
        held, fell = walk(seed, False)
        assert fell and held > 1.0, (seed, held)
        assert not walk(seed, True)[1], seed


def test_com_speed_lead_keeps_a_pushed_crawls_com_over_its_feet():
    """``CRAWLS["compensated"]`` pushed at 6 cm/s with ``com_speed_waits``, zero
    actions on the rocks at difficulty 0.4, on two seeds where it falls (seeds 2000–2039 it
    was not selected on; it falls in 9 of those 40 episodes): the COM runs ahead of feet that
    fall behind, more than 5 cm ahead of their mean (measured 8.2 and 8.8 cm) before the body
    tips over within 12 s. With ``com_speed_lead=0.02`` the push pauses while the COM is more
    than 2 cm ahead (along the heading, here +x, measured here against the feet's mean x),
    the COM stays within 3.5 cm of them (measured 2.6 and 2.4 cm) and the crawl walks on
    (2 falls in those 40 episodes)."""
    config = {**dict(CRAWLS["compensated"]), "com_speed": 0.06}
    config["com_speed_waits"] = True

    def walk(seed, lead):
        """(the COM's largest lead over the feet's mean x after the first second, in m;
        whether it fell within 12 s)."""
        env = CrawlEnv(**config, com_speed_lead=lead)
        env.reset(seed=seed)
        most = -np.inf
        for k in range(1200):
            _, _, term, _, info = env.step(np.zeros(6))
            if k >= 100:
                ahead = info["com_position"][0] - np.mean([f[0] for f in info["feet"]])
                most = max(most, ahead)
            if term:
                return most, True
        return most, False

    for seed in (2014, 2031):
        most, fell = walk(seed, None)
        assert fell and most > 0.05, (seed, most)
        most, fell = walk(seed, 0.02)
        assert not fell and most < 0.035, (seed, most)


def test_shift_duration_sets_the_four_foot_phases_the_gate_does_not_hold():
    """``CRAWLS["compensated"]`` on the flat board, 6 s of zero actions: its
    lift-off gate opens at once at the end of every 0.1 s shift, so every four-foot phase
    after the first lasts exactly 10 control steps; with ``shift_duration=0.03`` none lasts
    less than 3 and most (the median) 3, the gate holding a few until the COM is in the
    coming triangle, and the shorter shifts leave time for more swings in the same 6 s."""
    config = {**dict(CRAWLS["compensated"]), "terrain": "flat"}

    def shifts(**kwargs):
        """(the four-foot phases' lengths in control steps, the swings begun)."""
        env = CrawlEnv(**config, **kwargs)
        env.reset(seed=0)
        lengths, run, swings, was = [], 0, 0, True
        for _ in range(600):
            _, _, term, _, info = env.step(np.zeros(6))
            assert not term
            if info["swinging"]:
                if not was:
                    lengths.append(run)
                    swings += 1
                run = 0
            else:
                run += 1
            was = info["swinging"]
        return lengths[1:], swings

    default, n_default = shifts()
    short, n_short = shifts(shift_duration=0.03)
    assert default and set(default) == {10}, default
    assert short and min(short) == 3 and np.median(short) == 3, short
    assert n_short > n_default, (n_short, n_default)


def _flat_touchdowns(kwargs, steps=600):
    """(leg index, info) at every step of a zero-action walk from seed 0 (600 steps, 6 s)
    whose gait update ended a swing; the walk must not fall."""
    env = CrawlEnv(**kwargs)
    _, info = env.reset(seed=0)
    for _ in range(steps):
        was, leg = info["swinging"], info["swing_leg"]
        _, _, term, _, info = env.step(np.zeros(6))
        assert not term
        if was and not info["swinging"]:
            yield ["FL", "FR", "HL", "HR"].index(leg), info


def test_swing_widening_lands_the_feet_wider_by_that_much():
    """``swing_widening``: the lowered crawl on the flat ground, 6 s of zero actions, with
    its footholds 1 cm wider on each side lands its swing feet (their simulated positions at
    touch-down, ``info["feet"]``, from the COM across the heading) 0.7–1.3 cm further out
    than without, on the left and on the right; both walk without a fall."""
    lowered = {**dict(CRAWLS["lowered"]), "terrain": "flat"}

    def landings(**kwargs):
        out = {"left": [], "right": []}
        for i, info in _flat_touchdowns({**lowered, **kwargs}):
            side = info["feet"][i][1] - info["com_position"][1]
            out["left" if i % 2 == 0 else "right"].append(abs(side))
        return {k: np.mean(v[2:]) for k, v in out.items()}

    narrow, wide = landings(), landings(swing_widening=0.01)
    for side in ("left", "right"):
        assert 0.007 < wide[side] - narrow[side] < 0.013, (side, narrow, wide)


def test_swing_lengthening_lands_the_front_feet_further_ahead_and_the_hind_feet_further_back():
    """``swing_lengthening``: the wide crawl on the flat ground, 6 s of zero actions, with its
    footholds 1 cm longer lands each swing foot (its simulated position at touch-down,
    ``info["feet"]``, against the mean of the four feet along the heading) 0.7–1.3 cm further
    forward for a front foot and further back for a hind one than without (the other three
    feet move as much the other way on average, so the mean stays); its width does not
    change by more than 2 mm; both walk without a fall."""
    wide = {**dict(CRAWLS["wide"]), "terrain": "flat"}

    def landings(**kwargs):
        out = {"front": [], "hind": [], "width": []}
        for i, info in _flat_touchdowns({**wide, **kwargs}):
            feet = np.asarray(info["feet"])
            out["front" if i < 2 else "hind"].append(feet[i, 0] - feet[:, 0].mean())
            out["width"].append(abs(feet[i, 1] - feet[:, 1].mean()))
        return {k: np.mean(v[2:]) for k, v in out.items()}

    short, long = landings(), landings(swing_lengthening=0.01)
    assert 0.007 < long["front"] - short["front"] < 0.013, (short, long)
    assert 0.007 < short["hind"] - long["hind"] < 0.013, (short, long)
    assert abs(long["width"] - short["width"]) < 0.002, (short, long)


def test_swing_foothold_is_the_spot_each_swing_foot_lands_on():
    """``info["swing_foothold"]`` on the rocks (the lowered crawl, zero actions, 4 s): none
    (``swing_foothold_chosen`` false, the spot zeros) after a reset, in every four-foot phase
    and on the step that lifts a foot (the search runs at the swing's first command, the next
    step); one spot for the rest of the swing, and each swing foot lands (in the simulation,
    ``info["feet"]`` at its touch-down) within 2 cm of it; the vector env reports the same
    spots. Without a search (the default, flat) there is none throughout."""
    lowered = dict(CRAWLS["lowered"])
    env = CrawlEnv(**lowered)
    _, info = env.reset(seed=21001)
    assert info["swing_foothold"].shape == (2,) and info["swing_foothold"].dtype == np.float64

    def none(info):
        return not info["swing_foothold_chosen"] and not info["swing_foothold"].any()

    assert none(info)
    trace, landed, spot, started = [info], [], None, False
    for _ in range(400):
        _, _, term, _, info = env.step(np.zeros(6))
        assert not term
        trace.append(info)
        here = info["swing_foothold"]
        if info["swinging"] and not started:
            # The step whose gait update lifts the foot: the spot is chosen at the next one.
            assert none(info)
            started = True
        elif info["swinging"]:
            assert info["swing_foothold_chosen"] and np.isfinite(here).all()
            assert spot is None or np.array_equal(spot[1], here)
            spot = (info["swing_leg"], here.copy())
        else:
            assert none(info)
            started = False
            if spot is not None:
                leg = ["FL", "FR", "HL", "HR"].index(spot[0])
                landed.append(np.linalg.norm(info["feet"][leg][:2] - spot[1]))
                spot = None
    assert len(landed) >= 6 and max(landed) < 0.02, landed
    venv = CrawlVectorEnv(num_envs=2, **lowered)
    _, vinfo = venv.reset(seed=21001)
    for k in range(200):
        if k:
            _, _, _, _, vinfo = venv.step(np.zeros((2, 6)))
        for key in ("swing_foothold", "swing_foothold_chosen"):
            np.testing.assert_array_equal(vinfo[key][0], trace[k][key], f"step {k} {key}")
    flat = CrawlEnv()
    flat.reset(seed=0)
    for _ in range(100):
        _, _, _, _, info = flat.step(np.zeros(6))
        assert none(info)


def test_com_guard_keeps_the_com_inside_the_support_polygon():
    """With ``com_guard_margin`` = 3 cm, COM commands pushing at full speed forward, back,
    sideways and diagonally for a whole four-foot phase (0.9 s: the lift-off gate waits for a
    margin it never sees) leave the COM inside the four feet (the margin stays positive; the
    servos let it overshoot the 3 cm by up to 2 cm) and the robot standing; without the
    guard each of them takes the COM out of the polygon, and two of them topple the robot."""
    pushes = [[0.6, 0, 0, 0, 0, 0], [-1, 0, 0, 0, 0, 0], [0, 1, 0, 0, 0, 0], [0.5, 0.5, 0, 0, 0, 0]]

    def least_margin(action, **kwargs):
        env = CrawlEnv(swing_lift_margin=0.1, **kwargs)
        env.reset(seed=0)
        margins, fell = [], False
        for _ in range(85):
            _, _, fell, _, info = env.step(np.array(action, dtype=float))
            assert not info["swinging"]
            margins.append(info["stability_margin"])
            if fell:
                break
        return min(margins), fell

    guarded = [least_margin(a, com_guard_margin=0.03) for a in pushes]
    free = [least_margin(a) for a in pushes]
    assert all(m > 0.005 and not fell for m, fell in guarded), guarded
    assert all(m < 0 for m, _ in free), free
    assert sum(fell for _, fell in free) >= 2, free


def _assert_info_row(single: dict, vector: dict, i: int, where: str):
    """The single environment's info equals row i of the vector env's, key by key."""
    assert set(vector) == set(single) | {f"_{k}" for k in single}, where
    for key, value in single.items():
        assert vector[f"_{key}"][i], (where, key)
        got, want = np.asarray(vector[key][i]), np.asarray(value)
        np.testing.assert_array_equal(got, want, f"{where} {key}")


def test_vector_env_equals_single_envs():
    """Observations, rewards, ends and every info entry of the vector env equal those of N
    single environments stepped with the same seeds and actions."""
    n, steps, s = 3, 400, 10
    venv = gym.make_vec("littledog/Crawl-v0", num_envs=n)
    assert isinstance(venv, CrawlVectorEnv)
    assert venv.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
    actions = np.stack([random_actions(venv, steps, seed=i) for i in range(n)], axis=1)
    vobs, vinfo = venv.reset(seed=s)
    vtrace = [(vobs, vinfo)]
    for t in range(steps):
        obs, rew, term, trunc, info = venv.step(actions[t])
        vtrace.append((obs, rew, term, trunc, info))
    for i in range(n):
        env = gym.make("littledog/Crawl-v0")
        obs, info = env.reset(seed=s + i)
        np.testing.assert_array_equal(obs, vtrace[0][0][i])
        _assert_info_row(info, vtrace[0][1], i, f"env {i} reset")
        ended = False
        for t in range(steps):
            vo, vr, vt, vu, vi = vtrace[t + 1]
            if ended:
                obs, info = env.reset()
                r, term, trunc = 0.0, False, False
                # The autoreset step reports the new episode's facts and no reward terms.
                info = {**info, **{k: 0.0 for k in littledog.envs.REWARD_TERMS}}
            else:
                obs, r, term, trunc, info = env.step(actions[t, i])
            ended = term or trunc
            np.testing.assert_array_equal(obs, vo[i], err_msg=f"env {i} step {t}")
            assert (r, term, trunc) == (vr[i], vt[i], vu[i])
            _assert_info_row(info, vi, i, f"env {i} step {t}")


def test_observation_table_is_the_cores():
    """The docstring's observation table is a copy of the Rust core's (observation.rs): the
    same index ranges with the same units, covering 0..OBS_DIM+PERCEPTION_DIM-1 once."""
    root = Path(__file__).resolve().parents[1]
    rust = (root / "rust/littledog/src/env/observation.rs").read_text()
    core = re.findall(r"^//! \| ([\d–]+) \| \d+ \| [^|]+ \|\s*([^|]*?)\s*\|$", rust, re.M)
    section = littledog.envs.CrawlEnv.__doc__.split("## Observation Space")[1].split("##")[0]
    doc = re.findall(r"^\s*\| ([\d-]+) \| [^|]+ \|\s*([^|]*?)\s*\|$", section, re.M)
    unit = lambda u: u.strip().replace("–", "")  # noqa: E731
    assert [(r.replace("–", "-"), unit(u)) for r, u in core] == [(r, unit(u)) for r, u in doc]
    covered = []
    for r, _ in doc:
        a, _, b = r.partition("-")
        covered += list(range(int(a), int(b or a) + 1))
    assert covered == list(range(littledog.envs.OBS_DIM + littledog.envs.PERCEPTION_DIM))


def test_same_step_autoreset_reports_final_observation():
    venv = CrawlVectorEnv(num_envs=2, autoreset_mode="same_step", max_episode_steps=30)
    venv.reset(seed=0)
    for _ in range(30):
        obs, _, term, trunc, infos = venv.step(np.zeros((2, 6)))
    assert trunc.all() and not term.any()
    assert infos["_final_obs"].all()
    assert not np.array_equal(infos["final_obs"][0], obs[0])


@pytest.mark.parametrize("env_id", IDS)
def test_bad_actions_raise_and_change_nothing(env_id):
    env, ref = gym.make(env_id), gym.make(env_id)
    env.reset(seed=5)
    ref.reset(seed=5)
    dim = env.action_space.shape[0]
    for act in random_actions(env, 20, seed=9):
        for bad in (
            np.zeros(dim + 1),
            np.zeros((1, dim)),
            [np.nan] * dim,
            [np.inf] + [0] * (dim - 1),
        ):
            with pytest.raises(ValueError):
                env.step(bad)
        with pytest.raises((TypeError, ValueError)):
            env.step(["a"] * dim)
        with pytest.raises((TypeError, ValueError)):
            env.step(None)
        out = env.step(list(act))  # a list of Python floats is accepted
        expected = ref.step(act)
        np.testing.assert_array_equal(out[0], expected[0])
        assert out[1:4] == expected[1:4]
        if out[2]:
            break


def test_out_of_range_actions_are_clipped():
    a, b = gym.make("littledog/Crawl-v0"), gym.make("littledog/Crawl-v0")
    a.reset(seed=1)
    b.reset(seed=1)
    big = np.array([5.0, -7.0, 0.3, 100.0, -2.0, 0.0])
    oa = a.step(big)
    ob = b.step(np.clip(big, -1, 1))
    np.testing.assert_array_equal(oa[0], ob[0])
    assert oa[1] == ob[1]


def test_step_before_reset_and_after_close():
    env = CrawlEnv()
    with pytest.raises(ValueError, match="reset"):
        env.step(np.zeros(6))
    env.reset(seed=0)
    env.close()
    with pytest.raises(RuntimeError, match="closed"):
        env.step(np.zeros(6))


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"controller": "centering"}, "controller"),
        ({"control_hz": 0.0}, "control_hz"),
        ({"control_hz": 300.0}, "control_hz"),
        ({"physics_dt": float("nan")}, "physics_dt"),
        ({"friction": -1.0}, "friction"),
        ({"reset_noise_scale": 1.0}, "reset_noise_scale"),
        ({"physics_dt": 1e-6}, "physics_dt"),
        ({"forward_reward_weight": "big"}, "forward_reward_weight"),
        ({"forward_speed_cap": 0.0}, "forward_speed_cap"),
        ({"slip_cost_weight": float("nan")}, "slip_cost_weight"),
        ({"swing_contact_cost_weight": float("inf")}, "swing_contact_cost_weight"),
        ({"action_rate_cost_weight": float("nan")}, "action_rate_cost_weight"),
        ({"swing_lift_height": 0.2}, "swing_lift_height"),
        ({"swing_lift_height": -0.01}, "swing_lift_height"),
        ({"swing_lift_margin": 0.5}, "swing_lift_margin"),
        ({"com_guard_margin": -0.01}, "com_guard_margin"),
        ({"com_guard_margin": 0.5}, "com_guard_margin"),
        ({"swing_lift_wait": -1.0}, "swing_lift_wait"),
        ({"swing_lift_wait": float("inf")}, "swing_lift_wait"),
        ({"com_guard_next_triangle": 1}, "com_guard_next_triangle"),
        ({"capture_point": 1}, "capture_point"),
        ({"swing_reach": (0.05,)}, "swing_reach"),
        ({"swing_reach": (0.05, float("nan"))}, "swing_reach"),
        ({"swing_reach": (-0.01, 0.03)}, "swing_reach"),
        ({"swing_reach": (0.05, 0.3)}, "swing_reach"),
        ({"swing_reach": "far"}, "swing_reach"),
        ({"swing_stride": -0.05}, "swing_stride"),
        ({"swing_stride": float("inf")}, "swing_stride"),
        ({"swing_stride": 0.5}, "swing_stride"),
        ({"foothold_search": 0.03}, "foothold_search"),
        ({"com_centering": 1}, "com_centering"),
        ({"foothold_search": -0.01, "swing_stride": 0.1}, "foothold_search"),
        ({"foothold_search": 0.2, "swing_stride": 0.1}, "foothold_search"),
        ({"foothold_search": float("nan"), "swing_stride": 0.1}, "foothold_search"),
        ({"swing_widening": 0.01}, "swing_widening"),
        ({"swing_widening": -0.01, "swing_stride": 0.1}, "swing_widening"),
        ({"swing_widening": 0.06, "swing_stride": 0.1}, "swing_widening"),
        ({"swing_widening": float("nan"), "swing_stride": 0.1}, "swing_widening"),
        ({"swing_lengthening": 0.01}, "swing_lengthening"),
        ({"swing_lengthening": -0.01, "swing_stride": 0.1}, "swing_lengthening"),
        ({"swing_lengthening": 0.06, "swing_stride": 0.1}, "swing_lengthening"),
        ({"swing_lengthening": float("inf"), "swing_stride": 0.1}, "swing_lengthening"),
        ({"swing_touchdown_speed": -0.1}, "swing_touchdown_speed"),
        ({"swing_touchdown_speed": float("nan")}, "swing_touchdown_speed"),
        ({"com_velocity_scale": (0.1, 0.1)}, "com_velocity_scale"),
        ({"com_velocity_scale": (0.1, -0.1, 0.0)}, "com_velocity_scale"),
        ({"com_velocity_scale": (0.1, float("inf"), 0.0)}, "com_velocity_scale"),
        ({"com_velocity_scale": 0.1}, "com_velocity_scale"),
        ({"swing_velocity_scale": (1.0, 0.3)}, "swing_velocity_scale"),
        ({"swing_velocity_scale": (1.0, -0.3, 0.5)}, "swing_velocity_scale"),
        ({"swing_velocity_scale": (1.0, 0.3, float("nan"))}, "swing_velocity_scale"),
        ({"swing_duration": 0.25}, "swing_duration"),
        ({"swing_duration": 0.05, "swing_stride": 0.1}, "swing_duration"),
        ({"swing_duration": 1.0, "swing_stride": 0.1}, "swing_duration"),
        ({"swing_duration": float("nan"), "swing_stride": 0.1}, "swing_duration"),
        ({"swing_duration": "fast", "swing_stride": 0.1}, "swing_duration"),
        ({"com_height": 0.01}, "com_height"),
        ({"com_height": 0.5}, "com_height"),
        ({"com_height": float("nan")}, "com_height"),
        ({"com_height": "high"}, "com_height"),
        ({"stance_placing": True}, "stance_placing"),
        ({"stance_placing": "yes", "swing_touchdown_speed": 0.2}, "stance_placing"),
        ({"com_speed": -0.01}, "com_speed"),
        ({"com_speed": 0.2}, "com_speed"),
        ({"com_speed": float("inf")}, "com_speed"),
        ({"com_speed": "fast"}, "com_speed"),
        ({"swing_touchdown_force": 0.0}, "swing_touchdown_force"),
        ({"swing_touchdown_force": -1.0}, "swing_touchdown_force"),
        ({"swing_touchdown_force": 31.0}, "swing_touchdown_force"),
        ({"swing_touchdown_force": float("nan")}, "swing_touchdown_force"),
        ({"swing_touchdown_force": "firm"}, "swing_touchdown_force"),
        ({"load_compensation": "yes"}, "load_compensation"),
        ({"load_compensation": 1.5}, "load_compensation"),
        ({"com_speed_waits": "yes"}, "com_speed_waits"),
        ({"com_speed_waits": True}, "com_speed_waits"),
        ({"com_speed_lead": 0.02}, "com_speed_lead"),
        ({"shift_duration": 0.0}, "shift_duration"),
        ({"shift_duration": 11.0}, "shift_duration"),
        ({"shift_duration": float("nan")}, "shift_duration"),
        ({"shift_duration": None}, "shift_duration"),
        ({"com_speed_lead": -0.01, "com_speed": 0.05}, "com_speed_lead"),
        ({"com_speed_lead": 0.2, "com_speed": 0.05}, "com_speed_lead"),
        ({"com_speed_lead": float("nan"), "com_speed": 0.05}, "com_speed_lead"),
        ({"com_speed_lead": "far", "com_speed": 0.05}, "com_speed_lead"),
        ({"solver_iterations": 0}, "solver_iterations"),
        ({"pgs_iterations": 65}, "pgs_iterations"),
        ({"pgs_iterations": 2.0}, "pgs_iterations"),
        ({"mass_matrix": "never"}, "mass_matrix"),
        ({"mass_matrix": 1}, "mass_matrix"),
        ({"render_mode": "human"}, "render_mode"),
        ({"width": 0}, "width"),
        ({"height": 5000}, "height"),
    ],
)
def test_invalid_arguments_name_the_argument(kwargs, name):
    with pytest.raises(littledog.InvalidArgument, match=name) as e:
        CrawlEnv(**kwargs)
    assert e.value.argument == name
    assert isinstance(e.value, ValueError)


def test_reset_options_and_vector_arguments():
    env = CrawlEnv()
    with pytest.raises(ValueError, match="options"):
        env.reset(seed=0, options={"noise": 1})
    with pytest.raises(ValueError, match="num_envs"):
        CrawlVectorEnv(num_envs=0)
    with pytest.raises(ValueError, match="autoreset_mode"):
        CrawlVectorEnv(num_envs=2, autoreset_mode="sometimes")
    with pytest.raises(ValueError, match="unknown argument"):
        CrawlVectorEnv(num_envs=2, bogus=1)
    venv = CrawlVectorEnv(num_envs=2)
    venv.reset(seed=0)
    with pytest.raises(ValueError, match="shape"):
        venv.step(np.zeros((3, 6)))
    with pytest.raises(ValueError, match="NaN"):
        venv.step(np.full((2, 6), np.nan))


def test_cloudpickle_round_trip_mid_episode():
    env = gym.make("littledog/Crawl-v0")
    env.reset(seed=3)
    acts = random_actions(env, 60, seed=4)
    for a in acts[:50]:
        env.step(a)
    clone = cloudpickle.loads(cloudpickle.dumps(env))
    for a in acts[50:]:
        x, y = env.step(a), clone.step(a)
        np.testing.assert_array_equal(x[0], y[0])
        assert x[1:4] == y[1:4]
    core = pickle.loads(pickle.dumps(env.unwrapped._env))
    np.testing.assert_array_equal(core.observation(), env.unwrapped._env.observation())


def _single_trajectory_obs(seed: int, steps: int) -> np.ndarray:
    """The observation of one environment reset with ``seed`` after ``steps`` zero actions."""
    env = gym.make("littledog/Crawl-v0")
    obs, _ = env.reset(seed=seed)
    for _ in range(steps):
        obs, *_ = env.step(np.zeros(6))
    return obs


def test_async_vector_env_with_default_context():
    venv = gym.vector.AsyncVectorEnv([lambda: gym.make("littledog/Crawl-v0")] * 2)
    try:
        obs, _ = venv.reset(seed=0)
        assert obs.shape == (2, 60)
        for _ in range(5):
            obs, *_ = venv.step(np.zeros((2, 6)))
        # The worker processes compute what one environment computes in this process.
        for i in range(2):
            np.testing.assert_array_equal(obs[i], _single_trajectory_obs(i, 5))
    finally:
        venv.close()


def test_render_returns_fresh_frames():
    env = gym.make("littledog/Crawl-v0", render_mode="rgb_array", width=160, height=120)
    env.reset(seed=0)
    a = env.render()
    env.step(np.zeros(6))
    b = env.render()
    assert a.shape == (120, 160, 3) and a.dtype == np.uint8
    assert not np.shares_memory(a, b)
    assert a.std() > 5
    assert env.metadata["render_fps"] == 100


def test_random_policy_long_run_keeps_its_books():
    """100,000 steps of a random policy (the fast physics settings keep this under a minute):
    at every step the reward is the sum of its terms, the simulated clock is the reset's
    settling time plus the episode's step count times dt, and an episode is truncated exactly
    at its 500th step unless it fell first. Then a shorter run at the default settings."""
    for n, steps, limit, kwargs in (
        (4, 25_000, 500, {"physics_dt": 0.005, "solver_iterations": 2}),
        (2, 2_000, 2000, {}),
    ):
        venv = CrawlVectorEnv(num_envs=n, max_episode_steps=limit, **kwargs)
        _, info = venv.reset(seed=0)
        settled = info["time"]  # the reset's settling time, before the first step
        rng = np.random.default_rng(0)
        length = np.zeros(n, dtype=int)
        restart = np.zeros(n, dtype=bool)
        for _ in range(steps):
            _, rew, term, trunc, info = venv.step(rng.uniform(-1, 1, (n, 6)))
            length = np.where(restart, 0, length + 1)
            total = sum(info[k] for k in littledog.envs.REWARD_TERMS)
            np.testing.assert_array_equal(rew, total)
            np.testing.assert_allclose(info["time"], settled + length * venv._batch.dt, rtol=1e-9)
            np.testing.assert_array_equal(trunc, ~term & (length == limit))
            assert (length <= limit).all()
            restart = term | trunc


def test_registration_from_a_fresh_interpreter():
    import subprocess
    import sys

    code = (
        "import gymnasium as gym; env = gym.make('littledog:littledog/Crawl-v0'); "
        "obs, _ = env.reset(seed=0); print(obs.shape, env.spec.max_episode_steps)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "(60,) 2000"


def _step_inherited_batch(venv, queue):
    obs, *_ = venv.step(np.zeros((venv.num_envs, 6)))
    queue.put(obs)


def test_a_forked_child_can_step_the_batch_it_inherited():
    # A fork copies the batch's thread pool but not its threads: the child must make its own
    # pool instead of waiting on threads that do not exist.
    import multiprocessing

    venv = CrawlVectorEnv(num_envs=4, threads=2)
    venv.reset(seed=0)
    venv.step(np.zeros((4, 6)))
    ctx = multiprocessing.get_context("fork")
    queue = ctx.Queue()
    child = ctx.Process(target=_step_inherited_batch, args=(venv, queue))
    child.start()
    child.join(timeout=60)
    hung = child.is_alive()
    if hung:
        child.kill()
    assert not hung, "the forked child hung stepping the inherited batch"
    assert child.exitcode == 0
    child_obs = queue.get(timeout=5)
    # The parent's pool still works, and the child's copy stepped the same state alike.
    obs, *_ = venv.step(np.zeros((4, 6)))
    np.testing.assert_array_equal(child_obs, obs)


def test_forked_workers_after_the_parent_used_a_batch():
    # The parent's batch keeps its pool; the children make their own environments.
    parent = CrawlVectorEnv(num_envs=2, threads=2)
    parent.reset(seed=0)
    parent.step(np.zeros((2, 6)))
    venv = gym.vector.AsyncVectorEnv([lambda: gym.make("littledog/Crawl-v0")] * 2)
    try:
        venv.reset(seed=1)
        obs, *_ = venv.step(np.zeros((2, 6)))
        for i in range(2):
            np.testing.assert_array_equal(obs[i], _single_trajectory_obs(1 + i, 1))
    finally:
        venv.close()


def test_docstring_argument_table_names_every_keyword_of_version_1():
    """Version 1's Arguments table documents each keyword of the signature, and only those."""
    import inspect

    from littledog import envs

    params = set(inspect.signature(envs.CrawlEnv.__init__).parameters) - {"self"}
    section = envs.CrawlEnv.__doc__.split("## Arguments")[1].split("##")[0]
    rows = re.findall(r"^\s*\| ((?:``\w+``(?:, )?)+) \|", section, re.M)
    named = {n for row in rows for n in re.findall(r"``(\w+)``", row)}
    assert named == params


def test_dt_is_the_control_period():
    assert CrawlEnv().dt == pytest.approx(0.01)
    assert CrawlEnv(control_hz=40.0).dt == pytest.approx(0.025)
    env = gym.make("littledog/Crawl-v0", control_hz=50.0)
    obs, info = env.reset(seed=0)
    t0 = info["time"]
    _, _, _, _, info = env.step(np.zeros(6, np.float32))
    assert info["time"] - t0 == pytest.approx(env.unwrapped.dt)


def test_python_constants_are_the_documented_ones_and_the_stub_lists_the_controllers():
    import typing

    from littledog import envs

    # The docstring's observation table (60 entries, clipped to ±100) and the paper's three.
    assert (envs.OBS_DIM, envs.OBS_BOUND) == (60, 100.0)
    assert envs.CONTROLLERS == ("single_leg", "workspace_centering", "hybrid")
    stub = (Path(envs.__file__).parent / "_core.pyi").read_text()
    literal = re.search(r"ControllerName = (Literal\[.*\])", stub).group(1)
    assert typing.get_args(eval(literal, {"Literal": typing.Literal})) == envs.CONTROLLERS
    env = CrawlEnv()
    assert env.observation_space.shape == (envs.OBS_DIM,)
    assert env.observation_space.high.max() == envs.OBS_BOUND


def test_the_core_takes_every_default_it_publishes():
    """Each keyword of ``_core.ENV_DEFAULTS`` (groups as dicts) is one the binding parses, and
    each of version 0's flat keywords is one ``envs_v0`` converts: given its default alone,
    either steps the same episode as no keyword (200 steps of random actions: observations and
    rewards, so that the reward weights and the gait options count, not only the first
    observation)."""
    from littledog import _core, envs_v0

    def run(env):
        out = [env.reset(0).tobytes()]
        for a in np.random.default_rng(1).uniform(-1, 1, (200, 6)):
            obs, reward, term, _ = env.step(a)
            out += [obs.tobytes(), np.float64(reward).tobytes()]
            if term:
                out.append(env.reset(None).tobytes())
        return out

    reference = run(_core.CrawlEnv())
    for key, value in _core.ENV_DEFAULTS.items():
        assert run(_core.CrawlEnv(**{key: value})) == reference, key
    for key, value in envs_v0.ENV_DEFAULTS.items():
        assert run(envs_v0.CrawlEnv(**{key: value})._env) == reference, key
    assert len(envs_v0.ENV_DEFAULTS) == 47  # version 0's keywords but render_mode, all still taken
    with pytest.raises(littledog.InvalidArgument, match="the arguments are") as e:
        _core.CrawlEnv(bogus=1)
    named = set(re.findall(r"[\"'](\w+)[\"']", str(e.value)))
    assert named == set(_core.ENV_DEFAULTS) | {"mode"}
