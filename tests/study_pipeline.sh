#!/usr/bin/env bash
# The study pipeline on a small sweep (coarse mesh, 3 angles, 2 types):
# the sweep runner runs it (and skips it when run again), the report generator
# turns it into a table and figures, and the table shows the summaries' alpha*.
set -u
top=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED $*"; exit 1; }
# A copied run's summary.json changed by the Python statements $2 (on s),
# so that it stands for another run.
edit_summary() {
  /usr/bin/python3 - "$1" "$2" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
exec(sys.argv[2])
json.dump(s, open(sys.argv[1], "w"))
PY
}
# A copy of the run $1 (below results/angles) as $2 (below results), its
# summary changed by $3 as edit_summary does.
copy_run() {
  mkdir -p "$(dirname "$work/results/$2")"
  cp -r "$work/results/angles/$1" "$work/results/$2"
  edit_summary "$work/results/$2/summary.json" "$3"
}
# The report on the results so far; $1 says with what, should it fail.
report() {
  /usr/bin/python3 "$top/scripts/report.py" --results "$work/results" --out "$work/doc" \
    > /dev/null || fail "the report ran$1"
}

python3 "$top/scripts/sweep.py" -j 2 --output "$work/results" "$top/tests/small_sweep.json" \
  > "$work/sweep.log" 2>&1 || { cat "$work/sweep.log"; fail "the sweep ran"; }
[ "$(grep -c '^\[' "$work/sweep.log")" -eq 6 ] || fail "one progress line per scene"
echo "OK     the sweep runs 6 scenes with one progress line each"

python3 "$top/scripts/sweep.py" -j 2 --output "$work/results" "$top/tests/small_sweep.json" \
  > "$work/again.log" 2>&1
grep -q "6 already complete, running 0" "$work/again.log" || fail "a complete sweep is skipped"
echo "OK     a complete sweep is not run again"

# Longest first by an earlier run's wall times (here the run above's).
python3 "$top/scripts/sweep.py" --list --order-from "$work/results" "$top/tests/small_sweep.json" \
  > "$work/order.log" 2>&1 || { cat "$work/order.log"; fail "--order-from lists"; }
/usr/bin/python3 - "$work" <<'PY' || fail "--order-from starts the longest scene first"
import json, os, sys
work = sys.argv[1]
names = [line.split()[0].split("/")[-1] for line in open(os.path.join(work, "order.log"))]
times = [json.load(open(os.path.join(work, "results", "angles", n, "summary.json")))["wall_time_s"]
         for n in names]
assert len(names) == 6 and times == sorted(times, reverse=True), (names, times)
PY
python3 "$top/scripts/sweep.py" --list --order-from "$work/none" "$top/tests/small_sweep.json" \
  > "$work/order.log" 2>&1 && fail "--order-from a missing directory is refused"
grep -q "not a directory" "$work/order.log" || fail "--order-from says why it refuses"
echo "OK     --order-from lists the scenes longest first by an earlier run's times"

# Ctrl-C stops a sweep: no scene starts after it, and a second call goes on.
# (A background job of a script ignores SIGINT; the wrapper restores it.)
short=(-j 1 --output "$work/stop" --set "Loading/Maximum displacement=3" "$top/tests/small_sweep.json")
/usr/bin/python3 -c 'import os, signal, sys
signal.signal(signal.SIGINT, signal.SIG_DFL)
os.execv(sys.executable, [sys.executable] + sys.argv[1:])' "$top/scripts/sweep.py" "${short[@]}" \
  > "$work/stop.log" 2>&1 &
pid=$!
for _ in $(seq 1200); do grep -q '^\[1/' "$work/stop.log" && break; sleep 0.05; done
kill -INT $pid; wait $pid
status=$?
started=$(ls "$work/stop/angles" | wc -l)
[ $status -eq 130 ] && grep -q "sweep: interrupted" "$work/stop.log" && [ "$started" -lt 6 ] ||
  { cat "$work/stop.log"; fail "an interrupted sweep stops (exit $status, $started scenes begun)"; }
