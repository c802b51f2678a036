"""Starting a policy whose observation extends another's: a perception policy
(``perception=True``, 145 entries) from a blind one (60 entries, the same first 60).

``train.py --init-from RUN`` calls :func:`widen` when RUN's observation is shorter than the
new environment's. The new policy is the old one exactly: every weight is copied, and the
first layer of the policy and of the value network gets zero weights on the new inputs, so
the new entries change nothing until training gives them weight (net2net's function-preserving
widening, on the input side). The normalisation statistics of the old entries are the old
run's; those of the new entries are measured over ``WARMUP_STEPS`` steps of the old policy in
the new environment, so they start normalised to about zero mean and unit variance.
"""

from __future__ import annotations

import numpy as np
import torch
from stable_baselines3.common.vec_env import VecNormalize

#: Steps of the old policy in the new environment that measure the new entries' statistics.
WARMUP_STEPS = 2000


def obs_dim(stats: VecNormalize) -> int:
    """The observation length a VecNormalize was made for."""
    return int(np.prod(stats.obs_rms.mean.shape))


def widen(model, old_params: dict, old_stats: VecNormalize, venv: VecNormalize) -> None:
    """Loads `old_params` (``model.get_parameters()`` of a policy on a shorter observation) into
    `model`, whose inputs extend the old ones, and `old_stats` into `venv`'s statistics, as the
    module doc says. Fails if any parameter other than a first layer's weight differs in shape,
    or if the new observation is not longer."""
    old_n, new_n = obs_dim(old_stats), int(np.prod(venv.observation_space.shape))
    if new_n <= old_n:
        raise ValueError(f"the new observation ({new_n}) does not extend the old ({old_n})")
    policy = old_params["policy"]
    new_state = model.policy.state_dict()
    widened = []
    for name, old in policy.items():
        new = new_state[name]
        if old.shape == new.shape:
            new_state[name] = old.clone()
        elif old.dim() == 2 and old.shape[0] == new.shape[0] and old.shape[1] == old_n:
            w = torch.zeros_like(new)
            w[:, :old_n] = old
            new_state[name] = w
            widened.append(name)
        else:
            raise ValueError(f"{name}: {tuple(old.shape)} cannot become {tuple(new.shape)}")
    if not widened:
        raise ValueError("no first layer took the new inputs")
    model.policy.load_state_dict(new_state)
    rms = venv.obs_rms
    rms.mean[:old_n] = old_stats.obs_rms.mean
    rms.var[:old_n] = old_stats.obs_rms.var
    rms.count = old_stats.obs_rms.count
    mean, var = warmup_statistics(model, venv, old_n)
    rms.mean[old_n:] = mean
    rms.var[old_n:] = var
    venv.ret_rms = old_stats.ret_rms


def warmup_statistics(model, venv: VecNormalize, start: int) -> tuple[np.ndarray, np.ndarray]:
    """Mean and variance of the raw observation entries from `start` on, over
    ``WARMUP_STEPS`` steps of `model`'s deterministic policy in `venv` (whose statistics are
    not updated meanwhile)."""
    training = venv.training
    venv.training = False
    obs = venv.reset()
    seen = []
    for _ in range(max(1, WARMUP_STEPS // venv.num_envs)):
        raw = venv.get_original_obs()
        seen.append(raw[:, start:])
        action, _ = model.predict(obs, deterministic=True)
        obs, *_ = venv.step(action)
    venv.training = training
    x = np.concatenate(seen)
    return x.mean(axis=0), np.maximum(x.var(axis=0), 1e-8)
