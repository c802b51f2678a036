"""Two evaluations of the same seeds compared episode by episode (issue 40: the policy must do
clearly better than its reference gait's zero actions): each seed's forward speed in both,
Wilcoxon's signed-rank test on the paired differences, the falls in both with Fisher's exact
test (``scipy.stats``), and the share of seeds where ``a`` did better, standing and faster or
standing where ``b`` fell (a falling gait can dive forward faster than it walks).

Usage::

    python training/research/paired_episodes.py OUT_A/metrics.json OUT_B/metrics.json

Both files are ``training/evaluate.py``'s, on the same ``--seeds`` (an error otherwise).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
from scipy import stats


def compare(a: dict, b: dict) -> dict:
    """Speeds and falls of evaluation ``a`` against ``b``, paired by seed."""
    ea = {e["seed"]: e for e in a["per_episode"]}
    eb = {e["seed"]: e for e in b["per_episode"]}
    if set(ea) != set(eb):
        raise SystemExit("the evaluations played different seeds")
    seeds = sorted(ea)
    va = np.array([ea[s]["forward_speed_cm_s"] for s in seeds])
    vb = np.array([eb[s]["forward_speed_cm_s"] for s in seeds])
    fell_a = np.array([ea[s]["fell"] for s in seeds], dtype=bool)
    fell_b = np.array([eb[s]["fell"] for s in seeds], dtype=bool)
    fa, fb = int(fell_a.sum()), int(fell_b.sum())
    n = len(seeds)
    return {
        "episodes": n,
        "speed_a_cm_s": float(va.mean()),
        "speed_b_cm_s": float(vb.mean()),
        "speed_difference_median_cm_s": float(np.median(va - vb)),
        "a_faster_share": float(np.mean(va > vb)),
        "a_better_share": float(np.mean(~fell_a & (fell_b | (va > vb)))),
        "wilcoxon_p": float(stats.wilcoxon(va, vb).pvalue),
        "falls_a": fa,
        "falls_b": fb,
        "fisher_p": float(stats.fisher_exact([[fa, n - fa], [fb, n - fb]]).pvalue),
    }


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("a", type=Path)
    p.add_argument("b", type=Path)
    args = p.parse_args(argv)
    result = compare(json.loads(args.a.read_text()), json.loads(args.b.read_text()))
    for k, v in result.items():
        print(f"{k:32s} {v}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
