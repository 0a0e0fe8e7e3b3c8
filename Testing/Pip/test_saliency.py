# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""The pip package's saliency: the numpy functions, the VTK classes, and what bad input gets.

Run in a venv where the pip package is installed (Testing/Pip/run.sh):

    python test_saliency.py

The numpy functions must give the VTK classes' bits (the same core), the voxel saliency the
definition's values (a brute force here), every dtype the same result for the same values,
and bad input a ValueError or TypeError with the message of the C++ filters.
"""
import itertools
import math
import unittest
import warnings

import numpy as np
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import vtkCamera

import vtkobscurance
from vtkobscurance.arrays import SUPPORTED_DTYPES

OPACITY = [(0.0, 0.0), (0.3, 0.1, 0.5, 0.2), (0.7, 0.8), (1.0, 1.0, 0.4, 0.9)]


def make_image(arrays, spacing=(1.0, 1.0, 1.0)):
    """vtkImageData with point arrays name -> numpy [z, y, x] or [z, y, x, c]; the first
    one the active scalars."""
    image = vtkImageData()
    first = next(iter(arrays.values()))
    image.SetDimensions(first.shape[2], first.shape[1], first.shape[0])
    image.SetSpacing(*spacing)
    for i, (name, values) in enumerate(arrays.items()):
        components = values.shape[3] if values.ndim == 4 else 1
        array = numpy_to_vtk(np.ascontiguousarray(values).reshape(-1, components), deep=True)
        array.SetName(name)
        image.GetPointData().AddArray(array)
        if i == 0:
            image.GetPointData().SetActiveScalars(name)
    return image


def piecewise(nodes):
    function = vtkPiecewiseFunction()
    for node in nodes:
        function.AddPoint(*node)
    return function


class Errors:
    """The ErrorEvent messages of an algorithm (its executive's "returned failure" kept
    apart, and off the console)."""

    def __init__(self, algorithm):
        self.messages = []
        self.executive = []
        algorithm.AddObserver(vtkCommand.ErrorEvent, self.on_error)
        algorithm.GetExecutive().AddObserver(vtkCommand.ErrorEvent, self.on_executive_error)

    @calldata_type(VTK_STRING)
    def on_error(self, caller, event, message):
        self.messages.append(message)

    @calldata_type(VTK_STRING)
    def on_executive_error(self, caller, event, message):
        self.executive.append(message)


def brute_force_saliency(o, spacing, radius, weight, normalize=True):
    """2 |g| of the definition (docs/user-guide.md, vtkImageSaliency), unscaled, borders
    replicated."""
    nz, ny, nx = o.shape
    offsets = list(itertools.product(range(-radius, radius + 1), repeat=3))
    w = {"Distance": lambda d: d, "InverseDistance": lambda d: 1.0 / d if d > 0 else 0.0,
         "Uniform": lambda d: 1.0}[weight]
    m = [0.0, 0.0, 0.0]
    for dz, dy, dx in offsets:
        r = (dx * spacing[0], dy * spacing[1], dz * spacing[2])
        for j in range(3):
            m[j] += w(math.sqrt(sum(c * c for c in r))) * r[j] * r[j]
    out = np.zeros(o.shape)
    for z, y, x in itertools.product(range(nz), range(ny), range(nx)):
        g = [0.0, 0.0, 0.0]
        for dz, dy, dx in offsets:
            r = (dx * spacing[0], dy * spacing[1], dz * spacing[2])
            value = o[min(nz - 1, max(0, z + dz)), min(ny - 1, max(0, y + dy)),
                      min(nx - 1, max(0, x + dx))]
            for j in range(3):
                g[j] += w(math.sqrt(sum(c * c for c in r))) * value * r[j]
        if normalize:
            g = [g[j] / m[j] for j in range(3)]
        out[z, y, x] = 2.0 * math.sqrt(sum(c * c for c in g))
    return out


def run_saliency(image, **parameters):
    f = vtkobscurance.vtkImageSaliency()
    f.SetInputData(image)
    for name, value in parameters.items():
        getattr(f, "Set" + name)(value)
    errors = Errors(f)
    f.Update()
    return f, errors.messages


class TestSaliency(unittest.TestCase):
    def setUp(self):
        rng = np.random.default_rng(7)
        self.obscurance = rng.random((7, 8, 9)).astype(np.float32)

    def test_equals_brute_force(self):
        for spacing, radius, weight, normalize in [
                ((1.0, 1.0, 1.0), 2, "Distance", True), ((0.5, 1.0, 2.0), 1, "Uniform", True),
                ((1.0, 0.7, 1.3), 2, "InverseDistance", False)]:
            with self.subTest(spacing=spacing, radius=radius, weight=weight):
                got = vtkobscurance.saliency(self.obscurance, spacing=spacing, radius=radius,
                                             weight_function=weight,
                                             normalize_gradient=normalize,
                                             scale_to_unit_range=False)
                self.assertEqual(got.shape, self.obscurance.shape)
                self.assertEqual(got.dtype, np.float32)
                expected = brute_force_saliency(self.obscurance.astype(np.float64), spacing,
                                                radius, weight, normalize)
                np.testing.assert_allclose(got, expected, rtol=2e-5, atol=2e-5 * expected.max())
                scaled = vtkobscurance.saliency(self.obscurance, spacing=spacing, radius=radius,
                                                weight_function=weight,
                                                normalize_gradient=normalize)
                self.assertEqual(float(scaled.max()), 1.0)
                np.testing.assert_allclose(scaled, got / got.max(), rtol=0, atol=1e-6)

    def test_numpy_function_equals_the_vtk_class(self):
        spectral = np.random.default_rng(3).random((7, 8, 9, 3)).astype(np.float32)
        for name, values, parameters in [
                ("default", self.obscurance, {}),
                ("radius 1 uniform", self.obscurance, {"NeighborhoodRadius": 1,
                                                       "WeightFunction": 2}),
                ("unscaled, unnormalised", self.obscurance, {"ScaleToUnitRange": False,
                                                             "NormalizeGradient": False}),
                ("fixed scale", self.obscurance, {"ScaleMaximum": 0.5}),
                ("spectral luminance", spectral, {})]:
            with self.subTest(name):
                image = make_image({"Obscurance": values}, (0.8, 1.0, 1.2))
                f, errors = run_saliency(image, OutputGradient=True, **parameters)
                self.assertEqual(errors, [])
                data = f.GetOutput().GetPointData()
                self.assertEqual(data.GetScalars().GetName(), "Saliency")
                mapping = {"NeighborhoodRadius": "radius", "WeightFunction": "weight_function",
                           "ScaleToUnitRange": "scale_to_unit_range",
                           "NormalizeGradient": "normalize_gradient",
                           "ScaleMaximum": "scale_maximum"}
                got, gradient = vtkobscurance.saliency(
                    values, spacing=(0.8, 1.0, 1.2), output_gradient=True,
                    **{mapping[k]: v for k, v in parameters.items()})
                np.testing.assert_array_equal(
                    got.reshape(-1).view(np.uint32),
                    vtk_to_numpy(data.GetArray("Saliency")).view(np.uint32))
                np.testing.assert_array_equal(
                    gradient.reshape(-1, 3),
                    vtk_to_numpy(data.GetArray("ObscuranceGradient")))
                field = f.GetOutput().GetFieldData().GetArray("SaliencyMaximum")
                if parameters.get("ScaleToUnitRange", True):
                    expected = parameters.get("ScaleMaximum", f.GetSaliencyMaximum())
                    self.assertEqual(field.GetValue(0), expected)
                else:
                    self.assertIsNone(field)

    def test_every_dtype_gives_the_same_saliency(self):
        base = np.random.default_rng(5).integers(0, 100, size=(6, 7, 8))
        expected = vtkobscurance.saliency(base.astype(np.float64))
        for dtype in SUPPORTED_DTYPES:
            with self.subTest(dtype=dtype.name):
                got = vtkobscurance.saliency(base.astype(dtype))
                np.testing.assert_array_equal(got, expected)
        strided = np.zeros((6, 7, 16))
        strided[:, :, ::2] = base
        np.testing.assert_array_equal(vtkobscurance.saliency(strided[:, :, ::2]), expected)

    def test_pieces_equal_the_whole(self):
        image = make_image({"Obscurance": self.obscurance})
        for parameters in ({"ScaleToUnitRange": False}, {"ScaleMaximum": 0.3}, {}):
            with self.subTest(**parameters):
                whole, _ = run_saliency(image, **parameters)
                expected = vtk_to_numpy(whole.GetOutput().GetPointData().GetArray("Saliency"))
                expected = expected.reshape(self.obscurance.shape)[2:5, 1:6, 3:8]
                f = vtkobscurance.vtkImageSaliency()
                f.SetInputData(image)
                for name, value in parameters.items():
                    getattr(f, "Set" + name)(value)
                f.UpdateExtent((3, 7, 1, 5, 2, 4))
                piece = f.GetOutput()
                self.assertEqual(list(piece.GetExtent()), [3, 7, 1, 5, 2, 4])
                got = vtk_to_numpy(piece.GetPointData().GetArray("Saliency"))
                np.testing.assert_array_equal(got.reshape(expected.shape), expected)

    def test_non_finite_voxels_warn(self):
        values = self.obscurance.copy()
        values[3, 4, 4] = np.nan
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            got = vtkobscurance.saliency(values, radius=1)
        self.assertEqual(len(caught), 1)
        self.assertIn("26 voxels have a non-finite obscurance gradient", str(caught[0].message))
        self.assertTrue(np.all(np.isfinite(got)))
        self.assertEqual(got[3, 4, 5], 0.0)

    def test_threads_and_progress(self):
        expected = vtkobscurance.saliency(self.obscurance, threads=1)
        for threads in (2, 3, 0):
            np.testing.assert_array_equal(
                vtkobscurance.saliency(self.obscurance, threads=threads), expected)
        seen = []
        self.assertIsNone(vtkobscurance.saliency(
            self.obscurance, progress=lambda f: seen.append(f) or len(seen) < 2))
        self.assertEqual(len(seen), 2)

    def test_bad_input(self):
        o = self.obscurance
        for call, error, text in [
                (lambda: vtkobscurance.saliency(o, radius=3), ValueError,
                 "NeighborhoodRadius must be 1 (3^3 voxels) or 2 (5^3 voxels), not 3"),
                (lambda: vtkobscurance.saliency(o, radius=1.5), TypeError, "radius"),
                (lambda: vtkobscurance.saliency(o, weight_function="Gauss"), ValueError,
                 "weight_function"),
                (lambda: vtkobscurance.saliency(o, spacing=(1, 0, 1)), ValueError,
                 "Input spacing must be positive and finite, got (1, 0, 1)"),
                (lambda: vtkobscurance.saliency(o, scale_maximum=-1), ValueError,
                 "ScaleMaximum must be 0 or positive"),
                (lambda: vtkobscurance.saliency(o.tolist()), TypeError, "numpy array"),
                (lambda: vtkobscurance.saliency(o.astype(np.complex64)), TypeError, "dtype"),
                (lambda: vtkobscurance.saliency(np.zeros((4, 4, 4, 2))), ValueError,
                 "2 components"),
                (lambda: vtkobscurance.saliency(np.zeros((0, 4, 4))), ValueError, "no voxels"),
                (lambda: vtkobscurance.saliency(o, threads=-1), ValueError, "threads")]:
            with self.subTest(text):
                with self.assertRaises(error) as raised:
                    call()
                self.assertIn(text, str(raised.exception))

    def test_vtk_class_errors(self):
        image = make_image({"Obscurance": self.obscurance})
        _, errors = run_saliency(image, NeighborhoodRadius=3)
        self.assertEqual(errors, ["NeighborhoodRadius must be 1 (3^3 voxels) or 2 (5^3 voxels), "
                                  "not 3"])
        plain = make_image({"density": self.obscurance})
        _, errors = run_saliency(plain)
        self.assertEqual(len(errors), 1)
        self.assertIn("No obscurance array: the input has no point array 'Obscurance'", errors[0])

    def test_api(self):
        f = vtkobscurance.vtkImageSaliency()
        self.assertEqual((f.GetNeighborhoodRadius(), f.GetWeightFunctionAsString(),
                          f.GetNormalizeGradient(), f.GetScaleToUnitRange(),
                          f.GetScaleMaximum(), f.GetOutputGradient(), f.GetPassInputArrays()),
                         (2, "Distance", True, True, 0.0, False, False))
        f.SetWeightFunction(7)
        self.assertEqual(f.GetWeightFunction(), f.Uniform)
        f.SetScaleMaximum(-2)
        self.assertEqual(f.GetScaleMaximum(), 0.0)
        m = [0.0, 0.0, 0.0]
        self.assertTrue(vtkobscurance.vtkImageSaliency.ComputeNormalization(1, 2, (1, 1, 1), m))
        self.assertEqual(m, [18.0, 18.0, 18.0])
        self.assertFalse(vtkobscurance.vtkImageSaliency.ComputeNormalization(3, 0, (1, 1, 1), m))
        self.assertIn("vtkImageSaliency", str(f))


class TestSaliencyOpacity(unittest.TestCase):
    def setUp(self):
        rng = np.random.default_rng(9)
        self.scalars = rng.integers(0, 1000, size=(6, 7, 8)).astype(np.int16)
        self.saliency = rng.random((6, 7, 8)).astype(np.float32)
        self.nodes = [(0, 0.0), (300, 0.1, 0.5, 0.2), (700, 0.8), (999, 1.0, 0.4, 0.9)]

    def expected(self, mode, threshold=0.2, gain=1.0):
        function = piecewise(self.nodes)
        alpha = np.array([np.float32(function.GetValue(float(v)))
                          for v in self.scalars.reshape(-1)])
        out = [vtkobscurance.vtkImageSaliencyOpacity.ModulateOpacity(
            float(a), float(s), mode, threshold, gain)
            for a, s in zip(alpha, self.saliency.reshape(-1))]
        return np.array(out, dtype=np.float32).reshape(self.scalars.shape)

    def test_numpy_function_equals_the_vtk_class_and_the_formula(self):
        for mode, threshold, gain in [(0, 0.2, 1.0), (1, 0.4, 2.0), (1, 0.0, 0.5)]:
            with self.subTest(mode=mode, threshold=threshold, gain=gain):
                got = vtkobscurance.saliency_opacity(self.scalars, self.saliency, self.nodes,
                                                     mode=mode, threshold=threshold, gain=gain)
                self.assertEqual(got.dtype, np.float32)
                np.testing.assert_allclose(got, self.expected(mode, threshold, gain),
                                           rtol=0, atol=1e-7)
                f = vtkobscurance.vtkImageSaliencyOpacity()
                f.SetInputData(make_image({"density": self.scalars}))
                f.SetSaliencyInputData(make_image({"Saliency": self.saliency}))
                f.SetOpacityTransferFunction(piecewise(self.nodes))
                f.SetMode(mode)
                f.SetThreshold(threshold)
                f.SetGain(gain)
                errors = Errors(f)
                f.Update()
                self.assertEqual(errors.messages, [])
                data = f.GetOutput().GetPointData()
                self.assertEqual(data.GetScalars().GetName(), "ModulatedOpacity")
                self.assertIsNotNone(data.GetArray("density"))
                np.testing.assert_array_equal(
                    vtk_to_numpy(data.GetArray("ModulatedOpacity")), got.reshape(-1))

    def test_saliency_on_the_volume_and_editing_the_function(self):
        image = make_image({"density": self.scalars, "Saliency": self.saliency})
        function = piecewise(self.nodes)
        f = vtkobscurance.vtkImageSaliencyOpacity()
        f.SetInputData(image)
        f.SetOpacityTransferFunction(function)
        f.Update()
        first = vtk_to_numpy(f.GetOutput().GetPointData().GetArray("ModulatedOpacity")).copy()
        np.testing.assert_allclose(first, self.expected(0).reshape(-1), rtol=0, atol=1e-7)
        function.AddPoint(500, 1.0)
        f.Update()
        second = vtk_to_numpy(f.GetOutput().GetPointData().GetArray("ModulatedOpacity"))
        self.assertFalse(np.array_equal(first, second))

    def test_bad_input(self):
        for call, error, text in [
                (lambda: vtkobscurance.saliency_opacity(self.scalars, self.saliency, None),
                 ValueError, "No OpacityTransferFunction: there is no opacity to modulate"),
                (lambda: vtkobscurance.saliency_opacity(self.scalars, self.saliency[1:],
                                                        self.nodes), ValueError, "differs"),
                (lambda: vtkobscurance.saliency_opacity(self.scalars, self.saliency,
                                                        self.nodes, mode="Add"),
                 ValueError, "mode"),
                (lambda: vtkobscurance.saliency_opacity(self.scalars, self.saliency,
                                                        self.nodes, component=1),
                 ValueError, "component 1 does not exist"),
                (lambda: vtkobscurance.saliency_opacity(self.scalars, self.saliency,
                                                        [(0, 0.5, 2.0, 0.0)]),
                 ValueError, "midpoint")]:
            with self.subTest(text):
                with self.assertRaises(error) as raised:
                    call()
                self.assertIn(text, str(raised.exception))
        f = vtkobscurance.vtkImageSaliencyOpacity()
        f.SetInputData(make_image({"density": self.scalars}))
        errors = Errors(f)
        f.Update()
        self.assertEqual(errors.messages,
                         ["No OpacityTransferFunction: there is no opacity to modulate"])
        f.SetOpacityTransferFunction(piecewise(self.nodes))
        f.Update()
        self.assertEqual(errors.messages[-1], "No saliency array 'Saliency' (connect "
                         "vtkImageSaliency's output with SetSaliencyInputConnection)")


class TestViewpointSaliency(unittest.TestCase):
    def setUp(self):
        rng = np.random.default_rng(4)
        self.scalars = rng.random((9, 10, 11)).astype(np.float32)
        self.saliency = vtkobscurance.saliency(self.scalars)

    def test_numpy_function_equals_the_vtk_class(self):
        for count, threshold, spacing in [(12, 0.0, (1.0, 1.0, 1.0)),
                                          (42, 0.3, (0.6, 1.0, 1.5))]:
            with self.subTest(count=count):
                got = vtkobscurance.viewpoint_saliency(
                    self.scalars, self.saliency, OPACITY, spacing=spacing, viewpoints=count,
                    area_opacity_threshold=threshold)
                self.assertEqual(got["ViewpointDirection"].shape, (count, 3))
                np.testing.assert_array_equal(got["ViewpointDirection"],
                                              vtkobscurance.directions(count))
                views = vtkobscurance.vtkViewpointSaliency()
                views.SetInputData(make_image({"density": self.scalars}, spacing))
                views.SetSaliencyInputData(make_image({"Saliency": self.saliency}, spacing))
                views.SetOpacityTransferFunction(piecewise(OPACITY))
                views.SetNumberOfViewpoints(count)
                views.SetAreaOpacityThreshold(threshold)
                errors = Errors(views)
                views.Update()
                self.assertEqual(errors.messages, [])
                table = views.GetOutput()
                self.assertEqual(table.GetNumberOfRows(), count)
                for name in ("ViewpointDirection", "Saliency", "VoxelSaliency",
                             "ProjectedArea", "SaliencyPerUnitArea"):
                    np.testing.assert_array_equal(
                        vtk_to_numpy(table.GetColumnByName(name)), got[name])
                for name in ("MostSalientView", "LeastSalientView",
                             "MostSalientPerUnitAreaView"):
                    self.assertEqual(getattr(views, "Get" + name)(), got[name])
                    self.assertEqual(table.GetFieldData().GetArray(name).GetValue(0), got[name])
                best = got["MostSalientView"]
                self.assertEqual(best, int(np.argmax(got["Saliency"])))
                self.assertEqual(got["LeastSalientView"], int(np.argmin(got["Saliency"])))
                camera = vtkCamera()
                self.assertTrue(views.PlaceCamera(camera, best))
                self.assertTrue(camera.GetParallelProjection())
                np.testing.assert_array_equal(
                    vtk_to_numpy(table.GetColumnByName("CameraPosition"))[best],
                    camera.GetPosition())
                u = [0.0, 0.0, 0.0]
                self.assertTrue(views.GetViewpointDirection(best, u))
                offset = np.subtract(camera.GetPosition(), camera.GetFocalPoint())
                np.testing.assert_allclose(offset / np.linalg.norm(offset), u, atol=1e-12)
                self.assertFalse(views.PlaceCamera(camera, count))

    def test_dtypes_and_threads(self):
        values = np.random.default_rng(1).integers(0, 255, size=(8, 9, 10))
        expected = vtkobscurance.viewpoint_saliency(
            values.astype(np.float64), self.saliency[:8, :9, :10].copy(),
            [(0, 0.0), (255, 1.0)], viewpoints=12, threads=1)
        for dtype in (np.uint8, np.int16, np.int32, np.float32):
            for threads in (1, 3):
                got = vtkobscurance.viewpoint_saliency(
                    values.astype(dtype), self.saliency[:8, :9, :10].copy(),
                    [(0, 0.0), (255, 1.0)], viewpoints=12, threads=threads)
                np.testing.assert_array_equal(got["Saliency"], expected["Saliency"])

    def test_bad_input(self):
        for call, text in [
                (lambda: vtkobscurance.viewpoint_saliency(self.scalars, self.saliency, OPACITY,
                                                          viewpoints=13),
                 "NumberOfViewpoints must be 12, 42, 162, 642 or 2562, not 13"),
                (lambda: vtkobscurance.viewpoint_saliency(self.scalars, self.saliency, None),
                 "No OpacityTransferFunction: visibility needs the rendering's opacity"),
                (lambda: vtkobscurance.viewpoint_saliency(self.scalars, self.saliency, OPACITY,
                                                          spacing=(1, -1, 1)),
                 "Volume spacing must be positive and finite, got (1, -1, 1)")]:
            with self.subTest(text):
                with self.assertRaises(ValueError) as raised:
                    call()
                self.assertEqual(str(raised.exception), text)
        views = vtkobscurance.vtkViewpointSaliency()
        views.SetInputData(make_image({"density": self.scalars, "Saliency": self.saliency}))
        errors = Errors(views)
        views.Update()
        self.assertEqual(errors.messages,
                         ["No OpacityTransferFunction: visibility needs the rendering's opacity"])
        self.assertEqual(views.GetMostSalientView(), -1)
        views.SetOpacityTransferFunction(piecewise(OPACITY))
        views.SetNumberOfViewpoints(13)
        views.Update()
        self.assertEqual(errors.messages[-1],
                         "NumberOfViewpoints must be 12, 42, 162, 642 or 2562, not 13")

    def test_abort(self):
        seen = []
        self.assertIsNone(vtkobscurance.viewpoint_saliency(
            self.scalars, self.saliency, OPACITY, progress=lambda f: seen.append(f) or False))
        self.assertEqual(seen, [0.1])


if __name__ == "__main__":
    unittest.main()
