#!/usr/bin/env bash
# README command 2: set up, build, and run the whole test suite.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/scripts/setup.sh"
cd "$top/build"
ctest -j2 --output-on-failure "$@"
