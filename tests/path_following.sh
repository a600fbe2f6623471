#!/usr/bin/env bash
# Path following through the snap-off (Type I at 60 degrees, 60 x 3 cells):
# the arc-length branch in branch.csv starts on the displacement-controlled
# path, matches it at every step before d, turns at d, and goes on past it,
# peeling further while the pull falls back, until the strip is detached,
# with the energy balanced along the way; the displacement-controlled run
# (history.csv, alpha*) is the same with path following as without. With the
# friction frozen along the branch, the same before and at d, no dissipation
# booked, and past the turn the unstable side, the pull and force falling.
source "$(dirname "$0")/run_test.sh"
export OPENBLAS_NUM_THREADS=1
# The branch past d hangs on round-off: with KLU (what `auto` takes on this
# mesh), or with UMFPACK on a Jacobian summed in another order, it had steps
# where Pi_a fell by 0.03 aJ of 113, or stalled 0.02 nm past d
# (doc/verification.md). The test pins UMFPACK, with which it was verified.
# At 30 degrees the branch stalls just past the turn, in the stick/slip
# switching of the reversed pull (doc/verification.md, "still not robust");
# at 60 degrees it reaches detachment.
scene=(--threads 1 --set "Mesh/Cells along length=60" --set "Mesh/Cells through height=3"
       --set "Output/Checkpoint interval=0" --set "Output/Timings=false"
       --set "Solver/Direct solver=UMFPACK" --set "Loading/Peeling angle=60")

"$spatula" "${scene[@]}" --set "Output/Directory=$work/plain" "$top/parameters/default.prm" \
  > "$work/plain.txt" 2>&1 || { tail "$work/plain.txt"; fail "the run without path following"; }
for friction in "return map" frozen; do
  out=$work/traced-${friction// /-}
  "$spatula" "${scene[@]}" --set "Output/Directory=$out" --set "Path following/Enabled=true" \
    --set "Path following/Friction along the branch=$friction" "$top/parameters/default.prm" \
    > "$out.txt" 2>&1 || { tail "$out.txt"; fail "the run with path following ($friction)"; }
  cmp "$work/plain/history.csv" "$out/history.csv" ||
    fail "path following ($friction) changed the displacement-controlled history.csv"
done
[ ! -e "$work/plain/branch.csv" ] || fail "branch.csv without path following"
echo "OK     history.csv is the same with path following as without, friction along the branch return map or frozen"

# The frozen branch starts where the other does, and is the same problem as
# long as the path's own friction state does not change: before d it must
# match displacement control as closely. Past the turn the two differ.
/usr/bin/python3 - "$work/traced-return-map" "$work/traced-frozen" <<'PY'
import csv, json, math, sys
read = lambda f: [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(f))]
failed = False
def check(ok, text):
    global failed
    print(("OK     " if ok else "FAILED ") + text)
    failed = failed or not ok

