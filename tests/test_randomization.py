"""Domain randomisation through the environments: off by default, seeded, within its
documented ranges, each part's effect against a second formulation (latency as the same
run with the actions shifted, noise as the difference from the noiseless run, pushes as
runs equal until the first push), bad input, the vector env and pickling."""

import cloudpickle
import gymnasium as gym
import numpy as np
import pytest

import littledog
from littledog.envs import RANDOMIZATION_DEFAULTS
from littledog.envs_v0 import CrawlEnv, CrawlVectorEnv

#: Every part off: a dict that turns each one off.
NONE = {
    "friction": None,
    "body_mass_scale": None,
    "body_com_offset": 0,
    "servo_gain_scale": None,
    "action_latency": False,
    "observation_noise": 0,
    "push_impulse": 0,
}


def only(**parts):
    return {**NONE, **parts}


def trace(env, seed, actions):
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for a in actions:
        obs, reward, term, trunc, info = env.step(a)
        out.append(obs)
        if term:
            break
    return np.array(out)


ACTIONS = np.random.default_rng(5).uniform(-0.5, 0.5, (300, 6))


def test_off_by_default_and_every_part_off_is_the_plain_environment():
    assert CrawlEnv().physics_variation()["friction"] is None
    plain = trace(CrawlEnv(), 2, ACTIONS)
    np.testing.assert_array_equal(plain, trace(CrawlEnv(domain_randomization=False), 2, ACTIONS))
    np.testing.assert_array_equal(plain, trace(CrawlEnv(domain_randomization=NONE), 2, ACTIONS))


def test_draws_are_seeded_and_within_their_documented_ranges():
    env = CrawlEnv(domain_randomization=True)
    draws = []
    for seed in range(60):
        env.reset(seed=seed)
        draws.append(env.physics_variation())
    again = CrawlEnv(domain_randomization=True)
    again.reset(seed=17)
    v = again.physics_variation()
    assert v["friction"] == draws[17]["friction"] and v["kp_scale"] == draws[17]["kp_scale"]
    d = RANDOMIZATION_DEFAULTS
    for key, (lo, hi) in [
        ("friction", d["friction"]),
        ("body_mass_scale", d["body_mass_scale"]),
        ("kp_scale", d["servo_gain_scale"]),
        ("kd_scale", d["servo_gain_scale"]),
    ]:
        x = np.array([v[key] for v in draws])
        assert x.min() >= lo and x.max() <= hi, key
        # Spread over the range, not stuck at one value.
        assert x.max() - x.min() > 0.7 * (hi - lo), key
    off = np.array([v["body_com_offset"] for v in draws])
    assert np.abs(off[:, :2]).max() <= d["body_com_offset"] and np.all(off[:, 2] == 0)
    assert np.abs(off[:, :2]).max() > 0.7 * d["body_com_offset"]
    # The same seed, the same episode, bit for bit.
    np.testing.assert_array_equal(
        trace(CrawlEnv(domain_randomization=True), 9, ACTIONS),
        trace(CrawlEnv(domain_randomization=True), 9, ACTIONS),
    )


def test_latency_is_the_same_run_with_the_actions_one_step_later():
    late = trace(CrawlEnv(domain_randomization=only(action_latency=True)), 4, ACTIONS)
    shifted = np.vstack([np.zeros((1, 6)), ACTIONS[:-1]])
    np.testing.assert_array_equal(late, trace(CrawlEnv(), 4, shifted))


def test_observation_noise_is_bounded_by_its_table_and_leaves_the_physics_alone():
    noisy = trace(CrawlEnv(domain_randomization=only(observation_noise=1.0)), 6, ACTIONS)
    clean = trace(CrawlEnv(), 6, ACTIONS)
    noise = noisy - clean
    scale = np.zeros(60)
    scale[0], scale[1:5], scale[5:8], scale[8:11] = 0.005, 0.01, 0.05, 0.1
    scale[11:23], scale[23:35], scale[35:47], scale[57:60] = 0.01, 0.3, 0.005, 0.005
    assert np.all(np.abs(noise) <= scale * (1 + 1e-6) + 1e-6)
    # Uniform noise reaches near its bounds and is not the same every step.
    assert np.all(np.abs(noise[:, scale > 0]).max(axis=0) > 0.8 * scale[scale > 0])
    assert np.all(noise[:, scale == 0] == 0)
    assert np.abs(noise[1:] - noise[:-1]).max() > 0
    # Perception entries get 1 cm.
    env = CrawlEnv(terrain="rough", perception=True, domain_randomization=only(observation_noise=2))
    obs = trace(env, 1, ACTIONS[:50])
    blind = trace(CrawlEnv(terrain="rough", perception=True), 1, ACTIONS[:50])
    assert 0.015 < np.abs(obs - blind)[:, 60:].max() <= 0.02 + 1e-6


