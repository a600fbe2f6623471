#!/usr/bin/python3
"""Benchmark spatula: where the time of a run goes, against the floor of Newton.

    scripts/benchmark.py [--threads N] [--set ENTRY=VALUE]... [--scenes NAME...]
    scripts/benchmark.py --scaling [--plot FILE.png]
    scripts/benchmark.py --peer [--angles 15 45 90]

Runs each scene (default: the reference scene, Type I at 30 degrees, and
Type III at 85 degrees) to detachment and prints its wall time, steps, Newton
iterations (accepted, in cut steps, in continuation) and the time split of
the program's TimerOutput. Then build/spatula-floor times, on the same mesh a
few steps into the same scene, one Jacobian of the bulk alone and with the
pad effects, one residual, one numeric factorisation and one
back-substitution. The floor of a Newton iteration with a direct solver is
one factorisation plus one back-substitution with the scene's direct solver
(Solver/Direct solver, which --set can change); the ratio printed is the wall
time per Newton iteration over it. With --scaling it prints (and plots) these
timings, for each of the three direct solvers (UMFPACK, KLU, MUMPS), for the
uniform meshes 120 x 6 to 960 x 48 of degree 2 instead. With --peer it runs
Type I at the given angles side by side with the independent numpy/scipy
implementation (../shared/peers/numpy-ref, or --peer-dir), each on one core
at the same time, on its discretisation (240 x 12 cells of degree 1, 10
Gauss points per pad face), and prints both wall times and both alpha*.
Not part of ctest: speed is measured, not asserted.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

import spatula_run

TOP = spatula_run.TOP
SOLVERS = ("umfpack", "klu", "mumps")
SCENES = {
    "I-30": ("parameters/default.prm", []),
    "III-85": ("parameters/type3.prm", ["Loading/Shaft angle=85"]),
}


def run(name, extra, threads, work):
    scene, entries = SCENES[name]
    out = os.path.join(work, name)
    _, wall = spatula_run.run(scene, entries + extra + ["Output/VTU interval=0",
                                                       "Output/Checkpoint interval=0"],
                              out, threads)
    summary = spatula_run.summary(out)
    floor = spatula_run.floor(scene, entries + extra + [f"Output/Directory={out}-floor",
                                                        "Loading/Maximum displacement=10"],
                              threads)
    return summary, spatula_run.timings(summary), floor, wall


PEER_MESH = ["Mesh/Cells along length=240", "Mesh/Cells through height=12",
             "Mesh/Polynomial degree=1", "Mesh/Pad quadrature points=10",
             "Mesh/Adaptive refinement=false"]


def newton_iterations(s):
    """All Newton iterations of a run: accepted, in cut steps, in continuation."""
    return s["n_newton_iterations"] + s["n_failed_iterations"] + s["n_continuation_iterations"]


def peer(angles, peer_dir, extra):
    """Type I at each angle, numpy-ref and spatula at the same time."""
    script = os.path.join(peer_dir, "peel_friction.py")
    if not os.path.exists(script):
        sys.exit(f"benchmark: no {script} (give --peer-dir)")
    print("peer: Type I, numpy-ref and spatula at the same time, one core and one BLAS thread "
          "each, 240 x 12 cells of degree 1, 10 pad points")
    print(f"{'theta':>5s} {'numpy-ref (s)':>13s} {'alpha*':>10s} {'spatula (s)':>11s} "
          f"{'alpha*':>10s} {'speed-up':>8s} {'|d alpha*|':>10s}  spatula steps, iterations")
    with tempfile.TemporaryDirectory() as work:
        for theta in angles:
            out = os.path.join(work, f"peer-{theta:g}.csv")
            numpy_ref = subprocess.Popen(["/usr/bin/python3", script, "--theta", f"{theta:g}",
                                          "--out", out, "--max-wall", "3600"],
                                         stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT,
                                         env=spatula_run.environment(1))
            ours = os.path.join(work, f"spatula-{theta:g}")
            spatula_run.run("parameters/default.prm",
                            PEER_MESH + [f"Loading/Peeling angle={theta:g}",
                                         "Output/VTU interval=0",
                                         "Output/Checkpoint interval=0"] + extra, ours, 1)
            if numpy_ref.wait() != 0:
                sys.exit(f"benchmark: numpy-ref failed at theta = {theta:g}")
            with open(out[:-4] + "_summary.json") as f:
                theirs = json.load(f)
            s = spatula_run.summary(ours)
            if s is None:
                sys.exit(f"benchmark: spatula wrote no summary at theta = {theta:g}")
            a, b = theirs.get("alpha_star_deg"), s.get("alpha_star_deg")
            nan = float("nan")
            difference = abs(a - b) if a is not None and b is not None else nan
            print(f"{theta:5g} {theirs['wall_time_s']:13.1f} {nan if a is None else a:10.4f} "
                  f"{s['wall_time_s']:11.1f} {nan if b is None else b:10.4f} "
                  f"{theirs['wall_time_s'] / s['wall_time_s']:7.2f}x {difference:10.4f}  "
                  f"{s['n_steps']}, {newton_iterations(s)}", flush=True)


def scaling(threads, plot):
    rows = []
    keys = ["jacobian_full", "residual"] + [f"{solver}_{part}" for solver in SOLVERS
                                            for part in ("factorisation", "solve")]
    print(f"{'mesh':>8s} {'dofs':>8s} {'Jacobian':>10s} {'residual':>10s} " +
          " ".join(f"{solver.upper() + ' ' + part:>10s}" for solver in SOLVERS
                   for part in ("f", "s")) + "   (ms)")
    with tempfile.TemporaryDirectory() as work:
        for n in (120, 240, 480, 960):
            f = spatula_run.floor("parameters/default.prm",
                              [f"Mesh/Cells along length={n}", f"Mesh/Cells through height={n // 20}",
                               "Loading/Maximum displacement=1", f"Output/Directory={work}/{n}"],
                              threads)
            rows.append((n, f))
            print(f"{n:>4d}x{n // 20:<3d} {int(f['dofs']):8d} " + " ".join(
                f"{1e3 * f[k]:10.2f}" for k in keys), flush=True)
    if plot:
        plot_scaling(rows, plot)


def plot_scaling(rows, plot):
    """Log-log figure of the floor's parts against dofs; rows: (cells, timings)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    dofs = [f["dofs"] for _, f in rows]
    ax.loglog(dofs, [f["jacobian_full"] for _, f in rows], "o-", label="Jacobian assembly")
    for solver in SOLVERS:
        line, = ax.loglog(dofs, [f[f"{solver}_factorisation"] for _, f in rows], "o-",
                          label=f"{solver.upper()} factorisation")
        ax.loglog(dofs, [f[f"{solver}_solve"] for _, f in rows], "s:", color=line.get_color(),
                  label=f"{solver.upper()} back-substitution")
    ax.set_xlabel("dofs (degree 2, 120 x 6 to 960 x 48 cells)")
    ax.set_ylabel("seconds")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(plot, dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--threads", type=int, default=os.cpu_count())
    parser.add_argument("--set", action="append", default=[], metavar="ENTRY=VALUE")
    parser.add_argument("--scenes", nargs="+", default=list(SCENES), choices=list(SCENES))
    parser.add_argument("--scaling", action="store_true",
                        help="time the floor on the meshes 120 x 6 to 960 x 48 instead")
    parser.add_argument("--plot", default=None, help="with --scaling: a log-log figure")
    parser.add_argument("--peer", action="store_true",
                        help="Type I side by side with numpy-ref on its discretisation")
    parser.add_argument("--angles", nargs="+", type=float, default=[15., 45., 90.],
                        help="with --peer: the peeling angles")
    parser.add_argument("--peer-dir", default=os.path.join(TOP, "..", "shared", "peers",
                                                           "numpy-ref"))
    args = parser.parse_args()
    for exe in ("spatula", "spatula-floor"):
        if not os.access(os.path.join(TOP, "build", exe), os.X_OK):
            sys.exit(f"benchmark: build/{exe} is not built (run scripts/setup.sh)")
    blas = subprocess.run(["update-alternatives", "--query",
                           "libblas.so.3-x86_64-linux-gnu"], capture_output=True,
                          text=True).stdout
    blas = re.search(r"^Value: (.*)$", blas, re.M)
    print(f"benchmark: {args.threads} thread(s), BLAS {blas.group(1) if blas else '?'}, "
          f"overrides {args.set or 'none'}")
    if args.scaling:
        scaling(args.threads, args.plot)
        return 0
    if args.peer:
        peer(args.angles, args.peer_dir, args.set)
        return 0
    with tempfile.TemporaryDirectory() as work:
        for name in args.scenes:
            s, sections, floor, wall = run(name, args.set, args.threads, work)
            iterations = newton_iterations(s)
            per_iteration = s["wall_time_s"] / iterations
            floor_time = floor["factorisation"] + floor["back_substitution"]
            print(f"\n{name}: {s['status']}, alpha* = {s['alpha_star_deg']}, "
                  f"{s['n_dofs']} dofs")
            print(f"  wall time {s['wall_time_s']:.1f} s ({wall:.1f} s with start-up), "
                  f"{s['n_steps']} steps, {iterations} Newton iterations "
                  f"({s['n_newton_iterations']} accepted, {s['n_failed_iterations']} in cut "
                  f"steps, {s['n_continuation_iterations']} in continuation)")
            accounted = 0.
            for section, (seconds, calls) in sorted(sections.items(), key=lambda kv: -kv[1][0]):
                accounted += seconds
                print(f"  {section:28s} {seconds:8.2f} s {100 * seconds / s['wall_time_s']:5.1f} %"
                      f" {calls:7d} calls {1e3 * seconds / calls:8.2f} ms/call")
            rest = s["wall_time_s"] - accounted
            print(f"  {'(not in a timer section)':28s} {rest:8.2f} s "
                  f"{100 * rest / s['wall_time_s']:5.1f} %")
            pad = floor["jacobian_full"] - floor["jacobian_bulk"]
            print(f"  one Jacobian {1e3 * floor['jacobian_full']:.2f} ms: bulk "
                  f"{1e3 * floor['jacobian_bulk']:.2f} ms, pad effects {1e3 * pad:.2f} ms; "
                  f"one residual {1e3 * floor['residual']:.2f} ms")
            print(f"  floor: factorisation {1e3 * floor['factorisation']:.2f} ms + "
                  f"back-substitution {1e3 * floor['back_substitution']:.2f} ms = "
                  f"{1e3 * floor_time:.2f} ms")
            print(f"  time per Newton iteration {1e3 * per_iteration:.2f} ms = "
                  f"{per_iteration / floor_time:.2f} x the floor")
    return 0


if __name__ == "__main__":
    sys.exit(main())
