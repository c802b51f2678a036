"""Walking checks during training: every ``freq`` environment steps, a few deterministic
episodes of the policy being trained, their forward speed and falls, appended to
``RUN/speed_eval.csv``. ``compare.py`` reads from them when each run first walked (the target
speed with no fall), its measure of sample efficiency.

The episodes use their own seeds (``SEED_BASE`` + episode index, the same at every check),
apart from the training environments' and from the final evaluation's (1000 and up).
"""

from __future__ import annotations

import csv
import time
from pathlib import Path

import gymnasium as gym
import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

from littledog.config import env_arguments

#: Seeds of the check episodes: SEED_BASE, SEED_BASE + 1, ...
SEED_BASE = 5000
#: The columns of speed_eval.csv.
COLUMNS = ["timesteps", "episodes", "falls", "speed_cm_s", "wall_s"]


def first_walk(path: Path, speed_cm_s: float = 7.2) -> int | None:
    """The timesteps of the first check with every episode standing and a mean speed of at
    least ``speed_cm_s`` (None if no check reached it, or the file does not exist)."""
    if not path.is_file():
        return None
    with path.open(newline="") as f:
        for row in csv.DictReader(f):
            if int(row["falls"]) == 0 and float(row["speed_cm_s"]) >= speed_cm_s:
                return int(row["timesteps"])
    return None


def truncate(path: Path, timesteps: int) -> None:
    """Drops the checks after ``timesteps`` from ``path`` (a run resumed from a checkpoint at
    ``timesteps`` trains those steps again; its checks replace the interrupted process's)."""
    if not path.is_file():
        return
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, COLUMNS)
        w.writeheader()
        w.writerows(r for r in rows if int(r["timesteps"]) <= timesteps)


class SpeedEvalCallback(BaseCallback):
    """Every ``freq`` steps, ``episodes`` deterministic episodes of at most ``max_steps``
    steps in a fresh ``env_id`` environment, observations normalised with the training
    statistics; one row of :data:`COLUMNS` appended to ``path`` per check."""

    def __init__(
        self,
        path: Path,
        env_id: str,
        env_kwargs: dict,
        freq: int,
        episodes: int = 5,
        max_steps: int = 2000,
    ):
        super().__init__(verbose=0)
        self.path = Path(path)
        self.env_id, self.env_kwargs = env_id, dict(env_kwargs)
        self.freq, self.episodes, self.max_steps = int(freq), int(episodes), int(max_steps)
        self._next = None
        self._env = None

    def _on_training_start(self) -> None:
        done = self.num_timesteps // self.freq
        self._next = (done + 1) * self.freq
        if not self.path.is_file():
            with self.path.open("w", newline="") as f:
                csv.writer(f).writerow(COLUMNS)

    def _on_step(self) -> bool:
        if self.num_timesteps >= self._next:
            self._next += self.freq
            self.check()
        return True

    def check(self) -> dict:
        """Runs the episodes now (``episodes.run_episode``'s, with the training statistics as
        the observation normaliser) and appends their row."""
        import episodes  # a sibling (training/)

        if self._env is None:
            self._env = gym.make(self.env_id, **env_arguments(self.env_id, self.env_kwargs))
        norm = self.model.get_vec_normalize_env()
        started = time.perf_counter()
        episodes = [
            episodes.run_episode(self._env, self.model, norm, SEED_BASE + i, False, self.max_steps)
            for i in range(self.episodes)
        ]
        falls = sum(ep["fell"] for ep in episodes)
        speeds = [
            (ep["rows"][-1]["x_position"] - ep["x0"]) / (len(ep["rows"]) * ep["dt"])
            for ep in episodes
        ]
        row = {
            "timesteps": int(self.num_timesteps),
            "episodes": self.episodes,
            "falls": falls,
            "speed_cm_s": round(100 * float(np.mean(speeds)), 4),
            "wall_s": round(time.perf_counter() - started, 3),
        }
        with self.path.open("a", newline="") as f:
            csv.writer(f).writerow([row[c] for c in COLUMNS])
        return row

    def _on_training_end(self) -> None:
        if self._env is not None:
            self._env.close()
            self._env = None
