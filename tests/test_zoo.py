"""rl-baselines3-zoo's own commands on littledog (tiny budget): ``rl_zoo3.train`` with
training/hyperparams/ppo.yml, ``rl_zoo3.enjoy`` replaying the model, ``rl_zoo3.record_video``
recording it.

Each runs as the user would run it, in a subprocess. ``record_video`` takes no
``--gym-packages`` (DLR-RM/rl-baselines3-zoo#396), so it runs after ``import littledog``
(:data:`RECORD_VIDEO`)."""

import csv
import os
import pickle
import subprocess
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

pytest.importorskip("rl_zoo3")

ENV_ID = "littledog/Crawl-v0"
#: The zoo's folder name for the environment (slashes become dashes).
ENV_NAME = "littledog-Crawl-v0"
PPO_YML = Path(__file__).resolve().parents[1] / "training" / "hyperparams" / "ppo.yml"
#: Tiny budget: two PPO iterations of 2 environments × 64 steps, 50-step episodes (so the
#: monitor logs whole episodes).
N_ENVS, N_STEPS, BUDGET, EPISODE_STEPS = 2, 64, 256, 50
VIDEO_STEPS = 20
#: ``python -m rl_zoo3.record_video`` with littledog registered first.
RECORD_VIDEO = (
    "import littledog, runpy; "
    "runpy.run_module('rl_zoo3.record_video', run_name='__main__', alter_sys=True)"
)


def _run(args: list[str], cwd: Path) -> str:
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    proc = subprocess.run(
        [sys.executable, *args], cwd=cwd, env=env, capture_output=True, text=True, timeout=120
    )
    assert proc.returncode == 0, f"{args[:2]} failed:\n{proc.stdout[-2000:]}\n{proc.stderr[-4000:]}"
    return proc.stdout


@pytest.fixture(scope="module")
def trained(tmp_path_factory) -> Path:
    """The zoo's log folder after ``rl_zoo3.train`` on the tiny budget."""
    logs = tmp_path_factory.mktemp("zoo")
    _run(
        [
            "-m",
            "rl_zoo3.train",
            "--algo",
            "ppo",
            "--env",
            ENV_ID,
            "--gym-packages",
            "littledog",
            "--conf-file",
            str(PPO_YML),
            "-n",
            str(BUDGET),
            "--log-folder",
            str(logs),
            "--seed",
            "0",
            "--device",
            "cpu",
            "--num-threads",
            "1",
            "--eval-freq",
            "-1",
            "--hyperparams",
            f"n_envs:{N_ENVS}",
            f"n_steps:{N_STEPS}",
            "batch_size:64",
            "n_epochs:1",
            "--env-kwargs",
            f"max_episode_steps:{EPISODE_STEPS}",
        ],
        cwd=logs,
    )
    return logs


def _run_folder(logs: Path) -> Path:
    runs = sorted((logs / "ppo").glob(f"{ENV_NAME}_*"))
    assert len(runs) == 1, runs
    return runs[0]


def test_train_saves_a_model_of_the_budget_and_its_statistics(trained):
    from stable_baselines3 import PPO

    run = _run_folder(trained)
    model = PPO.load(run / f"{ENV_NAME}.zip", device="cpu")
    assert model.observation_space.shape == (60,)
    assert model.action_space.shape == (6,)
    assert model.num_timesteps >= BUDGET
    assert model.n_steps == N_STEPS and model.n_envs == N_ENVS
    # ppo.yml's VecNormalize, with statistics gathered over the whole budget.
    with open(run / ENV_NAME / "vecnormalize.pkl", "rb") as f:
        stats = pickle.load(f)
    assert stats.obs_rms.mean.shape == (60,)
    assert stats.obs_rms.count >= BUDGET
    assert stats.norm_obs and stats.norm_reward


def test_train_monitor_logs_whole_episodes_of_every_environment(trained):
    run = _run_folder(trained)
    monitors = sorted(run.glob("*.monitor.csv"))
    assert len(monitors) == N_ENVS
    per_env = BUDGET // N_ENVS
    for path in monitors:
        with path.open() as f:
            assert ENV_ID in f.readline()
            rows = list(csv.DictReader(f))
        lengths = [int(r["l"]) for r in rows]
        # Every episode ends by the step limit at the latest, so each environment's 128 steps
        # hold at least two whole episodes, and no more steps than it took.
        assert len(lengths) >= per_env // EPISODE_STEPS, lengths
        assert all(1 <= n <= EPISODE_STEPS for n in lengths), lengths
        assert per_env - EPISODE_STEPS < sum(lengths) <= per_env, lengths
        assert all(np.isfinite(float(r["r"])) for r in rows)


def test_enjoy_replays_episodes(trained):
    out = _run(
        [
            "-m",
            "rl_zoo3.enjoy",
            "--algo",
            "ppo",
            "--env",
            ENV_ID,
            "--gym-packages",
            "littledog",
            "-f",
            str(trained),
            "-n",
            str(2 * EPISODE_STEPS + 5),
            "--no-render",
            "--device",
            "cpu",
            "--num-threads",
            "1",
            "--seed",
            "0",
        ],
        cwd=trained,
    )
    assert "Loading running average" in out
    # The step limit the model was trained with (args.yml) holds: episodes end by step 50.
    lengths = [
        int(line.split()[-1]) for line in out.splitlines() if line.startswith("Episode Length")
    ]
    assert len(lengths) >= 2, out[-2000:]
    assert all(1 <= n <= EPISODE_STEPS for n in lengths), lengths


def test_record_video_writes_frames_of_the_render_size(trained, tmp_path):
    imageio = pytest.importorskip("imageio")
    _run(
        [
            "-c",
            RECORD_VIDEO,
            "--algo",
            "ppo",
            "--env",
            ENV_ID,
            "-f",
            str(trained),
            "-n",
            str(VIDEO_STEPS),
            "-o",
            str(tmp_path),
            "--seed",
            "0",
        ],
        cwd=tmp_path,
    )
    videos = list(tmp_path.glob(f"*{ENV_NAME}*.mp4"))
    assert len(videos) == 1, list(tmp_path.iterdir())
    env = gym.make(ENV_ID, render_mode="rgb_array")
    env.reset(seed=0)
    shape = env.render().shape
    env.close()
    with imageio.get_reader(videos[0]) as reader:
        fps = reader.get_meta_data()["fps"]
        frames = list(reader.iter_data())  # (len(reader) is inf for a stream)
    # The reset frame and one per step, at the environment's real-time rate.
    assert len(frames) == VIDEO_STEPS + 1
    assert fps == pytest.approx(env.metadata["render_fps"])
    assert all(frame.shape == shape for frame in frames)
    assert min(float(frame.std()) for frame in frames) > 5.0  # pictures, not blank frames