def before_and_at_d(d, friction):
    """The checks both branches must pass: on the path before d, turning at
    d. Returns the run's summary, history and branch and the turn's index."""
    s = json.load(open(d + "/summary.json"))
    history, branch = read(d + "/history.csv"), read(d + "/branch.csv")
    u_d, alpha_star = s["points"]["d"]["ubar_nm"], s["alpha_star_deg"]
    check(all(math.isfinite(x) for r in branch for x in r.values()),
          "%s: branch.csv is finite" % friction)
    start = [h for h in history if h["ubar_nm"] == branch[0]["ubar_nm"]]
    check(bool(start) and start[0]["F_res_nN"] == branch[0]["F_res_nN"] and
          branch[0]["ubar_nm"] <= u_d - 1,
          "%s: the branch starts on the path, 1 nm or more before d" % friction)

    turn = max(range(len(branch)), key=lambda i: branch[i]["ubar_nm"])
    worst_F = worst_alpha = 0.
    compared = compared_F = 0
    for h in history:
        u = h["ubar_nm"]
        if h["jump"] or not branch[0]["ubar_nm"] < u < u_d - 1e-3:
            continue
        for a, b in zip(branch[:turn], branch[1:turn + 1]):
            # Across a change of the contact the path has a kink, and a straight
            # line between the branch's states is no measure of it.
            if a["ubar_nm"] <= u <= b["ubar_nm"]:
                if a["contact_length_nm"] != b["contact_length_nm"]:
                    break
                t = (u - a["ubar_nm"]) / (b["ubar_nm"] - a["ubar_nm"])
                at = lambda key: a[key] + t * (b[key] - a[key])
                worst_alpha = max(worst_alpha, abs(h["alpha_deg"] - at("alpha_deg")))
                compared += 1
                # In the last 0.1 nm before the fold F_res falls ever more steeply
                # with the pull (20 nN/nm at 60 degrees), and 0.007 nm of offset
                # along the path already makes 1e-3 of the force; alpha is flat.
                if u < u_d - 0.1:
                    worst_F = max(worst_F, abs(h["F_res_nN"] / at("F_res_nN") - 1))
                    compared_F += 1
                break
    check(compared >= 2 and compared_F >= 1 and worst_F < 1e-3 and worst_alpha < 0.01,
          "%s: before d it matches displacement control: alpha within %.4f deg (< 0.01) at "
          "each of its %d steps, F_res within %.1e (< 1e-3) at the %d more than 0.1 nm before d"
          % (friction, worst_alpha, compared, worst_F, compared_F))
    tu, ta = branch[turn]["ubar_nm"], branch[turn]["alpha_deg"]
    check(abs(tu - u_d) < 0.01 and abs(ta - alpha_star) < 0.01,
          "%s: it turns at d: ubar %.4f against %.4f nm, alpha %.4f against alpha* %.4f deg"
          % (friction, tu, u_d, ta, alpha_star))
    return s, history, branch, turn

s, history, branch, turn = before_and_at_d(sys.argv[1], "return map")
u_d, Pi_a0 = s["points"]["d"]["ubar_nm"], s["Pi_a0_aJ"]
after = branch[turn:]
check(all(b["Pi_a_aJ"] > a["Pi_a_aJ"] for a, b in zip(after, after[1:])),
      "past d the peel front only advances (Pi_a rises at every step)")
last = branch[-1]
check(last["ubar_nm"] < u_d - 1 and abs(last["Pi_a_aJ"]) < 0.05 * abs(Pi_a0),
      "it snaps back: detached (Pi_a/Pi_a0 = %.3f) at ubar %.2f nm, %.2f nm short of d"
      % (last["Pi_a_aJ"] / Pi_a0, last["ubar_nm"], u_d - last["ubar_nm"]))
h0 = history[0]
balance = lambda r: (r["W_ext_aJ"] - (r["Pi_int_aJ"] - h0["Pi_int_aJ"]) -
                     (r["Pi_a_aJ"] - h0["Pi_a_aJ"]) - (r["Pi_t_aJ"] - h0["Pi_t_aJ"]) -
                     r["D_fric_aJ"] - r["W_visc_aJ"])
W = max(abs(r["W_ext_aJ"]) for r in history + branch)
error = max(abs(balance(r)) for r in branch) / W
check(error < 5e-3 and all(r["W_visc_aJ"] == branch[0]["W_visc_aJ"] for r in branch),
      "the energy balances along the branch without viscous work (error %.1e of W_ext)" % error)

# Frozen: nothing is committed along the branch, and past the turn it is
# followed onto the unstable side (the pull and the force falling together),
# not back along the loading branch it came from.
s, history, frozen, turn = before_and_at_d(sys.argv[2], "frozen")
check(all(r["D_fric_aJ"] == frozen[0]["D_fric_aJ"] for r in frozen),
      "frozen: no friction dissipation booked along the branch")
end = turn
while end + 1 < len(frozen) and frozen[end]["ubar_nm"] >= frozen[turn]["ubar_nm"] - 0.5:
    end += 1
pairs = list(zip(frozen[turn:end], frozen[turn + 1:end + 1]))
check(frozen[end]["ubar_nm"] < frozen[turn]["ubar_nm"] - 0.5 and
      all(b["ubar_nm"] < a["ubar_nm"] and b["F_res_nN"] < a["F_res_nN"] for a, b in pairs),
      "frozen: past the turn the pull and the force fall together at each of %d steps "
      "over the first 0.5 nm" % len(pairs))
sys.exit(1 if failed else 0)
PY
