#!/usr/bin/env bash
# Reproduce the whole study of doc/results.md in one command: set up, run the
# sweeps of parameters/sweeps/ (Types I, II, III over the angles; the
# thicknesses; the shaft lengths) on all cores, and write doc/results.md with
# its figures. Interrupted, it resumes where it stopped.
#
#   scripts/study.sh            the reference discretisation (p = 2, 240 x 12)
#   scripts/study.sh --fast     degree 1 on the same mesh (about 20 x cheaper,
#                               alpha* some 0.06 degrees higher)
#   scripts/study.sh --fast angles   only the sweeps named (angles, thickness, shaft)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/scripts/setup.sh"
cd "$top"

preset=()
results=results/study
note="Reference discretisation: 240 x 12 cells of degree 2, 6 Gauss points per pad face."
if [ "${1:-}" = "--fast" ]; then
  shift
  preset=(--set "Mesh/Polynomial degree=1" --set "Mesh/Pad quadrature points=4")
  results=results/study-fast
  note="Fast preset: 240 x 12 cells of degree 1, 4 Gauss points per pad face (alpha* about 0.06 degrees above the reference discretisation, see doc/verification.md)."
fi
sweeps=()
for name in "${@:-angles thickness shaft}"; do
  for n in $name; do sweeps+=("parameters/sweeps/$n.json"); done
done

start=$(date +%s)
python3 scripts/sweep.py "${preset[@]}" --output "$results" "${sweeps[@]}"
/usr/bin/python3 scripts/report.py --results "$results" --out doc \
  --note "$note Study run by scripts/study.sh $*; sweep wall time $(( $(date +%s) - start )) s on $(nproc) cores."
