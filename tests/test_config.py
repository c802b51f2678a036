"""Version 1's surface: the configuration groups, the gait presets and the registered ids.

Each preset is compared with the flat configuration it replaced (the v0 keywords, as the
committed configs held them before the presets), by stepping both: the same episode bit for
bit, or, for the rounded ``LONG``, the same episode once its rounding is undone.
"""

import dataclasses
import inspect

import gymnasium as gym
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import littledog
from crawl_configs import CRAWLS, ROUGH, STATIC
from littledog import config, gaits
from littledog.config import Gait, InvalidArgument, ReferenceSwing
from littledog.envs import CrawlEnv, CrawlVectorEnv

#: The rough board every replaced crawl config ran on, and its action scale, in version 1.
ROUGH_V1 = {
    "terrain": {"kind": "rough", "difficulty": 0.4},
    "action_scale": {"com_velocity": [0.15, 0.2, 0.05]},
}
#: LONG with the search's values: what the rounding changed, path by path.
LONG_UNROUNDED = gaits.LONG.replace(
    gate={"margin": 0.003922881176241727},
    guard={"margin": 0.0050039832066793325},
    reach=(0.0878690608296412, 0.04),
    swing={"duration": 0.3955355805381345},
    com={"push": {"speed": 0.06980614817748501, "lead": 0.023656769614489502}},
    touchdown_force=6.005274016745863,
    shift_s=0.044710061182928654,
)


def episode(env_id: str, steps: int = 400, seed: int = 1000, **kwargs) -> list[bytes]:
    """Observations and rewards of a zero-action episode, as bytes."""
    env = gym.make(env_id, **kwargs)
    obs, _ = env.reset(seed=seed)
    out = [obs.tobytes()]
    for _ in range(steps):
        obs, reward, term, _, info = env.step(np.zeros(env.action_space.shape))
        out += [obs.tobytes(), np.float64(reward).tobytes(), info["feet"].tobytes()]
        if term:
            break
    return out


def v0(**kwargs):
    return episode("littledog/Crawl-v0", **kwargs)


def v1(**kwargs):
    return episode("littledog/Crawl-v1", **kwargs)


@pytest.mark.parametrize(
    ("preset", "flat"),
    [
        (gaits.STATIC, {**ROUGH, **STATIC}),
        (gaits.REFERENCE, CRAWLS["reference"]),
        (gaits.TIMED, CRAWLS["timed-reference"]),
    ],
    ids=["static", "reference", "timed"],
)
def test_each_preset_steps_its_old_configuration_bit_for_bit(preset, flat):
    old = v0(**flat)
    assert len(old) > 100
    assert v1(gait=preset, **ROUGH_V1) == old


def test_long_is_the_long_crawl_rounded_and_unrounded_replays_it_bit_for_bit():
    old = v0(**CRAWLS["long"])
    assert v1(gait=LONG_UNROUNDED, **ROUGH_V1) == old
    # The rounding changes the episode (it is not a no-op) ...
    assert v1(gait=gaits.LONG, **ROUGH_V1) != old

    # ... and each rounded value is within half a unit of its last digit of the search's.
    def at(gait, path):
        value = gait
        for part in path.split("."):
            value = getattr(value, part)
        return value

    units = {
        "gate.margin": 1e-3,
        "guard.margin": 1e-3,
        "swing.duration": 0.1,
        "com.push.speed": 0.01,
        "com.push.lead": 1e-3,
        "touchdown_force": 1.0,
        "shift_s": 1e-3,
    }
    for path, unit in units.items():
        rounded, search = at(gaits.LONG, path), at(LONG_UNROUNDED, path)
        assert rounded != search and abs(rounded - search) <= unit / 2 + 1e-12, path
    assert abs(gaits.LONG.reach[0] - LONG_UNROUNDED.reach[0]) <= 5e-4
    assert gaits.LONG.replace(**{"reach": LONG_UNROUNDED.reach}).reach == LONG_UNROUNDED.reach


def test_the_flat_policy_config_replays_v0():
    old = v0(forward_speed_cap=0.1, steps=300)
    assert v1(reward={"forward_speed_cap": 0.1}, steps=300) == old


