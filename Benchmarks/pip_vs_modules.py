#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""The pip package's vtkImageObscurance against the C++ module's, interleaved in one run.

    pip_vs_modules.py --pip-python VENV/bin/python --modules BUILD/lib/python3.11/dist-packages
                      [--data DIR] [--rounds N] [--configs LIST] [--json FILE]

Each measurement is a child process (this script with --child) that reads the volume, runs
vtkImageObscurance.Update() --repeat times and prints the median wall time of Update (the
reading is not timed): with the venv's python and pip's vtk for the pip package, with
Debian's python3 and PYTHONPATH=--modules for the C++ module.  Rounds alternate which side
goes first, so a load change hits both.  Configurations are VOLUME:DIRECTIONS[:opacity],
opacity meaning a bone-like opacity density with VisibleVoxelsOnly.  Prints a Markdown
table; --json writes every sample, the medians, the per-round ratios pip / module and the
load average before each round.
"""
import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_DATA = os.path.join(HERE, "..", "..", "shared", "data")
DEFAULT_CONFIGS = "aneurism:42,stanford_cthead:12,stanford_cthead:42,stanford_cthead:42:opacity"
BONE = [(0, 0.0), (1100, 0.0), (1400, 0.6), (4000, 0.9)]


def child(args):
    import vtkobscurance
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader
    reader = vtkXMLImageDataReader()
    reader.SetFileName(args.child[0])
    reader.Update()
    f = vtkobscurance.vtkImageObscurance()
    f.SetInputData(reader.GetOutput())
    f.SetNumberOfDirections(int(args.child[1]))
    if len(args.child) > 2 and args.child[2] == "opacity":
        opacity = vtkPiecewiseFunction()
        for node in BONE:
            opacity.AddPoint(*node)
        f.SetOpacityTransferFunction(opacity)
        f.SetDensityModeToOpacity()
        f.SetVisibleVoxelsOnly(True)
    times = []
    for _ in range(args.repeat):
        f.Modified()
        start = time.perf_counter()
        f.Update()
        times.append(time.perf_counter() - start)
        if f.GetOutput().GetPointData().GetArray("Obscurance") is None:
            raise SystemExit("no Obscurance array")
    print(statistics.median(times))


def measure(side, args, config):
    parts = config.split(":")
    path = os.path.join(args.data, parts[0] + ".vti")
    command = [__file__, "--child", path, *parts[1:], "--repeat", str(args.repeat)]
    if side == "pip":
        command = [args.pip_python, *command]
        env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    else:
        command = ["/usr/bin/python3", *command]
        env = dict(os.environ, PYTHONPATH=args.modules)
    out = subprocess.run(command, env=env, capture_output=True, text=True, cwd="/")
    if out.returncode != 0:
        raise RuntimeError(f"{side} failed on {config}: {out.stderr.strip()[-2000:]}")
    return float(out.stdout.strip().splitlines()[-1])


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--child", nargs="+", help=argparse.SUPPRESS)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--pip-python", help="the venv's python with the pip package")
    parser.add_argument("--modules", help="the build's Python folder (the C++ modules)")
    parser.add_argument("--data", default=DEFAULT_DATA)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--configs", default=DEFAULT_CONFIGS)
    parser.add_argument("--json")
    args = parser.parse_args()
    if args.child:
        return child(args)
    if not args.pip_python or not args.modules:
        parser.error("--pip-python and --modules are needed")
    configs = args.configs.split(",")
    samples = {c: {"pip": [], "module": []} for c in configs}
    loads = []
    for r in range(args.rounds):
        loads.append(os.getloadavg()[0])
        order = ("pip", "module") if r % 2 == 0 else ("module", "pip")
        for config in configs:
            for side in order:
                samples[config][side].append(measure(side, args, config))
    rows = []
    print("| configuration | module s | pip s | pip / module |")
    print("|---|---:|---:|---:|")
    for config in configs:
        s = samples[config]
        ratios = [p / m for p, m in zip(s["pip"], s["module"])]
        row = {"config": config, "module_seconds": s["module"], "pip_seconds": s["pip"],
               "module_median_seconds": statistics.median(s["module"]),
               "pip_median_seconds": statistics.median(s["pip"]),
               "ratios": ratios, "median_ratio": statistics.median(ratios)}
        rows.append(row)
        print(f"| {config} | {row['module_median_seconds']:.3f} | {row['pip_median_seconds']:.3f}"
              f" | {row['median_ratio']:.3f} |")
    versions = subprocess.run([args.pip_python, "-c", "import vtkmodules; print(vtkmodules.__version__)"],
                              capture_output=True, text=True).stdout.strip()
    result = {"program": "Benchmarks/pip_vs_modules.py", "rounds": args.rounds,
              "repeat": args.repeat, "pip_vtk": versions, "modules_vtk": "9.1.0 (Debian)",
              "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
              "cpu": platform.processor() or platform.machine(), "logical_cores": os.cpu_count(),
              "load_average_before_rounds": loads, "rows": rows}
    if args.json:
        with open(args.json, "w", encoding="utf-8") as out:
            json.dump(result, out, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
