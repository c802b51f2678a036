"""A terrain curriculum (legged_gym's terrain levels): each training environment has its own
difficulty; an environment whose episode crosses the board moves up a level, one that falls
before the board's middle moves down, and the others stay. With ``promote_x``
(``train.py --curriculum-promote-x X``) an episode that ends without a fall past X also moves
up, as legged_gym promotes on the distance walked: a slow, statically stable crawl that never
crosses the 1.2 m board in 20 s (7.5 cm/s) otherwise stays on the flat board for good.

``train.py --terrain-curriculum START:STEP:MAX`` adds :class:`TerrainCurriculum`. The level
changes from the environment's next episode on (the vector env resets an ended environment in
the step that ended it, so a new level waits one episode). The levels are saved in
``RUN/curriculum.json`` after every rollout and read back by ``--resume``; ``RUN/curriculum.csv``
logs their mean.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

#: Where the boards are along x, m (terrain/boards.rs: the pad ends at 0.3, a board is 1.2
#: long): crossing means the COM got past its end, falling short means a fall before its
#: middle.
BOARD_END_X = 1.5
BOARD_MIDDLE_X = 0.9


def parse(text: str) -> tuple[float, float, float]:
    """``START:STEP:MAX`` as three difficulties in [0, 1]."""
    try:
        start, step, top = (float(v) for v in text.split(":"))
    except ValueError as e:
        raise ValueError(f"expected START:STEP:MAX, got {text!r}") from e
    if not (0 <= start <= top <= 1 and 0 < step <= 1):
        raise ValueError(f"need 0 <= START <= MAX <= 1 and 0 < STEP <= 1, got {text!r}")
    return start, step, top


class TerrainCurriculum(BaseCallback):
    def __init__(
        self,
        run: Path,
        start: float,
        step: float,
        top: float,
        resume: bool,
        promote_x: float | None = None,
    ):
        super().__init__(verbose=0)
        if promote_x is not None and not 0 < promote_x <= BOARD_END_X:
            raise ValueError(f"promote_x must be in (0, {BOARD_END_X}] m, got {promote_x}")
        self.promote_x = promote_x
        self.path, self.log = run / "curriculum.json", run / "curriculum.csv"
        self.start, self.step, self.top = start, step, top
        self.levels: np.ndarray | None = None
        self.resume = resume

    def _on_training_start(self) -> None:
        n = self.training_env.num_envs
        self.levels = np.full(n, self.start)
        if self.resume and self.path.is_file():
            saved = np.asarray(json.loads(self.path.read_text())["levels"], dtype=float)
            if saved.shape == (n,):
                self.levels = saved
        elif not self.resume:
            self.log.write_text("timesteps,mean_level,min_level,max_level\n")
        for i, d in enumerate(self.levels):
            self.training_env.env_method("set_terrain_difficulty", float(d), indices=[i])

    def _on_step(self) -> bool:
        for i, (done, info) in enumerate(
            zip(self.locals["dones"], self.locals["infos"], strict=True)
        ):
            if not done:
                continue
            x = float(info["x_position"])
            fell = not info.get("TimeLimit.truncated", False)
            level = self.levels[i]
            walked = self.promote_x is not None and not fell and x >= self.promote_x
            if x >= BOARD_END_X or walked:
                level = min(self.top, level + self.step)
            elif fell and x < BOARD_MIDDLE_X:
                level = max(0.0, level - self.step)
            if level != self.levels[i]:
                self.levels[i] = level
                self.training_env.env_method("set_terrain_difficulty", float(level), indices=[i])
        return True

    def _on_rollout_end(self) -> None:
        self.path.write_text(json.dumps({"levels": [float(v) for v in self.levels]}))
        with self.log.open("a") as f:
            v = self.levels
            f.write(f"{self.num_timesteps},{v.mean():.4f},{v.min():.4f},{v.max():.4f}\n")
