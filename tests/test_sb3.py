"""The stable-baselines3 adapter: SB3's VecEnv semantics, and PPO training through
VecNormalize(VecMonitor(...))."""

import numpy as np
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

from littledog.envs_v0 import CrawlEnv
from littledog.sb3 import SB3CrawlVecEnv


def test_same_step_autoreset_with_terminal_observation_and_time_limit():
    venv = SB3CrawlVecEnv(num_envs=2, seed=0, max_episode_steps=25)
    obs = venv.reset()
    assert obs.shape == (2, 60) and obs.dtype == np.float32
    for _ in range(25):
        obs, rewards, dones, infos = venv.step(np.zeros((2, 6)))
        assert rewards.dtype == np.float32
    assert dones.all()
    for info in infos:
        assert info["TimeLimit.truncated"] is True
        assert info["terminal_observation"].shape == (60,)
        assert not np.array_equal(info["terminal_observation"], obs[0])
    # The first observations after the autoreset are those of a fresh episode.
    assert abs(float(obs[0, 0]) - 0.143) < 0.01


def test_adapter_matches_single_environments():
    venv = SB3CrawlVecEnv(num_envs=2, seed=7)
    obs = venv.reset()
    rng = np.random.default_rng(1)
    acts = rng.uniform(-1, 1, (40, 2, 6))
    singles = [CrawlEnv(), CrawlEnv()]
    for i, env in enumerate(singles):
        o, _ = env.reset(seed=7 + i)
        np.testing.assert_array_equal(o, obs[i])
    for a in acts:
        obs, rewards, dones, _ = venv.step(a)
        for i, env in enumerate(singles):
            o, r, term, trunc, _ = env.step(a[i])
            if not (term or trunc):
                np.testing.assert_array_equal(o, obs[i])
            assert np.float32(r) == rewards[i]


def test_ppo_trains_through_vec_normalize_and_vec_monitor():
    torch.set_num_threads(1)
    venv = VecNormalize(VecMonitor(SB3CrawlVecEnv(num_envs=2, seed=0, max_episode_steps=200)))
    model = PPO("MlpPolicy", venv, n_steps=256, batch_size=128, n_epochs=2, seed=0, device="cpu")
    model.learn(total_timesteps=2048)
    assert model.num_timesteps >= 2048
    obs = venv.reset()
    action, _ = model.predict(obs, deterministic=True)
    assert action.shape == (2, 6) and np.isfinite(action).all()
