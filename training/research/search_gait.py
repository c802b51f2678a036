"""Search a configuration's reference-gait options for the fastest crawl that does not fall.

Usage::

    python training/research/search_gait.py littledog/CrawlRough-v1 --trials 50 --episodes 40 \\
        --seed 1000 --workers 2 --out out/search --space gait.swing.stride=0.12:0.16

RUN is a run folder (only its ``config.yml`` is read) or a registered id, played with zero
actions as ``evaluate.py RUN --zero-actions`` plays it: the environment's own gait, the
reference swing under the gate and guard, with no policy. Each trial sets the options of the
search space (``SPACE``, or the ``--space KEY=LOW:HIGH`` given: a version 0 keyword, which on a
version 1 environment means its path, or a path such as ``gait.swing.stride``; ``KEY[i]`` is
element ``i`` of a list option such as ``swing_reach``) to values that optuna's TPE sampler
draws within their ranges, plays ``--episodes`` episodes of ``--max-seconds`` on seeds S, S+1,
… and scores the trial by its mean forward speed (cm/s) less ``--fall-cost`` per fall. The
first trial is the configuration as it is (``--env-kwarg`` overrides applied), so the search
starts from it, when it has a value within range for every option of the space.
The sampler is seeded (``--sampler-seed``) and every episode depends only on its seed, so
the same arguments give the same trials, for any ``--workers``.

Writes ``OUT/trials.csv`` (one row per trial: its options, falls, speed and score, written as
the search goes) and ``OUT/best/config.yml``, the configuration with the best trial's options,
which ``evaluate.py OUT/best --zero-actions`` plays again, on other seeds too.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # training/, for its siblings

import argparse
import copy
import csv
import math
import warnings
from pathlib import Path

import episodes
import evaluate
import gait_metrics
import gymnasium as gym
import optuna
import yaml

import littledog
from littledog import gaits
from littledog.config import CORE_KEYWORDS, Group, merge

#: The default search space: the reference gait's numeric options (README, "Rough ground")
#: and their ranges, each about the timed reference crawl's value. Project choice: wide enough
#: to reach the gait's known failures on each side (a lift-off margin above about 1.5 cm stops
#: the crawl at the gate; swings of 0.3 s and strides of 14 cm fall in most episodes at
#: difficulty 0.4, `docs/presets.md`), the forward reach up to 9 cm (the leg's
#: 17.7 cm reaches about 13 cm forward of the hip at the body's 11 cm), and the touch-down
#: load from a graze to a third of what a foot bears in a three-foot stance (27 N / 3).
SPACE: dict[str, tuple[float, float]] = {
    "swing_stride": (0.10, 0.17),
    "swing_reach[0]": (0.06, 0.09),
    "com_speed": (0.03, 0.08),
    "swing_duration": (0.28, 0.42),
    "com_height": (0.10, 0.125),
    "com_guard_margin": (0.003, 0.02),
    "swing_lift_margin": (0.0, 0.02),
    "swing_lift_height": (0.035, 0.06),
    "foothold_search": (0.015, 0.04),
    "swing_touchdown_speed": (0.1, 0.3),
    "swing_touchdown_force": (1.0, 10.0),
}

#: Speed given up per fall in a trial's score, cm/s. Project choice: the goal allows one fall
#: in 20 episodes, so over 40 episodes a trial falling 3 more times has to be about 2 cm/s
#: faster, a third of the goal's 7.2 cm/s, to score higher.
FALL_COST_CM_S = 0.7

#: Trials drawn at random before TPE models the scores (optuna's default is 10; project
#: choice: two per option of the default space).
STARTUP_TRIALS = 20


def space_entry(s: str) -> tuple[str, tuple[float, float]]:
    """``KEY=LOW:HIGH`` as (KEY, (LOW, HIGH)), for ``--space``."""
    key, sep, rng = s.partition("=")
    low, colon, high = rng.partition(":")
    try:
        bounds = (float(low), float(high))
    except ValueError:
        bounds = None
    if not (sep and colon and key and bounds and all(map(math.isfinite, bounds))):
        raise argparse.ArgumentTypeError(f"expected KEY=LOW:HIGH with finite numbers, got {s!r}")
    if not bounds[0] < bounds[1]:
        raise argparse.ArgumentTypeError(f"{key}: LOW must be below HIGH, got {rng}")
    return key, bounds


def split_key(key: str) -> tuple[str, int | None]:
    """``"swing_reach[0]"`` as ``("swing_reach", 0)``; ``"com_speed"`` as ``("com_speed", None)``
    (a key without an index)."""
    if key.endswith("]") and "[" in key:
        name, index = key[:-1].split("[", 1)
        return name, int(index)
    return key, None


def option_path(env_id: str, key: str) -> str:
    """Where ``key`` (a version 0 keyword such as ``swing_stride``, or a version 1 path such as
    ``gait.swing.stride``, either with an optional ``[i]``) sits in ``env_id``'s arguments:
    version 1's environments take the path of a version 0 keyword
    (``littledog.config.CORE_KEYWORDS``), so the default space fits either version."""
    name, index = split_key(key)
    if not env_id.endswith("-v0"):
        name = CORE_KEYWORDS.get(name, name)
    return name if index is None else f"{name}[{index}]"


def _at(kwargs: dict, name: str):
    """The value at ``name`` (a keyword, or a dotted path into the groups; a preset's name or a
    group instance is read as its fields)."""
    node = kwargs
    for part in name.split("."):
        if isinstance(node, str):
            node = gaits.get(node).to_dict()
        elif isinstance(node, Group):
            node = node.to_dict()
        node = node.get(part) if isinstance(node, dict) else None
    return node


def current_values(kwargs: dict, space: dict, env_id: str) -> dict[str, float]:
    """The configuration's own values of the space's options (``None`` where it has none)."""
    values = {}
    for key in space:
        name, index = split_key(option_path(env_id, key))
        value = _at(kwargs, name)
        values[key] = value if index is None or value is None else value[index]
    return values


def with_values(kwargs: dict, values: dict[str, float], env_id: str) -> dict:
    """A copy of the environment arguments ``kwargs`` with the space's ``values`` set (each
    at :func:`option_path`; a dotted path changes one field of its group)."""
    out = copy.deepcopy(kwargs)
    for key, value in values.items():
        name, index = split_key(option_path(env_id, key))
        if index is None:
            out = merge(out, {name: float(value)})
        else:
            items = list(_at(out, name))
            items[index] = float(value)
            out = merge(out, {name: items})
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("run", type=Path)
    p.add_argument("--trials", type=int, default=50)
    p.add_argument("--episodes", type=int, default=40)
    p.add_argument("--seed", type=int, default=1000, help="the first episode's seed")
    p.add_argument("--max-seconds", type=float, default=20.0)
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--fall-cost", type=float, default=FALL_COST_CM_S, help="cm/s per fall")
    p.add_argument("--sampler-seed", type=int, default=1)
    p.add_argument(
        "--space",
        action="append",
        type=space_entry,
        metavar="KEY=LOW:HIGH",
        help="search this option in this range (repeatable; default: SPACE)",
    )
    evaluate.add_override_arguments(p)
    args = p.parse_args(argv)
    if args.trials < 1 or args.episodes < 1:
        p.error("--trials and --episodes must be at least 1")
    space = dict(args.space) if args.space else SPACE
    config = episodes.run_config(args.run, dict(args.env_kwarg))
    kwargs = config["env_kwargs"]
    try:
        start = current_values(kwargs, space, config["env_id"])
        # Both ends of every range must make a valid environment (checks names and ranges).
        for end in (0, 1):
            values = {k: b[end] for k, b in space.items()}
            gym.make(config["env_id"], **with_values(kwargs, values, config["env_id"])).close()
        env = gym.make(config["env_id"], **kwargs)
    except (KeyError, IndexError, TypeError, ValueError) as e:
        p.error(f"the search space does not fit {args.run}'s environment: {e}")
    max_steps = int(round(args.max_seconds / env.unwrapped.dt))
    zeros = [0.0] * env.action_space.shape[0]
    env.close()
    seeds = [args.seed + i for i in range(args.episodes)]
    args.out.mkdir(parents=True, exist_ok=True)
    mass = littledog.Robot().total_mass

    def objective(trial: optuna.Trial) -> float:
        values = {k: trial.suggest_float(k, *b) for k, b in space.items()}
        overrides = with_values(kwargs, values, config["env_id"])
        played = episodes.play(args.run, overrides, seeds, max_steps, zeros, args.workers)
        m = gait_metrics.metrics(played, mass)
        speed, falls = m["mean_forward_speed_cm_s"], m["falls"]
        score = speed - args.fall_cost * falls
        rows.writerow([trial.number, *values.values(), falls, f"{speed:.4f}", f"{score:.4f}"])
        table.flush()
        print(f"trial {trial.number}: {falls} falls, {speed:.2f} cm/s, {values}", flush=True)
        return score

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)
    sampler = optuna.samplers.TPESampler(
        seed=args.sampler_seed, n_startup_trials=STARTUP_TRIALS, multivariate=True
    )
    study = optuna.create_study(direction="maximize", sampler=sampler)
    inside = {k: v for k, v in start.items() if v is not None and space[k][0] <= v <= space[k][1]}
    if len(inside) == len(space):
        study.enqueue_trial(inside)
    with open(args.out / "trials.csv", "w", newline="") as table:
        rows = csv.writer(table)
        rows.writerow(["trial", *space, "falls", "speed_cm_s", "score"])
        study.optimize(objective, n_trials=args.trials)
    best = study.best_trial
    (args.out / "best").mkdir(exist_ok=True)
    config["env_kwargs"] = with_values(kwargs, best.params, config["env_id"])
    (args.out / "best" / "config.yml").write_text(
        f"# The best of {len(study.trials)} trials of training/research/search_gait.py"
        f" on {args.run}\n"
        f"# (trial {best.number}, score {best.value:.4f}; {args.out / 'trials.csv'}).\n"
        + yaml.safe_dump(config, sort_keys=False)
    )
    print(f"best: trial {best.number}, score {best.value:.3f}; wrote {args.out}/trials.csv, best/")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
