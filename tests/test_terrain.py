"""The terrain boards and perception through the Gymnasium environments: the checkers, seeded
boards, perception against the documented grid computed here, the curriculum's difficulty,
bad input, pickling and the vector env."""

import warnings
from pathlib import Path

import cloudpickle
import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import littledog
from crawl_configs import CRAWLS
from littledog.envs import OBS_DIM, PERCEPTION_DIM, TERRAINS
from littledog.envs_v0 import CrawlEnv, CrawlVectorEnv

IDS = ["littledog/Crawl-v0", "littledog/JointCrawl-v0"]
BOARDS = [t for t in TERRAINS if t != "flat"]


def run(env, seed, steps, action_seed=1):
    """Observations and rewards of `steps` random actions after a reset with `seed`."""
    rng = np.random.default_rng(action_seed)
    obs, _ = env.reset(seed=seed)
    trace = [obs]
    for _ in range(steps):
        obs, reward, term, trunc, _ = env.step(rng.uniform(-1, 1, env.action_space.shape))
        trace += [obs, np.array([reward, term, trunc], dtype=np.float32)]
        if term or trunc:
            break
    return np.concatenate(trace)


@pytest.mark.parametrize("env_id", IDS)
def test_checkers_pass_on_a_board_with_perception(env_id):
    env = gym.make(env_id, terrain="rough", perception=True).unwrapped
    assert env.observation_space.shape == (OBS_DIM + PERCEPTION_DIM,) == (145,)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env, skip_render_check=True)


def test_terrain_names_and_the_flat_default():
    assert TERRAINS == ("flat", "rough", "steps", "slope", "barrier", "course")
    flat = CrawlEnv()
    assert flat.terrain_map() is None
    assert flat.observation_space.shape == (OBS_DIM,)
    # The difficulty means nothing on the flat ground: the same run.
    a = run(CrawlEnv(), 4, 300)
    b = run(CrawlEnv(terrain="flat", terrain_difficulty=1.0), 4, 300)
    np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("terrain", BOARDS)
def test_boards_are_seeded_and_their_obstacles_scale_with_the_difficulty(terrain):
    env = CrawlEnv(terrain=terrain)
    env.reset(seed=7)
    heights, x0, y0, cell = env.terrain_map()
    assert cell == 0.01 and x0 == -0.4 and heights.shape[0] == 81
    top = heights.max()
    assert 0.02 < top <= 3 * 0.4 * 0.107 + 1e-9
    # The start pad is flat, the robot stands on it.
    j = int(round((0.25 - x0) / cell))
    assert np.all(heights[:, :j] == 0.0)
    np.testing.assert_array_equal(env.reset(seed=7)[0], env.reset(seed=7)[0])
    again = CrawlEnv(terrain=terrain)
    again.reset(seed=7)
    np.testing.assert_array_equal(again.terrain_map()[0], heights)
    # Twice the difficulty, twice the obstacles (the same seed draws the same layout).
    env.reset(seed=7, options={"terrain_difficulty": 0.8})
    np.testing.assert_allclose(env.terrain_map()[0], 2 * heights, atol=1e-12)
    if terrain in ("rough", "course", "barrier"):
        env.reset(seed=8, options={"terrain_difficulty": 0.4})
        assert not np.array_equal(env.terrain_map()[0], heights)
    # ground_height reads the map (on its vertices, exactly).
    i, j = 40, 100
    assert env.ground_height(x0 + j * cell, y0 + i * cell) == env.terrain_map()[0][i, j]


def _rotation(q):
    """World-from-body rotation matrix of a (w, x, y, z) quaternion."""
    w, x, y, z = q / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def _expected_heights(env, obs, feet):
    """The 85 perception entries as the module doc of perception.rs defines them, computed
    here: the body origin from the feet (info) and the body-frame foot positions of the
    observed joint angles (littledog.Robot's kinematics), the heading from the observed
    orientation, the ground from ground_height."""
    r = _rotation(obs[1:5].astype(np.float64))
    body_feet = littledog.Robot().foot_positions(obs[11:23].astype(np.float64))
    base = np.mean(feet - body_feet @ r.T, axis=0)
    yaw = np.arctan2(r[1, 0], r[0, 0])
    c, s = np.cos(yaw), np.sin(yaw)

    def turned(dx, dy):
        return c * dx - s * dy, s * dx + c * dy

    points = []
    for f in feet:
        for dx in (-0.04, 0.0, 0.04):
            for dy in (-0.04, 0.0, 0.04):
                ox, oy = turned(dx, dy)
                points.append((f[0] + ox, f[1] + oy))
    for dx in np.arange(7) * 0.05:
        for dy in np.arange(-3, 4) * 0.05:
            ox, oy = turned(dx, dy)
            points.append((base[0] + ox, base[1] + oy))
    return np.array([base[2] - env.ground_height(x, y) for x, y in points]), base


