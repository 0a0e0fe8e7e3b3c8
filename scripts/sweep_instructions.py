#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Instructions and simulated branch mispredictions of vtkImageObscurance's bundle sweep.

    sweep_instructions.py --build BUILD [--build BUILD2 ...] --json FILE [--densities LIST]

Runs BUILD/bin/BenchmarkClinical once per build and density on the CT head at its own size
(256 x 256 x 113, 12 directions, one run) under callgrind with --toggle-collect='*SweepBundle*'
(the gather, the line sweeps, the scatter and the buffers' reset of every bundle) and
--branch-sim=yes, and writes the counts, per voxel and direction pair too.  Valgrind runs one
thread at a time and reports no AVX-512, so these are the counts of the portable and AVX2 code
paths; they are exact and do not depend on the machine's load.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

VOXELS = 256 * 256 * 113
PAIRS = 6  # 12 directions


def count(build, density, folder):
    program = os.path.join(build, "bin", "BenchmarkClinical")
    out = os.path.join(folder, "callgrind.out")
    command = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
               "--toggle-collect=*SweepBundle*", "--branch-sim=yes", program,
               "--volumes", "stanford_cthead", "--grids", "native", "--densities", density,
               "--directions", "12", "--repeat", "1", "--no-memory", "--no-preview"]
    log = subprocess.run(command, check=True, capture_output=True, text=True).stderr
    numbers = {}
    for name, pattern in (("instructions", r"I\s+refs:\s+([\d,]+)"),
                          ("conditional_branches", r"Branches:\s+[\d,]+\s+\(\s*([\d,]+) cond"),
                          ("mispredicted_branches", r"Mispredicts:\s+([\d,]+)")):
        match = re.search(pattern, log)
        if not match:
            raise RuntimeError(f"no {name} in the callgrind output of {program}:\n{log}")
        numbers[name] = int(match.group(1).replace(",", ""))
    numbers["instructions_per_voxel_and_pair"] = numbers["instructions"] / (VOXELS * PAIRS)
    numbers["mispredictions_per_voxel_and_pair"] = (
        numbers["mispredicted_branches"] / (VOXELS * PAIRS))
    return numbers


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", action="append", required=True)
    parser.add_argument("--densities", default="ct-bone,intensity")
    parser.add_argument("--json", required=True)
    options = parser.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        for build in options.build:
            for density in options.densities.split(","):
                row = {"build": build, "density": density, "volume": "stanford_cthead",
                       "dimensions": "256x256x113", "directions": 12}
                row.update(count(build, density, folder))
                rows.append(row)
                print(f"{build} {density}: {row['instructions']:,} instructions "
                      f"({row['instructions_per_voxel_and_pair']:.1f} per voxel and pair), "
                      f"{row['mispredicted_branches']:,} mispredicted branches")
    with open(options.json, "w") as f:
        json.dump({"program": "scripts/sweep_instructions.py", "voxels": VOXELS,
                   "direction_pairs": PAIRS, "rows": rows}, f, indent=2)
        f.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
