"""Reliability of the Python API: property-based bad input (hypothesis), calls in the wrong
order, no Rust panic reaching Python, divergence, and determinism across processes."""

import subprocess
import sys

import gymnasium as gym
import hypothesis.extra.numpy as hnp
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import littledog
from littledog.envs_v0 import CrawlEnv, CrawlVectorEnv

SETTINGS = settings(
    max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
DOCUMENTED = (ValueError, TypeError, RuntimeError)

dtypes = st.sampled_from(
    [np.float16, np.float32, np.float64, np.int8, np.int64, np.uint8, np.bool_, np.complex64]
)
arrays = hnp.arrays(
    dtype=dtypes,
    shape=hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=13),
    elements=None,
)
junk = st.one_of(
    arrays,
    st.none(),
    st.text(max_size=5),
    st.lists(st.one_of(st.floats(allow_nan=True), st.text(max_size=2)), max_size=13),
    st.dictionaries(st.text(max_size=3), st.integers(), max_size=3),
    st.floats(allow_nan=True, allow_infinity=True),
)


@pytest.fixture(scope="module")
def pair():
    env, ref = CrawlEnv(), CrawlEnv()
    return env, ref


@SETTINGS
@given(bad=junk)
def test_any_action_either_steps_or_raises_and_a_failure_changes_nothing(pair, bad):
    env, ref = pair
    env.reset(seed=11)
    ref.reset(seed=11)
    a = np.asarray(bad) if isinstance(bad, np.ndarray) else None
    valid = (
        a is not None
        and a.shape == (6,)
        and a.dtype.kind in "fiub"
        and bool(np.all(np.isfinite(a.astype(np.float64))))
    )
    try:
        out = env.step(bad)
    except DOCUMENTED:
        assert not valid
        # The failed call left the state alone: the next valid step matches the reference.
        x, y = env.step(np.full(6, 0.3)), ref.step(np.full(6, 0.3))
        np.testing.assert_array_equal(x[0], y[0])
        assert x[1:4] == y[1:4]
    else:
        assert valid or (a is None and np.asarray(bad).shape == (6,))
        assert not np.iscomplexobj(bad)
        expected = ref.step(np.clip(np.asarray(bad, dtype=np.float64), -1, 1))
        np.testing.assert_array_equal(out[0], expected[0])


@SETTINGS
@given(
    name=st.sampled_from(
        [
            "control_hz",
            "physics_dt",
            "solver_iterations",
            "friction",
            "reset_noise_scale",
            "forward_reward_weight",
            "tilt_cost_weight",
            "width",
            "height",
            "controller",
            "render_mode",
        ]
    ),
    value=st.one_of(
        st.floats(allow_nan=True, allow_infinity=True),
        st.integers(-(2**70), 2**70),
        st.text(max_size=4),
        st.none(),
        st.booleans(),
    ),
)
def test_constructor_arguments_are_accepted_or_rejected_by_name(name, value):
    try:
        CrawlEnv(**{name: value})
    except ValueError as e:
        assert name in str(e)


@SETTINGS
@given(options=st.dictionaries(st.text(max_size=4), st.integers(), min_size=1, max_size=3))
def test_reset_options_are_rejected(options):
    with pytest.raises(ValueError, match="options"):
        CrawlEnv().reset(seed=0, options=options)


def test_calls_in_the_wrong_order():
    env = CrawlEnv()
    with pytest.raises(ValueError, match="reset"):
        env.step(np.zeros(6))
    assert env.render() is None  # no render_mode: documented to return None
    env.reset(seed=0)
    env.close()
    for call in (
        lambda: env.step(np.zeros(6)),
        lambda: env.reset(seed=0),
        lambda: env.push([0, 0, 1]),
    ):
        with pytest.raises(RuntimeError, match="closed"):
            call()
    venv = CrawlVectorEnv(num_envs=2)
    venv.close()
    with pytest.raises(RuntimeError, match="closed"):
        venv.step(np.zeros((2, 6)))


EXTREMES = [0.0, -0.0, 1e-300, 1e300, -1e300, 3.4e38, np.finfo(np.float64).max, 7.0]


