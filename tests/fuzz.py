"""Bounded fuzz test: seeded random mutations of a valid scene never crash spatula.

    fuzz.py SPATULA [--cases N] [--seed S] [--keep DIR]

Every scene is the full parameter set (spatula --print-parameters) on a small
mesh with one to three mutations: a value replaced by a number of another
size or sign, a non-number, nothing or garbage; a line deleted, doubled or
cut; an entry or subsection name misspelt; an `end` dropped or added; the file
truncated. Each outcome must be one of

  exit 0  a complete run: summary.json with status detached or
          max_displacement_reached, alpha* if detached, and a history.csv of
          finite numbers, one row per step;
  exit 1  a failed run: summary.json with status failed and a message;
  exit 2  bad input: exactly one line on stderr, "spatula: error: ...", and
          no summary.json or history.csv anywhere;
  exit 3  a run stopped by the SIGINT this test sends after a time limit:
          summary.json with status interrupted.

Anything else (a signal, an abort, an exception escaping, another exit status,
a run that ignores SIGINT) fails the test. Mutations keep integers within ten
times their value: the test is about bad input, not about meshes too large for
the machine.
"""
import argparse
import csv
import json
import math
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

TIME_LIMIT = 10.0  # seconds before SIGINT
GRACE = 30.0  # seconds after SIGINT before the run counts as hung

SMALL = {
    ("Mesh", "Cells along length"): "40",
    ("Mesh", "Cells through height"): "2",
    ("Mesh", "Polynomial degree"): "1",
    ("Mesh", "Pad quadrature points"): "3",
    ("Loading", "Maximum displacement"): "6",
    ("Loading", "Peeling angle"): "45",
    ("Output", "Directory"): "out",
    ("Output", "Timings"): "false",
    ("Output", "Verbose"): "false",
    ("Output", "Checkpoint interval"): "5",
    ("Output", "VTU interval"): "4",
}

REPLACEMENTS = ["0", "-1", "-0.5", "1", "2", "3", "0.999", "1e-12", "1e300", "-1e300", "nan",
                "inf", "-inf", "", "abc", "1,2", "2 3", "1e", "0x10", "true", "false", "I",
                "II", "III", "IV", "midpoint", "grip", "99999999999999999999", "180", "181",
                "-5", "1e-300", "5.", ".5", "+3", "%", "\"", "newton", "picard",
                # subnormal, underflowing and overflowing numbers
                "1e-310", "5e-324", "2e-308", "-1e-320", "1e-400", "1e999", "-1e999",
                # bytes that are not UTF-8 (written as such, see main)
                "\udcff\udcfe", "1\udcc0", "\udce9t\udce9"]


def base_scene(spatula):
    text = subprocess.run([spatula, "--print-parameters"], capture_output=True, text=True,
                          check=True).stdout
    lines, section = [], None
    for line in text.splitlines():
        if line.strip().startswith("#") or not line.strip():
            continue
        m = re.match(r"\s*subsection\s+(.*\S)", line)
        if m:
            section = m.group(1)
        m = re.match(r"(\s*set\s+)(.*?\S)(\s*=\s*)(.*)$", line)
        if m and (section, m.group(2)) in SMALL:
            line = m.group(1) + m.group(2) + m.group(3) + SMALL[(section, m.group(2))]
        lines.append(line)
    return lines


def mutate(lines, rng):
    lines = list(lines)
    kind = rng.choice(["value", "value", "value", "value", "scale", "delete", "double",
                       "cut", "misspell", "end", "truncate", "garbage"])
    # Entries an earlier mutation of the same case left whole (a cut can
    # leave "set Height" without its value).
    entry = r"(\s*set\s+)(.*?\S)(\s*=\s*)(.*)$"
    setting = [i for i, l in enumerate(lines) if re.match(entry, l)]
    if not setting:
        kind = "garbage"
    else:
        i = rng.choice(setting)
        m = re.match(entry, lines[i])
    if kind == "value":
        lines[i] = m.group(1) + m.group(2) + m.group(3) + rng.choice(REPLACEMENTS)
    elif kind == "scale":
        try:
            v = float(m.group(4))
        except ValueError:
            v = 1.0
        factor = rng.choice([-1, 0, 0.1, 0.5, 1.5, 2, 10])
        value = v * factor
        if re.fullmatch(r"[+-]?\d+", m.group(4).strip()):
            value = str(int(round(value)))
        lines[i] = m.group(1) + m.group(2) + m.group(3) + str(value)
    elif kind == "delete":
        del lines[rng.randrange(len(lines))]
    elif kind == "double":
        j = rng.randrange(len(lines))
        lines.insert(j, lines[j])
    elif kind == "cut":
        j = rng.randrange(len(lines))
        lines[j] = lines[j][: rng.randrange(len(lines[j]) + 1)]
    elif kind == "misspell":
        j = rng.randrange(len(lines))
        name = lines[j]
        if len(name) > 4:
            k = rng.randrange(2, len(name) - 1)
            lines[j] = name[:k] + name[k + 1] + name[k] + name[k + 2:]
    elif kind == "end":
        ends = [j for j, l in enumerate(lines) if l.strip() == "end"]
        if rng.random() < 0.5 and ends:
            del lines[rng.choice(ends)]
        else:
            lines.insert(rng.randrange(len(lines) + 1), "end")
    elif kind == "truncate":
        text = "\n".join(lines)
        return text[: rng.randrange(len(text))].split("\n"), kind
    elif kind == "garbage":
        lines.insert(rng.randrange(len(lines) + 1),
                     rng.choice(["set = 3", "subsection", "set Foo = 1", "{}", "\x00\x01",
                                 "set Height", "subsection Nowhere", "= = ="]))
    return lines, kind


