#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Single-thread CPU time of vtkImageObscurance.Update(): two builds of the filter library,
interleaved in one run.

    compare_libraries.py --base DIR --new DIR [--rounds N] [--configs LIST] [--data DIR]

DIR holds a libvtkObscuranceFilters.so.1 (for instance a copy of an older build's lib/); each
measurement is a run of BenchmarkObscuranceUpdate (--child) with LD_LIBRARY_PATH=DIR, which
takes precedence over the program's RUNPATH, so the same program runs both libraries (their
ABI must match: the program calls only New, the setters and Update).  Rounds alternate base/new (and which goes first), so that a load
change on a shared machine hits both sides; the table gives the medians of the per-round
times and the median of the per-round ratios new / base.  CPU time (time.process_time) with
one SMP thread: on a shared machine wall time measures the other users too.

Configurations are VOLUME:DIRECTIONS[:spectral][:dmaxN], e.g. aneurism:42,
stanford_cthead:42:spectral, lidc2_ct_chest:42:dmax8 (Intensity, SquareRoot, dmax 64 unless
said).  Prints a Markdown table; --json FILE also writes the samples.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_DATA = os.path.join(HERE, "..", "..", "shared", "data")
DEFAULT_CONFIGS = ("aneurism:12,aneurism:42,aneurism:42:spectral,aneurism:42:dmax8,"
                   "stanford_cthead:42,stanford_cthead:42:spectral,"
                   "lidc2_ct_chest:42,lidc2_ct_chest:42:spectral")

def parse_config(text):
    parts = text.split(":")
    config = {"volume": parts[0], "directions": int(parts[1]), "spectral": False, "dmax": 64.0}
    for extra in parts[2:]:
        if extra == "spectral":
            config["spectral"] = True
        elif extra.startswith("dmax"):
            config["dmax"] = float(extra[4:])
        else:
            raise ValueError("unknown configuration part " + extra)
    return config


def measure(child, lib, data, config):
    env = dict(os.environ, LD_LIBRARY_PATH=lib)
    path = os.path.join(data, config["volume"] + ".vti")
    command = [child, path, str(config["directions"]), "--dmax", str(config["dmax"])]
    if config["spectral"]:
        command.append("--spectral")
    out = subprocess.run(command, env=env, capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError("measurement failed (%s): %s" % (lib, out.stderr.strip()))
    return float(out.stdout.strip().splitlines()[-1])


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--base", required=True, help="folder of the baseline library")
    parser.add_argument("--new", required=True, help="folder of the new library")
    parser.add_argument("--child", default=os.path.join(HERE, "..", "build", "bin",
                                                        "BenchmarkObscuranceUpdate"),
                        help="the BenchmarkObscuranceUpdate program (default: build/bin)")
    parser.add_argument("--data", default=DEFAULT_DATA, help="folder of the .vti volumes")
    parser.add_argument("--rounds", type=int, default=3, help="rounds (default 3)")
    parser.add_argument("--configs", default=DEFAULT_CONFIGS,
                        help="comma-separated VOLUME:DIRECTIONS[:spectral][:dmaxN]")
    parser.add_argument("--json", help="also write the samples here")
    args = parser.parse_args()

    configs = [parse_config(c) for c in args.configs.split(",")]
    samples = {c: {"base": [], "new": []} for c in args.configs.split(",")}
    for r in range(args.rounds):
        for name, config in zip(samples, configs):
            order = ("base", "new") if (r % 2 == 0) else ("new", "base")
            for side in order:
                lib = args.base if side == "base" else args.new
                samples[name][side].append(measure(args.child, lib, args.data, config))
            print("round %d %s: base %.3f s, new %.3f s" % (
                r + 1, name, samples[name]["base"][-1], samples[name]["new"][-1]),
                file=sys.stderr, flush=True)

    print("| configuration | base CPU s (median) | new CPU s (median) | new / base (median of"
          " rounds) | rounds |")
    print("|---|---:|---:|---:|---:|")
    for name in samples:
        base, new = samples[name]["base"], samples[name]["new"]
        ratio = statistics.median(n / b for n, b in zip(new, base))
        print("| %s | %.3f | %.3f | %.3f | %d |" % (
            name, statistics.median(base), statistics.median(new), ratio, len(base)))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(samples, f, indent=1)


if __name__ == "__main__":
    main()
