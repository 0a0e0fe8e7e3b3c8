#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Markdown tables from the JSON that BenchmarkObscurance --json writes.

    /usr/bin/python3 scripts/benchmark_markdown.py docs/benchmarks/obscurance.json \\
        [--notes notes.md] > docs/benchmarks/obscurance.md

--notes appends a hand-written section (e.g. a profile of a missed target).
"""

import argparse
import json
import pathlib
import sys


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("json", help="output of BenchmarkObscurance --json")
    parser.add_argument("--notes", help="Markdown file appended after the tables")
    args = parser.parse_args()
    path = pathlib.Path(args.json)
    if not path.is_file():
        sys.exit(f"benchmark_markdown.py: {path} not found")
    data = json.loads(path.read_text())
    m = data["machine"]
    s = data["settings"]
    out = ["# vtkImageObscurance benchmark", "",
           f"Measured {m['date']} on {m['cpu']}, {m['logical_cores']} logical cores, "
           f"{m['memory_gib']:.0f} GiB, {m['os']}; VTK {m['vtk']}, SMP {m['smp_backend']} with "
           f"{m['smp_threads']} threads.  The machine is shared with other builds (load average "
           f"{m['load_average_at_start']:.2f} at the start), so absolute times carry noise; "
           "ratios come from runs interleaved in the same round.", "",
           f"Settings: {s['density']} density, {s['distance_function']} rho, dmax "
           f"{s['max_distance']:g} unless noted; medians of {s['repeat']} runs (162 directions: "
           "3); time targets are for 256^3 voxels and scale with the voxel count.  Produced by "
           "`BenchmarkObscurance --json obscurance.json` (see `--help`); the raw samples are in "
           "`obscurance.json`.", ""]
    for v in data["volumes"]:
        dims = "x".join(str(int(d)) for d in v["dimensions"])
        spacing = ", ".join(f"{x:g}" for x in v["spacing"])
        out += [f"## {v['name']}", "",
                f"{dims} {v['scalar_type']}, spacing ({spacing}), {v['input_mib']:.1f} MiB"
                + (f"; synthetic: {v['source']}" if v["synthetic"] else "")
                + f".  {v['passed']} PASS, {v['missed']} MISS.  CPU time / wall time of the "
                f"filter runs: {v.get('cpu_utilisation_cores', float('nan')):.2f} cores.", "",
                "| measurement | median | runs | target | result |",
                "|---|---:|---:|---|---|"]
        for r in v["measurements"]:
            value = r["value"]
            unit = r["unit"]
            if value is None:
                shown = "failed"
            elif unit == "x":
                shown = f"{value:.2f}x" if value < 10 else f"{value:.0f}x"
            elif unit == "s":
                shown = f"{value:.3f} s"
            elif unit == "MiB":
                shown = f"{value:.1f} MiB"
            elif unit == "":
                shown = f"{value:.2e}"
            else:
                shown = f"{value:.3g} {unit}"
            result = "" if r["pass"] is None else ("PASS" if r["pass"] else "**MISS**")
            runs = str(r["runs"]) if r["runs"] else ""
            label = r["label"].replace("|", "\\|")
            out.append(f"| {label} | {shown} | {runs} | {r['target']} | {result} |")
        out.append("")
    if data.get("skipped"):
        out += ["Skipped (not found): " + ", ".join(data["skipped"]) + ".", ""]
    if args.notes:
        out.append(pathlib.Path(args.notes).read_text().rstrip() + "\n")
    sys.stdout.write("\n".join(out))


if __name__ == "__main__":
    main()