def finite_table(path):
    rows = list(csv.reader(open(path)))
    for row in rows[1:]:
        for cell in row:
            if not math.isfinite(float(cell)):
                return False, rows
    return True, rows


def check(case_dir, status, stderr):
    found = {name: [os.path.join(d, name) for d, _, files in os.walk(case_dir)
                    if name in files]
             for name in ("summary.json", "history.csv")}
    if status == 2:
        lines = stderr.strip().splitlines()
        if len(lines) != 1 or not lines[0].startswith("spatula: error: "):
            return "bad input must give exactly one 'spatula: error:' line: %r" % stderr[-400:]
        if found["summary.json"] or found["history.csv"]:
            return "bad input left outputs behind"
        return None
    if status not in (0, 1, 3):
        return "exit status %d: %s" % (status, stderr[-400:])
    if len(found["summary.json"]) != 1:
        return "exit status %d without one summary.json" % status
    summary = json.load(open(found["summary.json"][0]))
    expected = {0: ("detached", "peeled_off", "max_displacement_reached"), 1: ("failed",),
                3: ("interrupted",)}[status]
    if summary["status"] not in expected:
        return "exit status %d with status %s" % (status, summary["status"])
    if status == 1 and not summary.get("message"):
        return "a failed run without a message"
    history = os.path.join(os.path.dirname(found["summary.json"][0]), "history.csv")
    ok, rows = finite_table(history)
    if not ok:
        return "history.csv has a NaN or inf"
    if len(rows) - 1 != summary["n_steps"] + 1:
        return "history.csv has %d rows for %d steps" % (len(rows) - 1, summary["n_steps"])
    if summary["status"] == "detached" and summary["alpha_star_deg"] is None:
        return "detached without alpha*"
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("spatula")
    parser.add_argument("--cases", type=int, default=300)
    parser.add_argument("--seed", type=int, default=2021)
    parser.add_argument("--keep", default=None, help="copy failing cases here")
    args = parser.parse_args()
    spatula = os.path.abspath(args.spatula)
    rng = random.Random(args.seed)
    base = base_scene(spatula)
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    counts, failures = {}, []
    start = time.time()
    work = tempfile.mkdtemp()
    try:
        for case in range(args.cases):
            lines, kinds = base, []
            for _ in range(rng.choice([1, 1, 2, 3])):
                lines, kind = mutate(lines, rng)
                kinds.append(kind)
            case_dir = os.path.join(work, "case%03d" % case)
            os.makedirs(case_dir)
            with open(os.path.join(case_dir, "scene.prm"), "w", encoding="utf-8",
                      errors="surrogateescape") as f:
                f.write("\n".join(lines) + "\n")
            process = subprocess.Popen([spatula, "--threads", "1", "scene.prm"], cwd=case_dir,
                                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                       text=True, errors="replace", env=env)
            try:
                _, stderr = process.communicate(timeout=TIME_LIMIT)
            except subprocess.TimeoutExpired:
                process.send_signal(signal.SIGINT)
                try:
                    _, stderr = process.communicate(timeout=GRACE)
                except subprocess.TimeoutExpired:
                    process.kill()
                    process.communicate()
                    stderr, process.returncode = "hung after SIGINT", -999
            os.remove(os.path.join(case_dir, "scene.prm"))
            problem = check(case_dir, process.returncode, stderr)
            counts[process.returncode] = counts.get(process.returncode, 0) + 1
            if problem:
                failures.append((case, kinds, problem))
                print("FAILED case %d (%s): %s" % (case, ", ".join(kinds), problem))
                with open(os.path.join(case_dir, "scene.prm"), "w", encoding="utf-8",
                          errors="surrogateescape") as f:
                    f.write("\n".join(lines) + "\n")
                if args.keep:
                    shutil.copytree(case_dir, os.path.join(args.keep, "case%03d" % case))
            shutil.rmtree(case_dir)
    finally:
        shutil.rmtree(work)
    print("fuzz: %d cases (seed %d) in %.0f s; exit statuses %s" %
          (args.cases, args.seed, time.time() - start,
           ", ".join("%d: %d" % kv for kv in sorted(counts.items()))))
    if failures:
        print("fuzz: %d cases FAILED" % len(failures))
        return 1
    print("OK     every mutated scene gave a clean error or a valid run")
    return 0


if __name__ == "__main__":
    sys.exit(main())
