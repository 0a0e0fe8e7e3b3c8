#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Two builds' BenchmarkClinical on the same rows, interleaved in one run.

    clinical_compare.py --base BUILD --new BUILD --rounds N --json FILE [BENCHMARK ARGS...]

Each round runs BUILD/bin/BenchmarkClinical of both builds (alternating which goes first) with
the same arguments (everything after the options, e.g. --grids native,linear --densities
ct-bone --directions 12 --repeat 3 --no-memory), so that a load change on the shared machine
hits both sides.  For every row (volume, grid, density, voxels, kind, directions) the JSON
holds each side's per-round medians of CPU and wall time, their medians over the rounds, and
the median over the rounds of the per-round ratio new / base.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

KEY = ("volume", "dimensions", "density", "computed_voxels", "kind", "directions")


def run(build, args, path):
    program = os.path.join(build, "bin", "BenchmarkClinical")
    subprocess.run([program, *args, "--json", path], check=True, stdout=subprocess.DEVNULL)
    with open(path) as f:
        data = json.load(f)
    return data["machine"], {tuple(row[k] for k in KEY): row for row in data["rows"]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--base", required=True, help="build folder of the baseline")
    parser.add_argument("--new", required=True, help="build folder of the new code")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--json", required=True)
    options, benchmark_args = parser.parse_known_args()
    samples = {}
    machines = []
    with tempfile.TemporaryDirectory() as folder:
        for r in range(options.rounds):
            order = ("base", "new") if r % 2 == 0 else ("new", "base")
            for side in order:
                build = options.base if side == "base" else options.new
                machine, rows = run(build, benchmark_args, os.path.join(folder, side + ".json"))
                machines.append(machine)
                for key, row in rows.items():
                    entry = samples.setdefault(key, {"base": [], "new": []})
                    entry[side].append(
                        {"cpu": row["median_cpu_seconds"], "wall": row["median_wall_seconds"]})
    result = []
    for key, sides in samples.items():
        if len(sides["base"]) != options.rounds or len(sides["new"]) != options.rounds:
            continue
        row = dict(zip(KEY, key))
        for side in ("base", "new"):
            for measure in ("cpu", "wall"):
                values = [s[measure] for s in sides[side]]
                row[f"{side}_{measure}_seconds"] = values
                row[f"{side}_median_{measure}_seconds"] = statistics.median(values)
        for measure in ("cpu", "wall"):
            ratios = [n[measure] / b[measure] for b, n in zip(sides["base"], sides["new"])]
            row[f"ratio_{measure}"] = ratios
            row[f"median_ratio_{measure}"] = statistics.median(ratios)
        result.append(row)
    report = {"program": "scripts/clinical_compare.py", "base": options.base,
              "new": options.new, "rounds": options.rounds,
              "benchmark_arguments": benchmark_args, "machines": machines, "rows": result}
    with open(options.json, "w") as f:
        json.dump(report, f, indent=2)
        f.write("\n")
    print("| volume | density | kind | directions | base CPU s | new CPU s | new / base |")
    print("|---|---|---|---:|---:|---:|---:|")
    for row in result:
        print(f"| {row['dimensions']} | {row['density']} | {row['kind']} | {row['directions']} "
              f"| {row['base_median_cpu_seconds']:.3f} | {row['new_median_cpu_seconds']:.3f} "
              f"| {row['median_ratio_cpu']:.3f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
