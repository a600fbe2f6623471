#!/usr/bin/python3
"""Figure of traced branches: F_res, the contact length and alpha against the
pull, displacement control (history.csv of the first run) against path
following (branch.csv of each run), with the first run's instabilities (limit
points and jumps) drawn from the state before to the state it landed on.

    scripts/branch_figure.py RUN_DIRECTORY [RUN_DIRECTORY ...] OUT.png

Each RUN_DIRECTORY is the Output/Directory of a run with Path following/Enabled
of the same scene; they may differ in where the branch starts and in the
friction along it (each branch is labelled with both).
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


def title(summary):
    p = summary["parameters"]
    loading, mesh, pf = p["Loading"], p["Mesh"], p["Path following"]
    kind = loading["Type"]
    angle = (f"{loading['Peeling angle']} deg" if kind == "I" else
             f"theta_sh = {loading['Shaft angle']} deg")
    return (f"Type {kind} at {angle} ({mesh['Cells along length']} x "
            f"{mesh['Cells through height']} cells of degree {mesh['Polynomial degree']}): "
            f"branches through the {pf['Through']}")


def label(summary, branch):
    pf = summary["parameters"]["Path following"]
    return (f"path following from {branch[0]['ubar_nm']:.2f} nm, friction: "
            f"{pf.get('Friction along the branch', 'return map')}")


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    runs, out = sys.argv[1:-1], sys.argv[-1]
    summaries = [json.load(open(os.path.join(r, "summary.json"))) for r in runs]
    branches = [read(os.path.join(r, "branch.csv")) for r in runs]
    history, summary = read(os.path.join(runs[0], "history.csv")), summaries[0]
    d = summary["points"].get("d")
    if not d:
        sys.exit(f"branch_figure: {runs[0]} has no d (the run did not detach)")
    # From a little before the earliest start to a little after d: a branch
    # can run far outside (back to the full pad, or on to the last pad
    # point), and is drawn up to where it first leaves.
    low = min(branch[0]["ubar_nm"] for branch in branches) - 4.
    high = d["ubar_nm"] + 2.
    inside = lambda u: low <= u <= high
    for n, branch in enumerate(branches):
        out_at = next((i for i, b in enumerate(branch) if not inside(b["ubar_nm"])), len(branch))
        branches[n] = branch[:out_at]
        if not branches[n]:
            sys.exit(f"branch_figure: the branch of {runs[n]} starts past d + 2 nm")
    shown = [h for h in history if inside(h["ubar_nm"])]
    events = [e for e in summary.get("instabilities", [])
              if e["kind"] != "solver failure" and inside(e["ubar_nm"])]
    keys = (("F_res_nN", "F_res (nN)"), ("contact_length_nm", "contact length (nm)"),
            ("alpha_deg", "alpha (deg)"))
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    for ax, (key, ylabel) in zip(axes, keys):
        for n, (s, branch) in enumerate(zip(summaries, branches)):
            ax.plot([b["ubar_nm"] for b in branch], [b[key] for b in branch], "-",
                    color=f"C{n + 1}", lw=1.5, label=label(s, branch))
        ax.plot([h["ubar_nm"] for h in shown], [h[key] for h in shown], "o",
                color="C0", ms=3, label="displacement control (history.csv)")
        for n, e in enumerate(events):
            ax.annotate("", xy=(e["ubar_nm"], e["after"][key]), xytext=(e["ubar_nm"], e[key]),
                        arrowprops=dict(arrowstyle="->", color="0.35", lw=1.2))
            ax.plot([], [], color="0.35", label="instability: where the damped flow landed"
                    if n == 0 else None)
        ax.plot([d["ubar_nm"]], [d[key]], "k*", ms=10, label="d")
        ax.set_xlabel("ubar (nm)")
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle(title(summary), fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