POLICY = Path(__file__).resolve().parents[1] / "policies" / "crawl-hybrid"


def test_perception_reads_the_documented_grid_on_a_slope():
    """The committed (blind) policy walks onto a gentle slope; every perception entry is the
    body's height above the ground at the documented points, and the grid ahead of the
    body sees the ramp before the feet reach it."""
    import episodes

    config, model, norm = episodes.load_run(POLICY)
    env = gym.make(
        config["env_id"],
        **config["env_kwargs"],
        terrain={"kind": "slope", "difficulty": 0.3},
        perception=True,
    ).unwrapped
    obs, info = env.reset(seed=0)
    ramp_seen = False
    for step in range(500):
        if step % 25 == 0:
            expected, base = _expected_heights(env, obs, info["feet"])
            # f32 observations (angles, quaternion) against f64 kinematics.
            np.testing.assert_allclose(obs[60:145], expected, atol=5e-5)
            ahead = obs[96:145].reshape(7, 7)
            feet_on_ramp = any(env.ground_height(f[0], f[1]) > 0 for f in info["feet"])
            if not feet_on_ramp and ahead[-1].min() < ahead[0].max() - 0.005:
                ramp_seen = True
        action, _ = model.predict(norm.normalize_obs(obs[None, :60]), deterministic=True)
        obs, _, term, trunc, info = env.step(action[0])
        assert not term, f"fell at step {step}"
    assert ramp_seen, "the grid ahead saw the ramp before the feet were on it"
    assert base[0] > 0.4, "the robot walked onto the slope"


def test_bad_terrain_input_is_refused_and_changes_nothing():
    for kwargs, name in [
        ({"terrain": "cobbles"}, "terrain"),
        ({"terrain": 3}, "terrain"),
        ({"terrain_difficulty": 1.5}, "terrain_difficulty"),
        ({"terrain_difficulty": -0.1}, "terrain_difficulty"),
        ({"terrain_difficulty": float("nan")}, "terrain_difficulty"),
        ({"terrain_difficulty": True}, "terrain_difficulty"),
        ({"perception": "yes"}, "perception"),
        ({"perception": 1}, "perception"),
    ]:
        with pytest.raises(littledog.InvalidArgument, match=name) as e:
            CrawlEnv(**kwargs)
        assert e.value.argument == name
    env = CrawlEnv(terrain="steps")
    env.reset(seed=2)
    before = env.terrain_map()[0].copy()
    for bad in (1.01, -1.0, float("inf"), float("nan")):
        with pytest.raises(littledog.InvalidArgument, match="terrain_difficulty"):
            env.set_terrain_difficulty(bad)
        with pytest.raises(littledog.InvalidArgument, match="terrain_difficulty"):
            env.reset(seed=2, options={"terrain_difficulty": bad})
    with pytest.raises(ValueError, match="options"):
        env.reset(seed=2, options={"difficulty": 0.5})
    assert env._env.terrain_difficulty == 0.4
    env.reset(seed=2)
    np.testing.assert_array_equal(env.terrain_map()[0], before)


def test_pickling_mid_episode_keeps_the_board_and_the_pending_difficulty():
    env = gym.make("littledog/Crawl-v0", terrain="course", perception=True)
    env.reset(seed=5, options={"terrain_difficulty": 0.9})
    rng = np.random.default_rng(2)
    acts = rng.uniform(-1, 1, (80, 6))
    for a in acts[:40]:
        env.step(a)
    env.unwrapped.set_terrain_difficulty(0.1)  # for the next episode, not this one
    clone = cloudpickle.loads(cloudpickle.dumps(env))
    np.testing.assert_array_equal(clone.unwrapped.terrain_map()[0], env.unwrapped.terrain_map()[0])
    for a in acts[40:]:
        x, y = env.step(a), clone.step(a)
        np.testing.assert_array_equal(x[0], y[0])
    assert clone.unwrapped._env.terrain_difficulty == 0.1
    clone.reset(seed=5)
    easy = CrawlEnv(terrain="course", terrain_difficulty=0.1)
    easy.reset(seed=5)
    np.testing.assert_array_equal(clone.unwrapped.terrain_map()[0], easy.terrain_map()[0])