def test_pushes_start_after_their_interval_and_change_the_body_velocity():
    env = CrawlEnv(domain_randomization=only(push_impulse=0.3, push_interval=(1.0, 1.5)))
    zero = np.zeros((300, 6))
    pushed = trace(env, 3, zero)
    calm = trace(CrawlEnv(), 3, zero)
    differ = np.flatnonzero(np.any(pushed != calm, axis=1))
    # Time starts at 0.05 s (the settling steps): the first push lands in [1.0, 1.5] s.
    first = differ[0] * 0.01 + 0.05
    assert 1.0 <= first <= 1.56, first
    # A push of at most 0.3 N·s on 2.75 kg: the body's velocity (obs 5-7, body frame) jumps
    # by at most 0.11 m/s more than the calm run's.
    k = differ[0]
    jump = np.linalg.norm(pushed[k, 5:8] - calm[k, 5:8])
    assert 0 < jump < 0.3 / littledog.Robot().total_mass * 1.5


def test_bad_randomization_input_is_refused():
    for value, part in [
        ("yes", "domain_randomization"),
        (1, "domain_randomization"),
        ({"bogus": 1}, "domain_randomization.bogus"),
        ({"friction": (1.0, 0.5)}, "domain_randomization.friction"),
        ({"friction": (0.5,)}, "domain_randomization.friction"),
        ({"friction": (0.5, float("nan"))}, "domain_randomization.friction"),
        ({"servo_gain_scale": (0.0, 1.0)}, "domain_randomization.servo_gain_scale"),
        ({"body_com_offset": 0.1}, "domain_randomization.body_com_offset"),
        ({"observation_noise": -1}, "domain_randomization.observation_noise"),
        ({"push_interval": None}, "domain_randomization.push_interval"),
        ({"push_interval": (0, 1)}, "domain_randomization.push_interval"),
        ({"action_latency": 1}, "domain_randomization.action_latency"),
    ]:
        with pytest.raises(littledog.InvalidArgument) as e:
            CrawlEnv(domain_randomization=value)
        assert e.value.argument == part, (value, e.value.argument)


def test_vector_env_and_pickling_with_randomization():
    venv = CrawlVectorEnv(num_envs=2, threads=2, domain_randomization=True)
    obs, _ = venv.reset(seed=20)
    singles = [CrawlEnv(domain_randomization=True) for _ in range(2)]
    for i, env in enumerate(singles):
        np.testing.assert_array_equal(env.reset(seed=20 + i)[0], obs[i])
    for a in ACTIONS[:100]:
        vobs, *_ = venv.step(np.stack([a, -a]))
        for i, env in enumerate(singles):
            o, *_ = env.step(a if i == 0 else -a)
            np.testing.assert_array_equal(o, vobs[i])
    env = gym.make("littledog/Crawl-v0", domain_randomization=True)
    env.reset(seed=8)
    for a in ACTIONS[:120]:
        env.step(a)
    clone = cloudpickle.loads(cloudpickle.dumps(env))
    for a in ACTIONS[120:200]:
        x, y = env.step(a), clone.step(a)
        np.testing.assert_array_equal(x[0], y[0])


@pytest.mark.parametrize("env_id", ["littledog/CrawlBrisk-v1", "littledog/JointCrawlBrisk-v1"])
def test_the_learned_crawls_environments_draw_only_the_servo_gains(env_id):
    """``CrawlBrisk-v1`` and its joint twin draw the servos' kp and kd within ±25 % per episode
    (spread over the range) and nothing else; the registration steps exactly as the same
    randomisation given as an argument (the committed policy's config.yml) and differs from
    the nominal gains."""
    env = gym.make(env_id).unwrapped
    draws = []
    for seed in range(40):
        env.reset(seed=seed)
        draws.append(env.physics_variation())
    for key in ("kp_scale", "kd_scale"):
        x = np.array([v[key] for v in draws])
        assert x.min() >= 0.75 and x.max() <= 1.25 and x.max() - x.min() > 0.35, key
    assert {v["friction"] for v in draws} == {None}  # the physics' own friction
    assert {v["body_mass_scale"] for v in draws} == {1.0}
    assert all(np.all(np.asarray(v["body_com_offset"]) == 0) for v in draws)
    explicit = only(servo_gain_scale=[0.75, 1.25])
    actions = np.random.default_rng(5).uniform(-0.3, 0.3, (300, env.action_space.shape[0]))
    np.testing.assert_array_equal(
        trace(gym.make(env_id).unwrapped, 3, actions),
        trace(gym.make(env_id, domain_randomization=explicit).unwrapped, 3, actions),
    )
    nominal = trace(gym.make(env_id, domain_randomization=False).unwrapped, 3, actions)
    assert not np.array_equal(trace(gym.make(env_id).unwrapped, 3, actions), nominal)
