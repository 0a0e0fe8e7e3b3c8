#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Instructions of vtkImageObscurance's RequestData: two builds of the filter library.

    instructions_compare.py --base DIR --new DIR [--configs LIST] [--data DIR] [--json FILE]

Exact and independent of the machine's load, unlike times: each configuration runs
BenchmarkObscuranceUpdate (one thread) under valgrind --tool=callgrind with collection on
inside vtkImageObscurance::RequestData only (everything the filter does for one Update,
the core included), once against each library (LD_LIBRARY_PATH=DIR, as compare_libraries.py).
Configurations as compare_libraries.py's: VOLUME:DIRECTIONS[:spectral][:dmaxN].
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_DATA = os.path.join(HERE, "..", "..", "shared", "data")
DEFAULT_CONFIGS = "aneurism:12,aneurism:12:spectral,stanford_cthead:12,lidc2_ct_chest:12:spectral"


def instructions(child, lib, data, config):
    parts = config.split(":")
    command = [child, os.path.join(data, parts[0] + ".vti"), parts[1], "--threads", "1"]
    for extra in parts[2:]:
        command += ["--spectral"] if extra == "spectral" else ["--dmax", extra[4:]]
    with tempfile.TemporaryDirectory() as folder:
        out = os.path.join(folder, "callgrind.out")
        subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out,
                        "--toggle-collect=vtkImageObscurance::RequestData*", *command],
                       env=dict(os.environ, LD_LIBRARY_PATH=lib), check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        with open(out) as f:
            totals = re.search(r"^totals:\s+(\d+)", f.read(), re.M)
    return int(totals.group(1))


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--base", required=True)
    parser.add_argument("--new", required=True)
    parser.add_argument("--child", default=os.path.join(HERE, "..", "build", "bin",
                                                        "BenchmarkObscuranceUpdate"))
    parser.add_argument("--data", default=DEFAULT_DATA)
    parser.add_argument("--configs", default=DEFAULT_CONFIGS)
    parser.add_argument("--json")
    args = parser.parse_args()
    rows = []
    print("| configuration | base instructions | new instructions | new / base |")
    print("|---|---:|---:|---:|")
    for config in args.configs.split(","):
        base = instructions(args.child, args.base, args.data, config)
        new = instructions(args.child, args.new, args.data, config)
        rows.append({"config": config, "base_instructions": base, "new_instructions": new,
                     "ratio": new / base})
        print(f"| {config} | {base:,} | {new:,} | {new / base:.4f} |", flush=True)
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"program": "Benchmarks/instructions_compare.py", "threads": 1,
                       "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
                       "base": args.base, "new": args.new,
                       "collected": "vtkImageObscurance::RequestData", "rows": rows}, f,
                      indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