@pytest.mark.parametrize("x", EXTREMES)
def test_no_rust_panic_reaches_python(x):
    robot = littledog.Robot()
    q = np.full(12, x)
    calls = [
        lambda: robot.foot_positions(q),
        lambda: robot.com(q),
        lambda: robot.com_jacobian(q),
        lambda: robot.leg_jacobians(q),
        lambda: robot.leg_ik("FL", [x, x, x]),
        lambda: robot.leg_ik(x, [0.1, 0.1, -0.1]),
        lambda: littledog.whole_body_jacobians(q, [x] * 3, [1, 0, 0, 0], [True] * 4),
        lambda: littledog.Controller("hybrid", com_gain=x),
        lambda: littledog.Controller("hybrid").solve(
            q, [x] * 3, [1, 0, 0, 0], [True] * 4, [x] * 3, [x] * 3
        ),
        lambda: littledog.Controller("single_leg").solve(
            robot.home_pose(),
            [0, 0, 0.15],
            [1, 0, 0, 0],
            [True, True, False, True],
            [x] * 3,
            [0, 0, 0],
            [x] * 3,
            [x] * 3,
            body_yaw=x,
        ),
        lambda: CrawlEnv(friction=x),
    ]
    env = CrawlEnv(render_mode="rgb_array", width=32, height=24)
    env.reset(seed=0)
    calls += [
        lambda: env.step(np.full(6, x)),
        lambda: env.push([x, -x, x]),
        lambda: env.step(np.zeros(6)),
        lambda: env.render(),
    ]
    venv = CrawlVectorEnv(num_envs=2)
    venv.reset(seed=0)
    calls += [
        lambda: venv.step(np.full((2, 6), x)),
        lambda: venv.push(1, [x, x, -x]),
        lambda: venv.step(np.zeros((2, 6))),
        lambda: venv.push(x, [0, 0, 0]),
    ]
    for call in calls:
        try:
            call()
        except BaseException as e:  # noqa: BLE001 - a pyo3 PanicException is a BaseException
            assert isinstance(e, DOCUMENTED), f"{type(e).__name__}: {e}"


def test_a_blow_up_ends_the_episode_as_diverged_and_leaves_the_next_one_alone():
    env = gym.make("littledog/Crawl-v0")
    env.reset(seed=0)
    env.step(np.zeros(6))
    env.unwrapped.push([1e4, 0.0, 3e4])
    obs, reward, terminated, truncated, info = env.step(np.zeros(6))
    assert terminated and info["diverged"]
    assert reward == 0.0
    obs, _ = env.reset()
    # Nothing of the blow-up reaches the next episode: it starts as that of an environment
    # that was never pushed (the same seed sequence from seed 0).
    fresh = gym.make("littledog/Crawl-v0")
    fresh.reset(seed=0)
    np.testing.assert_array_equal(obs, fresh.reset()[0])
    # In a batch, the other environments are unaffected.
    quiet, pushed = CrawlVectorEnv(num_envs=2), CrawlVectorEnv(num_envs=2)
    quiet.reset(seed=3)
    pushed.reset(seed=3)
    for k in range(10):
        if k == 5:
            pushed.push(0, [1e4, 0.0, 3e4])
        a = np.full((2, 6), 0.2)
        q, p = quiet.step(a), pushed.step(a)
        np.testing.assert_array_equal(q[0][1], p[0][1])
        if k == 5:
            assert p[2][0] and p[4]["diverged"][0]


def test_trajectories_are_byte_identical_across_processes():
    cmd = [sys.executable, "-m", "littledog.determinism", "--steps", "300", "--seed", "5"]
    a = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    b = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    assert a == b and len(a.splitlines()) == 3


@pytest.mark.parametrize("single", [False, True])
def test_soak_script_runs_briefly(single):
    cmd = [
        sys.executable,
        "-m",
        "littledog.soak",
        "--steps",
        "4000",
        "--num-envs",
        "2",
        "--physics-dt",
        "0.005",
        "--solver-iterations",
        "2",
        "--every",
        "500",
        "--max-growth-mib",
        "64",
    ] + (["--single"] if single else [])
    out = subprocess.run(cmd, capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "RSS growth" in out.stdout
    # Samples every 500 environment steps: 8 of them for one env, 4 for a batch of two.
    assert out.stdout.count("rss") == (8 if single else 4)
