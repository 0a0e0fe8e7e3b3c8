# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""The wrapped OpenVDB reader and writer: round trips, the query API, errors seen in Python.

Run by ctest (only in builds with OpenVDB) with PYTHONPATH=<build>/<python destination>:

    python3 TestObscuranceVDBIO.py
"""
import os
import sys
import tempfile
import unittest

import numpy as np
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPolyData

import vtkobscurance


class ErrorCatcher:
    """Collects the ErrorEvent messages of an algorithm and of its executive."""

    def __init__(self, algorithm):
        self.messages = []
        algorithm.AddObserver(vtkCommand.ErrorEvent, self.on_error)
        algorithm.GetExecutive().AddObserver(vtkCommand.ErrorEvent, self.on_error)

    @calldata_type(VTK_STRING)
    def on_error(self, caller, event, message):
        self.messages.append(message)


def add_array(image, name, values):
    """Adds a point array from a numpy array [z, y, x] or [z, y, x, c]."""
    flat = np.ascontiguousarray(values).reshape(image.GetNumberOfPoints(), -1)
    array = numpy_to_vtk(flat if flat.shape[1] > 1 else flat.ravel(), deep=True)
    array.SetName(name)
    image.GetPointData().AddArray(array)
    return array


def as_numpy(image, name):
    array = image.GetPointData().GetArray(name)
    nx, ny, nz = image.GetDimensions()
    values = vtk_to_numpy(array)
    return values.reshape((nz, ny, nx) + values.shape[1:])


class TestVDB(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.file = os.path.join(self.dir.name, "test.vdb")
        rng = np.random.default_rng(3)
        self.shape = (6, 9, 11)  # z, y, x
        self.density = np.where(rng.random(self.shape) < 0.6, 0,
                                rng.integers(1, 250, self.shape)).astype(np.uint8)
        self.colour = np.where(rng.random(self.shape + (3,)) < 0.5, 0.0,
                               rng.random(self.shape + (3,))).astype(np.float32)
        self.image = vtkImageData()
        self.image.SetExtent(-2, 8, 10, 18, 3, 8)
        self.image.SetSpacing(0.5, 0.75, 2.0)
        self.image.SetOrigin(1.0, -2.0, 3.5)
        density = add_array(self.image, "density", self.density)
        self.image.GetPointData().SetScalars(density)
        add_array(self.image, "colour", self.colour)

    def tearDown(self):
        self.dir.cleanup()

    def write(self, **settings):
        writer = vtkobscurance.vtkObscuranceVDBWriter()
        writer.SetInputData(self.image)
        writer.SetFileName(self.file)
        for name, value in settings.items():
            getattr(writer, "Set" + name)(value)
        errors = ErrorCatcher(writer)
        return writer.Write(), errors.messages

    def read(self, file=None, grids=()):
        reader = vtkobscurance.vtkObscuranceVDBReader()
        reader.SetFileName(file or self.file)
        for grid in grids:
            reader.AddGridName(grid)
        errors = ErrorCatcher(reader)
        reader.Update()
        return reader, errors.messages

    def test_round_trip(self):
        status, errors = self.write()
        self.assertEqual((status, errors), (1, []))
        reader, errors = self.read()
        self.assertEqual(errors, [])
        out = reader.GetOutput()
        self.assertEqual(out.GetExtent(), (-2, 8, 10, 18, 3, 8))
        self.assertEqual(out.GetSpacing(), (0.5, 0.75, 2.0))
        self.assertEqual(out.GetOrigin(), (1.0, -2.0, 3.5))
        self.assertEqual(out.GetPointData().GetScalars().GetName(), "density")
        np.testing.assert_array_equal(as_numpy(out, "density"), self.density.astype(np.float32))
        np.testing.assert_array_equal(as_numpy(out, "colour"), self.colour)

    def test_background_and_tolerance(self):
        status, _ = self.write(BackgroundValue=100.0, Tolerance=60.0)
        self.assertEqual(status, 1)
        reader, errors = self.read(grids=["density"])
        self.assertEqual(errors, [])
        expected = np.where(np.abs(self.density - 100.0) <= 60.0, 100.0, self.density)
        np.testing.assert_array_equal(as_numpy(reader.GetOutput(), "density"), expected)

    def test_query_api(self):
        self.write()
        reader = vtkobscurance.vtkObscuranceVDBReader()
        reader.SetFileName(self.file)
        reader.UpdateInformation()
        grids = [(reader.GetFileGridName(i), reader.GetFileGridType(i),
                  reader.GetFileGridNumberOfComponents(i))
                 for i in range(reader.GetNumberOfFileGrids())]
        self.assertEqual(grids, [("density", "float", 1), ("colour", "vec3s", 3)])
        self.assertTrue(reader.HasFileGrid("colour"))
        self.assertTrue(vtkobscurance.vtkObscuranceVDBReader.CanReadFile(self.file))

    def test_errors_reach_python(self):
        reader, errors = self.read(file=os.path.join(self.dir.name, "missing.vdb"))
        self.assertTrue(any("no such file" in m for m in errors), errors)
        self.assertEqual(reader.GetOutput().GetNumberOfPoints(), 0)

        self.write()
        reader, errors = self.read(grids=["nothing"])
        self.assertTrue(any("no grid named 'nothing'" in m for m in errors), errors)

        with open(self.file, "rb") as f:
            data = f.read()
        truncated = os.path.join(self.dir.name, "truncated.vdb")
        with open(truncated, "wb") as f:
            f.write(data[: len(data) // 2])
        reader, errors = self.read(file=truncated)
        self.assertTrue(any("truncated or corrupt" in m for m in errors), errors)

        flipped = os.path.join(self.dir.name, "flipped.vdb")
        with open(flipped, "wb") as f:
            f.write(data[:-40] + bytes([data[-40] ^ 4]) + data[-39:])
        reader, errors = self.read(file=flipped)
        self.assertTrue(any("checksum mismatch" in m for m in errors), errors)

        status, errors = self.write(FileName="")
        self.assertEqual(status, 0)
        self.assertTrue(errors)

        writer = vtkobscurance.vtkObscuranceVDBWriter()
        writer.SetInputData(vtkPolyData())
        writer.SetFileName(self.file)
        errors = ErrorCatcher(writer)
        self.assertEqual(writer.Write(), 0)
        self.assertTrue(any("vtkImageData" in m for m in errors.messages), errors.messages)


if __name__ == "__main__":
    unittest.main(verbosity=2)
