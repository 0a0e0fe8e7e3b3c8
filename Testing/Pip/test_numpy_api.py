# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""The pip package's numpy functions: results, dtypes, and what bad input gets.

Run in a venv where the pip package is installed (Testing/Pip/run.sh):

    python test_numpy_api.py

The results are checked against the definition (Testing/Python/TestPythonPackage.py's brute
force, imported from there so that there is one), against each other (dtypes, strided views,
thread counts), and bad input must raise ValueError or TypeError with a message.
"""
import math
import os
import sys
import unittest
import warnings

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
import TestPythonPackage as reference  # noqa: E402 (the brute force of the definition)

import vtkobscurance  # noqa: E402


class TestResults(unittest.TestCase):
    def test_equals_brute_force(self):
        rng = np.random.default_rng(11)
        for shape, spacing, count, dmax, rho in [
                ((4, 5, 6), (1.0, 1.0, 1.0), 42, 4.0, "SquareRoot"),
                ((3, 6, 5), (0.6, 1.0, 1.4), 12, 3.0, "Linear"),
                ((5, 4, 4), (1.0, 1.0, 1.0), 42, 10.0, "Exponential")]:
            with self.subTest(shape=shape, rho=rho):
                density = rng.integers(0, 5, size=shape).astype(np.int16)
                got = vtkobscurance.obscurance(density, spacing=spacing, directions=count,
                                               max_distance=dmax, distance_function=rho)
                self.assertEqual(got.shape, shape)
                self.assertEqual(got.dtype, np.float32)
                expected = reference.brute_force(density.astype(np.float64), spacing, count,
                                                 dmax, reference.RHO[rho])
                np.testing.assert_allclose(got, expected, rtol=0, atol=1e-5)
                self.assertLess(got.min(), 1.0)

    def test_every_dtype_compares_in_its_own_type(self):
        rng = np.random.default_rng(3)
        base = rng.integers(0, 100, size=(9, 10, 11))
        expected = vtkobscurance.obscurance(base.astype(np.float64), directions=12)
        for dtype in (np.int8, np.uint8, np.int16, np.uint16, np.int32, np.uint32, np.int64,
                      np.uint64, np.float32, np.float64):
            with self.subTest(dtype=np.dtype(dtype).name):
                got = vtkobscurance.obscurance(base.astype(dtype), directions=12)
                np.testing.assert_array_equal(got, expected)
        # A comparison in the input's type: 0.25 and 0.75 differ as floats, not as ints.
        fractions = np.full((6, 6, 6), 0.25)
        fractions[3, 3, 3] = 0.75
        as_float = vtkobscurance.obscurance(fractions, directions=12)
        as_int = vtkobscurance.obscurance(fractions.astype(np.int32), directions=12)
        self.assertLess(as_float.min(), 1.0)
        self.assertEqual(as_int.min(), 1.0)

    def test_views_and_read_only_arrays_read_the_right_voxels(self):
        rng = np.random.default_rng(5)
        volume = rng.integers(0, 9, size=(8, 10, 12)).astype(np.float32)
        expected = vtkobscurance.obscurance(volume, directions=42)
        strided = np.zeros((8, 10, 24), np.float32)
        strided[:, :, ::2] = volume
        np.testing.assert_array_equal(
            vtkobscurance.obscurance(strided[:, :, ::2], directions=42), expected)
        fortran = np.asfortranarray(volume)
        np.testing.assert_array_equal(vtkobscurance.obscurance(fortran, directions=42), expected)
        frozen = volume.copy()
        frozen.flags.writeable = False
        np.testing.assert_array_equal(vtkobscurance.obscurance(frozen, directions=42), expected)
        components = np.stack([np.zeros_like(volume), volume], axis=-1)
        np.testing.assert_array_equal(
            vtkobscurance.obscurance(components, directions=42, component=1), expected)

    def test_threads_give_the_same_bits(self):
        volume = np.random.default_rng(8).integers(0, 30, size=(20, 21, 22)).astype(np.uint8)
        one = vtkobscurance.obscurance(volume, threads=1)
        for threads in (2, 3, 0):
            np.testing.assert_array_equal(vtkobscurance.obscurance(volume, threads=threads), one)

    def test_opacity_spectral_and_nan(self):
        volume = np.random.default_rng(9).integers(0, 50, size=(10, 10, 10)).astype(np.float32)
        nodes = [(0, 0.0), (20, 0.0), (40, 1.0)]
        opaque = vtkobscurance.obscurance(volume, density_mode="Opacity", opacity=nodes)
        self.assertLess(opaque.min(), 1.0)
        visible = vtkobscurance.obscurance(volume, density_mode="opacity", opacity=nodes,
                                           visible_voxels_only=True)
        self.assertEqual(visible.shape, opaque.shape)
        o, spectral = vtkobscurance.spectral_obscurance(
            volume, colour=lambda v: (v / 50.0, 0.5, 1.0 - v / 50.0), ambient=(1, 1, 1))
        self.assertEqual(spectral.shape, volume.shape + (3,))
        self.assertEqual(spectral.dtype, np.float32)
        np.testing.assert_array_equal(o, vtkobscurance.obscurance(volume))
        volume[2, 3, 4] = np.nan
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            result = vtkobscurance.obscurance(volume)
        self.assertTrue(any("1 NaN voxels" in str(w.message) for w in caught),
                        [str(w.message) for w in caught])
        self.assertEqual(result[2, 3, 4], 1.0)

    def test_progress_and_abort(self):
        volume = np.zeros((6, 6, 6), np.uint8)
        seen = []
        self.assertIsNotNone(vtkobscurance.obscurance(volume, directions=12,
                                                      progress=seen.append))
        self.assertEqual(len(seen), 6)  # one per direction pair
        self.assertEqual(seen[-1], 1.0)
        self.assertIsNone(vtkobscurance.obscurance(volume, directions=12,
                                                   progress=lambda f: False))

        def fails(fraction):
            raise RuntimeError("stop here")

        with self.assertRaisesRegex(RuntimeError, "stop here"):
            vtkobscurance.obscurance(volume, directions=12, progress=fails)

    def test_preview_is_the_obscurance_of_the_block_means(self):
        volume = np.random.default_rng(4).integers(0, 9, size=(9, 10, 11)).astype(np.int16)
        preview, density = vtkobscurance.obscurance_preview(
            volume, spacing=(1.0, 1.0, 2.0), shrink_factor=2, return_density=True)
        self.assertEqual(preview.shape, (5, 5, 6))  # ceil(n / 2) per axis
        blocks = np.zeros((5, 5, 6))
        for k, j, i in np.ndindex(5, 5, 6):
            blocks[k, j, i] = volume[2 * k:2 * k + 2, 2 * j:2 * j + 2, 2 * i:2 * i + 2].mean()
        np.testing.assert_allclose(density, blocks, rtol=1e-6)
        # Exact for the coarse volume: its obscurance, with dmax from the fine spacing.
        exact = vtkobscurance.obscurance(density, spacing=(2.0, 2.0, 4.0), directions=12,
                                         max_distance=64.0)
        np.testing.assert_array_equal(preview, exact)
        with self.assertRaisesRegex(ValueError, "ShrinkFactor must be 2 to 8, not 9"):
            vtkobscurance.obscurance_preview(volume, shrink_factor=9)
        with self.assertRaisesRegex(ValueError, "needs an OpacityTransferFunction"):
            vtkobscurance.obscurance_preview(volume, density_mode="Opacity")

    def test_directions(self):
        for count in vtkobscurance.DIRECTION_COUNTS:
            u = vtkobscurance.directions(count)
            self.assertEqual(u.shape, (count, 3))
            np.testing.assert_allclose(np.linalg.norm(u, axis=1), 1.0, atol=1e-12)
            np.testing.assert_array_equal(u[1::2], -u[0::2])


class TestSettings(unittest.TestCase):
    def test_the_settings_are_the_librarys(self):
        # The same names and values as the Debian build's package (TestPythonPackage.py),
        # against the definitions: 10 * 4^k + 2 directions, the four rho names, 64 x spacing.
        counts = tuple(10 * 4 ** k + 2 for k in range(5))
        self.assertEqual(vtkobscurance.DIRECTION_COUNTS, counts)
        f = vtkobscurance.vtkImageObscurance
        for count in range(3000):
            self.assertEqual(f.IsValidNumberOfDirections(count), count in counts)
        self.assertEqual([f.GetValidDirectionCount(i)
                          for i in range(f.GetNumberOfValidDirectionCounts())], list(counts))
        self.assertEqual(f.GetValidDirectionCount(5), 0)
        self.assertEqual(f.GetValidDirectionCountsAsString(), "12, 42, 162, 642 or 2562")
        self.assertEqual(vtkobscurance.DEFAULT_NUMBER_OF_DIRECTIONS, f().GetNumberOfDirections())
        self.assertEqual(vtkobscurance.DISTANCE_FUNCTIONS,
                         ("AllOrNothing", "Linear", "Exponential", "SquareRoot"))
        self.assertEqual(vtkobscurance.DISTANCE_FUNCTION_OPTION_NAMES,
                         ("all-or-nothing", "linear", "exponential", "sqrt"))
        self.assertEqual(f.GetDistanceFunctionOptionNamesAsString(),
                         "all-or-nothing, linear, exponential or sqrt")
        for number, name in enumerate(vtkobscurance.DISTANCE_FUNCTIONS):
            self.assertEqual(getattr(f, name), number)
            self.assertEqual(f.GetDistanceFunctionName(number), name)
            self.assertEqual(f.GetDistanceFunctionFromName(
                f.GetDistanceFunctionOptionName(number)), number)
            self.assertEqual(vtkobscurance.distance_function_from_name(name.upper()), number)
        self.assertEqual(f.GetDistanceFunctionFromName("Square Root"), f.SquareRoot)
        self.assertEqual(f.GetDistanceFunctionFromName("cubic"), -1)
        with self.assertRaisesRegex(ValueError, "all-or-nothing, linear, exponential, sqrt"):
            vtkobscurance.distance_function_from_name("cubic")
        self.assertEqual(f.ComputeAutomaticMaxDistance((2.0, -0.5, 1.0)), 32.0)
        self.assertEqual(f.GetObscuranceArrayName(), vtkobscurance.OBSCURANCE_ARRAY_NAME)
        self.assertEqual(f.GetSpectralObscuranceArrayName(), "SpectralObscurance")
        views = vtkobscurance.vtkViewpointSaliency
        self.assertEqual(views.GetDefaultNumberOfViewpoints(), 162)
        self.assertEqual(views().GetNumberOfViewpoints(), 162)
        # The numpy function takes the command line's names too.
        density = np.zeros((3, 3, 3), dtype=np.float32)
        np.testing.assert_array_equal(
            vtkobscurance.obscurance(density, distance_function="sqrt"),
            vtkobscurance.obscurance(density, distance_function="SquareRoot"))


class TestPhantoms(unittest.TestCase):
    def test_cube_labels_and_pieces(self):
        cube = vtkobscurance.cube_phantom(32, wall_thickness=4)
        self.assertEqual((cube.shape, cube.dtype), ((32, 32, 32), np.uint8))
        self.assertTrue(np.all(cube[:4] == 3))           # the floor, z < t
        self.assertTrue(np.all(cube[4:, :, :4] == 1))    # the left wall, x < t
        self.assertTrue(np.all(cube[4:, :4, 4:] == 2))   # the right wall, y < t
        self.assertTrue(np.all(cube[4:, 4:, 4:] == 0))
        source = vtkobscurance.vtkImageVesselTreeSource()
        source.SetSize(40)
        source.SetBackgroundNoise(5)
        source.Update()
        whole = vtkobscurance.vessel_tree(40, noise=5)
        from vtkmodules.util.numpy_support import vtk_to_numpy
        np.testing.assert_array_equal(
            vtk_to_numpy(source.GetOutput().GetPointData().GetScalars()), whole.ravel())
        self.assertGreater(source.GetNumberOfVessels(), 1)
        pieces = vtkobscurance.vtkImageVesselTreeSource()  # a piece alone: the same voxels
        pieces.SetSize(40)
        pieces.SetBackgroundNoise(5)
        pieces.UpdateExtent((3, 30, 0, 39, 10, 20))
        piece = vtk_to_numpy(pieces.GetOutput().GetPointData().GetScalars())
        np.testing.assert_array_equal(piece.reshape(11, 40, 28), whole[10:21, :, 3:31])

    def test_bad_parameters(self):
        with self.assertRaisesRegex(ValueError, "Radii must be strictly decreasing"):
            vtkobscurance.concentric_spheres(16, radii=(0.5, 0.6, 0.1))
        with self.assertRaisesRegex(ValueError, "Densities must be strictly increasing"):
            vtkobscurance.concentric_spheres(16, densities=(9, 9, 9))
        with self.assertRaisesRegex(ValueError, "size must be 16 to 2048"):
            vtkobscurance.vessel_tree(8)
        source = vtkobscurance.vtkImageConcentricSpheresSource()
        source.SetRadii(0.3, 0.6, 0.9)
        self.assertFalse(source.HasValidParameters())
        errors = []
        from vtkmodules.util.misc import calldata_type
        from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand

        @calldata_type(VTK_STRING)
        def on_error(caller, event, message):
            errors.append(message)

        source.AddObserver(vtkCommand.ErrorEvent, on_error)
        source.Update()
        self.assertTrue(any("Radii must be strictly decreasing" in m for m in errors), errors)


class TestBadInput(unittest.TestCase):
    def raises(self, error, pattern, *args, **kwargs):
        with self.assertRaisesRegex(error, pattern):
            vtkobscurance.obscurance(*args, **kwargs)

    def test_bad_arrays(self):
        self.raises(TypeError, "numpy array", [[[1.0]]])
        self.raises(ValueError, "3D", np.zeros((4, 4)))
        self.raises(ValueError, "3D", np.zeros((2, 2, 2, 2, 2)))
        self.raises(ValueError, "no voxels", np.zeros((0, 4, 4)))
        self.raises(TypeError, "unsupported dtype float16", np.zeros((3, 3, 3), np.float16))
        self.raises(TypeError, "unsupported dtype complex128", np.zeros((3, 3, 3), complex))
        self.raises(TypeError, "unsupported dtype bool", np.zeros((3, 3, 3), bool))
        self.raises(TypeError, "unsupported dtype object", np.zeros((3, 3, 3), object))
        self.raises(ValueError, "component 2 does not exist", np.zeros((3, 3, 3, 2)),
                    component=2)

    def test_bad_parameters(self):
        volume = np.zeros((4, 4, 4), np.float32)
        self.raises(ValueError, "NumberOfDirections must be 12, 42, 162, 642 or 2562, not 13",
                    volume, directions=13)
        self.raises(TypeError, "directions must be an integer", volume, directions=42.0)
        for dmax in (0.0, -1.0, math.nan, math.inf):
            self.raises(ValueError, "max_distance must be positive and finite", volume,
                        max_distance=dmax)
        for spacing in ((0, 1, 1), (1, -1, 1), (1, 1, math.nan), (1, math.inf, 1)):
            self.raises(ValueError, "spacing must be positive and finite", volume,
                        spacing=spacing)
        self.raises(ValueError, "spacing must be one number or three", volume, spacing=(1, 1))
        self.raises(ValueError, "distance_function must be", volume, distance_function="cubic")
        self.raises(ValueError, "distance_function must be", volume, distance_function=7)
        self.raises(ValueError, "density_mode must be", volume, density_mode="colour")
        self.raises(ValueError, "DensityMode is Opacity but no OpacityTransferFunction",
                    volume, density_mode="Opacity")
        self.raises(ValueError, "VisibleVoxelsOnly needs an OpacityTransferFunction", volume,
                    visible_voxels_only=True)
        self.raises(ValueError, "midpoint and sharpness must be in", volume,
                    density_mode="Opacity", opacity=[(0, 0, 1.5, 0)])
        self.raises(ValueError, "not finite", volume, density_mode="Opacity",
                    opacity=[(math.nan, 0)])
        self.raises(TypeError, "opacity must be", volume, density_mode="Opacity", opacity=3)
        self.raises(ValueError, "threads must be", volume, threads=-1)
        with self.assertRaisesRegex(ValueError, "AmbientColor must be finite"):
            vtkobscurance.spectral_obscurance(volume, colour=lambda v: (1, 1, 1),
                                              ambient=(1, math.nan, 1))
        with self.assertRaisesRegex(TypeError, "colour must be"):
            vtkobscurance.spectral_obscurance(volume, colour=5)
        with self.assertRaisesRegex(ValueError, "count must be"):
            vtkobscurance.directions(13)


if __name__ == "__main__":
    unittest.main(verbosity=2)
