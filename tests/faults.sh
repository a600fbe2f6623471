#!/usr/bin/env bash
# Faults lose nothing (issue: write failures, corrupt checkpoints, early
# signals): a write that fails ends the run at once, status failed, one line
# naming the file and the reason, exit 1, everything written before it whole
# and no temporary file left; a damaged checkpoint is refused in one line
# (exit 2) without touching the outputs; a signal during start-up exits 3 and
# leaves no directory; a second run into a directory in use is refused.
source "$(dirname "$0")/run_test.sh"
export OPENBLAS_NUM_THREADS=1
coarse=(--threads 1 --set "Mesh/Cells along length=60" --set "Mesh/Cells through height=3"
        --set "Mesh/Polynomial degree=1" --set "Output/VTU interval=0")
one_line() { [ "$(wc -l < "$1")" -eq 1 ]; }
no_partial() { ! ls "$1" | grep -Eq '\.(part|tmp)$'; }
whole_rows() { # every row of history.csv has all its columns
  /usr/bin/python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
assert rows and all(len(r) == len(rows[0]) for r in rows), [len(r) for r in rows[-2:]]
PY
}

# history.csv on a device that is always full.
mkdir "$work/full"
ln -s /dev/full "$work/full/history.csv"
"$spatula" "${coarse[@]}" --set "Output/Directory=$work/full" "$top/parameters/default.prm" \
  > "$work/full.out" 2> "$work/full.err"
status=$?
[ $status -eq 1 ] && one_line "$work/full.err" &&
  grep -q "cannot write '$work/full/history.csv': No space left on device" "$work/full.err" ||
  { cat "$work/full.err"; fail "a full history.csv: exit 1 and one line naming it (got $status)"; }
grep -q '"status": "failed"' "$work/full/summary.json" || fail "a full history.csv: summary.json says failed"
no_partial "$work/full" || fail "a full history.csv left a temporary file"
echo "OK     history.csv on a full device: exit 1, one line naming it, a failed summary.json"

# A filesystem that fills up during the run (root only: a small tmpfs).
if [ "$(id -u)" -eq 0 ] && mkdir "$work/small" && mount -t tmpfs -o size=96k tmpfs "$work/small" 2>/dev/null; then
  trap 'umount "$work/small" 2>/dev/null; rm -rf "$work"' EXIT
  "$spatula" "${coarse[@]}" --set "Output/Directory=$work/small/run" --set "Output/VTU interval=1" \
    "$top/parameters/default.prm" > "$work/small.out" 2> "$work/small.err"
  status=$?
  [ $status -eq 1 ] && one_line "$work/small.err" &&
    grep -q "cannot write '$work/small/run/.*': No space left on device" "$work/small.err" ||
    { cat "$work/small.err"; fail "a full filesystem: exit 1 and one line (got $status)"; }
  whole_rows "$work/small/run/history.csv" || fail "a full filesystem cut a row of history.csv"
  no_partial "$work/small/run" || fail "a full filesystem left a temporary file"
  echo "OK     a filesystem that fills up: exit 1, one line, history.csv whole, no temporary file"
  umount "$work/small"
else
  echo "OK     (skipped: a full filesystem needs root to mount a small tmpfs)"
fi

# Damaged checkpoints.
"$spatula" "${coarse[@]}" --set "Output/Directory=$work/ck" --set "Output/Checkpoint interval=5" \
  --set "Loading/Maximum displacement=40" "$top/parameters/default.prm" > "$work/ck.out" 2>&1 &