python3 "$top/scripts/sweep.py" "${short[@]}" > "$work/resumed.log" 2>&1
printed=$(grep -c '^\[' "$work/stop.log")
complete=$(sed -n 's/.* \([0-9]*\) already complete.*/\1/p' "$work/resumed.log")
[ "${complete:-0}" -ge "$printed" ] && [ "${complete:-6}" -lt 6 ] &&
  [ "$(grep -c '^\[' "$work/resumed.log")" -eq $((6 - complete)) ] &&
  [ "$(ls "$work"/stop/angles/*/summary.json | wc -l)" -eq 6 ] ||
  { cat "$work/stop.log" "$work/resumed.log"; fail "the interrupted sweep goes on where it stopped"; }
echo "OK     Ctrl-C stops a sweep after $started of 6 scenes (exit 130); run again, it does the rest"

report ""
[ -s "$work/doc/results.md" ] && [ -s "$work/doc/results/alpha_star_types.png" ] \
  || fail "the report writes results.md and the figures"
echo "OK     the report writes results.md and the figures"

/usr/bin/python3 - "$work" <<'PY' || fail "table = summaries"
import json, os, re, sys
work = sys.argv[1]
md = open(os.path.join(work, "doc", "results.md")).read()
rows = {}
for line in md.splitlines():
    m = re.match(r"\| (\d+) \| (\S+) \| (\S+) \| (\S+) \|$", line)
    if m:
        rows[int(m.group(1))] = m.groups()[1:]
for kind, column in (("I", 0), ("III", 2)):
    for angle in (30, 60, 90):
        s = json.load(open(os.path.join(work, "results", "angles", f"{kind}-{angle}", "summary.json")))
        cell = rows[angle][column]
        expect = f"{s['alpha_star_deg']:.3f}" if s["status"] == "detached" else "–"
        assert cell == expect, (kind, angle, cell, expect)
PY
echo "OK     the alpha* table equals the runs' summaries"

# A finer run of an entry (here a copy of III-90 with its alpha* moved by
# 0.5 degrees and 14 pad points and a bracket of 1e-6 nm in its parameters,
# standing for a third level of refinement) replaces it in the alpha* table,
# marked, with those settings named, and is compared with it in a section of
# its own.
copy_run III-90 remnants/III-90 's["alpha_star_deg"] += 0.5; s["parameters"]["Mesh"]["Pad quadrature points"] = "14"; s["parameters"]["Step control"]["Minimum step"] = "1e-06"'
report " with a finer run"
/usr/bin/python3 - "$work" <<'PY' || fail "the finer run in the table and its section"
import json, os, sys
work = sys.argv[1]
md = open(os.path.join(work, "doc", "results.md")).read()
md = md[md.index("## α\\* of the three loading types"):]  # after the hand-written part
coarse = json.load(open(os.path.join(work, "results", "angles", "III-90", "summary.json")))
assert coarse["status"] == "detached", coarse["status"]
fine = coarse["alpha_star_deg"] + 0.5
row = next(l for l in md.splitlines() if l.startswith("| 90 | "))
assert row.split(" | ")[3].strip(" |") == f"{fine:.3f} †", row
assert "| III-60 |" not in md, "only the entries that ran again are compared"
line = next(l for l in md.splitlines() if l.startswith("| III-90 |"))
assert f"| {coarse['alpha_star_deg']:.3f} | {fine:.3f} | +0.500 |" in line, line
settings = "14 pad points per face and d bracketed to 1e-6 nm"
footnote = next(l for l in md.splitlines() if l.startswith("† "))
assert settings in footnote, footnote
section = md[md.index("## The snap of the last pad point"):].split("\n\n")[1]
assert settings in section, section
PY
echo "OK     a finer run of an entry shows in the alpha* table (marked, its pad points and bracket named) and beside the study's run"

# The load-step check (here copies of I-30 as it is, of III-60 with its
# alpha* moved by 0.02 degrees and of III-90 as a failed run, standing for
# runs with small load steps) is compared entry by entry in a section of its
# own, a failed run not counted as agreeing, and does not replace the
# study's value in the alpha* table.
mkdir -p "$work/results/steps"
for name in I-30 III-60 III-90; do
  cp -r "$work/results/angles/$name" "$work/results/steps/$name"