def test_rough_variants_are_the_rough_policies_old_configurations():
    rough_v0 = {
        "terrain": "rough",
        "terrain_difficulty": 0.4,
        "perception": True,
        "forward_speed_cap": 0.1,
        "stability_reward_weight": 10.0,
        "healthy_reward": 2.0,
    }
    joint = episode("littledog/JointCrawl-v0", **rough_v0)
    assert episode("littledog/JointCrawlRough-v1") == joint
    long = {k: v for k, v in CRAWLS["long"].items() if k not in ROUGH}
    task = episode("littledog/Crawl-v0", **rough_v0, **long)
    assert episode("littledog/CrawlRough-v1", gait=LONG_UNROUNDED) == task
    env = gym.make("littledog/CrawlRough-v1")
    assert env.observation_space.shape == (145,)
    env.reset(seed=3)
    assert env.unwrapped.terrain_map()[0].max() > 0.02  # rocks, not the flat ground


def test_presets_are_immutable_and_replace_returns_a_changed_copy():
    with pytest.raises(dataclasses.FrozenInstanceError):
        gaits.LONG.shift_s = 0.2
    longer = gaits.LONG.replace(swing={"stride": 0.12})
    assert longer.swing.stride == 0.12 and gaits.LONG.swing.stride == 0.138
    assert longer.swing.widening == gaits.LONG.swing.widening
    assert gaits.LONG.replace(com={"push": None}).com.push is None
    assert gaits.FREE.replace(swing={"stride": 0.1}).swing == ReferenceSwing(stride=0.1)
    assert gaits.get("long") is gaits.LONG


def test_the_environments_take_at_most_16_keywords():
    for cls in (CrawlEnv, CrawlVectorEnv):
        assert len(inspect.signature(cls.__init__).parameters) - 1 <= 16


BAD = [
    ({"gait": {"swing": {"strid": 0.1}}}, "gait.swing.strid"),
    ({"gait": {"swing": {"stride": "far"}}}, "gait.swing.stride"),
    ({"gait": {"swing": {"stride": 0.5}}}, "gait.swing.stride"),
    ({"gait": {"swing": {"widening": 0.01}}}, "gait.swing.stride"),
    ({"gait": {"com": {"push": {"speed": 0.5}}}}, "gait.com.push.speed"),
    ({"gait": {"com": {"push": {"speed": 0.05, "waits": 1}}}}, "gait.com.push.waits"),
    ({"gait": {"com": {"push": {"waits": True}}}}, "gait.com.push.speed"),
    ({"gait": {"search": {"speed": 0.0}}}, "gait.search.speed"),
    ({"gait": {"gate": {"margin": float("nan")}}}, "gait.gate.margin"),
    ({"gait": {"reach": [0.1]}}, "gait.reach"),
    ({"gait": "longest"}, "gait"),
    ({"gait": 3}, "gait"),
    ({"reward": {"forward_speed_cap": -1.0}}, "reward.forward_speed_cap"),
    ({"reward": {"healthy": 1.0}}, "reward.healthy"),
    ({"physics": {"control_hz": 0.0}}, "physics.control_hz"),
    ({"physics": {"solver_iterations": 2.5}}, "physics.solver_iterations"),
    ({"physics": {"mass_matrix": "never"}}, "physics.mass_matrix"),
    ({"terrain": {"kind": "lava"}}, "terrain.kind"),
    ({"terrain": {"difficulty": 1.5}}, "terrain.difficulty"),
    ({"domain_randomization": {"friction": [1.0]}}, "domain_randomization.friction"),
    ({"domain_randomization": {"pushes": 1}}, "domain_randomization.pushes"),
    ({"action_scale": {"com_velocity": [1, 2]}}, "action_scale.com_velocity"),
    ({"action_scale": {"com_velocity": [20.0, 0.0, 0.0]}}, "action_scale.com_velocity"),
    ({"perception": "yes"}, "perception"),
    ({"reset_noise_scale": None}, "reset_noise_scale"),
]


