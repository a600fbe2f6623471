#!/usr/bin/env bash
# SIGINT in the middle of a run: the run stops after its current step with
# exit status 3, a summary.json that says "interrupted", and a history.csv
# with one complete row per step it reports; the sweep runner does not count
# such a run as complete.
source "$(dirname "$0")/run_test.sh"

"$spatula" --set "Output/Directory=$work/run" --set "Output/VTU interval=0" \
  --set "Mesh/Cells along length=60" --set "Mesh/Cells through height=3" \
  "$top/parameters/default.prm" > "$work/out.txt" 2>&1 &
pid=$!
# Interrupt once the run is under way (a few steps written).
for _ in $(seq 600); do
  [ "$(wc -l < "$work/run/history.csv" 2>/dev/null || echo 0)" -ge 6 ] && break
  sleep 0.1
done
kill -INT $pid
wait $pid
status=$?
[ $status -eq 3 ] || { cat "$work/out.txt"; fail "exit status 3 after SIGINT (got $status)"; }
echo "OK     SIGINT ends the run with exit status 3"

/usr/bin/python3 - "$work/run" <<'PY' || fail "complete outputs after SIGINT"
import csv, json, os, sys
d = sys.argv[1]
s = json.load(open(os.path.join(d, "summary.json")))
assert s["status"] == "interrupted", s["status"]
rows = list(csv.DictReader(open(os.path.join(d, "history.csv"))))
assert len(rows) == s["n_steps"] + 1, (len(rows), s["n_steps"])
assert all(None not in r.values() and "" not in r.values() for r in rows)
assert s["n_steps"] >= 5
PY
echo "OK     summary.json says interrupted and history.csv has every step, complete"

/usr/bin/python3 - "$top/scripts" "$work/run" <<'PY' || fail "the sweep runner reruns an interrupted run"
import sys
sys.path.insert(0, sys.argv[1])
import sweep
assert not sweep.complete(sys.argv[2])
PY
echo "OK     the sweep runner does not take an interrupted run for complete"
