"""Figures of the paper's four test cases from the output of ``littledog cases --out DIR``.

Usage::

    python -m littledog.cases --plot DIR       # the figures
    python -m littledog.cases --markdown DIR   # DIR/cases.csv as the README's table

writes, next to ``DIR/cases.csv``:

- ``case{N}.png`` (like the paper's Figs 2, 3, 5, 6): commanded vs actual trajectory of the
  commanded task for each controller (COM seen from above in cases 1-2, the swing foot seen
  from the side in cases 3-4), over the measured window;
- ``case2_zmp.png`` (like its Fig 4): ZMP vs COM with the support triangle in case 2.

One panel per run in the table: the three controllers, and in the directories of
``littledog cases --replay`` (``DIR/replay_friction_F``) the hybrid's commands played back.
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import numpy as np

from littledog.envs import CONTROLLERS

TITLES = {
    "single_leg": "Single-leg IK",
    "workspace_centering": "Whole-body, workspace centering",
    "hybrid": "Whole-body, hybrid",
    "hybrid_replay": "Hybrid's commands, played back",
}
CASE_TITLES = {
    1: "Case 1: COM figure-8, 4 feet, 2 s",
    2: "Case 2: COM figure-8, 3 feet, 3 s",
    3: "Case 3: small fast swing-foot figure-8, 1 s",
    4: "Case 4: very large slow swing-foot figure-8, 15 s",
}


def load_series(path: Path) -> dict[str, np.ndarray]:
    """One run's time series as a dict of float arrays (column name -> values)."""
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return {}
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def load_table(path: Path) -> list[dict[str, str]]:
    """The rows of cases.csv."""
    with path.open(newline="") as f:
        return list(csv.DictReader(f))


def runs_of(table: list[dict[str, str]]) -> list[str]:
    """The runs (controller labels) of the table, the three controllers first."""
    labels = list(dict.fromkeys(r["controller"] for r in table))
    return [c for c in CONTROLLERS if c in labels] + [c for c in labels if c not in CONTROLLERS]


def _axes_for(case: int) -> tuple[str, str, str, str]:
    """(task prefix, horizontal axis, vertical axis, axis labels) for a case's trajectory."""
    if case in (1, 2):
        return "com", "x", "y", "COM seen from above"
    return "swing", "x", "z", "FR foot seen from the side"


