#!/usr/bin/env bash
# The figure of the 75 deg branches (doc/results.md): Type II (or III) at
# theta_sh = 75 deg on the fast preset's mesh, traced by path following
# through the first limit point with the friction frozen at 1, 0.5 and
# 0.2 nm of pull before it, beside the displacement-controlled history and
# where its damped flow landed. Three runs, two at a time (about a minute
# on the 2-core machine), into results/branches-75 (Type III:
# results/branches-75-III); the figure into doc/results/branches-75.png
# (branches-75-III.png).
#
#   scripts/branches_75.sh [II|III]    SPATULA=path/to/spatula to use another build
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
spatula=${SPATULA:-build/spatula}
type=${1:-II}
case $type in
  II) loading=(--set "Loading/Type=II" --set "Loading/Peeling angle=90"); name=branches-75 ;;
  III) loading=(--set "Loading/Type=III"); name=branches-75-III ;;
  *) echo "branches_75: the type is II or III, not '$type'"; exit 2 ;;
esac
out=results/$name
mkdir -p "$out"
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
run() {
  "$spatula" --threads 1 parameters/fast.prm "${loading[@]}" --set "Loading/Shaft angle=75" \
    --set "Output/VTU interval=0" --set "Output/Checkpoint interval=0" \
    --set "Path following/Enabled=true" --set "Path following/Through=first limit point" \
    --set "Path following/Friction along the branch=frozen" \
    --set "Path following/Arc step=0.005" --set "Path following/Maximum steps=400" \
    --set "Path following/Start before d=$1" --set "Output/Directory=$out/from-$1" \
    > "$out/from-$1.log" 2>&1
  grep "path following from" "$out/from-$1.log"
}
run 1 &
first=$!
run 0.5 &
second=$!
wait $first
wait $second
run 0.2
/usr/bin/python3 scripts/branch_figure.py "$out/from-1" "$out/from-0.5" "$out/from-0.2" \
  "doc/results/$name.png"