def test_vector_env_on_boards_equals_single_envs_and_sets_levels_per_env():
    kwargs = {"terrain": "rough", "perception": True}
    venv = CrawlVectorEnv(num_envs=3, threads=2, **kwargs)
    assert venv.single_observation_space.shape == (145,)
    obs, _ = venv.reset(seed=10)
    singles = [CrawlEnv(**kwargs) for _ in range(3)]
    for i, env in enumerate(singles):
        np.testing.assert_array_equal(env.reset(seed=10 + i)[0], obs[i])
    rng = np.random.default_rng(0)
    live = [True] * 3
    for _ in range(100):
        a = rng.uniform(-1, 1, (3, 6)) * 0.5
        vobs, vrew, vterm, *_ = venv.step(a)
        for i, env in enumerate(singles):
            if live[i]:
                o, r, term, *_ = env.step(a[i])
                np.testing.assert_array_equal(o, vobs[i])
                assert r == vrew[i] and term == vterm[i]
                live[i] = not term
    venv.set_terrain_difficulty(1, 1.0)
    with pytest.raises(littledog.InvalidArgument, match="terrain_difficulty"):
        venv.set_terrain_difficulty(0, 2.0)
    with pytest.raises(littledog.InvalidArgument, match="index"):
        venv.set_terrain_difficulty(3, 0.5)
    obs, _ = venv.reset(seed=10)
    np.testing.assert_array_equal(obs[0], CrawlEnv(**kwargs).reset(seed=10)[0])
    hard = CrawlEnv(terrain_difficulty=1.0, **kwargs)
    np.testing.assert_array_equal(obs[1], hard.reset(seed=11)[0])


def test_evaluate_reports_the_gait_on_a_board_and_draws_its_height_map(tmp_path):
    import json

    import evaluate

    out = tmp_path / "eval"
    evaluate.main(
        [str(POLICY), "--episodes", "1", "--max-seconds", "2", "--no-gif", "--out", str(out)]
        + ["--env-kwarg", "terrain.kind=steps", "--env-kwarg", "terrain.difficulty=0.2"]
    )
    m = json.loads((out / "metrics.json").read_text())
    assert m["env_overrides"] == {"terrain.kind": "steps", "terrain.difficulty": 0.2}
    assert m["env_kwargs"]["terrain"] == {"kind": "steps", "difficulty": 0.2}
    # A crawl: each foot touches down and lifts off about twice a stride, not every step.
    assert 0 < m["contact_changes_hz"] < 20
    assert m["stance_slide_per_m"] >= 0
    # The foot's lowest point never sinks more than a few mm into the ground under it.
    assert m["swing_clearance_p90_m"] >= m["swing_clearance_m"] > -0.005
    assert 0 <= m["grounded_swing"] <= 1
    assert (out / "com_path.png").stat().st_size > 10_000


def test_the_board_pictures_are_drawn(tmp_path):
    from littledog import boards

    assert boards.main(["--out", str(tmp_path), "--difficulty", "0.3", "--seed", "4"]) == 0
    assert (tmp_path / "boards.png").stat().st_size > 50_000


def _touchdown_spreads(seed: int, steps: int, **overrides):
    """(fell, spreads): the zero-action reference crawl of ``CRAWLS["reference"]``
    on its board, and for each touch-down on the rocks (x > 0.3) the spread (max - min) of the
    ground's heights over ±1.5 cm about the foot, read here from ``ground_height`` on a 2.5 mm
    grid."""

    config = {"env_kwargs": dict(CRAWLS["reference"])}
    env = CrawlEnv(**{**config["env_kwargs"], **overrides})
    _, info = env.reset(seed=seed)
    grid = np.linspace(-0.015, 0.015, 13)
    legs = ["FL", "FR", "HL", "HR"]
    spreads, fell = [], False
    for _ in range(steps):
        was, leg = info["swinging"], info["swing_leg"]
        _, _, fell, _, info = env.step(np.zeros(6))
        if fell:
            break
        if was and not info["swinging"]:
            x, y, _ = info["feet"][legs.index(leg)]
            if x > 0.3:
                z = [env.ground_height(x + a, y + b) for a in grid for b in grid]
                spreads.append(max(z) - min(z))
    return fell, np.array(spreads)


def test_foothold_search_keeps_the_reference_crawl_off_the_rocks_edges():
    """The reference crawl (zero actions) on rocks of up to 4.3 cm (difficulty 0.4), 30 s on
    the report seeds 1000 and 1001: without ``foothold_search`` its feet land across the
    rocks' edges (a median spread of the ground under a touch-down near 2 cm) and it falls on
    both; with a 3 cm search the median spread is under half that and it falls on neither."""
    with_search, without = [], []
    for seed in (1000, 1001):
        fell, spreads = _touchdown_spreads(seed, 3000)
        assert not fell, seed
        with_search += list(spreads)
        fell, spreads = _touchdown_spreads(seed, 3000, foothold_search=None)
        assert fell, seed
        without += list(spreads)
    assert len(with_search) >= 10 and len(without) >= 4, (len(with_search), len(without))
    assert np.median(with_search) < 0.5 * np.median(without), (with_search, without)
