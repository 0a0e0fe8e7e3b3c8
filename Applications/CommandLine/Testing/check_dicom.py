#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Checks DICOM reading against series written independently with pydicom.

    check_dicom.py --exe PATH --series FOLDER CASE

FOLDER holds what make_dicom_series.py wrote: CASE/ (the .dcm files) and CASE.json (their
geometry and voxel values).  The cases:

  axial, coronal, oblique, shuffled   `obscurance CASE/ --output X.vti`; X.vti, re-read with
                                      VTK's XML reader, must place every voxel where the series
                                      puts it (origin + direction * (ijk * spacing), in patient
                                      millimetres) with the series' rescaled value there
  python                              the same for every orientation through the Python
                                      package's vtkObscuranceVolumeReader
  viewer                              ObscuranceViewer --print-geometry on every orientation
                                      gives the geometry that the Python reader's checked
                                      output has (same reader, same numbers)
  truncated, garbage, gap             refused with status 2 and the bad slice named
  two-series                          refused with status 2 and both series listed; then each
                                      chosen with --dicom-series (by number and by UID)

The check maps each output voxel back to the series: its offset from the first slice's
ImagePositionPatient, projected on the row and column cosines and the normal, divided by the
spacings, must be a whole (column, row, slice) inside the series, and every pixel of the
series must be reached exactly once.  It does not assume any index order.
"""
import argparse
import json
import os
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLImageDataReader

FAILURES = []


def check(condition, message):
    print(("ok:   " if condition else "FAIL: ") + message)
    if not condition:
        FAILURES.append(message)


def run(exe, args):
    command = [exe] + args + ["--no-progress"]
    print("$ " + " ".join(command))
    result = subprocess.run(command, capture_output=True, text=True)
    sys.stdout.write(result.stdout)
    sys.stderr.write(result.stderr)
    return result


def voxel_positions(image):
    """World position of every point, x fastest, from origin, spacing and direction."""
    nx, ny, nz = image.GetDimensions()
    k, j, i = np.meshgrid(np.arange(nz), np.arange(ny), np.arange(nx), indexing="ij")
    ijk = np.stack([i.ravel(), j.ravel(), k.ravel()], axis=1) * np.array(image.GetSpacing())
    m = image.GetDirectionMatrix()
    direction = np.array([[m.GetElement(r, c) for c in range(3)] for r in range(3)])
    return np.array(image.GetOrigin()) + ijk @ direction.T


def check_geometry(image, series, label):
    """Every voxel of `image` at its place in the series, with the series' value."""
    n = series["dimensions"][0] * series["dimensions"][1] * series["dimensions"][2]
    check(image.GetNumberOfPoints() == n, "%s: %d voxels (the series has %d)" %
          (label, image.GetNumberOfPoints(), n))
    if image.GetNumberOfPoints() != n:
        return
    row = np.array(series["row_cosine"])
    column = np.array(series["column_cosine"])
    normal = np.cross(row, column)
    first = np.array(series["positions"][0])
    offsets = voxel_positions(image) - first
    c = offsets @ row / series["column_spacing"]
    r = offsets @ column / series["row_spacing"]
    s = offsets @ normal / series["slice_spacing"]
    where = np.stack([c, r, s], axis=1)
    whole = np.round(where)
    error = np.abs(where - whole).max()
    check(error < 1e-3, "%s: every voxel lies on a pixel of the series (largest offset %.2g "
          "of a voxel)" % (label, error))
    whole = whole.astype(int)
    inside = ((whole >= 0) & (whole < np.array(series["dimensions"]))).all(axis=1)
    check(inside.all(), "%s: every voxel inside the series (%d outside)" %
          (label, (~inside).sum()))
    if not inside.all():
        return
    flat = (whole[:, 2] * series["dimensions"][1] + whole[:, 1]) * series["dimensions"][0] + \
        whole[:, 0]
    check(len(np.unique(flat)) == n, "%s: every pixel of the series read once" % label)
    expected = np.array(series["values"]).ravel()[flat]
    got = vtk_to_numpy(image.GetPointData().GetScalars()).astype(np.float64)
    wrong = (got != expected).sum()
    check(wrong == 0, "%s: every voxel holds the series' rescaled value there (%d differ; "
          "range %g .. %g)" % (label, wrong, got.min(), got.max()))
    # The same statement in plain numbers, for the log: where the block's corner lands.
    block = np.argwhere(np.array(series["values"]) == 1376)[0]  # (slice, row, column)
    corner = first + block[2] * series["column_spacing"] * row + \
        block[1] * series["row_spacing"] * column + block[0] * series["slice_spacing"] * normal
    print("      %s: origin %s spacing %s; the block's first voxel at %s mm" %
          (label, np.round(image.GetOrigin(), 4).tolist(), np.round(image.GetSpacing(), 4).tolist(),
           np.round(corner, 3).tolist()))