pid=$!
for _ in $(seq 600); do [ -e "$work/ck/checkpoint.bin" ] && break; sleep 0.05; done
kill -INT $pid; wait $pid
[ -e "$work/ck/checkpoint.bin" ] || fail "no checkpoint to damage"
cp "$work/ck/checkpoint.bin" "$work/good.bin"
history=$(md5sum < "$work/ck/history.csv")
damaged() { # damaged NAME: resume from the damaged checkpoint, expect a refusal
  "$spatula" "${coarse[@]}" --set "Output/Directory=$work/ck" --set "Output/Checkpoint interval=5" \
    --set "Loading/Maximum displacement=40" --resume "$top/parameters/default.prm" \
    > "$work/$1.out" 2> "$work/$1.err"
  local status=$?
  [ $status -eq 2 ] && one_line "$work/$1.err" && grep -q "checkpoint.bin' is damaged" "$work/$1.err" ||
    { cat "$work/$1.err"; fail "$1: refused in one line with exit 2 (got $status)"; }
  [ "$(md5sum < "$work/ck/history.csv")" = "$history" ] || fail "$1: the refusal touched history.csv"
  echo "OK     a checkpoint $1 is refused: $(cat "$work/$1.err")"
}
/usr/bin/python3 - "$work/good.bin" "$work/ck/checkpoint.bin" truncate <<'PY'
import sys; d = open(sys.argv[1], "rb").read(); open(sys.argv[2], "wb").write(d[: len(d) // 2])
PY
damaged truncated
flip() { # flip OFFSET: one byte of the good checkpoint changed at OFFSET (from the start of its contents)
  /usr/bin/python3 - "$work/good.bin" "$work/ck/checkpoint.bin" "$1" <<'PY'
import sys
d = bytearray(open(sys.argv[1], "rb").read())
head = d.index(b"\n") + 1 + 8 + 4
i = int(sys.argv[3]) if int(sys.argv[3]) >= 0 else len(d) + int(sys.argv[3])
d[head + i if int(sys.argv[3]) >= 0 else i] ^= 0x40
open(sys.argv[2], "wb").write(d)
PY
}
flip 20; damaged "with a flipped byte in its scene header"
flip -100; damaged "with a flipped byte in its state"
# A length that runs past the end, with a checksum made to match: refused
# before anything is allocated.
/usr/bin/python3 - "$work/good.bin" "$work/ck/checkpoint.bin" <<'PY'
import struct, sys, zlib
d = open(sys.argv[1], "rb").read()
head = d.index(b"\n") + 1
body = bytearray(d[head + 12:])
body[0:8] = struct.pack("<Q", (1 << 62) + 5)
open(sys.argv[2], "wb").write(d[:head] + struct.pack("<QI", len(body), zlib.crc32(bytes(body))) + body)
PY
damaged "with a length past its end"
cp "$work/good.bin" "$work/ck/checkpoint.bin"
"$spatula" "${coarse[@]}" --set "Output/Directory=$work/ck" --set "Output/Checkpoint interval=5" \
  --set "Loading/Maximum displacement=40" --resume --threads 2 "$top/parameters/default.prm" \
  > "$work/threads.out" 2> "$work/threads.err"
status=$?
[ $status -eq 2 ] && grep -q "written with --threads 1" "$work/threads.err" ||
  { cat "$work/threads.err"; fail "--resume with another thread count: refused (got $status)"; }
echo "OK     --resume with another --threads is refused: $(cat "$work/threads.err")"
"$spatula" "${coarse[@]}" --set "Output/Directory=$work/ck" --set "Output/Checkpoint interval=5" \
  --set "Loading/Maximum displacement=40.0" --resume "$top/parameters/default.prm" > "$work/value.out" 2>&1 ||
  { cat "$work/value.out"; fail "--resume with Maximum displacement 40.0 for 40"; }
echo "OK     --resume compares values: 40.0 is the checkpoint's 40"

# A signal during start-up: the construction of a large mesh takes a while.
"$spatula" --threads 1 --set "Mesh/Cells along length=960" --set "Mesh/Cells through height=48" \
  --set "Output/Directory=$work/early" "$top/parameters/default.prm" > "$work/early.out" 2> "$work/early.err" &
pid=$!
# Not before the handler is installed (SIGTERM's bit in SigCgt): loading the
# libraries before main() can take more than a second on a busy machine.
for _ in $(seq 600); do
  mask=$(awk '/^SigCgt/ {print $2}' /proc/$pid/status 2>/dev/null) || break
  [ -n "$mask" ] && (( (16#$mask >> 14) & 1 )) && break
  sleep 0.05
done
kill -TERM $pid; wait $pid
status=$?
[ $status -eq 3 ] && grep -q "during start-up" "$work/early.err" && [ ! -e "$work/early" ] ||
  { cat "$work/early.err"; ls "$work"; fail "SIGTERM in start-up: exit 3 and no directory (got $status)"; }
echo "OK     a signal during start-up: exit 3, $(cat "$work/early.err"), no directory"

# Two runs into one directory.
"$spatula" "${coarse[@]}" --set "Output/Directory=$work/busy" "$top/parameters/default.prm" > "$work/busy1.out" 2>&1 &
pid=$!
for _ in $(seq 600); do [ -e "$work/busy/history.csv" ] && break; sleep 0.05; done
"$spatula" "${coarse[@]}" --set "Output/Directory=$work/busy" "$top/parameters/default.prm" \
  > "$work/busy2.out" 2> "$work/busy2.err"
status=$?
kill -INT $pid; wait $pid
[ $status -eq 2 ] && one_line "$work/busy2.err" && grep -q "in use by another spatula run" "$work/busy2.err" ||
  { cat "$work/busy2.err"; fail "a second run into a busy directory: refused (got $status)"; }
echo "OK     a second run into a directory in use is refused: $(cat "$work/busy2.err")"

# --resume without a checkpoint makes no directory.
"$spatula" "${coarse[@]}" --set "Output/Directory=$work/nothing" --resume "$top/parameters/default.prm" \
  > /dev/null 2> "$work/nothing.err"
[ $? -eq 2 ] && [ ! -e "$work/nothing" ] || fail "--resume without a checkpoint made a directory"
echo "OK     --resume without a checkpoint makes no directory"

# An output directory whose name is not UTF-8: summary.json stays valid JSON
# (the name is written with U+FFFD for the bytes that are not UTF-8).
odd="$work/$(printf 'out\xff\xfe')"
"$spatula" "${coarse[@]}" --set "Output/Directory=$odd" --set "Loading/Maximum displacement=1" \
  "$top/parameters/default.prm" > /dev/null 2> "$work/odd.err" || { cat "$work/odd.err"; fail "a run into a non-UTF-8 directory"; }
/usr/bin/python3 -c "import json, sys; s = json.load(open(sys.argv[1], encoding='utf-8')); assert s['status'] == 'max_displacement_reached', s['status']" \
  "$odd/summary.json" || fail "summary.json of a non-UTF-8 directory is not valid JSON"
echo "OK     a non-UTF-8 output directory: summary.json is valid JSON"

# A scene saved with a UTF-8 byte order mark reads as without one.
printf '\xef\xbb\xbf' > "$work/bom.prm"
printf 'subsection Loading\n  set Peeling angle = 45\nend\n' >> "$work/bom.prm"
"$spatula" --print-parameters json "$work/bom.prm" > "$work/bom.json" 2> "$work/bom.err" ||
  { cat "$work/bom.err"; fail "a scene with a byte order mark"; }
/usr/bin/python3 -c "import json, sys; v = json.load(open(sys.argv[1]))['Loading']['Peeling angle']['value']; assert float(v) == 45, v" \
  "$work/bom.json" || fail "a scene with a byte order mark: its Peeling angle was not read"
echo "OK     a scene with a UTF-8 byte order mark is read as without it"
