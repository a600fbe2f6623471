# Sourced by the shell tests that run spatula: "$1" is the program, "$2" the
# source tree; each test gets a scratch directory $work, removed on exit, and
# fail() to end it with a FAILED line.
set -u
spatula=$1
top=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED $*"; exit 1; }
