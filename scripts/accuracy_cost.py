#!/usr/bin/python3
"""What accuracy costs in time: alpha*, F_res,max and ubar at d over a grid of
discretisations, against wall time, for Type I at 30 degrees and Type III at
85 degrees (h = 10 nm, friction on).

    scripts/accuracy_cost.py [-j N] [--only TEXT] [--report-only]

Runs every case of CASES through scripts/sweep.py (one thread per run, -j runs
at once, default 1 so that the times are those of one core on an otherwise
quiet machine; finished cases are skipped, so the script resumes), then
writes doc/accuracy-cost.md and doc/results/accuracy-cost.png: the errors
against the finest case of each scene (the reference; the table shows how
its neighbours approach it), the wall time, and the Pareto front (the cases
no other case beats in both error and time). Not part of ctest. The whole
grid (56 runs) took about 26 min with -j 2 on the 2-core machine (the six
runs of the references with 14 and 20 pad points 7 min of it).
"""
import argparse
import json
import math
import os
import subprocess
import sys

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(TOP, "results", "accuracy-cost")
SCENES = {
    "I-30": ("parameters/default.prm", {"Loading/Type": "I", "Loading/Peeling angle": 30}),
    "III-85": ("parameters/type3.prm", {"Loading/Shaft angle": 85}),
}


def case(p, cells, q, levels=0, band=None, max_step=None, theta=None, interval=None, easy=None,
         flow=None, bracket=None):
    name = f"p{p}-{cells[0]}x{cells[1]}-q{q}"
    s = {"Mesh/Polynomial degree": p, "Mesh/Cells along length": cells[0],
         "Mesh/Cells through height": cells[1], "Mesh/Pad quadrature points": q}
    if levels:
        name += f"-a{levels}"
        s.update({"Mesh/Adaptive refinement": "true", "Mesh/Refinement levels": levels})
        if band is not None:
            name += f"-b{band:g}"
            s["Mesh/Refinement band"] = band
        if theta is not None:
            name += f"-k{theta:g}"
            s["Mesh/Bulk refinement threshold"] = theta
        if interval is not None:
            name += f"-i{interval}"
            s["Mesh/Refinement interval"] = interval
    if max_step is not None:
        name += f"-s{max_step:g}"
        s["Step control/Maximum step"] = max_step
    if easy is not None:
        name += f"-e{easy}"
        s["Step control/Easy iterations"] = easy
    if flow is not None:
        name += f"-f{flow}"
        s["Continuation/Pseudo step length"] = 1 / flow
    if bracket is not None:
        name += f"-d{-round(math.log10(bracket))}"
        s["Step control/Minimum step"] = bracket
    return name, s


def cases(scene):
    """The grid of one scene, cheapest first (runs start in this order)."""
    c = [case(1, (60, 3), 4), case(2, (60, 3), 6), case(1, (120, 6), 4), case(3, (60, 3), 8),
         case(2, (120, 6), 6), case(1, (240, 12), 4)]
    if scene == "I-30":
        c += [case(2, (120, 6), 3), case(2, (120, 6), 10), case(1, (240, 12), 2),
              case(1, (240, 12), 8), case(2, (120, 6), 6, max_step=1),
              case(2, (120, 6), 6, max_step=4)]
    c += [case(2, (60, 3), 6, levels=1), case(2, (60, 3), 6, levels=2),
          case(2, (120, 6), 6, levels=1), case(2, (60, 3), 6, levels=3),
          case(2, (120, 6), 6, levels=2), case(1, (120, 6), 4, levels=1),
          case(1, (120, 6), 4, levels=2), case(3, (120, 6), 8), case(2, (240, 12), 6),
          case(3, (60, 3), 8, levels=2)]
    if scene == "I-30":
        c += [case(2, (60, 3), 6, levels=2, band=2), case(2, (60, 3), 6, levels=2, band=8),
              case(2, (240, 12), 3), case(1, (480, 24), 4)]
    # parameters/sweep.prm: the band of 2 nm, the mesh checked every second
    # step, steps that grow after up to 8 Newton iterations.
    c += [case(2, (60, 3), 4, levels=2, band=2, interval=2, easy=8)]
    # parameters/accurate.prm: its damped flow in pseudo steps of 1/64 cell
    # length (doc/results.md, "Convergence of the damped flow").
    c += [case(2, (60, 3), 6, levels=2, flow=64)]
    # What the bulk error estimate adds to the accurate preset.
    c += [case(2, (60, 3), 6, levels=2, theta=t) for t in (1, 0.1)]
    # The reference: where the peel ends at the last pad point (Type III at
    # 85 degrees) its snap needs more pad points than 6 and d bracketed more
    # finely than 1e-4 nm (doc/results.md, "The last pad point's snap against
    # the pad quadrature and the bracket"); checked by other cells at the
    # front and by more pad points.
    c += [case(2, (60, 3), 14, levels=3, bracket=1e-6),
          case(2, (120, 6), 14, levels=2, bracket=1e-6),
          case(2, (60, 3), 20, levels=3, bracket=1e-6)]
    return c


