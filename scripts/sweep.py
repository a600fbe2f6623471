#!/usr/bin/env python3
"""Run a sweep of spatula scenes: a base scene plus lists of overrides.

A sweep file is JSON:

    {
      "base":   "parameters/default.prm",        # relative to the repository
      "output": "results/angles",                # one directory per scene below it
      "set":    {"Mesh/Polynomial degree": 1},   # overrides for every scene (optional)
      "groups": [
        {"name": "I-{Loading/Peeling angle}",
         "set":  {"Loading/Type": "I"},
         "vary": {"Loading/Peeling angle": [10, 15, 20]}},
        ...
      ]
    }

Each group runs the Cartesian product of its "vary" lists; "name" names the
output directory of each scene ({Entry} is replaced by its value). Scenes run
concurrently (-j, default: all cores), each with one assembly thread and one
BLAS thread, so processes x threads never exceed the cores. A scene whose
summary.json exists and is neither "failed" nor "interrupted" is skipped, so an interrupted sweep
resumes where it stopped, a killed scene from its checkpoint (spatula --resume).
One line is printed per finished scene. Ctrl-C (SIGINT) starts no further
scene; the running ones, which the terminal's Ctrl-C reaches too, stop after
their current step with a checkpoint, and the sweep exits with status 130.

Spreading a sweep over machines: every scene has a fixed index in the
expanded list; --shard K/N runs the scenes whose index is K mod N (K from 0).
Under MPI (mpirun -n N scripts/sweep.py FILE) each rank takes the shard of its
rank automatically; a cluster array job passes its task id, for example
`--shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT`. All shards write into
the same output tree, which the report reads when they are done.
"""

import argparse
import concurrent.futures
import itertools
import json
import os
import subprocess
import sys
import threading
import time

import spatula_run

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def expand(sweep, extra=None):
    """The scenes of a sweep, in a fixed order: (name, {entry: value}).
    Later overrides win: the sweep's "set", the group's, its "vary", extra."""
    scenes = []
    for group in sweep["groups"]:
        vary = group.get("vary", {})
        keys = list(vary)
        for values in itertools.product(*(vary[k] for k in keys)):
            # A study writes no ParaView files unless it asks for them.
            overrides = {"Output/VTU interval": 0}
            overrides.update(sweep.get("set", {}))
            overrides.update(group.get("set", {}))
            overrides.update(zip(keys, values))
            overrides.update(extra or {})
            name = group["name"]
            for k, v in overrides.items():
                name = name.replace("{" + k + "}", spatula_run.text(v))
            scenes.append((name, overrides))
    names = [n for n, _ in scenes]
    duplicates = {n for n in names if names.count(n) > 1}
    if duplicates:
        sys.exit(f"sweep: scene names are not unique: {sorted(duplicates)}")
    return scenes


def longest_first(work, earlier):
    """The work, longest first by the wall times of an earlier sweep: with
    as many scenes as cores, the last one started decides when the sweep
    ends, so it should be a short one. Unknown scenes go first, in order."""
    def seconds(item):
        sweep, scene = item[0].split(os.sep)[-2:]
        s = spatula_run.summary(os.path.join(earlier, sweep, scene))
        t = s.get("wall_time_s") if s else None
        return -t if isinstance(t, (int, float)) else -float("inf")
    return sorted(work, key=seconds)


def complete(directory):
    s = spatula_run.summary(directory)
    return s is not None and s.get("status") not in (None, "failed", "interrupted")


# Set once the sweep is interrupted: no scene starts after that.
stopping = threading.Event()


def run_scene(spatula, base, directory, overrides):
    # A killed or interrupted scene goes on from its checkpoint; one that
    # cannot (a checkpoint of another scene, say: exit status 2) starts anew.
    if stopping.is_set():
        return None, 0.
    log, wall = os.path.join(directory, "run.log"), 0.
    status = 2
    if os.path.exists(os.path.join(directory, "checkpoint.bin")):
        status, wall = spatula_run.run(base, overrides, directory, log=log, resume=True,
                                       executable=spatula)
    if status == 2:
        status, more = spatula_run.run(base, overrides, directory, log=log,
                                       executable=spatula)
        wall += more
    return status, wall


def check(spatula, work, jobs):
    """Whether every scene passes the program's input checks; prints the
    ones that do not, with the program's message."""
    def message(scene):
        _, base, overrides = scene
        c = [spatula, "--print-parameters", "json"] + spatula_run.sets(overrides) + [base]
        out = subprocess.run(c, capture_output=True, text=True, cwd=TOP)
        return None if out.returncode == 0 else (
            out.stderr.strip().splitlines() or ["no message"])[-1]

    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        messages = list(pool.map(message, work))
    for (directory, _, _), m in zip(work, messages):
        if m is not None:
            print(f"sweep: {os.path.relpath(directory, TOP)}: {m}", flush=True)
    invalid = sum(m is not None for m in messages)
    print(f"sweep: {len(work)} scenes checked, {invalid} invalid", flush=True)
    return 1 if invalid else 0


