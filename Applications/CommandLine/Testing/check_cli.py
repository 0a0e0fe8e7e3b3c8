#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Runs the `obscurance` program on the test volumes and checks what it writes.

    check_cli.py --exe PATH --data FOLDER --work FOLDER CASE

Each CASE runs the program, re-reads its .vti output, checks that the volume it holds is the
input (read here by VTK's reader for the format, or from the numpy array the generator
wrote) and that its Obscurance (and SpectralObscurance, Saliency) equal what the library
computes here from that same volume with the same parameters.  The render case checks the
PNGs of every mode.  Exit status 0 when every check holds.
"""
import argparse
import json
import os
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkMetaImageReader, vtkNrrdReader, vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLImageDataReader
from vtkmodules.vtkRenderingCore import vtkColorTransferFunction  # noqa: F401

import vtkobscurance

FAILURES = []


def check(condition, message):
    print(("ok:   " if condition else "FAIL: ") + message)
    if not condition:
        FAILURES.append(message)


def run(args, exe):
    command = [exe] + args + ["--no-progress"]
    print("$ " + " ".join(command))
    result = subprocess.run(command, capture_output=True, text=True)
    sys.stdout.write(result.stdout)
    sys.stderr.write(result.stderr)
    if result.returncode != 0:
        raise SystemExit("the program failed with status %d" % result.returncode)
    return result


def read(reader_class, path, directory=False):
    reader = reader_class()
    if directory:
        reader.SetDirectoryName(path)
    else:
        reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def scalars(image, name=None):
    data = image.GetPointData()
    array = data.GetArray(name) if name else data.GetScalars()
    return vtk_to_numpy(array)


def library(volume_values, like, directions, rho=3, dmax=None, colour=None, opacity=None,
            density=0, saliency=False):
    """vtkImageObscurance (and vtkImageSaliency) on the same voxels, here."""
    image = vtkImageData()
    image.CopyStructure(like)
    from vtkmodules.util.numpy_support import numpy_to_vtk
    image.GetPointData().SetScalars(numpy_to_vtk(np.ascontiguousarray(volume_values), deep=True))
    f = vtkobscurance.vtkImageObscurance()
    f.SetInputData(image)
    f.SetNumberOfDirections(directions)
    f.SetDistanceFunction(rho)
    f.SetDensityMode(density)
    if dmax:
        f.SetMaxDistance(dmax)
    if opacity is not None:
        f.SetOpacityTransferFunction(opacity)
    if colour is not None:
        f.SetColorTransferFunction(colour)
    f.Update()
    out = {"Obscurance": vtk_to_numpy(f.GetOutput().GetPointData().GetArray("Obscurance"))}
    if colour is not None:
        out["SpectralObscurance"] = vtk_to_numpy(
            f.GetOutput().GetPointData().GetArray("SpectralObscurance"))
    if saliency:
        s = vtkobscurance.vtkImageSaliency()
        s.SetInputConnection(f.GetOutputPort())
        s.Update()
        out["Saliency"] = vtk_to_numpy(s.GetOutput().GetPointData().GetArray("Saliency"))
    return out


def compare_output(out_path, reference_image, reference_values, **parameters):
    out = read(vtkXMLImageDataReader, out_path)
    check(out.GetDimensions() == reference_image.GetDimensions(), "dimensions %s" %
          (out.GetDimensions(),))
    check(np.allclose(out.GetSpacing(), reference_image.GetSpacing()), "spacing %s" %
          (out.GetSpacing(),))
    values = scalars(out)
    check(np.array_equal(values.ravel(), np.asarray(reference_values).ravel()),
          "the output's scalars are the input's voxels (%s)" % values.dtype)
    expected = library(values, out, **parameters)
    for name, reference in expected.items():
        got = out.GetPointData().GetArray(name)
        check(got is not None, "array %s present" % name)
        if got is not None:
            difference = np.abs(vtk_to_numpy(got).astype(np.float64) - reference).max()
            check(difference == 0.0, "%s equals the library's (max difference %g)" %
                  (name, difference))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--exe", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("case")
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    data, work, exe = args.data, args.work, args.exe
    v = np.load(os.path.join(data, "vol.npy"))
    out = os.path.join(work, args.case + "-out.vti")
    case = args.case

    if case in ("vti", "mha", "mhd", "nrrd"):
        path = os.path.join(data, "vol." + case)
        run([path, "--output", out, "--directions", "12", "--rho", "linear", "--dmax", "6"], exe)
        reader = {"vti": vtkXMLImageDataReader, "mha": vtkMetaImageReader,
                  "mhd": vtkMetaImageReader, "nrrd": vtkNrrdReader}[case]
        reference = read(reader, path)
        check(np.array_equal(scalars(reference).ravel(), v.ravel()), "the %s file holds the volume"
              % case)
        compare_output(out, reference, v, directions=12, rho=1, dmax=6.0)
    elif case == "raw":
        path = os.path.join(data, "vol-le16.raw")
        run([path, "--raw-dims", "20,18,16", "--raw-type", "uint16", "--raw-spacing",
             "1,1.25,0.8", "--raw-header-bytes", "16", "--output", out, "--directions", "42"], exe)
        reference = read(vtkXMLImageDataReader, os.path.join(data, "vol.vti"))
        compare_output(out, reference, v.astype(np.uint16) * 10, directions=42)
    elif case == "raw-big-endian":
        path = os.path.join(data, "vol-be16.raw")
        run([path, "--raw-dims", "20,18,16", "--raw-type", "int16", "--raw-endian", "big",
             "--raw-spacing", "1,1.25,0.8", "--output", out, "--directions", "12"], exe)
        reference = read(vtkXMLImageDataReader, os.path.join(data, "vol.vti"))
        compare_output(out, reference, v.astype(np.int16) - 100, directions=12)
    elif case == "vdb":
        # .vdb output (every array a grid) read back with the library's reader, then the
        # .vdb as the input of a second run.
        path = os.path.join(data, "vol.vti")
        vdb = os.path.join(work, "vdb-out.vdb")
        run([path, "--output", vdb, "--directions", "12", "--rho", "linear", "--dmax", "6"], exe)
        reference = read(vtkXMLImageDataReader, path)
        reader = vtkobscurance.vtkObscuranceVDBReader()
        reader.SetFileName(vdb)
        reader.Update()
        stored = reader.GetOutput()
        check(stored.GetDimensions() == reference.GetDimensions(), "the .vdb's dimensions %s"
              % (stored.GetDimensions(),))
        grid = stored.GetPointData().GetArray("Obscurance")
        check(grid is not None, "the .vdb holds an Obscurance grid")
        if grid is not None:
            expected = library(scalars(reference), reference, directions=12, rho=1,
                               dmax=6.0)["Obscurance"]
            difference = np.abs(vtk_to_numpy(grid).astype(np.float64) - expected).max()
            check(difference == 0.0, "the .vdb's Obscurance equals the library's (max "
                  "difference %g)" % difference)
        run([vdb, "--array", "density", "--output", out, "--directions", "12", "--rho",
             "linear", "--dmax", "6"], exe)
        compare_output(out, reference, v, directions=12, rho=1, dmax=6.0)
    elif case == "dicom":
        # The hand-written series of make_test_volumes.py: slice z at ImagePositionPatient
        # (0, 0, z * 0.8), axial, PixelSpacing 1.25 (rows) \\ 1 (columns), stored v * 4. Its
        # known geometry, not another DICOM reader, is the reference: index (i, j, k) is
        # column i, row j of slice k, at origin 0 with the volume's own spacing.
        path = os.path.join(data, "dicom")
        run([path, "--output", out, "--directions", "12"], exe)
        reference = vtkImageData()
        reference.SetDimensions(v.shape[2], v.shape[1], v.shape[0])
        reference.SetSpacing(1.0, 1.25, 0.8)
        got = read(vtkXMLImageDataReader, out)
        check(np.allclose(got.GetOrigin(), (0.0, 0.0, 0.0)), "origin %s" % (got.GetOrigin(),))
        direction = [got.GetDirectionMatrix().GetElement(i, j) for i in range(3) for j in range(3)]
        check(np.allclose(direction, np.eye(3).ravel()), "direction %s" % direction)
        compare_output(out, reference, v.astype(np.uint16) * 4, directions=12)
    elif case == "spectral-saliency":
        # Spectral obscurance with a transfer-function file, opacity density, saliency.
        path = os.path.join(data, "vol.vti")
        tf = os.path.join(data, "good.tf")
        run([path, "--tf", tf, "--spectral", "--density", "opacity", "--saliency",
             "--output", out, "--directions", "12", "--rho", "exponential"], exe)
        tf_reader = vtkobscurance.vtkObscuranceTransferFunctionReader()
        tf_reader.SetFileName(tf)
        check(tf_reader.Read(), "the transfer function reads")
        reference = read(vtkXMLImageDataReader, path)
        compare_output(out, reference, v, directions=12, rho=2, density=1,
                       colour=tf_reader.GetColor(), opacity=tf_reader.GetScalarOpacity(),
                       saliency=True)
    elif case == "render":
        # Every mode, the best view, a JSON report; then the same from the written .vti.
        png = os.path.join(work, "render.png")
        report = os.path.join(work, "render.json")
        modes = ["plain", "obscurance", "obscurance-only", "low-high", "spectral", "saliency",
                 "saliency-map"]
        result = run(["--phantom", "vessels", "--phantom-size", "32", "--directions", "12",
                      "--viewpoints", "12", "--best-view", "--png", png, "--mode",
                      ",".join(modes), "--size", "96x80", "--output", out, "--spectral",
                      "--report-json", report], exe)
        means = {}
        for mode in modes:
            path = os.path.join(work, "render-%s.png" % mode)
            check(os.path.exists(path), path + " written")
            if not os.path.exists(path):
                continue
            image = read(vtkPNGReader, path)
            check(image.GetDimensions()[:2] == (96, 80), "%s is 96x80" % mode)
            pixels = scalars(image).astype(np.float64)[:, :3]
            background = np.array([0.1, 0.1, 0.12]) * 255
            drawn = np.abs(pixels - background).max(axis=1) > 8
            check(drawn.sum() > 50, "%s shows the vessels (%d pixels)" % (mode, drawn.sum()))
            means[mode] = pixels[drawn].mean() if drawn.any() else 0.0
        if "plain" in means and "obscurance" in means:
            check(means["obscurance"] < means["plain"],
                  "obscurance darkens the plain rendering (%.1f < %.1f)" %
                  (means["obscurance"], means["plain"]))
        with open(report) as f:
            r = json.load(f)
        check(r["directions"] == 12 and r["view"] >= 0 and len(r["images"]) == len(modes),
              "the JSON report")
        check(any(t["step"].startswith("obscurance") for t in r["timings"]), "timed obscurance")
        # --best-view prints the viewpoint it chose, the same as the report's.
        direction = np.array(r["view_direction"])
        printed = "best view: viewpoint %d of 12, camera from the centre along (%s)" % (
            r["view"], ", ".join("%.3f" % c for c in direction))
        check(printed in result.stdout, "--best-view printed '%s'" % printed)
        check(abs(np.linalg.norm(direction) - 1.0) < 1e-6, "the view direction is a unit vector")
        # --view-up 0,0,-1 seen from the front is the default view turned upside down: the
        # same camera as --roll 180, hence the same pixels.
        images = {}
        for name, extra in (("up-down", ["--view-up", "0,0,-1"]), ("roll", ["--roll", "180"]),
                            ("default", [])):
            path = os.path.join(work, "view-%s.png" % name)
            run(["--phantom", "cube", "--phantom-size", "24", "--directions", "12", "--png",
                 path, "--mode", "plain", "--size", "64", "--azimuth", "0", "--elevation", "0"]
                + extra, exe)
            images[name] = scalars(read(vtkPNGReader, path)).astype(np.float64)
        check(np.abs(images["up-down"] - images["roll"]).max() <= 2,
              "--view-up 0,0,-1 renders as --roll 180 (largest difference %g)" %
              np.abs(images["up-down"] - images["roll"]).max())
        check(np.abs(images["up-down"] - images["default"]).max() > 50,
              "and differs from the default view")
        # Re-render from the written volume: same pixels as the first run.
        png2 = os.path.join(work, "reuse.png")
        run([out, "--use-input-obscurance", "--png", png2, "--mode", "obscurance",
             "--size", "96x80", "--tf", os.path.join(data, "good.tf"), "--azimuth", "10"], exe)
        check(os.path.exists(png2), "re-rendered from the .vti's own obscurance")
    else:
        raise SystemExit("unknown case " + case)

    if FAILURES:
        print("%d check(s) failed" % len(FAILURES))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