def run(jobs, only, spatula):
    sweeps = []
    for scene, (base, common) in SCENES.items():
        groups = [{"name": f"{scene}-{name}", "set": s, "vary": {}} for name, s in cases(scene)
                  if only is None or all(t in f"{scene}-{name}" for t in only.split(","))]
        if not groups:
            continue
        sweep = {"base": base, "output": os.path.relpath(OUT, TOP),
                 "set": dict(common, **{"Output/VTU interval": 0}), "groups": groups}
        path = os.path.join(OUT, f"{scene}.json")
        os.makedirs(OUT, exist_ok=True)
        with open(path, "w") as f:
            json.dump(sweep, f, indent=1)
        sweeps.append(path)
    if sweeps:
        subprocess.call([sys.executable, os.path.join(TOP, "scripts", "sweep.py"), "-j",
                         str(jobs), "--spatula", spatula] + sweeps)


# Candidates for the converged reference of a scene, finest first, each with
# the runs that resolve the front as finely in another way (coarse mesh,
# degree, pad points): how far they are from it is how well it has converged,
# and errors below that are not resolved. The first that has run to
# detachment is used.
CHECKS_Q6 = ["p2-120x6-q6-a2", "p3-60x3-q8-a2"]
REFERENCES = {"p2-60x3-q14-a3-d6": ["p2-120x6-q14-a2-d6", "p2-60x3-q20-a3-d6"],
              "p2-60x3-q6-a3": CHECKS_Q6, "p2-120x6-q6-a2": ["p3-60x3-q8-a2"],
              "p3-120x6-q8": CHECKS_Q6, "p2-240x12-q6": CHECKS_Q6}


def load(scene, failed=None):
    """The detached runs of a scene by case name; the others go to failed."""
    runs = {}
    prefix = scene + "-"
    for d in sorted(os.listdir(OUT)) if os.path.isdir(OUT) else []:
        path = os.path.join(OUT, d, "summary.json")
        if not d.startswith(prefix) or not os.path.exists(path):
            continue
        with open(path) as f:
            s = json.load(f)
        name = d[len(prefix):]
        if s["status"] != "detached":
            if failed is not None:
                failed.append((name, s["status"], s.get("message", ""), s["wall_time_s"],
                               last_ubar(os.path.join(OUT, d, "history.csv"))))
            continue
        mesh = s["parameters"]["Mesh"]
        runs[name] = {
            "name": name, "alpha": s["alpha_star_deg"], "F": s["F_res_max_nN"],
            "ubar_d": s["points"]["d"]["ubar_nm"], "dofs": s["n_dofs"],
            "time": s["wall_time_s"], "changes": s.get("n_mesh_changes", 0),
            "steps": s["n_steps"], "newton": s["n_newton_iterations"],
            "adaptive": mesh["Adaptive refinement"] == "true",
        }
    return runs


def last_ubar(history):
    """The pull of the last converged step of a run, from its history.csv."""
    try:
        with open(history) as f:
            rows = f.read().split("\n")
        return float([r for r in rows if r][-1].split(",")[1])
    except (OSError, ValueError, IndexError):
        return float("nan")


def pareto(rows, floor):
    """The rows no other row beats in both time and alpha* error; errors
    below the floor count as equal."""
    front, best = [], float("inf")
    for r in sorted(rows, key=lambda r: (r["time"], r["e_alpha"])):
        e = max(r["e_alpha"], floor)
        if e < best:
            front.append(r)
            best = e
    return front


def describe(name):
    """p2-120x6-q6-a2-b8-s1 in words."""
    parts = name.split("-")
    text = f"p = {parts[0][1:]}, {parts[1].replace('x', ' × ')}, {parts[2][1:]} pad points"
    for p in parts[3:]:
        if p[0] == "a":
            text += f", adaptive {p[1:]} level{'s' if p[1:] != '1' else ''}"
        elif p[0] == "b":
            text += f", band {p[1:]} nm"
        elif p[0] == "k":
            text += f", bulk estimate theta = {p[1:]}"
        elif p[0] == "s":
            text += f", max step {p[1:]} nm"
        elif p[0] == "i":
            text += f", mesh checked every {p[1:]} steps"
        elif p[0] == "e":
            text += f", steps grow after up to {p[1:]} iterations"
        elif p[0] == "f":
            text += f", pseudo steps of 1/{p[1:]} cell length"
        elif p[0] == "d":
            text += f", d bracketed to 1e-{p[1:]} nm"
    return text


