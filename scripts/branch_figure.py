#!/usr/bin/python3
"""Figure of a traced snap-off branch: F_res, alpha and Pi_a/Pi_a0 against the
pull, displacement control (history.csv) against path following (branch.csv).

    scripts/branch_figure.py RUN_DIRECTORY OUT.png

RUN_DIRECTORY is the Output/Directory of a run with Path following/Enabled.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read(path):
    return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(path))]


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    run, out = sys.argv[1:]
    history, branch = read(os.path.join(run, "history.csv")), read(os.path.join(run, "branch.csv"))
    summary = json.load(open(os.path.join(run, "summary.json")))
    Pi_a0 = summary["Pi_a0_aJ"]
    d = summary["points"]["d"]
    low = branch[0]["ubar_nm"] - 0.5
    shown = [h for h in history if h["ubar_nm"] >= low]
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for ax, key, label, scale in ((axes[0], "F_res_nN", "F_res (nN)", 1.),
                                  (axes[1], "alpha_deg", "alpha (deg)", 1.),
                                  (axes[2], "Pi_a_aJ", "Pi_a / Pi_a0", 1. / Pi_a0)):
        ax.plot([b["ubar_nm"] for b in branch], [b[key] * scale for b in branch], "-",
                color="C1", label="path following (branch.csv)")
        ax.plot([h["ubar_nm"] for h in shown], [h[key] * scale for h in shown], "o--",
                color="C0", ms=4, label="displacement control (history.csv)")
        ax.plot([d["ubar_nm"]], [d[key] * scale], "k*", ms=10, label="d")
        ax.set_xlabel("ubar (nm)")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("Snap-off of Type I at 30 deg (60 x 3 cells): the branch through d", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