done
/usr/bin/python3 - "$work/results/steps" <<'PY'
import json, os, sys
for name, shift in (("I-30", 0.), ("III-60", 0.02), ("III-90", None)):
    path = os.path.join(sys.argv[1], name, "summary.json")
    s = json.load(open(path))
    s["parameters"]["Step control"]["Maximum step"] = "0.1"
    if shift is None:
        s["status"], s["alpha_star_deg"] = "failed", None
    elif s["alpha_star_deg"] is not None:
        s["alpha_star_deg"] += shift
    json.dump(s, open(path, "w"))
PY
report " with the load-step check"
/usr/bin/python3 - "$work" <<'PY' || fail "the load-step check in its section"
import json, os, sys
work = sys.argv[1]
md = open(os.path.join(work, "doc", "results.md")).read()
md = md[md.index("## α\\* of the three loading types"):]
study = {n: json.load(open(os.path.join(work, "results", "angles", n, "summary.json")))
         for n in ("I-30", "III-60", "III-90")}
assert all(s["status"] == "detached" for s in study.values()), [s["status"] for s in study.values()]
section = md[md.index("## Load-step convergence"):]
section = section[:section.index("\n## ")] if "\n## " in section else section
assert "at most 0.1 nm" in section, section
a = study["I-30"]["alpha_star_deg"]
row = next(l for l in section.splitlines() if l.startswith("| I-30 |"))
assert row.startswith(f"| I-30 | {a:.4f} |") and "| +0.0000 |" in row, row
b = study["III-60"]["alpha_star_deg"]
row = next(l for l in section.splitlines() if l.startswith("| III-60 |"))
assert f"| {b:.4f} |" in row and f"| {b + 0.02:.4f} |" in row and "| +0.0200 |" in row, row
assert ("1 of 2 entries within 0.01°; moved by more: III-60; without α\\* in one of the two "
        "runs: III-90.") in section, section
table_row = next(l for l in md.splitlines() if l.startswith("| 60 | "))
assert table_row.split(" | ")[3].strip(" |") == f"{b:.3f}", table_row
PY
echo "OK     the load-step check shows beside the study's runs, and the table keeps the study's values"

# The check of the damped flow (copies of I-30 as it is and of III-60 with
# its alpha* moved by -0.3 degrees, standing for runs with shorter pseudo
# steps) has a section of its own beside the load-step check's, names the
# pseudo step lengths of both, and leaves the table to the study.
mkdir -p "$work/results/flow"
for name in I-30 III-60; do
  cp -r "$work/results/angles/$name" "$work/results/flow/$name"
done
/usr/bin/python3 - "$work/results/flow" <<'PY'
import json, os, sys
for name, shift in (("I-30", 0.), ("III-60", -0.3)):
    path = os.path.join(sys.argv[1], name, "summary.json")
    s = json.load(open(path))
    s["parameters"]["Continuation"]["Pseudo step length"] = "0.25"
    s["alpha_star_deg"] += shift
    json.dump(s, open(path, "w"))
PY
report " with the check of the damped flow"
/usr/bin/python3 - "$work" <<'PY' || fail "the check of the damped flow in its section"
import json, os, sys
work = sys.argv[1]
md = open(os.path.join(work, "doc", "results.md")).read()
md = md[md.index("## α\\* of the three loading types"):]
study = {n: json.load(open(os.path.join(work, "results", "angles", n, "summary.json")))
         for n in ("I-30", "III-60")}
