#!/usr/bin/env python3
"""The hard-case table of doc/verification.md, read from the summary.json of
every run the hard_* tests made (after ctest, in build/tests/hard_*.release).
Prints one Markdown row per run. Usage: scripts/hard_case_table.py [BUILD]"""

import glob
import json
import os
import sys

build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "build")
runs = sorted(glob.glob(os.path.join(build, "tests", "hard_*.release", "output-*", "summary.json")))
if not runs:
    sys.exit(f"hard_case_table: no hard-case runs under {build}/tests; run ctest -R hard_ first")
print("| test | run | status | steps | cuts | jumps | solver failures passed | alpha* (deg) | energy error |")
print("|---|---|---|---|---|---|---|---|---|")
for path in runs:
    with open(path) as f:
        s = json.load(f)
    test = path.split(os.sep)[-3].replace(".release", "")
    run = path.split(os.sep)[-2].replace("output-", "")
    alpha = s.get("alpha_star_deg")
    alpha = f"{alpha:.4f}" if alpha is not None else "-"
    print(f"| {test} | {run} | {s['status']} | {s['n_steps']} | {s['n_step_cuts']} | {s['n_jumps']} "
          f"| {s['n_traversed_failures']} | {alpha} | {s['energy_balance_error']:.1e} |")