def describe(directory):
    s = spatula_run.summary(directory)
    if s is None:
        return "no summary"
    text = s["status"]
    if s.get("alpha_star_deg") is not None:
        text += f", alpha* = {s['alpha_star_deg']:.4f} deg"
    if s.get("message"):
        text += f" ({s['message']})"
    return text


def mpi_shard():
    for rank, size in (("OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"),
                       ("PMI_RANK", "PMI_SIZE")):
        if rank in os.environ and size in os.environ:
            return int(os.environ[rank]), int(os.environ[size])
    return 0, 1


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sweep", nargs="+", help="sweep file(s), JSON")
    parser.add_argument("-j", "--jobs", type=int, default=os.cpu_count(),
                        help="scenes run at once (default: all cores)")
    parser.add_argument("--shard", default=None,
                        help="K/N: run only the scenes whose index is K mod N")
    parser.add_argument("--spatula", default=os.path.join(TOP, "build", "spatula"))
    parser.add_argument("--output", default=None,
                        help="write below this directory instead (one subdirectory per "
                             "sweep file, named after its output)")
    parser.add_argument("--set", action="append", default=[], metavar="ENTRY=VALUE",
                        help="an extra override for every scene (repeatable)")
    parser.add_argument("--order-from", default=None, metavar="DIR",
                        help="start the scenes longest first, by the wall times of an "
                             "earlier run of the sweeps written below DIR (as with --output; "
                             "e.g. results/study-fast); scenes without one there start first")
    parser.add_argument("--list", action="store_true",
                        help="print the scenes in the order they would start, and stop")
    parser.add_argument("--check", action="store_true",
                        help="check that every scene is valid input (spatula "
                             "--print-parameters, nothing is run), and stop")
    args = parser.parse_args()

    if args.shard:
        k, n = (int(x) for x in args.shard.split("/"))
    else:
        k, n = mpi_shard()
    if not 0 <= k < n:
        sys.exit(f"sweep: bad shard {k}/{n}")
    jobs = max(1, min(args.jobs, os.cpu_count() or 1))

    work = []
    for path in args.sweep:
        with open(path) as f:
            sweep = json.load(f)
        base = os.path.join(TOP, sweep["base"])
        output = os.path.join(TOP, sweep["output"])
        if args.output:
            output = os.path.join(os.path.abspath(args.output), os.path.basename(sweep["output"]))
        extra = dict(e.split("=", 1) for e in args.set)
        for index, (name, overrides) in enumerate(expand(sweep, extra)):
            if index % n == k:
                work.append((os.path.join(output, name), base, overrides))

    if args.order_from:
        if not os.path.isdir(args.order_from):
            sys.exit(f"sweep: --order-from {args.order_from}: not a directory")
        work = longest_first(work, args.order_from)
    if args.list:
        for directory, _, overrides in work:
            print(os.path.relpath(directory, TOP), overrides)
        return 0
    if not os.access(args.spatula, os.X_OK):
        sys.exit(f"sweep: {args.spatula} is not built (run scripts/setup.sh)")
    if args.check:
        return check(args.spatula, work, jobs)

    todo = [w for w in work if not complete(w[0])]
    print(f"sweep: {len(work)} scenes, {len(work) - len(todo)} already complete, "
          f"running {len(todo)} with {jobs} at a time", flush=True)
    failures = 0
    start = time.time()
    # Not a `with` block: its exit would wait for the scenes not yet started
    # and start them, so that Ctrl-C would not stop the sweep.
    pool = concurrent.futures.ThreadPoolExecutor(max_workers=jobs)
    try:
        futures = {pool.submit(run_scene, args.spatula, base, d, o): d for d, base, o in todo}
        for done, future in enumerate(concurrent.futures.as_completed(futures), 1):
            directory = futures[future]
            status, seconds = future.result()
            failures += status != 0
            print(f"[{done}/{len(todo)}] {os.path.relpath(directory, TOP)}: "
                  f"{describe(directory)} ({seconds:.0f} s)", flush=True)
    except KeyboardInterrupt:
        stopping.set()
        print("sweep: interrupted; the running scenes stop after their current step "
              "(a Ctrl-C reaches them too), no other starts; run the sweep again to go on",
              flush=True)
        pool.shutdown(wait=True, cancel_futures=True)
        return 130
    pool.shutdown()
    print(f"sweep: done in {time.time() - start:.0f} s, {failures} failed", flush=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
