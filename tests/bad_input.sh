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
expect "wrong type" "type.prm:5: entry 'Geometry/Height' has the value 'ten'; allowed: a number in \[0, inf\]" -- type.prm
scene pad.prm "subsection Geometry
  set Pad fraction = 1.5
end"
expect "Pad fraction > 1" "'Geometry/Pad fraction' has the value '1.5'; allowed: a number in \[0, 1\]" -- pad.prm
scene pad0.prm "subsection Geometry
  set Pad fraction = 0
end"
expect "Pad fraction = 0" "'Geometry/Pad fraction'.*allowed: a fraction in \(0, 1\]" -- pad0.prm
scene angle.prm "subsection Loading
  set Peeling angle = 190
end"
expect "Peeling angle > 180" "'Loading/Peeling angle' has the value '190'; allowed: a number in \[0, 180\]" -- angle.prm
scene negative_angle.prm "subsection Loading
  set Peeling angle = -5
end"
expect "Peeling angle < 0" "'Loading/Peeling angle' has the value '-5'; allowed: a number in \[0, 180\]" -- negative_angle.prm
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
expect "--set bad value" "'Friction/s_cut' has the value '2'; allowed: a number in \[0, 1\]" -- --set "Friction/s_cut=2" empty.prm
expect "unknown direct solver" "'Solver/Direct solver' has the value 'PARDISO'; allowed: one of auto, MUMPS, UMFPACK, KLU" -- --set "Solver/Direct solver=PARDISO" empty.prm
expect "--set without =" "expected \"Subsection/Entry=value\"" -- --set "Geometry/Height" empty.prm
expect "no scene" "no scene file given" --
expect "adaptivity without adhesion" "'Mesh/Adaptive refinement' = true needs 'Adhesion/Enabled' = true" -- --set "Mesh/Adaptive refinement=true" --set "Friction/Enabled=false" --set "Adhesion/Enabled=false" empty.prm
expect "refinement band of zero" "'Mesh/Refinement band' = 0; allowed: a width in nm > 0" -- --set "Mesh/Refinement band=0" empty.prm
expect "negative bulk threshold" "'Mesh/Bulk refinement threshold'.*allowed" -- --set "Mesh/Bulk refinement threshold=-1" empty.prm
expect "cut-off smoothing too wide" "'Friction/Cut-off smoothing' has the value '0.5'; allowed: a number in \[0, 0.1\]" -- --set "Friction/Cut-off smoothing=0.5" empty.prm
expect "minimum stick width negative" "'Friction/Minimum stick width' has the value '-0.001'; allowed: a number in \[0, 0.01\]" -- --set "Friction/Minimum stick width=-0.001" empty.prm
expect "minimum stick width too wide" "'Friction/Minimum stick width' has the value '0.1'; allowed: a number in \[0, 0.01\]" -- --set "Friction/Minimum stick width=0.1" empty.prm
expect "refinement levels out of range" "'Mesh/Refinement levels'.*allowed" -- --set "Mesh/Refinement levels=0" empty.prm
touch "$work/afile"
expect "unwritable output directory" "'Output/Directory' = 'afile/out' cannot be written \(Not a directory\); allowed: a directory that can be created and written" -- --set "Output/Directory=afile/out" empty.prm

# A misspelt or wrong-case name gets the nearest ones.
expect "wrong case" "there is no entry 'geometry/height'; did you mean 'Geometry/Height'" -- --set "geometry/height=5" empty.prm
scene misspelt.prm "subsection Loading
  set Peeling angel = 30
end"
expect "misspelt entry in a file" "there is no entry 'Loading/Peeling angel'; did you mean 'Loading/Peeling angle'" -- misspelt.prm

# Numbers no double holds, in --set and in a file.
expect "subnormal in --set" "'Geometry/Height' has the value '1e-310', which no double represents exactly.*allowed: 0 or a magnitude in" -- --set "Geometry/Height=1e-310" empty.prm
expect "normal but below the smallest normal" "'Geometry/Height' has the value '1e-308'" -- --set "Geometry/Height=1e-308" empty.prm
scene underflow.prm "subsection Material
  set Young's modulus = 1e-400
end"
expect "underflow in a file" "'Material/Young's modulus' has the value '1e-400'" -- underflow.prm
expect "in-range values, infinite adhesion energy" "initial state is not finite.*'Adhesion/Hamaker constant'" -- --set "Adhesion/Hamaker constant=1e308" empty.prm
expect "in-range values, d0 beyond a double" "initial state is not finite.*'Adhesion/d0'" -- --set "Adhesion/d0=1e308" empty.prm
expect "cells that resolve nothing" "cells of 'Geometry/Length'.*allowed: at most 20 'Adhesion/d0'" -- --set "Geometry/Length=1e308" empty.prm
mkdir "$work/adir.prm"
expect "a directory as the scene" "the scene file 'adir.prm' is a directory" -- adir.prm
expect "--threads beyond any integer" "threads '99999999999999999999'; allowed: an integer in \[1, 1024\]" -- --threads 99999999999999999999 empty.prm
expect "--threads that would wrap" "threads '4294967296'; allowed: an integer in \[1, 1024\]" -- --threads 4294967296 empty.prm
expect "a newline in a value" "'Loading/Type' has the value 'I\\\\nII'" -- --set "Loading/Type=I
II" empty.prm
expect "binary garbage in a value" "'Loading/Type' has the value '\\\\x01\\\\xff'" -- --set "$(printf 'Loading/Type=\001\377')" empty.prm

exit $failures
