#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Measures wood-grain banding in the program's renders, with and without jittering.

    check_banding.py --exe PATH --work FOLDER [--json FILE]

The scene: a 48^3 slab (value 200 below z = 24, 0 above; linear interpolation, shading on,
opacity 0.3 at 200) seen from the front and 31 degrees above, so that the flat top face is
crossed by the rays at a slant, which is where a ray-caster's fixed sampling grid draws
bands: the depth at which a ray meets the face steps from one sample to the next along
the image's rows.

The measure: in the middle 80 x 80 pixels of a 200 x 200 render (all on the top face), each
row's mean grey (which averages away pixel noise, such as jittering's, but keeps stripes that
run along the rows), minus its moving average over 9 rows (the face's smooth shading), as an
RMS in grey levels.  Half a grey level (0.5) is the threshold: a row-to-row oscillation below
half of one 8-bit step cannot show as stripes in a PNG.  Without jittering (--no-jittering,
VTK's default) the measure must be above the threshold, which shows that it sees the bands;
with the program's default (jittered ray starts, half-voxel steps) below it.  Both renders in
the plain and the obscurance modes.  Exit status 0 when every check holds.
"""
import argparse
import json
import os
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

THRESHOLD = 0.5  # grey levels, RMS (see above)
FAILURES = []


def check(condition, message):
    print(("ok:   " if condition else "FAIL: ") + message)
    if not condition:
        FAILURES.append(message)


def banding(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(height, width, -1)
    grey = pixels[:, :, :3].astype(np.float64).mean(axis=2)
    region = grey[60:140, 60:140]
    rows = region.mean(axis=1)
    k = 9
    smooth = np.convolve(rows, np.ones(k) / k, mode="valid")
    residual = rows[k // 2:-(k // 2)] - smooth
    return float(np.sqrt((residual ** 2).mean())), float(region.mean())


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--exe", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--json", help="write the measures here")
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)

    n = 48
    z = np.arange(n)[:, None, None] * np.ones((1, n, n))
    slab = np.where(z < n / 2, 200, 0).astype(np.uint8)
    image = vtkImageData()
    image.SetDimensions(n, n, n)
    array = numpy_to_vtk(slab.ravel(), deep=True)
    array.SetName("density")
    image.GetPointData().SetScalars(array)
    volume = os.path.join(args.work, "slab.vti")
    writer = vtkXMLImageDataWriter()
    writer.SetInputData(image)
    writer.SetFileName(volume)
    writer.Write()
    tf = os.path.join(args.work, "slab.tf")
    with open(tf, "w") as f:
        f.write("obscurance-transfer-function 1\nopacity 0 0\nopacity 100 0\n"
                "opacity 200 0.3\ncolor 0 1 1 1\ncolor 200 1 1 1\n")

    results = {"threshold_grey_levels": THRESHOLD, "scene": "48^3 slab, 200x200, elevation 31",
               "measures": []}
    for jitter in (False, True):
        for mode in ("plain", "obscurance"):
            png = os.path.join(args.work, "slab-%s-%s.png" % (mode, "jitter" if jitter else "grid"))
            command = [args.exe, volume, "--tf", tf, "--png", png, "--mode", mode, "--size",
                       "200", "--azimuth", "0", "--elevation", "31", "--zoom", "1.8",
                       "--directions", "12", "--no-progress", "--quiet"]
            if not jitter:
                command.append("--no-jittering")
            print("$ " + " ".join(command))
            result = subprocess.run(command, capture_output=True, text=True)
            sys.stderr.write(result.stderr)
            check(result.returncode == 0, "rendered %s" % os.path.basename(png))
            if result.returncode != 0:
                continue
            measure, mean = banding(png)
            results["measures"].append({"mode": mode, "jittering": jitter,
                                        "banding_rms_grey_levels": round(measure, 3),
                                        "mean_grey": round(mean, 1)})
            check(mean > 20, "%s: the face is drawn (mean grey %.1f)" % (png, mean))
            if jitter:
                check(measure < THRESHOLD, "%s, jittered: banding %.3f below %.1f grey levels"
                      % (mode, measure, THRESHOLD))
            else:
                check(measure > THRESHOLD, "%s, unjittered: banding %.3f above %.1f grey levels "
                      "(the measure sees the bands)" % (mode, measure, THRESHOLD))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)
            f.write("\n")
    if FAILURES:
        print("%d check(s) failed" % len(FAILURES))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