def plot_case(directory: Path, case: int, table: list[dict[str, str]]):
    """Commanded vs actual trajectory for the three controllers of one case."""
    import matplotlib.pyplot as plt

    prefix, h, v, label = _axes_for(case)
    runs = runs_of(table)
    fig, axes = plt.subplots(1, len(runs), figsize=(4.4 * len(runs), 4.4))
    limits = None
    for ax, controller in zip(axes, runs, strict=True):
        s = load_series(directory / "series" / f"case{case}_{controller}.csv")
        row = next(r for r in table if int(r["case"]) == case and r["controller"] == controller)
        if s:
            m = s["measuring"] > 0.5
            scale = 100.0  # cm
            des_h = s[f"{prefix}_des_{h}"][m] * scale
            des_v = s[f"{prefix}_des_{v}"][m] * scale
            ax.plot(des_h, des_v, color="tab:red", lw=1.5, label="commanded")
            if limits is None and des_h.size:
                # Frame the commanded figure with half its size around it, for every panel.
                span = max(np.ptp(des_h), np.ptp(des_v))
                ch, cv = (des_h.max() + des_h.min()) / 2, (des_v.max() + des_v.min()) / 2
                limits = (ch - span, ch + span, cv - span, cv + span)
            ax.plot(
                s[f"{prefix}_{h}"] * scale,
                s[f"{prefix}_{v}"] * scale,
                color="tab:blue",
                lw=0.6,
                alpha=0.35,
                label="actual (whole run)",
            )
            ax.plot(
                s[f"{prefix}_{h}"][m] * scale,
                s[f"{prefix}_{v}"][m] * scale,
                color="tab:blue",
                lw=1.2,
                label="actual (measured)",
            )
        fell = row["fell"] == "true"
        rms = float(row["rms_error_m"]) * 1000
        status = f"fell at {float(row['fall_time_s']):.1f} s" if fell else "did not fall"
        rms_text = "n/a" if np.isnan(rms) else f"{rms:.1f} mm"
        ax.set_title(f"{TITLES[controller]}\nRMS {rms_text}, {status}", fontsize=10)
        ax.set_xlabel(f"{h} (cm)")
        ax.grid(alpha=0.3)
    for ax in axes:
        if limits is not None:
            ax.set_xlim(limits[0], limits[1])
            ax.set_ylim(limits[2], limits[3])
        ax.set_aspect("equal", adjustable="box")
    axes[0].set_ylabel(f"{v} (cm)")
    axes[0].legend(fontsize=8, loc="best")
    fig.suptitle(f"{CASE_TITLES[case]} ({label})")
    fig.tight_layout()
    out = directory / f"case{case}.png"
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def plot_zmp(directory: Path, table: list[dict[str, str]]):
    """Case 2: ZMP vs COM over the support triangle, like the paper's Fig 4."""
    import matplotlib.pyplot as plt

    runs = runs_of(table)
    fig, axes = plt.subplots(1, len(runs), figsize=(4.4 * len(runs), 4.6))
    for ax, controller in zip(axes, runs, strict=True):
        s = load_series(directory / "series" / f"case2_{controller}.csv")
        if not s:
            continue
        m = s["measuring"] > 0.5
        title = TITLES[controller]
        if not m.any():
            m = np.ones_like(s["t"], dtype=bool)
            title += "\n(fell before the measured window: whole run)"
        k = int(np.argmax(m))
        tri = np.array([[s[f"{leg}_x"][k], s[f"{leg}_y"][k]] for leg in ("FL", "HL", "HR")])
        tri = np.vstack([tri, tri[:1]]) * 100
        ax.fill(tri[:, 0], tri[:, 1], color="0.9", label="support triangle")
        ax.plot(tri[:, 0], tri[:, 1], color="0.5", lw=1)
        ax.plot(s["zmp_x"][m] * 100, s["zmp_y"][m] * 100, color="tab:red", lw=0.8, label="ZMP")
        ax.plot(s["com_x"][m] * 100, s["com_y"][m] * 100, color="tab:blue", lw=1.2, label="COM")
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("x (cm)")
        pad = 3.0
        ax.set_xlim(tri[:, 0].min() - pad, tri[:, 0].max() + pad)
        ax.set_ylim(tri[:, 1].min() - pad, tri[:, 1].max() + pad)
        ax.set_aspect("equal", adjustable="box")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("y (cm)")
    axes[0].legend(fontsize=8)
    fig.suptitle("Case 2: ZMP vs COM ground projection (measured window)")
    fig.tight_layout()
    out = directory / "case2_zmp.png"
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def markdown_table(table: list[dict[str, str]]) -> str:
    """The rows of cases.csv as a Markdown table (millimetres and degrees), as the README has
    them."""

    def mm(key: str, row: dict[str, str], digits: int = 2) -> str:
        x = float(row[key]) * 1000
        return "–" if np.isnan(x) else f"{x:.{digits}f}".replace("-", "−")

    lines = [
        "| case | run | RMS error (mm) | fell | max ZMP–COM (mm) | min margin (mm) "
        "| max slip (mm) | body rotation RMS (°) | limit activations |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in table:
        fell = f"at {float(r['fall_time_s']):.1f} s" if r["fell"] == "true" else "no"
        rot = float(r["body_rotation_rms_rad"])
        lines.append(
            f"| {r['case']} | {r['controller']} | {mm('rms_error_m', r)} | {fell} "
            f"| {mm('max_zmp_com_m', r, 1)} | {mm('min_stability_margin_m', r, 1)} "
            f"| {mm('max_slip_m', r, 1)} | "
            f"{'–' if np.isnan(rot) else f'{np.degrees(rot):.2f}'} | {r['limit_activations']} |"
        )
    return "\n".join(lines)


def plot_all(directory: Path) -> list[Path]:
    """Every figure; returns their paths."""
    import matplotlib

    matplotlib.use("Agg")
    table = load_table(directory / "cases.csv")
    outs = [plot_case(directory, case, table) for case in (1, 2, 3, 4)]
    outs.append(plot_zmp(directory, table))
    return outs


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m littledog.cases",
        description="Plot the output of `littledog cases --out DIR`.",
    )
    what = parser.add_mutually_exclusive_group(required=True)
    what.add_argument("--plot", type=Path, metavar="DIR", help="write the figures")
    what.add_argument("--markdown", type=Path, metavar="DIR", help="print the table")
    args = parser.parse_args(argv)
    directory = args.plot or args.markdown
    if not (directory / "cases.csv").is_file():
        parser.error(f"{directory}/cases.csv not found: run `littledog cases --out {directory}`")
    if args.markdown:
        print(markdown_table(load_table(directory / "cases.csv")))
        return 0
    for path in plot_all(directory):
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
