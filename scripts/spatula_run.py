"""Running spatula from the scripts: one place for the command line, the
environment of a run and reading its outputs.

    import spatula_run
    status, wall = spatula_run.run("parameters/type3.prm", {"Loading/Shaft angle": 85},
                                   "results/III-85")
    summary = spatula_run.summary("results/III-85")
"""
import json
import os
import subprocess
import time

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SPATULA = os.path.join(TOP, "build", "spatula")
FLOOR = os.path.join(TOP, "build", "spatula-floor")


def text(value):
    """A value as an entry takes it: 30.0 -> "30", True -> "true"."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float) and value.is_integer():
        return str(int(value))
    return str(value)


def sets(overrides):
    """--set arguments from a dict {entry: value} or a list of "entry=value"."""
    items = overrides.items() if isinstance(overrides, dict) else (
        e.split("=", 1) for e in overrides)
    return [a for k, v in items for a in ("--set", f"{k}={text(v)}")]


def environment(threads):
    """BLAS (OpenBLAS, OpenMP) on as many threads as the assembly."""
    return dict(os.environ, OPENBLAS_NUM_THREADS=str(threads), OMP_NUM_THREADS=str(threads))


def command(scene, overrides, directory, threads=1, verbose=False, resume=False,
            executable=SPATULA):
    c = [executable, "--threads", str(threads)] + sets(overrides)
    c += sets({"Output/Directory": directory, "Output/Verbose": verbose})
    return c + (["--resume"] if resume else []) + [os.path.join(TOP, scene)]


def run(scene, overrides, directory, threads=1, log=None, resume=False, verbose=False,
        executable=SPATULA):
    """Run a scene to its end; returns (exit status, wall seconds). Output
    goes to the file `log` (appended when resuming) or is captured."""
    os.makedirs(directory, exist_ok=True)
    start = time.time()
    c = command(scene, overrides, directory, threads, verbose, resume, executable)
    if log:
        with open(log, "a" if resume else "w") as out:
            status = subprocess.call(c, stdout=out, stderr=subprocess.STDOUT,
                                     env=environment(threads), cwd=TOP)
    else:
        status = subprocess.run(c, capture_output=True, env=environment(threads),
                                cwd=TOP).returncode
    return status, time.time() - start


def summary(directory):
    """The run's summary.json, or None if it has none (yet) or it is unreadable."""
    try:
        with open(os.path.join(directory, "summary.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def timings(s):
    """{section: (seconds, calls)} of a summary."""
    return {k: (v["wall_time_s"], v["calls"]) for k, v in s.get("timings", {}).items()}


def floor(scene, overrides, threads=1):
    """What spatula-floor prints for a scene: {name: seconds (or dofs)}."""
    c = [FLOOR, "--threads", str(threads)] + sets(overrides) + [os.path.join(TOP, scene)]
    out = subprocess.run(c, capture_output=True, text=True, env=environment(threads),
                         check=True).stdout
    return {k: float(v) for k, v in (line.split() for line in out.splitlines())}
