#!/usr/bin/env bash
# The study pipeline on a small sweep (coarse mesh, 3 angles, 2 types):
# the sweep runner runs it (and skips it when run again), the report generator
# turns it into a table and figures, and the table shows the summaries' alpha*.
set -u
top=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED $*"; exit 1; }

python3 "$top/scripts/sweep.py" -j 2 --output "$work/results" "$top/tests/small_sweep.json" \
  > "$work/sweep.log" 2>&1 || { cat "$work/sweep.log"; fail "the sweep ran"; }
[ "$(grep -c '^\[' "$work/sweep.log")" -eq 6 ] || fail "one progress line per scene"
echo "OK     the sweep runs 6 scenes with one progress line each"

python3 "$top/scripts/sweep.py" -j 2 --output "$work/results" "$top/tests/small_sweep.json" \
  > "$work/again.log" 2>&1
grep -q "6 already complete, running 0" "$work/again.log" || fail "a complete sweep is skipped"
echo "OK     a complete sweep is not run again"

/usr/bin/python3 "$top/scripts/report.py" --results "$work/results" --out "$work/doc" \
  > /dev/null || fail "the report ran"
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