def provenance():
    """Which program made the runs, from their summary.json."""
    commits, total = {}, 0.
    for d in sorted(os.listdir(OUT)) if os.path.isdir(OUT) else []:
        path = os.path.join(OUT, d, "summary.json")
        if os.path.exists(path):
            with open(path) as f:
                s = json.load(f)
            commit = s.get("program", {}).get("commit", "unknown")
            commits[commit] = commits.get(commit, 0) + 1
            total += s.get("wall_time_s", 0.)
    made = ", ".join(f"{n} by {c}" for c, n in sorted(commits.items(), key=lambda x: -x[1]))
    return (f"Provenance: {sum(commits.values())} runs ({made}; the commit the program "
            f"was built from, '-dirty' when the tree had edits), {total / 3600:.1f} h of "
            "run time in all. The uniform 960 × 48 mesh of degree 1 (94 178 dofs) is not "
            "in the grid: in an earlier round it was stopped after 54 min, since from "
            "ū ≈ 31 nm, where the pad goes from stick to slip point by point, it needed "
            "steps of 0.01 nm with up to 25 Newton iterations each.")


def report(doc, figure):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    lines = ["# What accuracy costs in time", "",
             "Generated by `scripts/accuracy_cost.py` from the runs below "
             "`results/accuracy-cost/`; do not edit by hand.", "",
             "Each run is one scene on one discretisation, to detachment, on one core "
             "(`--threads 1`, one BLAS thread). Errors are against the scene's reference, "
             "the finest discretisation that ran (its convergence is shown below each "
             "table). *Time* is the wall time of the run; a second run shared the "
             "machine during most of them, so times are good to about 20 %. "
             "*Changes* counts the mesh changes of adaptive runs; *dofs* is the largest "
             "number during the run. Pareto: no other run is both faster and more "
             "accurate in α\*.", "",
             provenance(), ""]
    fig, axes = plt.subplots(1, len(SCENES), figsize=(6 * len(SCENES), 4.5))
    summary = {}
    for ax, scene in zip(axes, SCENES):
        failed = []
        runs = load(scene, failed)
        ref = next((runs[n] for n in REFERENCES if n in runs), None)
        if ref is None:
            lines += [f"## {scene}", "", "No reference run yet.", ""]
            continue
        rows = [r for r in runs.values() if r is not ref]
        for r in rows + [ref]:
            r["e_alpha"] = abs(r["alpha"] - ref["alpha"])
            r["e_F"] = abs(r["F"] - ref["F"]) / ref["F"]
            r["e_d"] = abs(r["ubar_d"] - ref["ubar_d"])
        checks = [runs[n] for n in REFERENCES[ref["name"]] if n in runs]
        floor = max((r["e_alpha"] for r in checks), default=0.)
        front = pareto(rows, floor)
        summary[scene] = (runs, ref, rows, front, floor)
        title = {"I-30": "Type I at 30°", "III-85": "Type III at 85°"}[scene]
        lines += [f"## {title}", "",
                  f"Reference: {describe(ref['name'])}: α\* = {ref['alpha']:.4f}°, "
                  f"F_res,max = {ref['F']:.2f} nN, ū at d = {ref['ubar_d']:.3f} nm, "
                  f"{ref['time']:.0f} s.", "",
                  "| discretisation | dofs | changes | α\* (°) | error α\* (°) | "
                  "error F_max | error ū_d (nm) | steps | Newton | time (s) | Pareto |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in sorted(rows + [ref], key=lambda r: r["time"]):
            error = "reference" if r is ref else f"{r['e_alpha']:.4f}"
            lines.append(
                f"| {describe(r['name'])} | {r['dofs']} | {r['changes'] or ''} | "
                f"{r['alpha']:.4f} | {error} | "
                f"{r['e_F']:.1e} | {r['e_d']:.3f} | {r['steps']} | {r['newton']} | "
                f"{r['time']:.0f} | {'**yes**' if r in front else ''} |")
        for name, status, message, seconds, ubar in failed:
            lines.append(f"| {describe(name)} | | | {status} after {seconds:.0f} s at "
                         f"ū = {ubar:.2f} nm: {message.split(';')[0]} | | | | | | | |")
        lines += ["", "Convergence of the reference: the runs that resolve the front as "
                  "finely in another way are " +
                  "; ".join(f"{describe(r['name'])} at {r['e_alpha']:.4f}°" for r in checks) +
                  (f" from it, so errors below {floor:.4f}° are not resolved (the Pareto front "
                   "counts them as equal)." if floor >= 5e-5 else
                   " from it: the reference is resolved to 1e-4°."), ""]
        # Adaptive against uniform at equal accuracy.
        uniform = [r for r in rows if not r["adaptive"]]
        for r in sorted((r for r in rows if r["adaptive"]), key=lambda r: r["time"]):
            match = [u for u in uniform if u["e_alpha"] <= r["e_alpha"]]
            if match:
                u = min(match, key=lambda u: u["time"])
                lines.append(f"- {describe(r['name'])}: error {r['e_alpha']:.4f}° in "
                             f"{r['time']:.0f} s; the cheapest uniform mesh at least as "
                             f"accurate, {describe(u['name'])}, takes {u['time']:.0f} s "
                             f"({u['time'] / r['time']:.1f} ×).")
            else:
                lines.append(f"- {describe(r['name'])}: error {r['e_alpha']:.4f}° in "
                             f"{r['time']:.0f} s; no uniform mesh that ran is as accurate.")
        lines.append("")

        for adaptive, marker in ((False, "o"), (True, "s")):
            pts = [r for r in rows if r["adaptive"] == adaptive and r["e_alpha"] > 0]
            ax.loglog([r["time"] for r in pts], [r["e_alpha"] for r in pts], marker,
                      label="adaptive" if adaptive else "uniform", alpha=0.8)
        ax.loglog([r["time"] for r in front], [max(r["e_alpha"], 1e-6) for r in front],
                  "k-", lw=1, label="Pareto front")
        for r in front:
            ax.annotate(r["name"], (r["time"], max(r["e_alpha"], 1e-6)), fontsize=6,
                        xytext=(3, 3), textcoords="offset points")
        if floor > 0:
            ax.axhspan(1e-6, floor, color="grey", alpha=0.15, lw=0,
                       label="not resolved by the reference")
        ax.set_ylim(bottom=max(1e-5, 0.3 * min((r["e_alpha"] for r in rows if r["e_alpha"] > 0),
                                               default=1e-5)))
        ax.axhline(0.5, color="grey", ls=":", lw=0.8)
        ax.axhline(0.02, color="grey", ls="--", lw=0.8)
        ax.set_xlabel("wall time of the run (s, one core)")
        ax.set_ylabel("|α* − α*_ref| (°)")
        ax.set_title(title)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(figure, dpi=120)

    if len(summary) == len(SCENES):
        lines += presets(summary)
    if "I-30" in summary:
        lines += bulk_estimate(summary["I-30"][0]) + hp(summary["I-30"][0])
    lines += ["![error against time](results/accuracy-cost.png)", ""]
    with open(doc, "w") as f:
        f.write("\n".join(lines))
    print(f"accuracy_cost: wrote {doc} and {figure}")


# The discretisation of each preset file (its Mesh and Step control entries
# and its pseudo step length).
PRESETS = {"fast.prm": "p1-120x6-q4-a1", "sweep.prm": "p2-60x3-q4-a2-b2-i2-e8",
           "accurate.prm": "p2-60x3-q6-a2-f64", "default.prm": "p2-240x12-q6"}


def presets(summary):
    """The cheapest discretisation within a bound in both scenes, and the
    preset files' rows."""
    lines = ["## Presets", "",
             "The cheapest discretisation, among those run for both scenes, whose α\* "
             "error is within the bound in both (time: the sum of both runs):", ""]
    runs = {s: summary[s][0] for s in SCENES}
    # The references themselves are left out: their error is 0 by definition.
    names = set.intersection(*({r["name"] for r in summary[s][2]} for s in SCENES))
    for bound in (0.5, 0.02, 0.01):
        ok = [n for n in names if all(runs[s][n]["e_alpha"] <= bound for s in SCENES)]
        unresolved = [f"{s} ({summary[s][4]:.4f}°)" for s in SCENES if summary[s][4] > bound]
        caveat = (" (finer than the reference resolves for " + ", ".join(unresolved) + ")"
                  if unresolved else "")
        if not ok:
            lines.append(f"- α\* within {bound}°{caveat}: none of the runs.")
            continue
        n = min(ok, key=lambda n: sum(runs[s][n]["time"] for s in SCENES))
        errors = ", ".join(f"{s} {runs[s][n]['e_alpha']:.4f}°" for s in SCENES)
        lines.append(f"- α\* within {bound}°{caveat}: {describe(n)}: errors {errors}; "
                     f"{sum(runs[s][n]['time'] for s in SCENES):.0f} s for both.")
    lines += ["", "The preset files (`parameters/`), whose Mesh and Step control entries "
              "(and pseudo step length) are these discretisations (`default.prm` is the "
              "reference study's uniform mesh):", "",
              "| preset | discretisation | " +
              " | ".join(f"{s} error α\* (°) | {s} time (s)" for s in SCENES) + " |",
              "|---|---|" + "---|---|" * len(SCENES)]
    for preset, n in PRESETS.items():
        cells = " | ".join(f"{runs[s][n]['e_alpha']:.4f} | {runs[s][n]['time']:.0f}"
                           if n in runs[s] else "no detached run | " for s in SCENES)
        lines.append(f"| `{preset}` | {describe(n)} | {cells} |")
    return lines + [""]


def bulk_estimate(runs):
    """What the Kelly estimate adds to the accurate preset (Type I at 30)."""
    base = runs.get("p2-60x3-q6-a2")
    with_k = sorted((r for n, r in runs.items() if n.startswith("p2-60x3-q6-a2-k")),
                    key=lambda r: -float(r["name"].split("-k")[1]))
    if base is None or not with_k:
        return []
    lines = ["## The bulk error estimate", "",
             "`Mesh/Bulk refinement threshold` θ on the accurate preset (p = 2, 60 × 3, "
             "2 levels), Type I at 30°. The estimate is largest at the corners of the grip "
             "(a clamped edge) and in the pad layer near the front, so that is where it "
             "refines besides the front (and, at θ = 0.1, much of the free strip). The two "
             "runs with it ran side by side, as the table's did.", "",
             "| θ | α\* (°) | error α\* (°) | dofs | changes | steps | Newton | time (s) |",
             "|---|---|---|---|---|---|---|---|"]
    for r in [base] + with_k:
        theta = r["name"].split("-k")[1] if "-k" in r["name"] else "0 (off)"
        lines.append(f"| {theta} | {r['alpha']:.4f} | {r['e_alpha']:.4f} | {r['dofs']} | "
                     f"{r['changes']} | {r['steps']} | {r['newton']} | {r['time']:.0f} |")
    spread = max(abs(r["alpha"] - base["alpha"]) for r in with_k)
    lines += ["", f"α\* moves by at most {spread:.4f}° while the largest mesh grows to "
              f"{max(r['dofs'] for r in with_k)} dofs (from {base['dofs']}): what limits "
              "α\* is the front, which the cohesive-zone indicator already resolves, so "
              "the estimate stays off by default.", ""]
    return lines


def hp(runs):
    """Whether a higher degree only in the pad layer could pay, from the
    runs of degree 2 and 3 at the front."""
    p2, p3, p2_3 = (runs.get(n) for n in ("p2-60x3-q6-a2", "p3-60x3-q8-a2", "p2-60x3-q6-a3"))
    if not (p2 and p3 and p2_3):
        return []
    return ["## A higher degree in the pad layer (hp)", "",
            f"Not implemented; the runs say when it could pay. On 60 × 3 refined twice, "
            f"degree 3 everywhere instead of 2 takes the α\* error from "
            f"{p2['e_alpha']:.4f}° to {p3['e_alpha']:.4f}° for {p3['time'] / p2['time']:.1f} "
            f"× the time ({p3['time']:.0f} s against {p2['time']:.0f} s, {p3['dofs']} "
            f"against {p2['dofs']} dofs); a third level at degree 2 instead gives "
            f"{p2_3['e_alpha']:.4f}° in {p2_3['time']:.0f} s. Degree 3 only in the pad layer (one of "
            "the three cell rows, and the refined cells at the front) would keep most of "
            "that gain for roughly half the extra dofs (an estimate, not a run), which "
            "could put it on the Pareto front only below about 0.002°: ten times finer "
            "than the accurate preset's bound of 0.02°, which degree 2 already meets "
            f"({p2['e_alpha']:.4f}° in {p2['time']:.0f} s). The program therefore has one "
            "degree for all cells (`Mesh/Polynomial degree`).", ""]


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("-j", "--jobs", type=int, default=1)
    parser.add_argument("--only", default=None, help="run only the cases whose name has TEXT (all of TEXT,TEXT,...)")
    parser.add_argument("--report-only", action="store_true")
    parser.add_argument("--spatula", default=os.path.join(TOP, "build", "spatula"))
    args = parser.parse_args()
    if not args.report_only:
        run(args.jobs, args.only, args.spatula)
    report(os.path.join(TOP, "doc", "accuracy-cost.md"),
           os.path.join(TOP, "doc", "results", "accuracy-cost.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
