#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""One build's BenchmarkClinical at several thread counts, interleaved in one run.

    threads_compare.py --build BUILD --threads 1,2 --rounds N --json FILE [BENCHMARK ARGS...]

Each round runs BUILD/bin/BenchmarkClinical once per thread count (--threads T, the order
turning from round to round) with the same arguments, so that a load change on the shared
machine hits every count.  For every row the JSON holds each count's per-round median wall
and CPU times, their medians over the rounds, the load average before each run, and the
speed-up of each count over the first one (median over the rounds of the per-round ratio).
"""
import argparse
import json
import os
import statistics
import tempfile

from clinical_compare import KEY, run as run_benchmark


def run(build, threads, args, path):
    return run_benchmark(build, ["--threads", str(threads), *args], path)[1]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", required=True)
    parser.add_argument("--threads", default="1,2")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--json", required=True)
    options, benchmark_args = parser.parse_known_args()
    counts = [int(t) for t in options.threads.split(",")]
    runs = {t: [] for t in counts}
    loads = []
    with tempfile.TemporaryDirectory() as folder:
        for r in range(options.rounds):
            order = counts[r % len(counts):] + counts[:r % len(counts)]
            for t in order:
                loads.append({"round": r, "threads": t, "load": os.getloadavg()[0]})
                runs[t].append(run(options.build, t, benchmark_args,
                                   os.path.join(folder, f"{t}-{r}.json")))
    rows = []
    for key in runs[counts[0]][0]:
        row = dict(zip(KEY, key))
        first = [rounds[key] for rounds in runs[counts[0]]]
        for t in counts:
            mine = [rounds[key] for rounds in runs[t]]
            row[f"wall_seconds_{t}"] = [m["median_wall_seconds"] for m in mine]
            row[f"cpu_seconds_{t}"] = [m["median_cpu_seconds"] for m in mine]
            row[f"median_wall_seconds_{t}"] = statistics.median(row[f"wall_seconds_{t}"])
            row[f"median_cpu_seconds_{t}"] = statistics.median(row[f"cpu_seconds_{t}"])
            row[f"median_speedup_{t}"] = statistics.median(
                f["median_wall_seconds"] / m["median_wall_seconds"] for f, m in zip(first, mine))
        rows.append(row)
    report = {"program": "scripts/threads_compare.py", "build": options.build,
              "threads": counts, "rounds": options.rounds,
              "benchmark_arguments": benchmark_args, "loads": loads, "rows": rows}
    with open(options.json, "w") as f:
        json.dump(report, f, indent=2)
    print("| row | " + " | ".join(f"{t} threads wall" for t in counts) + " | speed-up |")
    print("|---|" + "---:|" * (len(counts) + 1))
    for row in rows:
        label = f"{row['dimensions']} {row['density']} {row['computed_voxels']} {row['directions']}"
        print(f"| {label} | "
              + " | ".join(f"{row[f'median_wall_seconds_{t}']:.3f}" for t in counts)
              + f" | {row[f'median_speedup_{counts[-1]}']:.2f} |")


if __name__ == "__main__":
    main()
