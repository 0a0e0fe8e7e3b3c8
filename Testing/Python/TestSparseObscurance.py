# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""vtkSparseImageObscurance from Python: equals vtkImageObscurance on the active voxels,
CopyToImage gives a dense crop, WriteVDB and bad input report through ErrorEvent.

Run by ctest with PYTHONPATH=<build>/<OBSCURANCE_PYTHON_DESTINATION>:

    python3 TestSparseObscurance.py --output-dir DIR
"""
import argparse
import math
import os
import sys
import unittest

import numpy as np
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand
from vtkmodules.vtkCommonDataModel import vtkImageData

import vtkobscurance

ARGS = None


class ErrorCatcher:
    """Collects the ErrorEvent messages of an object."""

    def __init__(self, obj):
        self.messages = []
        obj.AddObserver(vtkCommand.ErrorEvent, self.on_error)

    @calldata_type(VTK_STRING)
    def on_error(self, caller, event, message):
        self.messages.append(message)


def sparse_volume(seed, shape, fill):
    rng = np.random.default_rng(seed)
    values = rng.integers(1, 5, size=shape).astype(np.uint8)
    values[rng.random(shape) >= fill] = 0
    image = vtkImageData()
    image.SetDimensions(shape[2], shape[1], shape[0])  # numpy is [z, y, x]
    image.SetSpacing(1.0, 1.5, 2.0)
    image.GetPointData().SetScalars(numpy_to_vtk(values.ravel(), deep=True))
    return image, values


class TestSparseObscurance(unittest.TestCase):
    def setUp(self):
        self.image, self.values = sparse_volume(4, (9, 10, 11), 0.3)
        self.sparse = vtkobscurance.vtkSparseImageObscurance()
        self.sparse.SetInputData(self.image)
        self.sparse.SetMaxDistance(6.0)
        self.sparse.SetThreshold(1.5)
        self.errors = ErrorCatcher(self.sparse)

    def test_equals_dense_on_active_voxels(self):
        self.sparse.Update()
        self.assertEqual(self.errors.messages, [])
        dense = vtkobscurance.vtkImageObscurance()
        dense.SetInputData(self.image)
        dense.SetMaxDistance(6.0)
        dense.Update()
        expected = vtk_to_numpy(dense.GetOutput().GetPointData().GetArray("Obscurance"))
        expected = expected.reshape(self.values.shape)
        out = self.sparse.GetOutput()
        ijk = vtk_to_numpy(out.GetPointData().GetArray("VoxelIndex"))
        got = vtk_to_numpy(out.GetPointData().GetArray("Obscurance"))
        self.assertEqual(len(got), int((self.values > 1.5).sum()))
        self.assertEqual(self.sparse.GetNumberOfActiveVoxels(), len(got))
        self.assertTrue(np.all(self.values[ijk[:, 2], ijk[:, 1], ijk[:, 0]] > 1.5))
        np.testing.assert_allclose(got, expected[ijk[:, 2], ijk[:, 1], ijk[:, 0]], atol=1e-6)

    def test_copy_to_image(self):
        self.sparse.SetInactiveValue(-1.0)
        self.sparse.Update()
        crop = vtkImageData()
        crop.SetExtent(2, 6, 1, 8, 0, 4)
        self.assertTrue(self.sparse.CopyToImage(crop))
        dense = vtk_to_numpy(crop.GetPointData().GetScalars()).reshape(5, 8, 5)
        active = self.values[0:5, 1:9, 2:7] > 1.5
        self.assertTrue(np.all(dense[~active] == -1.0))
        self.assertTrue(np.all((dense[active] >= 0.0) & (dense[active] <= 1.0)))
        self.assertEqual(crop.GetSpacing(), (1.0, 1.5, 2.0))

    def test_write_vdb(self):
        self.sparse.Update()
        path = os.path.join(ARGS.output_dir, "TestSparseObscurance.vdb")
        written = self.sparse.WriteVDB(path)
        self.assertEqual(written, self.sparse.HasVDBSupport())
        if written:
            self.assertGreater(os.path.getsize(path), 0)
            os.remove(path)
        else:
            self.assertEqual(len(self.errors.messages), 1)

    def test_nan_threshold_is_an_error(self):
        self.sparse.SetThreshold(math.nan)
        self.sparse.Update()
        self.assertEqual(len(self.errors.messages), 1)
        self.assertIn("Threshold", self.errors.messages[0])
        self.assertEqual(self.sparse.GetOutput().GetNumberOfPoints(), 0)


def main():
    global ARGS
    parser = argparse.ArgumentParser()
    parser.add_argument("--output-dir", required=True, help="where WriteVDB may write")
    ARGS, rest = parser.parse_known_args()
    os.makedirs(ARGS.output_dir, exist_ok=True)
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)


if __name__ == "__main__":
    main()
