#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""What one step of VisibleVoxelsOnly's sweep costs: voxels swept, instructions, branches.

    visible_sweep_floor.py --build BUILD --volume FILE.vti [--directions N] --json FILE

Run with Debian's python3 (it imports the project's VTK modules from BUILD). For the volume
(the clinical-size CT head: BenchmarkClinical --write-volume) and the ct-bone preset it
counts, from the definition in docs/obscurance.md and independently of the core, the seen
voxels (the 3 x 3 x 3 scalar range meets the opacity function's non-zero stretch, widened by
1/256 of the data range) and the active ones (seen, or denser than the least dense seen
voxel): every direction pair's sweep pushes each active voxel once.  It then runs
BUILD/bin/BenchmarkClinical on that volume with one thread under valgrind's callgrind
(branch simulation on, collection only inside the sweep of the active voxels) and reports
its instructions and mispredicted branches per active voxel and direction pair.  Exact and
independent of the load, unlike times; callgrind simulates no hardware prefetch or cache
latency, so the time per step comes from BenchmarkClinical's own runs.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile


def counts(build, volume):
    """Voxels, seen voxels and active voxels of the volume under the ct-bone preset."""
    import numpy
    from scipy import ndimage
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    sys.path.insert(0, os.path.join(build, "lib", "python3.11", "dist-packages"))
    import vtkobscurance

    reader = vtkXMLImageDataReader()
    reader.SetFileName(volume)
    reader.Update()
    image = reader.GetOutput()
    nx, ny, nz = image.GetDimensions()
    scalars = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx)
    opacity = vtkPiecewiseFunction()
    presets = vtkobscurance.vtkObscuranceTransferFunctionPresets()
    presets.SetPresetFromName("ct-bone")
    presets.SetScalarRange(image.GetScalarRange())
    presets.Build(opacity, None)

    # The stretches where the function may be above zero, widened (ObscuranceVisibleVoxels.h).
    low, high = image.GetScalarRange()
    margin = (high - low) / 256.0
    values = []
    for i in range(opacity.GetSize()):
        node = [0.0] * 4
        opacity.GetNodeValue(i, node)
        values.append(node)
    stretches = []
    for i, (x, y, _, _) in enumerate(values):
        if y > 0:
            stretches.append((x, x))
        if i > 0 and (values[i - 1][1] > 0 or y > 0):
            stretches.append((values[i - 1][0], x))
    if opacity.GetClamping() and values:
        if values[0][1] > 0:
            stretches.append((-numpy.inf, values[0][0]))
        if values[-1][1] > 0:
            stretches.append((values[-1][0], numpy.inf))
    lo = ndimage.minimum_filter(scalars, size=3, mode="nearest").astype(numpy.float64)
    hi = ndimage.maximum_filter(scalars, size=3, mode="nearest").astype(numpy.float64)
    seen = numpy.zeros(scalars.shape, dtype=bool)
    for first, last in stretches:
        seen |= (lo <= last + margin) & (hi >= first - margin)
    # The density: float(GetValue(scalar)), per distinct value.
    distinct, inverse = numpy.unique(scalars, return_inverse=True)
    table = numpy.array([opacity.GetValue(float(v)) for v in distinct], dtype=numpy.float32)
    density = table[inverse].reshape(scalars.shape)
    least = density[seen].min()
    active = seen | (density > least)
    return {"voxels": int(scalars.size), "seen_voxels": int(seen.sum()),
            "active_voxels": int(active.sum()), "least_seen_density": float(least),
            "dimensions": [nx, ny, nz]}


def callgrind(build, volume, directions):
    folder = os.path.dirname(os.path.abspath(volume))
    name = os.path.splitext(os.path.basename(volume))[0]
    with tempfile.TemporaryDirectory() as temp:
        out = os.path.join(temp, "callgrind.out")
        subprocess.run(["valgrind", "--tool=callgrind", "--branch-sim=yes",
                        "--callgrind-out-file=" + out, "--toggle-collect=*VisibleSweep*",
                        os.path.join(build, "bin", "BenchmarkClinical"), "--data", folder,
                        "--volumes", name, "--grids", "native", "--densities", "ct-bone",
                        "--voxels", "visible", "--directions", str(directions), "--repeat", "1",
                        "--threads", "1", "--no-memory", "--no-preview"],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        with open(out) as f:
            text = f.read()
    events = re.search(r"^events:\s+(.+)$", text, re.M).group(1).split()
    totals = [int(v) for v in re.search(r"^totals:\s+(.+)$", text, re.M).group(1).split()]
    return dict(zip(events, totals))


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", required=True)
    parser.add_argument("--volume", required=True)
    parser.add_argument("--directions", type=int, default=12)
    parser.add_argument("--json", required=True)
    args = parser.parse_args()
    report = {"program": "Benchmarks/visible_sweep_floor.py", "volume": args.volume,
              "directions": args.directions, "load_average_before": os.getloadavg()[0]}
    report.update(counts(args.build, args.volume))
    events = callgrind(args.build, args.volume, args.directions)
    steps = report["active_voxels"] * (args.directions // 2)
    report.update({"sweep_instructions": events["Ir"], "sweep_conditional_branches": events["Bc"],
                   "sweep_mispredicted_branches": events["Bcm"], "active_voxel_pairs": steps,
                   "instructions_per_active_voxel_pair": events["Ir"] / steps,
                   "mispredicted_branches_per_active_voxel_pair": events["Bcm"] / steps})
    with open(args.json, "w") as f:
        json.dump(report, f, indent=2)
    for key in ("voxels", "seen_voxels", "active_voxels", "instructions_per_active_voxel_pair",
                "mispredicted_branches_per_active_voxel_pair"):
        print(f"{key}: {report[key]}")


if __name__ == "__main__":
    main()
