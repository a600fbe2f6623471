#!/usr/bin/env bash
# README command 1: set up, build, and run the reference scene
# (parameters/default.prm: Type I at 30 degrees).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/scripts/setup.sh"
cd "$top"
./build/spatula parameters/default.prm
echo "Results: $top/output/default (history.csv, summary.json, solution.pvd)"