def read_vti(path):
    reader = vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def expect_refusal(exe, args, needles, label):
    result = run(exe, args)
    check(result.returncode == 2, "%s: exit status %d (2 expected)" % (label, result.returncode))
    for needle in needles:
        check(needle in result.stderr, "%s: the message names %s" % (label, needle))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--exe", required=True)
    parser.add_argument("--series", required=True)
    parser.add_argument("--viewer", help="ObscuranceViewer, for the viewer case")
    parser.add_argument("case")
    args = parser.parse_args()
    root, case, exe = args.series, args.case, args.exe
    marker = os.path.join(root, "pydicom-unavailable")
    if os.path.exists(marker):
        with open(marker) as f:
            print("SKIP: no pydicom series: " + f.read().strip())
        return 77
    if not os.path.exists(os.path.join(root, "axial.json")):
        print("FAIL: no series in %s (make_dicom_series.py did not run)" % root)
        return 1

    def series(name):
        with open(os.path.join(root, name + ".json")) as f:
            return json.load(f)

    out = os.path.join(root, "out-%s.vti" % case)
    if case in ("axial", "coronal", "oblique", "shuffled"):
        result = run(exe, [os.path.join(root, case), "--output", out, "--directions", "12"])
        check(result.returncode == 0, "%s: the program ran (status %d)" % (case, result.returncode))
        if result.returncode == 0:
            check_geometry(read_vti(out), series(case), case)
    elif case == "python":
        import vtkobscurance
        for name in ("axial", "coronal", "oblique", "shuffled"):
            reader = vtkobscurance.vtkObscuranceVolumeReader()
            reader.SetFileName(os.path.join(root, name))
            reader.Update()
            check(reader.GetErrorMessage() == "", "python %s: read (%s)" %
                  (name, reader.GetErrorMessage() or reader.GetDICOMSeriesDescription()))
            check_geometry(reader.GetOutput(), series(name), "python " + name)
        reader = vtkobscurance.vtkObscuranceVolumeReader()
        reader.SetFileName(os.path.join(root, "garbage"))
        reader.Update()
        check("slice006.dcm" in reader.GetErrorMessage() and
              reader.GetOutput().GetNumberOfPoints() == 0,
              "python garbage: refused, naming the slice (%s)" % reader.GetErrorMessage())
    elif case == "viewer":
        import vtkobscurance
        for name in ("axial", "coronal", "oblique", "shuffled"):
            result = subprocess.run([args.viewer, "--input", os.path.join(root, name),
                                     "--print-geometry"], capture_output=True, text=True)
            check(result.returncode == 0, "viewer %s: ran (%s)" % (name, result.stderr.strip()))
            if result.returncode != 0:
                continue
            printed = json.loads(result.stdout.strip().splitlines()[-1])
            reader = vtkobscurance.vtkObscuranceVolumeReader()
            reader.SetFileName(os.path.join(root, name))
            reader.Update()
            image = reader.GetOutput()
            check_geometry(image, series(name), "python " + name)
            m = image.GetDirectionMatrix()
            direction = [m.GetElement(r, c) for r in range(3) for c in range(3)]
            same = (printed["dimensions"] == list(image.GetDimensions()) and
                    np.allclose(printed["origin"], image.GetOrigin(), atol=1e-6) and
                    np.allclose(printed["spacing"], image.GetSpacing(), atol=1e-6) and
                    np.allclose(printed["direction"], direction, atol=1e-6))
            check(same, "viewer %s: the same geometry (%s)" % (name, printed))
        result = subprocess.run([args.viewer, "--input", os.path.join(root, "truncated"),
                                 "--print-geometry"], capture_output=True, text=True)
        check(result.returncode == 2 and "slice005.dcm" in result.stderr,
              "viewer truncated: refused with status 2, naming the slice (%d: %s)" %
              (result.returncode, result.stderr.strip()))
    elif case == "truncated":
        expect_refusal(exe, [os.path.join(root, case), "--output", out], ["slice005.dcm"], case)
    elif case == "garbage":
        expect_refusal(exe, [os.path.join(root, case), "--output", out], ["slice006.dcm"], case)
    elif case == "gap":
        expect_refusal(exe, [os.path.join(root, case), "--output", out],
                       ["slice003.dcm", "slice005.dcm", "missing"], case)
    elif case == "two-series":
        folder = os.path.join(root, case)
        a, b = series("two-series-a"), series("two-series-b")
        expect_refusal(exe, [folder, "--output", out],
                       ["--dicom-series", a["series_uid"], b["series_uid"]], case)
        for choice, wanted in ((b["series_uid"], b), ("1", a)):
            result = run(exe, [folder, "--dicom-series", choice, "--output", out,
                               "--directions", "12"])
            check(result.returncode == 0, "--dicom-series %s: ran" % choice)
            if result.returncode == 0:
                check_geometry(read_vti(out), wanted, "--dicom-series " + choice)
        expect_refusal(exe, [folder, "--dicom-series", "3", "--output", out],
                       ["no DICOM series '3'", a["series_uid"]], "--dicom-series 3")
    else:
        raise SystemExit("unknown case " + case)
    if FAILURES:
        print("%d check(s) failed" % len(FAILURES))
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
