#!/usr/bin/env python3
"""A preset's discretisation as --set arguments, one per line.

    preset_entries.py SPATULA PRESET.prm

Prints "--set" and "Subsection/Entry=value" on alternate lines for every
entry of the preset's Mesh and Step control subsections, as the program reads
them (defaults included), for scripts/study.sh to put in front of a sweep's
own entries: a preset is a mesh and its load steps, never physics.
"""
import json
import subprocess
import sys

import spatula_run

SECTIONS = ("Mesh", "Step control")

spatula, preset = sys.argv[1], sys.argv[2]
listing = json.loads(subprocess.run([spatula, "--print-parameters", "json", preset],
                                    capture_output=True, text=True, check=True).stdout)
print("\n".join(spatula_run.sets({f"{section}/{name}": entry["value"]
                                  for section in SECTIONS
                                  for name, entry in listing[section].items()})))
