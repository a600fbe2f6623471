#!/usr/bin/env bash
# ParaView shows the truth (doc/paraview.md): solution.pvd and pad.pvd list
# the VTU files with ubar as their time, the strip and its pad are both drawn
# deformed, degree-2 cells are written as Lagrange cells, and
# scripts/paraview_view.py renders the pictures of b, c, d and e in real
# ParaView. Skipped (exit 77) where pvbatch or xvfb-run is not installed.
source "$(dirname "$0")/run_test.sh"
command -v pvbatch > /dev/null && command -v xvfb-run > /dev/null ||
  { echo "SKIPPED: ParaView (pvbatch) or xvfb-run is not installed (Debian: paraview python3-paraview xvfb xauth)"; exit 77; }
pvbatch() { # A server that is not reset between pvbatch's connections.
  xvfb-run -a -s "-noreset -screen 0 1600x1200x24" command pvbatch "$@"
}
export OPENBLAS_NUM_THREADS=1
"$spatula" --threads 1 --set "Mesh/Cells along length=60" --set "Mesh/Cells through height=3" \
  --set "Output/VTU interval=20" --set "Output/Directory=$work/run" "$top/parameters/default.prm" \
  > "$work/run.txt" 2>&1 || { tail "$work/run.txt"; fail "the run"; }

/usr/bin/python3 - "$work/run" <<'PY' || fail "the PVD records"
import csv, json, os, re, sys
d = sys.argv[1]
ubar = {int(r["step"]): float(r["ubar_nm"]) for r in csv.DictReader(open(os.path.join(d, "history.csv")))}
points = json.load(open(os.path.join(d, "summary.json")))["points"]
for part in ("solution", "pad"):
    pvd = open(os.path.join(d, part + ".pvd")).read()
    listed = [(float(t), f) for t, f in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', pvd)]
    steps = [int(re.search(r"-(\d+)\.vtu", f).group(1)) for _, f in listed]
    assert all(abs(t - ubar[s]) < 1e-6 for (t, _), s in zip(listed, steps)), part
    assert [t for t, _ in listed] == sorted(t for t, _ in listed), part
    assert all(os.path.exists(os.path.join(d, f)) for _, f in listed), part
    assert all(p["step"] in steps for p in points.values()), (part, steps)
print("OK     solution.pvd and pad.pvd list the files with ubar as time, b, c, d and e among them")
PY

d=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['points']['d']['step'])" "$work/run/summary.json")
pvbatch "$(dirname "$0")/paraview_check.py" "$work/run" "$d" 2> "$work/check.err" | grep -E "^(OK|FAILED)" |
  tee "$work/check.txt"
grep -q "^OK" "$work/check.txt" || { tail -5 "$work/check.err"; fail "the pad on the deformed strip"; }

pvbatch "$top/scripts/paraview_view.py" "$work/run" "$work/pictures" > "$work/view.txt" 2> "$work/view.err" ||
  { tail -5 "$work/view.err"; fail "scripts/paraview_view.py"; }
/usr/bin/python3 - "$work/pictures" <<'PY' || fail "the pictures"
import os, sys
import matplotlib.image as image
import numpy as np
d = sys.argv[1]
for event in "bcde":
    for kind in ("strip", "pad"):
        picture = image.imread(os.path.join(d, f"{kind}-{event}.png"))[..., :3]
        colours = len(np.unique((picture * 255).astype(int).reshape(-1, 3), axis=0))
        assert picture.std() > 0.02 and colours > 50, (kind, event, picture.std(), colours)
print("OK     scripts/paraview_view.py renders 8 pictures (strip and pad at b, c, d, e), none blank")
PY