section = md[md.index("## Convergence of the damped flow"):]
section = section[:section.index("\n## ")] if "\n## " in section else section
assert "## Load-step convergence" in md, "the load-step check is still reported"
length = study["I-30"]["parameters"]["Continuation"]["Pseudo step length"]
assert f"aimed at 0.25 cell lengths instead of the study's {length} " in section, section
b = study["III-60"]["alpha_star_deg"]
row = next(l for l in section.splitlines() if l.startswith("| III-60 |"))
assert f"| {b:.4f} |" in row and f"| {b - 0.3:.4f} |" in row and "| -0.3000 |" in row, row
assert "1 of 2 entries within 0.01°; moved by more: III-60." in section, section
table_row = next(l for l in md.splitlines() if l.startswith("| 60 | "))
assert table_row.split(" | ")[3].strip(" |") == f"{b:.3f}", table_row
PY
echo "OK     the check of the damped flow shows in its own section, and the table keeps the study's values"

# The 75-degree fold runs (here a copy of III-60 with another penalty and its
# alpha* moved by 0.1 degrees) are listed in a section of their own with the
# penalty and load steps they ran with, and leave the table to the study.
copy_run III-60 fold75/III-75-penalty-400 \
  's["parameters"]["Friction"]["Penalty"] = "400"; s["alpha_star_deg"] += 0.1'
report " with the fold runs"
/usr/bin/python3 - "$work" <<'PY' || fail "the fold runs in their section"
import json, os, sys
work = sys.argv[1]
md = open(os.path.join(work, "doc", "results.md")).read()
md = md[md.index("## α\\* of the three loading types"):]
section = md[md.index("## The 75° folds against the sticking penalty and the load step"):]
section = section[:section.index("\n## ")] if "\n## " in section else section
b = json.load(open(os.path.join(work, "results", "angles", "III-60", "summary.json")))["alpha_star_deg"]
row = next(l for l in section.splitlines() if l.startswith("| III-75-penalty-400 (fold75) |"))
assert row.startswith("| III-75-penalty-400 (fold75) | III | 400 | preset's | "), row
assert f"| {b + 0.1:.4f} |" in row, row
table_row = next(l for l in md.splitlines() if l.startswith("| 60 | "))
assert table_row.split(" | ")[3].strip(" |") == f"{b:.3f}", table_row
PY
echo "OK     the 75-degree fold runs show in their own section with their penalty, and the table keeps the study's values"

# The fold ahead of d: the mechanism table gives a run's alpha at the fold
# beside its alpha* (here III-60's, set to alpha* + 0.05 degrees), and the
# pad-quadrature runs (a copy of it with 14 pad points and a bracket of
# 1e-6 nm) are listed in a section of their own with both.
edit_summary "$work/results/angles/III-60/summary.json" \
  's["fold"] = {"ubar_nm": s["points"]["d"]["ubar_nm"] + 5e-5, "alpha_deg": s["alpha_star_deg"] + 0.05}'
copy_run III-60 quadrature/III-85-q14-bracket-1e-6 \
  's["parameters"]["Mesh"]["Pad quadrature points"] = "14"; s["parameters"]["Step control"]["Minimum step"] = "1e-06"'
report " with the fold and the quadrature runs"
/usr/bin/python3 - "$work" <<'PY' || fail "the fold in the mechanism table and the quadrature section"
import json, os, sys
work = sys.argv[1]
md = open(os.path.join(work, "doc", "results.md")).read()
s = json.load(open(os.path.join(work, "results", "angles", "III-60", "summary.json")))
a, fold = s["alpha_star_deg"], s["fold"]["alpha_deg"]
mechanism = md[md.index("## How each α\\* came about"):]
row = next(l for l in mechanism.splitlines() if l.startswith("| III | 60 | "))
assert row.startswith(f"| III | 60 | {a:.3f} | {fold:.3f} | "), row
section = md[md.index("## The last pad point's snap against the pad quadrature and the bracket"):]
section = section[:section.index("\n## ")] if "\n## " in section else section
row = next(l for l in section.splitlines() if l.startswith("| III | 14 | "))
assert row.startswith(f"| III | 14 | 1e-06 | {s['points']['d']['ubar_nm']:.6f} | {a:.4f} | "
                      f"{s['fold']['ubar_nm']:.6f} | {fold:.4f} | "), row
PY
echo "OK     the mechanism table gives alpha at the fold beside alpha*, and the quadrature runs show in their own section"