@pytest.mark.parametrize(("kwargs", "path"), BAD, ids=[p for _, p in BAD])
def test_bad_configuration_raises_invalid_argument_naming_its_full_path(kwargs, path):
    for make in (CrawlEnv, lambda **k: CrawlVectorEnv(num_envs=2, **k)):
        with pytest.raises(InvalidArgument) as err:
            make(**kwargs)
        assert err.value.argument == path
        assert path in str(err.value)


def test_a_bad_replace_raises_and_changes_nothing():
    before = gaits.LONG.to_dict()
    with pytest.raises(InvalidArgument) as err:
        gaits.LONG.replace(swing={"strid": 0.1})
    assert err.value.argument == "gait.swing.strid"
    with pytest.raises(InvalidArgument) as err:
        gaits.LONG.replace(swing={"stride": "x"})
    assert err.value.argument == "gait.swing.stride"
    assert gaits.LONG.to_dict() == before


def test_unknown_top_level_keyword_is_refused_by_name():
    with pytest.raises(TypeError, match="swing_stride"):
        CrawlEnv(swing_stride=0.1)


def test_merge_changes_one_field_of_the_registered_configuration():
    args = config.env_arguments(
        "littledog/CrawlRough-v1", {"gait.swing.stride": 0.12, "reward": {"healthy_reward": 1.0}}
    )
    assert args["gait"]["swing"]["stride"] == 0.12
    assert args["gait"]["swing"]["widening"] == gaits.LONG.swing.widening
    assert args["reward"] == {
        "forward_speed_cap": 0.1,
        "stability_reward_weight": 10.0,
        "healthy_reward": 1.0,
    }
    assert args["terrain"] == {"kind": "rough", "difficulty": 0.4}
    assert Gait.build(args["gait"]) == gaits.LONG.replace(swing={"stride": 0.12})


def test_arguments_reference_is_generated_from_the_groups():
    from pathlib import Path

    from littledog import reference

    text = (Path(__file__).resolve().parents[1] / "docs" / "arguments.md").read_text()
    assert text == reference.markdown(), "run python -m littledog.reference > docs/arguments.md"


_VALUES = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-3, 3),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=4),
    st.lists(st.floats(-1, 1), max_size=4),
)
_KEYS = st.sampled_from(
    ["stride", "duration", "speed", "margin", "height", "push", "swing", "com", "kind", "x"]
)
_TREES = st.recursive(
    _VALUES, lambda inner: st.dictionaries(_KEYS, inner, max_size=3), max_leaves=6
)


@settings(max_examples=150, deadline=None)
@given(
    group=st.sampled_from(["gait", "reward", "physics", "terrain", "domain_randomization"]),
    tree=_TREES,
)
def test_fuzzed_groups_build_or_raise_invalid_argument(group, tree):
    """Whatever a group is given, making an environment either works or raises
    InvalidArgument naming a path inside that group; nothing else escapes."""
    try:
        env = CrawlEnv(**{group: tree})
    except InvalidArgument as err:
        assert err.argument == group or err.argument.startswith(f"{group}.")
    else:
        env.reset(seed=0)
        env.step(np.zeros(6))


def test_import_registers_every_version():
    assert set(littledog._registration.ENV_IDS) <= set(gym.registry)


def test_the_rough_variants_zero_actions_fall_rarely():
    """``CrawlRough-v1`` with zero actions (``gaits.LONG`` alone) on 60 episodes of 20 s on
    seeds no selection used (41000-41059): at most 3 falls. Sized to its claim: at the long
    crawl's measured rate (about 2 %, ``docs/presets.md``) 60 episodes stay within 3 falls with
    a chance of 0.97, at 10 % with one of 0.14 (``scipy.stats.binom.cdf(3, 60, p)``), so a
    regression to a 10 % fall rate fails it."""
    n = 60
    venv = gym.make_vec("littledog/CrawlRough-v1", num_envs=n, threads=2)
    venv.reset(seed=41000)
    ended = np.zeros(n, dtype=bool)
    fell = np.zeros(n, dtype=bool)
    for _ in range(2000):
        _, _, term, trunc, _ = venv.step(np.zeros((n, 6)))
        fell |= term & ~ended
        ended |= term | trunc
        if ended.all():
            break
    assert ended.all()
    assert fell.sum() <= 3, np.flatnonzero(fell) + 41000
