# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""The vtkobscurance Python package: import, re-exports, every class, known values.

Run by ctest with PYTHONPATH=<build>/<OBSCURANCE_PYTHON_DESTINATION>:

    python3 TestPythonPackage.py --version X.Y.Z --readme README.md

and, unchanged, against the pip package (a venv with pip's vtk, Testing/Pip/run.sh):

    python TestPythonPackage.py --front-end pip --version X.Y.Z --readme README.md

where the tests of what the pip package does not have yet are skipped with the reason.

Classes are discovered from the package's compiled modules (vtkObscurance*), so classes and
modules added later are covered without editing this file: every class is instantiated and
printed, every source with SetSize runs at a small size, every one-input image filter runs
on a small image.  A class that cannot run with its defaults goes in NEEDS_SETUP, with why.
"""
import argparse
import importlib
import math
import os
import pkgutil
import re
import sys
import unittest

import numpy as np
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand, vtkDoubleArray, vtkObjectBase
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm, vtkImageAlgorithm

import vtkobscurance

# Classes that cannot run with their default parameters: name -> reason.
NEEDS_SETUP = {
    "vtkImageSaliencyOpacity": "needs an OpacityTransferFunction (tested in C++)",
}

ARGS = None  # command line (--version, --readme, --front-end), set in main

# What the pip package has: its classes are Python (VTKPythonAlgorithmBase), not modules.
PIP_CLASSES = ("vtkImageObscurance", "vtkImageObscurancePreview", "vtkImageCubePhantomSource",
               "vtkImageConcentricSpheresSource", "vtkImageVesselTreeSource", "vtkImageSaliency",
               "vtkImageSaliencyOpacity", "vtkViewpointSaliency")


def pip_front_end():
    return ARGS.front_end == "pip"


class ErrorCatcher:
    """Collects the ErrorEvent messages of an algorithm and of its executive."""

    def __init__(self, algorithm):
        self.messages = []
        algorithm.AddObserver(vtkCommand.ErrorEvent, self.on_error)
        algorithm.GetExecutive().AddObserver(vtkCommand.ErrorEvent, self.on_error)

    @calldata_type(VTK_STRING)
    def on_error(self, caller, event, message):
        self.messages.append(message)


def our_modules():
    """The package's compiled modules (vtkObscuranceFilters, vtkObscuranceRendering, ...)."""
    names = [m.name for m in pkgutil.iter_modules(vtkobscurance.__path__)
             if m.name.startswith("vtkObscurance")]
    return [importlib.import_module("vtkobscurance." + name) for name in sorted(names)]


def our_classes():
    """name -> class, for every VTK class of every compiled module (of the pip package)."""
    if pip_front_end():
        return {name: getattr(vtkobscurance, name) for name in PIP_CLASSES}
    classes = {}
    for module in our_modules():
        for name in dir(module):
            value = getattr(module, name)
            if name.startswith("vtk") and isinstance(value, type):
                classes[name] = value
    return classes


def make_image(array, spacing=(1.0, 1.0, 1.0)):
    """vtkImageData from a numpy array indexed [z, y, x] (VTK's x-fastest layout)."""
    image = vtkImageData()
    image.SetDimensions(array.shape[2], array.shape[1], array.shape[0])
    image.SetSpacing(*spacing)
    scalars = numpy_to_vtk(np.ascontiguousarray(array).ravel(), deep=True)
    scalars.SetName("density")
    image.GetPointData().SetScalars(scalars)
    return image


def run_obscurance(image, **parameters):
    """Runs vtkImageObscurance; returns (obscurance as numpy [z, y, x], error messages)."""
    f = vtkobscurance.vtkImageObscurance()
    f.SetInputData(image)
    for name, value in parameters.items():
        getattr(f, "Set" + name)(value)
    errors = ErrorCatcher(f)
    f.Update()
    array = f.GetOutput().GetPointData().GetArray("Obscurance")
    dims = image.GetDimensions()
    values = None if array is None else vtk_to_numpy(array).reshape(dims[2], dims[1], dims[0])
    return values, errors.messages


def production_directions(count):
    """vtkImageObscurance.GetDirections, the directions the filter uses."""
    array = vtkDoubleArray()
    assert vtkobscurance.vtkImageObscurance.GetDirections(count, array)
    return [array.GetTuple3(i) for i in range(array.GetNumberOfTuples())]


def directions(count):
    """The icosphere's vertices built here from their definition, independently of the
    production code (as Testing/Reference/ObscuranceReference.cxx does in C++): the 12
    vertices (0, +-1, +-phi) and their cyclic permutations, normalised; the 20 faces of
    mutually neighbouring vertices; each face split into 4 at its normalised edge
    midpoints, once per level (12, 42, 162, 642, 2562 vertices)."""
    counts = [12]
    while len(counts) < 5:
        counts.append(4 * counts[-1] - 6)
    if count not in counts:
        raise ValueError("%d is not an icosphere vertex count" % count)

    def normalised(v):
        n = math.sqrt(sum(c * c for c in v))
        return tuple(c / n for c in v)

    phi = (1.0 + math.sqrt(5.0)) / 2.0
    vertices = []
    for s1 in (-1, 1):
        for s2 in (-1, 1):
            vertices += [normalised((0.0, s1, phi * s2)), normalised((s1, phi * s2, 0.0)),
                         normalised((phi * s2, 0.0, s1))]

    def dot(a, b):
        return sum(x * y for x, y in zip(a, b))

    neighbour = max(dot(vertices[0], v) for v in vertices[1:])
    near = lambda a, b: abs(dot(a, b) - neighbour) < 1e-9
    faces = [(a, b, c) for ia, a in enumerate(vertices) for ib, b in enumerate(vertices)
             for ic, c in enumerate(vertices)
             if ia < ib < ic and near(a, b) and near(b, c) and near(a, c)]
    assert len(faces) == 20
    mid = lambda a, b: normalised([x + y for x, y in zip(a, b)])
    for _ in range(counts.index(count)):
        refined = []
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            refined += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = refined
    unique = {}
    for face in faces:
        for v in face:
            unique.setdefault(tuple(round(c * 1e9) for c in v), v)
    assert len(unique) == count
    return list(unique.values())


def brute_force(density, spacing, count, dmax, rho):
    """The definition (docs/obscurance.md), voxel by voxel (small arrays only)."""
    nz, ny, nx = density.shape
    size = (nx, ny, nz)
    result = np.zeros(density.shape)
    us = directions(count)
    for i in np.ndindex(nx, ny, nz):
        total = 0.0
        for u in us:
            v = [u[j] / spacing[j] for j in range(3)]
            m = 0
            for j in (1, 2):
                if abs(v[j]) > abs(v[m]):
                    m = j
            sign = 1 if v[m] > 0 else -1
            slope = [v[j] / v[m] for j in range(3)]
            key = [i[j] - math.floor(i[m] * slope[j] + 0.5) for j in range(3)]
            contribution = 1.0
            k = 1
            while True:
                q = [0, 0, 0]
                q[m] = i[m] + sign * k
                for j in range(3):
                    if j != m:
                        q[j] = key[j] + math.floor(q[m] * slope[j] + 0.5)
                if not all(0 <= q[j] < size[j] for j in range(3)):
                    break
                if density[q[2], q[1], q[0]] > density[i[2], i[1], i[0]]:
                    d = math.sqrt(sum((spacing[j] * (q[j] - i[j])) ** 2 for j in range(3)))
                    if d <= dmax:
                        contribution = rho(d / dmax)
                    break
                k += 1
            total += contribution
        result[i[2], i[1], i[0]] = total / len(us)
    return result


RHO = {
    "AllOrNothing": lambda t: 0.0,
    "Linear": lambda t: t,
    "Exponential": lambda t: 1.0 - math.exp(-t),
    "SquareRoot": math.sqrt,
}


class TestPackage(unittest.TestCase):
    def test_version(self):
        self.assertEqual(vtkobscurance.__version__, ARGS.version)

    def test_imported_from_pythonpath(self):
        if pip_front_end():
            # Installed from the wheel into the venv, not read from the source tree.
            where = os.path.realpath(vtkobscurance.__file__)
            self.assertTrue(where.startswith(os.path.realpath(sys.prefix) + os.sep), where)
            self.assertIn("site-packages", where)
            return
        # Not some other installed copy (e.g. under /usr/local).
        entries = os.environ.get("PYTHONPATH", "").split(os.pathsep)
        paths = [os.path.realpath(p) for p in entries if p]
        where = os.path.realpath(vtkobscurance.__file__)
        self.assertTrue(any(where.startswith(p + os.sep) for p in paths), where)

    def test_every_class_is_reexported(self):
        classes = our_classes()
        self.assertIn("vtkImageObscurance", classes)
        for name, cls in classes.items():
            with self.subTest(name):
                self.assertIs(getattr(vtkobscurance, name, None), cls)

    def test_every_class_instantiates_and_prints(self):
        for name, cls in our_classes().items():
            if not issubclass(cls, vtkObjectBase):
                continue
            with self.subTest(name):
                try:
                    instance = cls()
                except TypeError:  # abstract class
                    continue
                self.assertIn(name, str(instance))  # PrintSelf

    def test_sources_run_at_a_small_size(self):
        ran = []
        for name, cls in our_classes().items():
            if name in NEEDS_SETUP or not issubclass(cls, vtkAlgorithm):
                continue
            if not hasattr(cls, "SetSize"):
                continue
            with self.subTest(name):
                source = cls()
                if source.GetNumberOfInputPorts() != 0:
                    continue
                source.SetSize(16)
                errors = ErrorCatcher(source)
                source.Update()
                self.assertEqual(errors.messages, [])
                output = source.GetOutputDataObject(0)
                self.assertGreater(output.GetNumberOfPoints(), 0)
                self.assertIsNotNone(output.GetPointData().GetScalars())
                ran.append(name)
        print("sources run:", ", ".join(ran) or "none")
        self.assertIn("vtkImageCubePhantomSource", ran)

    def test_image_filters_run_on_a_small_image(self):
        rng = np.random.default_rng(1)
        image = make_image(rng.integers(0, 8, size=(10, 11, 12)).astype(np.uint8))
        # Filters downstream of vtkImageObscurance (vtkImageSaliency) read its array.
        obscurance = numpy_to_vtk(rng.random(image.GetNumberOfPoints()).astype(np.float32),
                                  deep=True)
        obscurance.SetName("Obscurance")
        image.GetPointData().AddArray(obscurance)
        ran = []
        for name, cls in our_classes().items():
            image_filter = issubclass(cls, vtkImageAlgorithm) or pip_front_end()
            if not image_filter or name in NEEDS_SETUP:
                continue
            with self.subTest(name):
                f = cls()
                if f.GetNumberOfInputPorts() != 1:
                    continue
                f.SetInputData(image)
                errors = ErrorCatcher(f)
                f.Update()
                self.assertEqual(errors.messages, [])
                expected = image.GetNumberOfPoints()
                if name == "vtkImageObscurancePreview":
                    # Approximate, on the coarse grid: ceil(n / 2) points per axis.
                    expected = int(np.prod([(n + 1) // 2 for n in image.GetDimensions()]))
                self.assertEqual(f.GetOutputDataObject(0).GetNumberOfPoints(), expected)
                ran.append(name)
        print("filters run:", ", ".join(ran) or "none")
        self.assertIn("vtkImageObscurance", ran)


class TestSaliency(unittest.TestCase):
    def test_obscurance_saliency_and_views(self):
        # The paper's chain: obscurance -> saliency (scaled to [0, 1]) -> salient views.
        from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
        cube = vtkobscurance.vtkImageCubePhantomSource()
        cube.SetSize(24)
        obscurance = vtkobscurance.vtkImageObscurance()
        obscurance.SetInputConnection(cube.GetOutputPort())
        obscurance.SetNumberOfDirections(12)
        obscurance.SetMaxDistance(8.0)
        saliency = vtkobscurance.vtkImageSaliency()
        saliency.SetInputConnection(obscurance.GetOutputPort())
        errors = ErrorCatcher(saliency)
        saliency.Update()
        self.assertEqual(errors.messages, [])
        values = vtk_to_numpy(saliency.GetOutput().GetPointData().GetArray("Saliency"))
        self.assertTrue(np.all(np.isfinite(values)))
        self.assertAlmostEqual(float(values.max()), 1.0, places=6)
        self.assertGreaterEqual(float(values.min()), 0.0)

        opacity = vtkPiecewiseFunction()
        opacity.AddPoint(0, 0.0)
        opacity.AddPoint(1, 1.0)
        views = vtkobscurance.vtkViewpointSaliency()
        views.SetInputConnection(cube.GetOutputPort())
        views.SetSaliencyInputConnection(saliency.GetOutputPort())
        views.SetOpacityTransferFunction(opacity)
        views.SetNumberOfViewpoints(12)
        views.Update()
        table = views.GetOutput()
        self.assertEqual(table.GetNumberOfRows(), 12)
        best = views.GetMostSalientView()
        worst = views.GetLeastSalientView()
        self.assertNotEqual(best, worst)
        column = table.GetColumnByName("Saliency")
        self.assertGreaterEqual(column.GetValue(best), column.GetValue(worst))


class TestImageObscurance(unittest.TestCase):
    def test_constant_volume_is_unoccluded(self):
        image = make_image(np.full((6, 7, 8), 3.0, dtype=np.float32))
        for function in range(4):
            with self.subTest(function=function):
                values, errors = run_obscurance(image, DistanceFunction=function)
                self.assertEqual(errors, [])
                np.testing.assert_array_equal(values, 1.0)

    def test_equals_brute_force(self):
        rng = np.random.default_rng(7)
        cases = [
            # 1-D-ish: a row of voxels, then a thin slab, then a small block.
            ((1, 1, 14), (1.0, 1.0, 1.0), 42, 5.0, "SquareRoot"),
            ((1, 3, 9), (0.7, 1.0, 1.3), 42, 4.0, "Linear"),
            ((4, 5, 6), (1.0, 1.0, 1.0), 12, 3.0, "Exponential"),
            ((4, 5, 6), (1.0, 0.8, 1.5), 42, 10.0, "AllOrNothing"),
        ]
        for shape, spacing, count, dmax, rho in cases:
            with self.subTest(shape=shape, spacing=spacing, count=count, rho=rho):
                density = rng.integers(0, 4, size=shape).astype(np.float32)
                values, errors = run_obscurance(
                    make_image(density, spacing), NumberOfDirections=count, MaxDistance=dmax,
                    DistanceFunction=list(RHO).index(rho))
                self.assertEqual(errors, [])
                expected = brute_force(density, spacing, count, dmax, RHO[rho])
                np.testing.assert_allclose(values, expected, rtol=0, atol=1e-5)
                self.assertLess(values.min(), 1.0)  # the case does test occlusion

    def test_directions_equal_the_definition(self):
        # The brute force's own icosphere against GetDirections: the same set of unit vectors.
        for count in (12, 42, 162, 642):
            with self.subTest(count=count):
                ours = np.array(directions(count))
                theirs = np.array(production_directions(count))
                self.assertEqual(theirs.shape, (count, 3))
                # Each production direction is one of ours, each of ours matched once.
                nearest = np.argmin(((theirs[:, None, :] - ours[None, :, :]) ** 2).sum(-1), 1)
                self.assertEqual(len(set(nearest.tolist())), count)
                np.testing.assert_allclose(theirs, ours[nearest], rtol=0, atol=1e-12)

    def test_bad_number_of_directions_reports_an_error(self):
        values, errors = run_obscurance(make_image(np.zeros((3, 3, 3), dtype=np.float32)),
                                        NumberOfDirections=13)
        self.assertTrue(any("NumberOfDirections" in m for m in errors), errors)

    def test_shared_settings_are_the_librarys(self):
        # The names scripts use (the pip package's, too) against the definitions: 10 * 4^k + 2
        # directions, the rho names parsed back by the library, 64 x the smallest spacing.
        self.assertEqual(vtkobscurance.DIRECTION_COUNTS, tuple(10 * 4 ** k + 2 for k in range(5)))
        f = vtkobscurance.vtkImageObscurance
        for count in range(0, 3000):
            self.assertEqual(f.IsValidNumberOfDirections(count),
                             count in vtkobscurance.DIRECTION_COUNTS)
        self.assertEqual(vtkobscurance.DEFAULT_NUMBER_OF_DIRECTIONS,
                         f().GetNumberOfDirections())
        self.assertEqual(vtkobscurance.DISTANCE_FUNCTIONS,
                         ("AllOrNothing", "Linear", "Exponential", "SquareRoot"))
        for number, (name, option) in enumerate(zip(
                vtkobscurance.DISTANCE_FUNCTIONS, vtkobscurance.DISTANCE_FUNCTION_OPTION_NAMES)):
            self.assertEqual(getattr(f, name), number)
            self.assertEqual(vtkobscurance.distance_function_from_name(name), number)
            self.assertEqual(vtkobscurance.distance_function_from_name(option), number)
        self.assertEqual(vtkobscurance.distance_function_from_name("Square Root"), f.SquareRoot)
        with self.assertRaisesRegex(ValueError, "all-or-nothing, linear, exponential, sqrt"):
            vtkobscurance.distance_function_from_name("cubic")
        self.assertEqual(f.ComputeAutomaticMaxDistance((2.0, -0.5, 1.0)), 32.0)
        image = make_image(np.zeros((3, 3, 3), dtype=np.float32))
        obscurance = f()
        obscurance.SetInputData(image)
        obscurance.Update()
        self.assertIsNotNone(obscurance.GetOutput().GetPointData().GetArray(
            vtkobscurance.OBSCURANCE_ARRAY_NAME))
        saliency = vtkobscurance.vtkImageSaliency()
        saliency.SetInputConnection(obscurance.GetOutputPort())
        saliency.Update()
        self.assertEqual(vtkobscurance.SALIENCY_ARRAY_NAME, "Saliency")
        self.assertEqual(vtkobscurance.vtkViewpointSaliency.GetDefaultNumberOfViewpoints(), 162)
        self.assertEqual(vtkobscurance.vtkViewpointSaliency().GetNumberOfViewpoints(), 162)
        self.assertIsNotNone(saliency.GetOutput().GetPointData().GetArray(
            vtkobscurance.vtkImageSaliency.GetSaliencyArrayName()))

    def test_readme_example(self):
        # The README's Python example, run as written.
        with open(ARGS.readme, encoding="utf-8") as readme:
            blocks = re.findall(r"```python\n(.*?)```", readme.read(), re.S)
        self.assertTrue(blocks, "no ```python block in README.md")
        namespace = {}
        exec(compile(blocks[0], "README.md (Python example)", "exec"), namespace)
        self.assertEqual(namespace["o"][8, 8, 8], 1.0)
        self.assertLess(namespace["o"][8, 8, 3], 1.0)


def main():
    global ARGS
    parser = argparse.ArgumentParser()
    parser.add_argument("--version", required=True, help="the expected __version__")
    parser.add_argument("--readme", required=True, help="README.md, for its Python example")
    parser.add_argument("--front-end", choices=("vtk", "pip"), default="vtk",
                        help="vtk: the C++ modules' package (default); pip: the pip package")
    ARGS, rest = parser.parse_known_args()
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)


if __name__ == "__main__":
    main()
