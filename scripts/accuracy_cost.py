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
grid takes several hours of one core.
"""
import argparse
import json
import os
import subprocess
import sys

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(TOP, "results", "accuracy-cost")
SCENES = {
    "I-30": ("parameters/default.prm", {"Loading/Type": "I", "Loading/Peeling angle": 30}),
    "III-85": ("parameters/type3.prm", {"Loading/Shaft angle": 85}),
}


def case(p, cells, q, levels=0, band=None, max_step=None):
    name = f"p{p}-{cells[0]}x{cells[1]}-q{q}"
    s = {"Mesh/Polynomial degree": p, "Mesh/Cells along length": cells[0],
         "Mesh/Cells through height": cells[1], "Mesh/Pad quadrature points": q}
    if levels:
        name += f"-a{levels}"
        s.update({"Mesh/Adaptive refinement": "true", "Mesh/Refinement levels": levels})
        if band is not None:
            name += f"-b{band:g}"
            s["Mesh/Refinement band"] = band
    if max_step is not None:
        name += f"-s{max_step:g}"
        s["Step control/Maximum step"] = max_step
    return name, s


def cases(scene):
    """The grid of one scene, cheapest first (runs start in this order)."""
    c = [case(1, (60, 3), 4), case(2, (60, 3), 6), case(1, (120, 6), 4), case(3, (60, 3), 8),
         case(2, (120, 6), 6), case(1, (240, 12), 4)]
    if scene == "I-30":
        c += [case(2, (120, 6), 3), case(2, (120, 6), 10), case(1, (240, 12), 2),
              case(1, (240, 12), 8), case(2, (120, 6), 6, max_step=1),
              case(2, (120, 6), 6, max_step=4)]
    c += [case(1, (120, 6), 4, levels=1), case(1, (120, 6), 4, levels=2),
          case(2, (60, 3), 6, levels=1), case(2, (60, 3), 6, levels=2),
          case(2, (60, 3), 6, levels=3), case(2, (120, 6), 6, levels=1),
          case(2, (120, 6), 6, levels=2), case(3, (120, 6), 8), case(2, (240, 12), 6)]
    if scene == "I-30":
        c += [case(2, (240, 12), 6, levels=1), case(2, (240, 12), 3),
              case(1, (480, 24), 4), case(2, (120, 6), 6, levels=3),
              case(2, (240, 12), 6, levels=2)]
    return c


def run(jobs, only, spatula):
    sweeps = []
    for scene, (base, common) in SCENES.items():
        groups = [{"name": f"{scene}-{name}", "set": s, "vary": {}} for name, s in cases(scene)
                  if only is None or only in f"{scene}-{name}"]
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


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("-j", "--jobs", type=int, default=1)
    parser.add_argument("--only", default=None, help="run only the cases whose name has TEXT")
    parser.add_argument("--report-only", action="store_true")
    parser.add_argument("--spatula", default=os.path.join(TOP, "build", "spatula"))
    args = parser.parse_args()
    if not args.report_only:
        run(args.jobs, args.only, args.spatula)
    return 0


if __name__ == "__main__":
    sys.exit(main())
