#!/usr/bin/env bash
# A run that cannot go on (the snap-off with continuation switched off) ends
# with exit status 1, status "failed", complete outputs free of NaN, and a
# message that says where and why: the load, the last step size, the
# residual history of the failed Newton solve and where its largest residual
# sits.
source "$(dirname "$0")/run_test.sh"

"$spatula" --set "Output/Directory=$work/run" --set "Output/VTU interval=0" \
  --set "Mesh/Cells along length=60" --set "Mesh/Cells through height=3" \
  --set "Continuation/Enabled=false" "$top/parameters/default.prm" > "$work/out.txt" 2>&1
status=$?
[ $status -eq 1 ] || { tail "$work/out.txt"; fail "exit status 1 for a failed run (got $status)"; }
echo "OK     a run that cannot pass the snap-off exits with status 1"

/usr/bin/python3 - "$work/run" <<'PY' || fail "the failure is explained"
import json, math, os, re, sys
d = sys.argv[1]
s = json.load(open(os.path.join(d, "summary.json")))
assert s["status"] == "failed", s["status"]
m = s["message"]
assert re.search(r"at ubar = [0-9.]+ and Continuation/Enabled = false; last step [0-9.e-]+, "
                 r"residual max-norm per iteration( [0-9.e+-]+){2,}; largest residual "
                 r"[0-9.e+-]+ at \([0-9.e+-]+, [0-9.e+-]+\) nm \(reference\), component [xy]$", m), m
for line in open(os.path.join(d, "history.csv")).readlines()[1:]:
    assert all(math.isfinite(float(v)) for v in line.strip().split(",")), line
PY
echo "OK     the message gives the load, step, residual history and the largest residual's place"
