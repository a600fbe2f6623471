"""The documented values of every selection are the accepted ones.

    documented_values.py SPATULA TOP

For each entry whose pattern is a selection (spatula --print-parameters
json): its documentation names every value the pattern accepts (in quotes
or as a word), and every place in README.md, doc/*.md and parameters/*.prm
that sets it (`Subsection/Entry = value`, `Entry=value` in --set, or `set
Entry = value` in a .prm subsection) uses an accepted value. Prints one OK
or FAILED line per check.
"""
import glob
import json
import os
import re
import subprocess
import sys

spatula, top = sys.argv[1], sys.argv[2]
listing = json.loads(subprocess.run([spatula, "--print-parameters", "json"], capture_output=True,
                                    text=True, check=True).stdout)
selections = {}
for section, entries in listing.items():
    for name, entry in entries.items():
        m = re.match(r"\[Selection (.*?) ?\]$", entry["pattern_description"])
        if m:
            selections[(section, name)] = (m.group(1).split("|"), entry["documentation"])

failures = 0


def check(ok, what, detail=""):
    global failures
    print(("OK     " if ok else "FAILED ") + what + ("" if ok or not detail else f"  [{detail}]"))
    failures += not ok


check(len(selections) >= 6, "the selections are found", str(sorted(selections)))
for (section, name), (options, doc) in sorted(selections.items()):
    undocumented = [o for o in options if not re.search(r"(?<![\w-])" + re.escape(o) + r"(?![\w-])", doc)]
    check(not undocumented, f"{section}/{name}: its documentation names {', '.join(options)}",
          f"not named: {undocumented}")

texts = glob.glob(os.path.join(top, "README.md")) + glob.glob(os.path.join(top, "doc", "*.md")) + \
    glob.glob(os.path.join(top, "parameters", "*.prm"))
uses = 0
bad = []
for path in texts:
    text = open(path).read()
    for (section, name), (options, _) in selections.items():
        # Subsection/Entry = value, Subsection/Entry=value (in --set)
        for m in re.finditer(re.escape(f"{section}/{name}") + r"\s*=\s*([A-Za-z0-9 _.-]+?)[`\"'),;\n]", text):
            uses += 1
            if m.group(1).strip() not in options:
                bad.append(f"{os.path.relpath(path, top)}: {section}/{name} = {m.group(1).strip()}")
    if path.endswith(".prm"):
        current = None
        for line in text.splitlines():
            line = line.split("#")[0]
            s = re.match(r"\s*subsection\s+(.*\S)", line)
            if s:
                current = s.group(1)
            e = re.match(r"\s*set\s+(.*?\S)\s*=\s*(.*\S)", line)
            if e and (current, e.group(1)) in selections:
                uses += 1
                if e.group(2) not in selections[(current, e.group(1))][0]:
                    bad.append(f"{os.path.relpath(path, top)}: {current}/{e.group(1)} = {e.group(2)}")
check(uses > 0 and not bad, f"README, doc/ and parameters/ set selections only to accepted values "
      f"({uses} places)", "; ".join(bad))
sys.exit(1 if failures else 0)
