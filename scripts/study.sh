#!/usr/bin/env bash
# Reproduce the whole study of doc/results.md in one command: set up, run the
# sweeps of parameters/sweeps/ (Types I, II, III over the angles; the
# thicknesses; the shaft lengths) on all cores, and write doc/results.md with
# its figures. Interrupted, it resumes where it stopped.
#
#   scripts/study.sh                     the reference discretisation (240 x 12, degree 2)
#   scripts/study.sh --preset accurate   the mesh, load steps and pseudo steps of parameters/accurate.prm (or fast, sweep, default)
#   scripts/study.sh --preset p1         240 x 12 cells of degree 1, 4 pad points
#   scripts/study.sh --preset accurate angles   only the sweeps named (angles, thickness, shaft, remnants)
#   scripts/study.sh --preset accurate steps    the load-step check (steps-accurate.json: Types II and III
#                                               at 40-90 degrees and Type I at 30 with steps of at most 0.1 nm;
#                                               not in the default list)
#   scripts/study.sh --preset accurate flow     the check of the damped flow (flow-accurate.json: the same
#                                               entries with the continuation's pseudo steps half as long;
#                                               not in the default list)
#   scripts/study.sh --preset accurate fold75   the 75-degree folds again (fold75-accurate.json: Type III with
#                                               sticking penalties of 100-1000 GPa/nm, Type II with 400 and
#                                               1000 and with steps of 0.025-0.00625 nm; not in the default list)
#   scripts/study.sh --preset accurate quadrature  the last pad point's snap (Type II at 90, Type III at 85
#                                               deg, third level) with 6-20 pad points and d bracketed to
#                                               1e-4 nm, and with 6 to 1e-6 nm (quadrature-accurate.json;
#                                               not in the default list)
#   scripts/study.sh --preset accurate remnants-mesh  the remnants sweep's third level checked by another mesh
#                                               with the same cells at the front (remnants-mesh-accurate.json:
#                                               Type II at 90, Type III at 85, h = 15 nm at 85 and 90 deg;
#                                               not in the default list)
#   scripts/study.sh --check --preset fast      only check that every scene is valid input
#                                               (needs build/spatula; runs nothing)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
check=()
if [ "${1:-}" = "--check" ]; then
  check=(--check)
  shift
else
  "$top/scripts/setup.sh"
fi
cd "$top"

preset=default
if [ "${1:-}" = "--preset" ]; then
  preset=${2:?"--preset needs a name: default, fast, accurate, sweep or p1"}
  shift 2
fi
case $preset in
  p1)
    mesh=(--set "Mesh/Polynomial degree=1" --set "Mesh/Pad quadrature points=4")
    note="Preset p1: 240 x 12 cells of degree 1, 4 Gauss points per pad face." ;;
  default|fast|accurate|sweep)
    [ -f "parameters/$preset.prm" ] || { echo "study: no parameters/$preset.prm"; exit 2; }
    # The preset's discretisation: its Mesh and Step control entries and pseudo step length.
    mapfile -t mesh < <(/usr/bin/python3 scripts/preset_entries.py build/spatula "parameters/$preset.prm")
    note="Preset $preset: the mesh, load steps and pseudo steps of parameters/$preset.prm."
    if [ "$preset" = sweep ]; then
      caveat="Types II and III at 45-90 degrees are not converged on this preset (doc/performance.md); use --preset accurate for them."
      echo "study: $caveat"
      note="$note $caveat"
    fi ;;
  *) echo "study: unknown preset '$preset' (default, fast, accurate, sweep or p1)"; exit 2 ;;
esac
results=results/study-$preset
# A sweep with a file of its own for the preset (thickness-accurate.json:
# the preset's mesh with as many cells through each thickness as its cells
# are tall at h = 10 nm; shaft-accurate.json, -fast, -sweep: as many cells
# along each length as keep the cells' length and the pad's end Q on a
# vertex) runs as that file says, without the preset's mesh entries, which
# would set one number of cells through every thickness, and along every
# length one that puts Q between vertices (invalid input). The remnants
# sweep exists only as a preset's own file (remnants-accurate.json: the
# entries that peel down to the last pad point, again with a third level of
# refinement at the front, 14 pad points per face and d bracketed to 1e-6 nm,
# since that snap is not converged on the preset); a preset without one
# leaves it out.
sweeps=()
own=()
for name in "${@:-angles thickness shaft remnants}"; do
  for n in $name; do
    if [ -f "parameters/sweeps/$n-$preset.json" ]; then
      own+=("parameters/sweeps/$n-$preset.json")
    elif [ -f "parameters/sweeps/$n.json" ]; then
      sweeps+=("parameters/sweeps/$n.json")
    elif [ "$n" = remnants ] && [ $# -eq 0 ]; then
      echo "study: no remnants sweep for preset $preset"
    else
      echo "study: no sweep '$n' (parameters/sweeps/$n.json or $n-$preset.json)"
      exit 2
    fi
  done
done

# Longest scenes first, timed by the fast preset's study if it ran: the last
# scene started then is a short one, and no core idles at the end.
order=()
if [ "$preset" != fast ] && [ -d results/study-fast ]; then
  order=(--order-from results/study-fast)
fi
start=$(date +%s)
if [ ${#sweeps[@]} -gt 0 ]; then
  python3 scripts/sweep.py "${check[@]}" "${mesh[@]}" "${order[@]}" --output "$results" "${sweeps[@]}"
fi
if [ ${#own[@]} -gt 0 ]; then
  python3 scripts/sweep.py "${check[@]}" "${order[@]}" --output "$results" "${own[@]}"
fi
[ ${#check[@]} -eq 0 ] || exit 0
/usr/bin/python3 scripts/report.py --results "$results" --out doc \
  --note "$note Study run by scripts/study.sh --preset $preset $*; sweep wall time $(( $(date +%s) - start )) s on $(nproc) cores."
