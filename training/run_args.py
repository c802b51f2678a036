"""A run's environment on the command line and in hyperparameter files: ``--env``,
``--controller`` and ``--env-kwarg`` (``KEY=VALUE``, dotted paths such as
``gait.swing.stride=0.12`` changing one field of the registered configuration), the
registered ids, and a zoo-format hyperparameter entry. ``train.py``, ``rllib_train.py``,
``evaluate.py`` and the research tools share them.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import yaml


def load_hyperparams(path: Path, env_id: str) -> dict[str, Any]:
    """The zoo-format entry for ``env_id`` (strings such as policy_kwargs evaluated)."""
    with path.open() as f:
        table = yaml.safe_load(f)
    if env_id not in table:
        raise SystemExit(f"{path} has no entry for {env_id}")
    return dict(table[env_id])


def env_kwargs(env_id: str, controller: str | None) -> dict[str, Any]:
    """``--controller``'s environment argument: the task-action envs take one (hybrid by
    default), the joint-action ones none."""
    if "/JointCrawl" not in env_id:
        return {"controller": controller or "hybrid"}
    if controller not in (None, "joint"):
        raise SystemExit("--controller applies to the littledog/Crawl environments only")
    return {}


def key_value(text: str) -> tuple[str, Any]:
    """``KEY=VALUE`` as (key, the YAML value): the type of ``--set`` and ``--env-kwarg`` here and
    in evaluate.py."""
    key, sep, value = text.partition("=")
    if not key or not sep:
        raise argparse.ArgumentTypeError(f"expected KEY=VALUE, got {text!r}")
    return key, yaml.safe_load(value)


def add_env_arguments(p: argparse.ArgumentParser) -> None:
    """``--env``, ``--controller`` and ``--env-kwarg``: the environment of a training run, here
    and in rllib_train.py (``env_kwargs`` turns them into the environment's arguments)."""
    p.add_argument("--env", default="littledog/Crawl-v1", choices=sorted(env_ids()))
    p.add_argument("--controller", default=None, help="a Crawl env's controller (default hybrid)")
    p.add_argument(
        "--env-kwarg",
        type=key_value,
        action="append",
        default=None,
        help="an environment argument, KEY=VALUE, on the registered configuration (e.g. "
        "reward.healthy_reward=1.0, gait=timed)",
    )


def env_ids() -> list[str]:
    """The environment ids the SB3 adapter takes."""
    from littledog.sb3 import ENVS

    return list(ENVS)
