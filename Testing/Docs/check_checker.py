#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""The docs' figure checker must fail when it should: a page whose figure matches its JSON
passes; the same page with the figure changed, with the marker removed, or naming a missing
JSON file fails.

    check_checker.py CHECKER WORKDIR
"""
import json
import os
import subprocess
import sys

checker, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
with open(os.path.join(work, "run.json"), "w") as f:
    json.dump({"time_s": 0.22714, "ratio": 2.0713, "memory_mib": 91.06}, f)

PAGE = """# A page

<!-- numbers from: run.json -->
The filter takes 0.227 s; the spectral run {ratio} the scalar one.

<!-- numbers from: run.json -->
| case | time s | memory |
|---|---:|---:|
| one | {cell} | 91.1 MiB |

The machine has two cores.
"""
cases = [
    ("backed", PAGE.format(ratio="2.07x", cell="0.227"), 0),
    ("wrong figure in the text", PAGE.format(ratio="2.17x", cell="0.227"), 1),
    ("wrong number in a table cell", PAGE.format(ratio="2.07x", cell="0.231"), 1),
    ("no marker", PAGE.format(ratio="2.07x", cell="0.227").replace(
        "<!-- numbers from: run.json -->\n", "", 1), 1),
    ("a missing JSON file", PAGE.format(ratio="2.07x", cell="0.227").replace(
        "run.json", "gone.json"), 2),
    ("not measured without a reason", "# A page\n\n<!-- not measured: -->\nIt takes 3 s.\n", 1),
]
failures = 0
for name, text, expected in cases:
    page = os.path.join(work, "page.md")
    with open(page, "w") as f:
        f.write(text)
    result = subprocess.run([sys.executable, checker, page], capture_output=True, text=True)
    ok = result.returncode == expected
    failures += not ok
    print("%s %s: exit %d (expected %d)" % ("ok:  " if ok else "FAIL:", name,
                                             result.returncode, expected))
    if not ok:
        print(result.stdout + result.stderr)
sys.exit(1 if failures else 0)
