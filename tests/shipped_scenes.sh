#!/usr/bin/env bash
# Every scene in parameters/ is valid input and runs its first nm of pull
# (on 60 x 3 cells, unrotated, so that this stays quick); the presets
# fast.prm, accurate.prm and sweep.prm refine at the front as they say.
source "$(dirname "$0")/run_test.sh"
for prm in "$top"/parameters/*.prm; do
  name=$(basename "$prm" .prm)
  "$spatula" --set "Output/Directory=$work/$name" --set "Output/Verbose=false" \
    --set "Mesh/Cells along length=60" --set "Mesh/Cells through height=3" \
    --set "Loading/Shaft angle=0" --set "Loading/Maximum displacement=1" "$prm" \
    > "$work/$name.txt" 2>&1 || { cat "$work/$name.txt"; fail "$name.prm does not run"; }
  /usr/bin/python3 - "$work/$name/summary.json" "$name" <<'PY' || fail "$name.prm: summary.json"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["status"] == "max_displacement_reached", s["status"]
if sys.argv[2] in ("fast", "accurate", "sweep"):
    assert s["parameters"]["Mesh"]["Adaptive refinement"] == "true"
    assert s["n_mesh_changes"] > 0, s["n_mesh_changes"]
PY
  echo "OK     parameters/$name.prm runs"
done

# scripts/study.sh runs a preset's sweeps with the preset's Mesh and Step
# control entries and its pseudo step length, and with nothing else.
entries() { /usr/bin/python3 "$top/scripts/preset_entries.py" "$spatula" "$top/parameters/$1.prm" | paste -d ' ' - -; }
entries sweep > "$work/sweep-entries.txt" || fail "preset_entries.py sweep.prm"
for want in "Mesh/Refinement band=2" "Mesh/Pad quadrature points=4" "Step control/Easy iterations=8"; do
  grep -qx -- "--set $want" "$work/sweep-entries.txt" || fail "study.sh would not pass $want for sweep.prm"
done
entries accurate > "$work/accurate-entries.txt" || fail "preset_entries.py accurate.prm"
grep -qx -- "--set Step control/Easy iterations=4" "$work/accurate-entries.txt" ||
  fail "accurate.prm's load steps are not the defaults"
grep -qx -- "--set Continuation/Pseudo step length=0.015625" "$work/accurate-entries.txt" ||
  fail "study.sh would not pass accurate.prm's pseudo step length"
grep -qx -- "--set Continuation/Pseudo step length=0.5" "$work/sweep-entries.txt" ||
  fail "study.sh would not pass sweep.prm's (default) pseudo step length"
if grep -v -e "^--set Mesh/" -e "^--set Step control/" -e "^--set Continuation/Pseudo step length=" \
    "$work/sweep-entries.txt" "$work/accurate-entries.txt"; then
  fail "a preset passes entries outside Mesh, Step control and the pseudo step length"
fi
echo "OK     scripts/preset_entries.py gives the presets' Mesh and Step control entries and pseudo step length"

# Every scene of the study's sweeps whose groups set Mesh entries of their
# own is valid input on the presets' meshes (with a preset's 60 cells along
# 175 nm the pad's end lay between vertices): the shaft lengths on each
# preset, and the accurate preset's thicknesses, remnants, load-step check and flow check,
# files of its own.
for check in "fast shaft" "sweep shaft" "accurate thickness shaft remnants steps flow"; do
  read -r preset sweeps <<< "$check"
  # shellcheck disable=SC2086 # the sweeps are words
  "$top/scripts/study.sh" --check --preset "$preset" $sweeps > "$work/check-$preset.txt" 2>&1 ||
    { cat "$work/check-$preset.txt"; fail "a scene of scripts/study.sh --preset $preset $sweeps is invalid input"; }
done
echo "OK     the shaft lengths on the fast, accurate and sweep presets and the accurate thicknesses, remnants, load-step and flow checks are valid input"
