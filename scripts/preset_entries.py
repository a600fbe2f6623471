#!/usr/bin/env python3
"""A preset's discretisation as --set arguments, one per line.

    preset_entries.py SPATULA PRESET.prm

Prints "--set" and "Subsection/Entry=value" on alternate lines for every
entry of the preset's Mesh and Step control subsections and for the damped
flow's pseudo step length, as the program reads them (defaults included), for
scripts/study.sh to put in front of a sweep's own entries: a preset is a
discretisation (mesh, load steps, pseudo steps), never physics or the
definition of d.
"""
import json
import subprocess
import sys

import spatula_run

# Whole subsections (None), or the named entries of one: the continuation's
# other entries (the detached and contact-loss fractions, viscosity, push)
# belong to the protocol, not to its resolution.
DISCRETISATION = {"Mesh": None, "Step control": None, "Continuation": ("Pseudo step length",)}

spatula, preset = sys.argv[1], sys.argv[2]
listing = json.loads(subprocess.run([spatula, "--print-parameters", "json", preset],
                                    capture_output=True, text=True, check=True).stdout)
print("\n".join(spatula_run.sets({f"{section}/{name}": entry["value"]
                                  for section, names in DISCRETISATION.items()
                                  for name, entry in listing[section].items()
                                  if names is None or name in names})))
