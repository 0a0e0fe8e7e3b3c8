#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Where vtkImageObscurance spends its time, by step of the bundle sweep (perf samples).

    profile_shares.py --build BUILD --json FILE [BENCHMARK ARGS...]

Runs BUILD/bin/BenchmarkClinical with the given arguments (e.g. --volumes stanford_cthead
--grids linear --densities ct-bone --directions 12 --repeat 5 --no-memory --no-preview) under
`perf record` (CPU-clock sampling, 999 Hz, all threads), groups the samples by function into
the steps of the filter, and writes each step's share of the filter's samples with the
benchmark's own rows.  The samples outside the filter (reading and resampling the volume, the
benchmark's visible-voxel count) are counted apart.  From the shares, the time the rest of the
filter would take if the line sweeps cost nothing: the bound on what any faster sweep gives.
Give it one configuration (one grid, density and direction count): the shares are those of
everything the run computed, and they are applied to each of its exact rows.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

# Step of the filter -> patterns of the function names whose samples it owns.
STEPS = [
    ("line sweeps (SweepLines and the occlusions they add)",
     [r"::SweepLines$", r"MatrixOcclusion<.*>::", r"TabledOcclusion<.*>::",
      r"ObscuranceLineSweep::"]),
    ("scatter to the accumulators (ScatterBundle)", [r"::ScatterBundle$"]),
    ("gather into the bundle buffers (Gather)", [r"::Gather$"]),
    ("candidate lines (ConstantLines)", [r"ConstantLines<.*>::"]),
    ("bundle windows and buffers (SweepBundle)",
     [r"::SweepBundle$", r"::ResetDeficits$", r"ObscuranceLineGeometry::"]),
    ("occlusion tables", [r"OcclusionMatrix::", r"RhoTable::"]),
    ("accumulators: zeroing and conversion",
     [r"ConvertAccumulators", r"^clear_page", r"^folio_zero", r"^__memset", r"AllocateZeroed"]),
]


def samples_by_symbol(data):
    report = subprocess.run(
        ["perf", "report", "-i", data, "--no-children", "--sort", "symbol", "--stdio", "-q",
         "-g", "none", "--percent-limit", "0"],
        check=True, capture_output=True, text=True).stdout
    shares = {}
    for line in report.splitlines():
        match = re.match(r"\s*([\d.]+)%\s+\[[.k]\]\s+(.*\S)\s*$", line)
        if match:
            name = re.sub(r"(\s+-)+$", "", match.group(2)).strip()
            shares[name] = shares.get(name, 0.0) + float(match.group(1))
    if not shares:
        raise RuntimeError("perf report gave no samples:\n" + report[:2000])
    return shares


def step_of(name):
    for step, patterns in STEPS:
        if any(re.search(p, name) for p in patterns):
            return step
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", required=True)
    parser.add_argument("--json", required=True)
    options, benchmark_args = parser.parse_known_args()
    program = os.path.join(options.build, "bin", "BenchmarkClinical")
    with tempfile.TemporaryDirectory() as folder:
        data = os.path.join(folder, "perf.data")
        bench_json = os.path.join(folder, "bench.json")
        subprocess.run(["perf", "record", "-F", "999", "-o", data, "--", program,
                        *benchmark_args, "--json", bench_json],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        shares = samples_by_symbol(data)
        with open(bench_json) as f:
            bench = json.load(f)
    steps = {step: 0.0 for step, _ in STEPS}
    outside = {}
    for name, share in shares.items():
        step = step_of(name)
        if step:
            steps[step] += share
        else:
            outside[name] = share
    filter_share = sum(steps.values())
    of_filter = {step: 100.0 * share / filter_share for step, share in steps.items()}
    sweep_step = STEPS[0][0]
    rows = []
    for row in bench["rows"]:
        if row.get("kind") == "exact":
            rest = 1.0 - of_filter[sweep_step] / 100.0
            rows.append({**row, "wall_seconds_without_line_sweeps": rest * row["median_wall_seconds"],
                         "cpu_seconds_without_line_sweeps": rest * row["median_cpu_seconds"]})
    result = {
        "program": "scripts/profile_shares.py",
        "benchmark_arguments": benchmark_args,
        "machine": bench["machine"],
        "sampling": "perf record -F 999 (cpu-clock), all threads of the benchmark's process",
        "filter_share_of_samples_percent": filter_share,
        "steps_percent_of_filter": of_filter,
        "largest_outside_the_filter_percent_of_samples": dict(
            sorted(outside.items(), key=lambda item: -item[1])[:8]),
        "rows": rows,
    }
    with open(options.json, "w") as f:
        json.dump(result, f, indent=2)
        f.write("\n")
    print(f"filter: {filter_share:.1f}% of the samples")
    for step, share in sorted(of_filter.items(), key=lambda item: -item[1]):
        print(f"  {share:5.1f}%  {step}")
    for row in rows:
        print(f"{row['volume']} {row['dimensions']} {row['density']} {row['directions']}: "
              f"{row['median_wall_seconds']:.3f} s wall; without the line sweeps "
              f"{row['wall_seconds_without_line_sweeps']:.3f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
