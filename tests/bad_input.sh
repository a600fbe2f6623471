#!/usr/bin/env bash
# Bad input on the command line and in scene files: each case must end with
# exit status 2, one line on stderr that names the entry (or the file) and,
# for values, what is allowed, and no output directory.
set -u
spatula=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

# expect NAME REGEX -- ARGS...: run spatula with ARGS in $work.
expect() {
  local name=$1 regex=$2
  shift 3
  (cd "$work" && "$spatula" "$@" > out.txt 2> err.txt)
  local status=$?
  local lines
  lines=$(wc -l < "$work/err.txt")
  if [ $status -ne 2 ] || [ "$lines" -ne 1 ] || ! grep -Eq "$regex" "$work/err.txt" \
     || [ -e "$work/never" ]; then
    echo "FAILED $name: status $status, stderr:"; cat "$work/err.txt"
    failures=$((failures + 1))
  else
    echo "OK     $name: $(cat "$work/err.txt")"
  fi
}

scene() { # scene FILE CONTENT: write a scene whose output would go to ./never
  printf 'subsection Output\n  set Directory = never\nend\n%s\n' "$2" > "$work/$1"
}

expect "missing file" "cannot open the scene file 'nothere.prm'" -- nothere.prm
scene syntax.prm "subsection Geometry
  Height 10
end"
expect "syntax error" "syntax.prm:5:" -- syntax.prm
scene unknown.prm "subsection Geometry
  set Heigth = 10
end"
expect "unknown entry" "unknown.prm:5: there is no entry .Geometry/Heigth." -- unknown.prm
scene unknown_sub.prm "subsection Geometrie
  set Height = 10
end"
expect "unknown subsection" "unknown_sub.prm:4: there is no subsection .Geometrie." -- unknown_sub.prm
scene height.prm "subsection Geometry
  set Height = 0
end"
expect "Height <= 0" "'Geometry/Height'.*allowed: a thickness > 0" -- height.prm
scene type.prm "subsection Geometry
  set Height = ten
end"
expect "wrong type" "type.prm:5: entry 'Geometry/Height' has the value 'ten'; allowed: a floating point number" -- type.prm
scene pad.prm "subsection Geometry
  set Pad fraction = 1.5
end"
expect "Pad fraction > 1" "'Geometry/Pad fraction'.*allowed: a fraction in \(0, 1\]" -- pad.prm
scene pad0.prm "subsection Geometry
  set Pad fraction = 0
end"
expect "Pad fraction = 0" "'Geometry/Pad fraction'.*allowed: a fraction in \(0, 1\]" -- pad0.prm
scene angle.prm "subsection Loading
  set Peeling angle = 190
end"
expect "Peeling angle > 180" "'Loading/Peeling angle'.*allowed: an angle in \[0, 180\]" -- angle.prm
scene negative_angle.prm "subsection Loading
  set Peeling angle = -5
end"
expect "Peeling angle < 0" "'Loading/Peeling angle'.*allowed: an angle in \[0, 180\]" -- negative_angle.prm
scene cells.prm "subsection Mesh
  set Cells through height = 0
end"
expect "cells < 1" "'Mesh/Cells through height' has the value '0'; allowed: an integer in \[1, inf\]" -- cells.prm
scene vertex.prm "subsection Mesh
  set Cells along length = 241
end"
expect "Q not a vertex" "'Mesh/Cells along length' = 241 puts Q between mesh vertices" -- vertex.prm
scene selection.prm "subsection Loading
  set Type = IV
end"
expect "unknown loading type" "'Loading/Type' has the value 'IV'; allowed: one of I, II, III" -- selection.prm
scene friction.prm "subsection Adhesion
  set Enabled = false
end"
expect "friction without adhesion" "'Friction/Enabled' = true needs 'Adhesion/Enabled' = true" -- friction.prm
scene empty.prm ""
expect "--set unknown entry" "no entry 'Geometry/Heigth'" -- --set "Geometry/Heigth=1" empty.prm
expect "--set bad value" "'Friction/s_cut'.*allowed: a value in \[0, 1\]" -- --set "Friction/s_cut=2" empty.prm
expect "unknown direct solver" "'Solver/Direct solver' has the value 'PARDISO'; allowed: one of auto, MUMPS, UMFPACK, KLU" -- --set "Solver/Direct solver=PARDISO" empty.prm
expect "--set without =" "expected \"Subsection/Entry=value\"" -- --set "Geometry/Height" empty.prm
expect "no scene" "no scene file given" --
expect "adaptivity without adhesion" "'Mesh/Adaptive refinement' = true needs 'Adhesion/Enabled' = true" -- --set "Mesh/Adaptive refinement=true" --set "Friction/Enabled=false" --set "Adhesion/Enabled=false" empty.prm
expect "refinement band of zero" "'Mesh/Refinement band' = 0; allowed: a width in nm > 0" -- --set "Mesh/Refinement band=0" empty.prm
expect "negative bulk threshold" "'Mesh/Bulk refinement threshold'.*allowed" -- --set "Mesh/Bulk refinement threshold=-1" empty.prm
expect "cut-off smoothing too wide" "'Friction/Cut-off smoothing' = 0.5 is out of range; allowed: a width in \[0, 0.1\] nm" -- --set "Friction/Cut-off smoothing=0.5" empty.prm
expect "minimum stick width negative" "'Friction/Minimum stick width' = -0.001 is out of range; allowed: a width in \[0, 0.01\] nm" -- --set "Friction/Minimum stick width=-0.001" empty.prm
expect "minimum stick width too wide" "'Friction/Minimum stick width' = 0.1 is out of range; allowed: a width in \[0, 0.01\] nm" -- --set "Friction/Minimum stick width=0.1" empty.prm
expect "refinement levels out of range" "'Mesh/Refinement levels'.*allowed" -- --set "Mesh/Refinement levels=0" empty.prm
touch "$work/afile"
expect "unwritable output directory" "'Output/Directory' = 'afile/out' cannot be written \(Not a directory\); allowed: a directory that can be created and written" -- --set "Output/Directory=afile/out" empty.prm

exit $failures
