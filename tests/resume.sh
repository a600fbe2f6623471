#!/usr/bin/env bash
# Nothing lost: a run killed with SIGKILL, or stopped with SIGINT, and then
# resumed with --resume writes the same history.csv, byte for byte, and the
# same summary.json (wall time and timings aside) as the run that was never stopped, also
# with adaptive refinement (the resumed run replays the mesh changes);
# --resume refuses a missing checkpoint and a changed scene, and leaves the
# checkpoint for the right one.
source "$(dirname "$0")/run_test.sh"
export OPENBLAS_NUM_THREADS=1
# Pseudo steps a quarter of the default: the snap-off's continuation then
# takes long enough (a hundred pseudo steps or more) for a signal sent after its
# first progress line to arrive inside it.
scene=(--threads 1 --set "Mesh/Cells along length=60" --set "Mesh/Cells through height=3"
       --set "Output/VTU interval=0" --set "Output/Checkpoint interval=10"
       --set "Continuation/Pseudo step length=0.125")
run() { local dir=$1; shift; "$spatula" "${scene[@]}" --set "Output/Directory=$work/$dir" "$@" \
          "$top/parameters/default.prm"; }
rows() { cat "$work/$1/history.csv" 2>/dev/null | wc -l; }
# Start a run and stop it with a signal once it is past its second checkpoint.
stop_with() {
  local signal=$1 dir=$2
  # Not through run(): $! must be spatula, not a subshell.
  "$spatula" "${scene[@]}" --set "Output/Directory=$work/$dir" "$top/parameters/default.prm" \
    > "$work/$dir.txt" 2>&1 &
  local pid=$!
  for _ in $(seq 1200); do
    [ "$(rows "$dir")" -ge 26 ] && break
    sleep 0.05
  done
  kill -"$signal" $pid
  wait $pid
}
same() {
  cmp "$work/whole/history.csv" "$work/$1/history.csv" || fail "$1: history.csv differs"
  /usr/bin/python3 - "$work/whole/summary.json" "$work/$1/summary.json" <<'PY' || fail "$1: summary.json differs"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
for s in (a, b):
    s.pop("wall_time_s")
    s.pop("timings")
    s.pop("program")
    s["parameters"].pop("Output")
assert a["status"] == "max_displacement_reached" or a["alpha_star_deg"] is not None
diff = [k for k in a if a[k] != b.get(k)]
assert not diff, diff
PY
  [ ! -e "$work/$1/checkpoint.bin" ] || fail "$1: the checkpoint outlives the finished run"
}

run whole > "$work/whole.txt" 2>&1 || { cat "$work/whole.txt"; fail "the uninterrupted run"; }

stop_with KILL killed
[ ! -e "$work/killed/summary.json" ] || fail "a killed run left a summary.json"
[ -e "$work/killed/checkpoint.bin" ] || fail "no checkpoint after 25 steps"
run killed --resume > "$work/killed-resumed.txt" 2>&1 ||
  { cat "$work/killed-resumed.txt"; fail "resuming the killed run"; }
grep -q "^resumed from .* after step [1-9][0-9]*0$" "$work/killed-resumed.txt" ||
  { head -3 "$work/killed-resumed.txt"; fail "the resumed run does not say from which step"; }
same killed
echo "OK     killed with SIGKILL and resumed: the same history.csv and summary.json"

stop_with INT stopped
status=$?
[ $status -eq 3 ] || { tail -3 "$work/stopped.txt"; fail "SIGINT: exit status 3 (got $status)"; }
checkpoint=$(md5sum < "$work/stopped/checkpoint.bin")
"$spatula" "${scene[@]}" --set "Output/Directory=$work/stopped" --set "Loading/Peeling angle=45" \
  --resume "$top/parameters/default.prm" > "$work/changed.txt" 2>&1
status=$?
[ $status -eq 2 ] || fail "a changed scene: exit status 2 (got $status)"
[ "$(wc -l < "$work/changed.txt")" -eq 1 ] && grep -q "'Loading/Peeling angle'" "$work/changed.txt" ||
  { cat "$work/changed.txt"; fail "a changed scene: one line naming the entry"; }
[ "$(md5sum < "$work/stopped/checkpoint.bin")" = "$checkpoint" ] || fail "a refused resume touched the checkpoint"
echo "OK     --resume refuses a changed scene in one line naming the entry"
run stopped --resume > "$work/stopped-resumed.txt" 2>&1 ||
  { cat "$work/stopped-resumed.txt"; fail "resuming the interrupted run"; }
same stopped
echo "OK     stopped with SIGINT and resumed: the same history.csv and summary.json"

mkdir "$work/empty"
run empty --resume > "$work/empty.txt" 2>&1
status=$?
[ $status -eq 2 ] && [ "$(wc -l < "$work/empty.txt")" -eq 1 ] && grep -q "checkpoint" "$work/empty.txt" ||
  { cat "$work/empty.txt"; fail "--resume without a checkpoint: one line and exit status 2 (got $status)"; }
[ ! -e "$work/empty/history.csv" ] || fail "--resume without a checkpoint started history.csv"
echo "OK     --resume without a checkpoint is refused in one line"

# Stopped in the middle of a continuation (the snap-off): the resumed run
# takes that step again, and counts its iterations once.
"$spatula" "${scene[@]}" --set "Output/Directory=$work/midjump" "$top/parameters/default.prm" \
  > "$work/midjump.txt" 2>&1 &
pid=$!
for _ in $(seq 6000); do
  grep -q "continuation towards" "$work/midjump.txt" 2>/dev/null && break
  sleep 0.02
done
kill -INT $pid
wait $pid
status=$?
grep -q "continuation towards" "$work/midjump.txt" && [ $status -eq 3 ] ||
  { tail -3 "$work/midjump.txt"; fail "SIGINT in a continuation: exit status 3 (got $status)"; }
run midjump --resume > "$work/midjump-resumed.txt" 2>&1 ||
  { cat "$work/midjump-resumed.txt"; fail "resuming the run stopped in a continuation"; }
same midjump
echo "OK     stopped with SIGINT in a continuation and resumed: the same history.csv and summary.json, counters included"

# With adaptive refinement, the first 30 nm: the mesh changes during the run.
scene+=(--set "Mesh/Adaptive refinement=true" --set "Mesh/Refinement levels=1"
        --set "Loading/Maximum displacement=30")
rm -rf "$work/whole"
run whole > "$work/whole.txt" 2>&1 || { cat "$work/whole.txt"; fail "the uninterrupted adaptive run"; }
changes=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['n_mesh_changes'])" "$work/whole/summary.json")
[ "$changes" -gt 0 ] || fail "the adaptive run changed no mesh"
stop_with KILL adaptive
[ -e "$work/adaptive/checkpoint.bin" ] || fail "adaptive: no checkpoint after 25 steps"
run adaptive --resume > "$work/adaptive-resumed.txt" 2>&1 ||
  { cat "$work/adaptive-resumed.txt"; fail "resuming the killed adaptive run"; }
same adaptive
echo "OK     adaptive refinement, killed with SIGKILL and resumed: the same history.csv and summary.json"
