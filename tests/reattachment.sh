#!/usr/bin/env bash
# Types III and II at 60 degrees on the accurate preset's mesh: the first
# limit point of the pull leaves a load-bearing contact, the continuation
# passes it and the strip lands re-attached (its contact at least doubles),
# and the pull goes on to a later snap-off that ends the contact, which is d.
# The continuation once failed to pass that limit point when its pseudo steps
# were not retried with the pad points held, and Type II's flow stalled there
# when a pseudo step below the last converged viscosity was solved plain also
# where that step had needed held branches (doc/model.md, "Continuation").
# Type III on the sweep preset's mesh landed only after more than 400 pseudo
# steps, the continuation's former cap, at which it failed; since the
# pseudo steps start from the last one's move it lands in 180.
source "$(dirname "$0")/run_test.sh"
export OPENBLAS_NUM_THREADS=1
status=0
for case in "III accurate" "II accurate" "III sweep"; do
read -r type preset <<< "$case"
echo "Type $type at 60 degrees, $preset preset"
peeling=()
[ "$type" = II ] && peeling=(--set "Loading/Peeling angle=90")
"$spatula" --threads 1 --set "Loading/Type=$type" --set "Loading/Shaft angle=60" "${peeling[@]}" \
  --set "Output/Directory=$work/run-$type-$preset" --set "Output/VTU interval=0" \
  --set "Output/Checkpoint interval=0" --set "Output/Timings=false" \
  "$top/parameters/$preset.prm" > "$work/run-$type-$preset.txt" 2>&1 ||
  { tail "$work/run-$type-$preset.txt"; echo "FAILED the run of Type $type, $preset preset"; status=1; continue; }
/usr/bin/python3 - "$work/run-$type-$preset/summary.json" <<'PY' || status=1
import json, sys
s = json.load(open(sys.argv[1]))
failed = False
def check(ok, text):
    global failed
    print(("OK     " if ok else "FAILED ") + text)
    failed = failed or not ok
check(s["status"] == "detached", "detaches (status %s)" % s["status"])
jumps = [j for j in s.get("instabilities", []) if j["kind"] != "solver failure"]
first = jumps[0] if jumps else None
check(first is not None and first["kind"] == "limit point" and not first["ends_contact"] and
      first["after"]["contact_length_nm"] > 2 * first["contact_length_nm"],
      "the first limit point re-attaches: contact %s -> %s nm" %
      (first and round(first["contact_length_nm"], 2),
       first and round(first["after"]["contact_length_nm"], 2)))
last = jumps[-1] if jumps else None
d = s["points"].get("d")
check(last is not None and last["ends_contact"] and d is not None and
      d["ubar_nm"] > first["ubar_nm"] + 1 and s["alpha_star_deg"] > first["alpha_deg"] + 1,
      "d is the later snap-off: at ubar %s nm (first limit point %s nm), alpha* %s deg "
      "(first limit point %s deg)" %
      (d and round(d["ubar_nm"], 3), first and round(first["ubar_nm"], 3),
       round(s.get("alpha_star_deg") or 0, 3), first and round(first["alpha_deg"], 3)))
sys.exit(1 if failed else 0)
PY
done
exit $status
