#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Where pip's vtkPiecewiseFunction.GetValue differs from the core's (VTK 9.1's arithmetic).

    python pip_piecewise_differences.py [--functions N] [--json FILE]

Run in a venv with pip's vtk and the pip package.  Random functions (1 to 6 nodes, some with
sharpness 0, 1 or 0.995, clamping on or off) are evaluated by both at random points and at
their nodes; the differing values are counted by where they are: in a segment whose first
node has sharpness above 0.99 ("step"), exactly at a node ("at a node"), or elsewhere.
"""
import argparse
import json
import sys

import numpy as np
import vtkmodules
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction

from vtkobscurance import _core


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--functions", type=int, default=300)
    parser.add_argument("--json")
    args = parser.parse_args()
    rng = np.random.default_rng(1)
    counts = {"step": 0, "at a node": 0, "elsewhere": 0}
    compared = 0
    for _ in range(args.functions):
        f = vtkPiecewiseFunction()
        f.SetClamping(int(rng.integers(0, 2)))
        for _ in range(int(rng.integers(1, 7))):
            sharpness = [0.0, 1.0, 0.995, rng.random()][int(rng.integers(0, 4))]
            f.AddPoint(float(rng.uniform(-100, 100)), float(rng.random()), float(rng.random()),
                       sharpness)
        nodes = np.zeros((f.GetSize(), 4))
        for i in range(f.GetSize()):
            node = [0.0] * 4
            f.GetNodeValue(i, node)
            nodes[i] = node
        for x in list(rng.uniform(-120, 120, 50)) + list(nodes[:, 0]):
            compared += 1
            theirs = f.GetValue(float(x))
            ours = _core.piecewise_value(nodes, bool(f.GetClamping()), False, float(x))
            if theirs == ours:
                continue
            segment = int(np.searchsorted(nodes[:, 0], x)) - 1
            if x in nodes[:, 0]:
                counts["at a node"] += 1
            elif 0 <= segment < len(nodes) and nodes[segment, 3] > 0.99:
                counts["step"] += 1
            else:
                counts["elsewhere"] += 1
    result = {"vtk": vtkmodules.__version__, "functions": args.functions,
              "values_compared": compared, "differing_values": counts}
    print(json.dumps(result))
    if args.json:
        with open(args.json, "w", encoding="utf-8") as out:
            json.dump(result, out, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
