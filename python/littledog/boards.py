"""Pictures of the terrain boards: for each board, a rendered frame of the robot on its start
pad and the board's height map from above.

Usage::

    python -m littledog.boards --out docs/terrain [--difficulty 1.0] [--seed 0]

writes ``OUT/boards.png`` (every board, one row each) at the given difficulty (the program's
10.7 cm obstacles at 1.0) from the given seed.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from littledog.envs import TERRAINS, CrawlEnv


def draw(out: Path, difficulty: float, seed: int) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    boards = [t for t in TERRAINS if t != "flat"]
    fig, axes = plt.subplots(
        len(boards), 2, figsize=(12, 2.6 * len(boards)), width_ratios=[1, 2.2], squeeze=False
    )
    for row, name in zip(axes, boards, strict=True):
        env = CrawlEnv(
            terrain={"kind": name, "difficulty": difficulty}, render_mode="rgb_array", width=360
        )
        env.reset(seed=seed)
        row[0].imshow(env.render())
        row[0].set_axis_off()
        row[0].set_title(f'terrain="{name}"', fontsize=10)
        heights, x0, y0, cell = env.terrain_map()
        ny, nx = heights.shape
        extent = (x0, x0 + (nx - 1) * cell, y0, y0 + (ny - 1) * cell)
        shown = row[1].imshow(100 * heights, origin="lower", extent=extent, cmap="terrain", vmin=0)
        row[1].set_xlabel("x (m)")
        row[1].set_ylabel("y (m)")
        row[1].set_title(
            f"height map, difficulty {difficulty} (highest {100 * np.max(heights):.1f} cm)",
            fontsize=10,
        )
        fig.colorbar(shown, ax=row[1], label="cm", shrink=0.9)
    fig.tight_layout()
    out.mkdir(parents=True, exist_ok=True)
    path = out / "boards.png"
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--out", type=Path, default=Path("docs/terrain"))
    p.add_argument("--difficulty", type=float, default=1.0)
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args(argv)
    print(f"wrote {draw(args.out, args.difficulty, args.seed)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
