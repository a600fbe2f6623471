#!/usr/bin/env bash
# Shared set-up of the README's two commands: install the Debian packages the
# build and the tests need (only those missing), then configure a Release
# build in build/ and build it with two jobs. Safe to re-run.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)

# OpenBLAS: Debian's reference BLAS makes the direct solvers about 1.5 x
# slower on the reference mesh (doc/performance.md); installed, it takes over
# through the alternatives system. KLU (SuiteSparse) and MUMPS come with
# deal.II's own dependencies and are named for the direct solver's sake.
# ParaView (pvbatch, under Xvfb) is for scripts/paraview_view.py and its test.
packages=(cmake make g++ git libdeal.ii-dev libsuitesparse-dev libmumps-dev libopenblas0-pthread
          numdiff perl python3-numpy python3-matplotlib paraview python3-paraview xvfb xauth)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "spatula set-up: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S "$top" -B "$top/build" -DCMAKE_BUILD_TYPE=Release > "$top/build.log" 2>&1 \
  || { cat "$top/build.log"; exit 1; }
cmake --build "$top/build" -j2 >> "$top/build.log" 2>&1 \
  || { tail -n 60 "$top/build.log"; exit 1; }
echo "spatula set-up: built $top/build/spatula"
