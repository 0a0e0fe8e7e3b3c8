# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""The Obscurance plugin in ParaView 5.11, run by pvbatch under Xvfb (ctest label paraview).

    pvbatch --force-offscreen-rendering TestObscurancePlugin.py \
        --plugin Obscurance.so --references DIR --output DIR [-k PATTERN]

--references holds the library's results computed outside ParaView with the VTK 9.1 build
(make_references.py); each filter of the plugin must reproduce them exactly.  The rendering
tests compare ParaView's plain volume rendering with the Obscurance Volume of the same view,
and write the screenshots of docs/paraview.md into --output.
"""
import argparse
import json
import os
import sys
import unittest

import numpy as np
from paraview import servermanager, simple
from paraview.vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGReader

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_references as ref  # noqa: E402 (the scene definitions, shared)

ARGS = None
SIZE = [256, 256]
HELPERS = None  # the plugin's Python module, once loaded


def load_plugin():
    """Loads the plugin once per process (a second load of the same file is an error)."""
    global HELPERS
    if HELPERS is None:
        simple.LoadPlugin(ARGS.plugin, remote=False)  # adds the proxies to paraview.simple
        import obscurance_paraview  # shipped by the plugin (PYTHON_MODULES)
        HELPERS = obscurance_paraview
    return HELPERS


def delete_everything():
    """What a test made, so that the next one starts from an empty pipeline."""
    for view in list(simple.GetViews()):
        simple.Delete(view)
    for source in list(simple.GetSources().values()):
        simple.Delete(source)


def point_array(proxy_or_data, name):
    data = proxy_or_data
    if not hasattr(data, "GetPointData"):
        proxy_or_data.UpdatePipeline()
        data = servermanager.Fetch(proxy_or_data)
    array = data.GetPointData().GetArray(name)
    if array is None:
        raise AssertionError("no point array %r" % name)
    return vtk_to_numpy(array).astype(np.float64)


def reference(name):
    reader = simple.XMLImageDataReader(FileName=[os.path.join(ARGS.references, name)])
    reader.UpdatePipeline()
    return servermanager.Fetch(reader)


def vessels():
    """The references' input, read back (the exact voxels of the library's phantom)."""
    reader = simple.XMLImageDataReader(FileName=[os.path.join(ARGS.references, "vessels.vti")])
    reader.PointArrayStatus = ["scalars"]
    reader.UpdatePipeline()
    return reader


def set_points(function, points):
    function.Points = [v for x, y in points for v in (x, y, 0.5, 0.0)]


def obscurance_of(source, scene):
    parameters = dict(ref.SCENES[scene])
    obscurance = simple.Obscurance(Input=source)
    obscurance.DensityArray = ["POINTS", "scalars"]
    obscurance.AutomaticMaxDistance = 0
    opacity_points = parameters.pop("opacity", None)
    color_points = parameters.pop("color", None)
    if opacity_points:
        opacity = simple.GetOpacityTransferFunction("scalars")
        set_points(opacity, opacity_points)
        obscurance.OpacityFunction = opacity
    if color_points:
        lut = simple.GetColorTransferFunction("scalars")
        lut.AutomaticRescaleRangeMode = "Never"
        lut.ColorSpace = "RGB"
        lut.Discretize = 0
        lut.RGBPoints = [v for point in color_points for v in point]
        obscurance.ColorFunction = lut
    for name, value in parameters.items():  # the library's names are the properties'
        obscurance.GetProperty(name).SetData(value)
    obscurance.UpdatePipeline()
    return obscurance


def volume(data, name):
    """A point array of an image as a [z, y, x] numpy array."""
    nx, ny, nz = data.GetDimensions()
    return point_array(data, name).reshape(nz, ny, nx)


def visible_voxels(scalars, points):
    """vtkImageObscurance::VisibleVoxelsOnly's seen voxels, from its definition: the scalar
    range of the 3 x 3 x 3 neighbourhood meets a stretch of the (clamped) opacity function
    that is not zero everywhere, widened by 1/256 of the data range."""
    raw = [(x, x) for x, y in points if y > 0]
    raw += [(x0, x1) for (x0, y0), (x1, y1) in zip(points, points[1:]) if y0 > 0 or y1 > 0]
    if points[0][1] > 0:
        raw.append((-np.inf, points[0][0]))
    if points[-1][1] > 0:
        raw.append((points[-1][0], np.inf))
    margin = (scalars.max() - scalars.min()) / 256.0
    padded = np.pad(scalars, 1, mode="edge")  # a border repeats: the same min and max
    n = scalars.shape
    shifted = [padded[z:z + n[0], y:y + n[1], x:x + n[2]]
               for z in range(3) for y in range(3) for x in range(3)]
    low, high = np.min(shifted, axis=0), np.max(shifted, axis=0)
    seen = np.zeros(n, dtype=bool)
    for first, last in raw:
        seen |= (low <= last + margin) & (high >= first - margin)
    return seen


def coarse_density(density, f):
    """vtkImageObscurancePreview's coarse density, from its definition: the mean of each
    block's voxel densities, summed in double in memory order, rounded to float."""
    n = np.array(density.shape)
    blocks = -(-n // f)
    padded = np.zeros(blocks * f)  # adding 0.0 to a double sum changes nothing
    padded[:n[0], :n[1], :n[2]] = density
    counted = np.zeros(blocks * f)
    counted[:n[0], :n[1], :n[2]] = 1.0
    total = np.zeros(blocks)
    count = np.zeros(blocks)
    for z in range(f):  # x fastest within a block, as memory runs
        for y in range(f):
            for x in range(f):
                total += padded[z::f, y::f, x::f]
                count += counted[z::f, y::f, x::f]
    return (total / count).astype(np.float32)


def image_source(values, spacing, origin, name):
    """A TrivialProducer of an image made from a [z, y, x] array (pvbatch: one process)."""
    image = vtkImageData()
    image.SetDimensions(values.shape[2], values.shape[1], values.shape[0])
    image.SetSpacing(spacing)
    image.SetOrigin(origin)
    array = numpy_to_vtk(np.ascontiguousarray(values).reshape(-1), deep=1)
    array.SetName(name)
    image.GetPointData().SetScalars(array)
    producer = simple.TrivialProducer()
    producer.GetClientSideObject().SetOutput(image)
    producer.UpdatePipeline()
    return producer


def preview_of(source, parameters):
    parameters = dict(parameters)
    preview = simple.ObscurancePreviewapproximate(Input=source)  # the label's Python name
    preview.DensityArray = ["POINTS", "scalars"]
    opacity_points = parameters.pop("opacity", None)
    if opacity_points:
        opacity = simple.GetOpacityTransferFunction("scalars")
        set_points(opacity, opacity_points)
        preview.OpacityFunction = opacity
    for name, value in parameters.items():
        preview.GetProperty(name).SetData(value)
    preview.UpdatePipeline()
    return preview


class Filters(unittest.TestCase):
    """Each filter's output, fetched from ParaView, equals the library's outside it."""

    def setUp(self):
        self.op = load_plugin()
        self.source = vessels()

    def tearDown(self):
        delete_everything()

    def check_equal(self, proxy, reference_name, names):
        expected = reference(reference_name)
        for name in names:
            got = point_array(proxy, name)
            want = point_array(expected, name)
            self.assertEqual(got.shape, want.shape, name)
            self.assertEqual(np.abs(got - want).max(), 0.0, "%s differs from the library" % name)

    def test_obscurance_from_intensity(self):
        self.check_equal(obscurance_of(self.source, "intensity"), "obscurance-intensity.vti",
                         ["Obscurance", "scalars"])

    def test_obscurance_from_the_color_map_opacity(self):
        self.check_equal(obscurance_of(self.source, "opacity"), "obscurance-opacity.vti",
                         ["Obscurance"])

    def test_spectral_obscurance(self):
        self.check_equal(obscurance_of(self.source, "spectral"), "obscurance-spectral.vti",
                         ["Obscurance", "SpectralObscurance"])

    def test_editing_the_opacity_function_recomputes(self):
        obscurance = obscurance_of(self.source, "opacity")
        before = point_array(obscurance, "Obscurance")
        # The edit the colour-map editor makes: the function proxy's points, nothing else.
        set_points(simple.GetOpacityTransferFunction("scalars"), ref.EDITED_OPACITY_POINTS)
        after = point_array(obscurance, "Obscurance")
        self.assertGreater(np.abs(after - before).max(), 0.01, "stale obscurance after the edit")
        want = point_array(reference("obscurance-opacity-edited.vti"), "Obscurance")
        self.assertEqual(np.abs(after - want).max(), 0.0)

    def test_visible_voxels_only(self):
        scalars = volume(reference("vessels.vti"), "scalars")
        seen = visible_voxels(scalars, ref.OPACITY_POINTS)
        self.assertTrue(0 < seen.sum() < seen.size, "every voxel or none is visible")
        for scene in ("opacity-visible", "intensity-visible"):
            obscurance = obscurance_of(self.source, scene)
            self.assertEqual(obscurance.VisibleVoxelsOnly, 1)
            on = volume(servermanager.Fetch(obscurance), "Obscurance")
            want = volume(reference("obscurance-%s.vti" % scene), "Obscurance")
            self.assertEqual(np.abs(on - want).max(), 0.0, "%s differs from the library" % scene)
            obscurance.VisibleVoxelsOnly = 0
            obscurance.UpdatePipeline()
            off = volume(servermanager.Fetch(obscurance), "Obscurance")
            self.assertEqual(np.abs(on[seen] - off[seen]).max(), 0.0,
                             "%s: a visible voxel changed" % scene)
            self.assertTrue(np.all(on[~seen] == 1.0), "%s: an invisible voxel is not 1" % scene)
            self.assertGreater((on != off).sum(), 100, "%s: nothing was skipped" % scene)
            delete_everything()
            self.source = vessels()

    def test_preview_is_the_obscurance_of_the_block_means(self):
        f = ref.PREVIEW["ShrinkFactor"]
        preview = preview_of(self.source, dict(ref.PREVIEW, AutomaticMaxDistance=0))
        got = servermanager.Fetch(preview)
        # The coarse grid: ceil(n / f) points per axis, f times the spacing, the first point
        # at the centre of the first block.
        fine = reference("vessels.vti")
        n = np.array(fine.GetDimensions())
        self.assertEqual(got.GetExtent(), tuple(v for m in -(-n // f) for v in (0, m - 1)))
        np.testing.assert_allclose(got.GetSpacing(), f * np.array(fine.GetSpacing()), rtol=1e-15)
        np.testing.assert_allclose(
            got.GetOrigin(),
            np.array(fine.GetOrigin()) + 0.5 * (f - 1) * np.array(fine.GetSpacing()), rtol=1e-15)
        self.assertEqual(got.GetPointData().GetScalars().GetName(), "Obscurance")
        # The library's C++ vtkImageObscurancePreview (VTK 9.1 build, outside ParaView).
        library = reference("preview-opacity.vti")
        self.assertEqual(got.GetExtent(), library.GetExtent())
        np.testing.assert_allclose(got.GetOrigin(), library.GetOrigin(), rtol=1e-15)
        self.assertEqual(np.abs(volume(got, "Obscurance") - volume(library, "Obscurance")).max(),
                         0.0, "the preview differs from the library's")
        # Its definition, in this process: the plugin's exact Obscurance (Intensity mode) of
        # the block means of the voxels' opacities, on the coarse grid.
        function = preview.OpacityFunction.GetClientSideObject()
        scalars = volume(fine, "scalars")
        opacity = {v: np.float32(function.GetValue(v)) for v in np.unique(scalars)}
        density = np.vectorize(opacity.get, otypes=[np.float64])(scalars)
        coarse = image_source(coarse_density(density, f), got.GetSpacing(), got.GetOrigin(),
                              "CoarseDensity")
        exact = simple.Obscurance(Input=coarse, AutomaticMaxDistance=0, DensityMode="Intensity")
        exact.DensityArray = ["POINTS", "CoarseDensity"]
        for name in ("NumberOfDirections", "MaxDistance", "DistanceFunction"):
            exact.GetProperty(name).SetData(ref.PREVIEW[name])
        want = volume(servermanager.Fetch(exact), "Obscurance")
        self.assertEqual(np.abs(volume(got, "Obscurance") - want).max(), 0.0,
                         "the preview is not the obscurance of the block means")
        self.assertGreater(np.abs(want - 1.0).max(), 0.05, "a trivial case: nothing occluded")

    def test_preview_follows_the_opacity_function(self):
        parameters = dict(ref.PREVIEW, AutomaticMaxDistance=0, DensityMode=0)
        parameters.pop("opacity")
        preview = preview_of(self.source, parameters)
        opacity = self.op.use_color_map(preview)  # the colour-map editor's function
        self.assertEqual(preview.DensityMode, "Opacity")
        self.assertEqual(preview.OpacityFunction, opacity)
        set_points(opacity, ref.OPACITY_POINTS)
        preview.UpdatePipeline()
        before = volume(servermanager.Fetch(preview), "Obscurance")
        want = volume(reference("preview-opacity.vti"), "Obscurance")
        self.assertEqual(np.abs(before - want).max(), 0.0)
        set_points(opacity, ref.EDITED_OPACITY_POINTS)
        preview.UpdatePipeline()
        after = volume(servermanager.Fetch(preview), "Obscurance")
        self.assertGreater(np.abs(after - before).max(), 0.01, "stale preview after the edit")

    def test_use_color_map_helper(self):
        obscurance = simple.Obscurance(Input=self.source)
        opacity = self.op.use_color_map(obscurance, "scalars", spectral=True)
        self.assertEqual(opacity.GetXMLName(), "PiecewiseFunction")
        self.assertEqual(obscurance.DensityMode, "Opacity")
        self.assertIsNotNone(obscurance.ColorFunction)
        obscurance.UpdatePipeline()
        self.assertIn("SpectralObscurance", obscurance.PointData.keys())

    def test_saliency(self):
        obscurance = obscurance_of(self.source, "intensity")
        saliency = simple.Saliency(Input=obscurance)
        saliency.ObscuranceArray = ["POINTS", "Obscurance"]
        saliency.NeighborhoodRadius = ref.SALIENCY["NeighborhoodRadius"]
        self.check_equal(saliency, "saliency.vti", ["Saliency", "Obscurance", "scalars"])

    def test_best_views(self):
        obscurance = obscurance_of(self.source, "intensity")
        saliency = simple.Saliency(Input=obscurance)
        saliency.ObscuranceArray = ["POINTS", "Obscurance"]
        opacity = simple.CreatePiecewiseFunction()
        set_points(opacity, ref.OPACITY_POINTS)
        views = simple.ViewpointSaliency(Input=saliency, OpacityFunction=opacity,
                                         NumberOfViewpoints=ref.VIEWPOINTS)
        views.Scalars = ["POINTS", "scalars"]
        with open(os.path.join(ARGS.references, "views.json")) as f:
            expected = json.load(f)
        view = simple.CreateRenderView()
        for which, camera in expected.items():
            row = self.op.place_camera(views, which, view)
            self.assertEqual(row, camera["row"], which)
            np.testing.assert_allclose(view.CameraPosition, camera["position"], rtol=1e-12)
            np.testing.assert_allclose(view.CameraFocalPoint, camera["focal_point"], rtol=1e-12)
            np.testing.assert_allclose(view.CameraViewUp, camera["view_up"], atol=1e-12)
            self.assertAlmostEqual(view.CameraParallelScale, camera["parallel_scale"], 12)

    def test_gui_macros(self):
        macros = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Macros")
        obscurance = simple.Obscurance(Input=self.source)
        simple.SetActiveSource(obscurance)
        exec(open(os.path.join(macros, "Obscurance - Use Color Map.py")).read(), {})
        self.assertEqual(obscurance.OpacityFunction.GetXMLName(), "PiecewiseFunction")
        self.assertEqual(obscurance.DensityMode, "Opacity")
        opacity = simple.CreatePiecewiseFunction()
        set_points(opacity, ref.OPACITY_POINTS)
        saliency = simple.Saliency(Input=obscurance_of(self.source, "intensity"))
        saliency.ObscuranceArray = ["POINTS", "Obscurance"]
        views = simple.ViewpointSaliency(Input=saliency, OpacityFunction=opacity,
                                         NumberOfViewpoints=12)
        views.Scalars = ["POINTS", "scalars"]
        view = simple.CreateRenderView()
        simple.SetActiveView(view)
        simple.SetActiveSource(views)
        exec(open(os.path.join(macros, "Obscurance - Best View.py")).read(), {})
        row, position, _, _, _ = self.op.best_view(views, "most")
        np.testing.assert_allclose(view.CameraPosition, position, rtol=1e-12)

    def test_sources_and_sparse_filter_run(self):
        for source in (simple.CubePhantom(Size=16), simple.ConcentricSpheresPhantom(Size=16),
                       simple.VesselTreePhantom(Size=24)):
            source.UpdatePipeline()
            self.assertGreater(len(source.PointData.keys()), 0)
        sparse = simple.SparseObscurance(Input=self.source, Threshold=100, NumberOfDirections=12)
        sparse.DensityArray = ["POINTS", "scalars"]
        sparse.UpdatePipeline()
        data = servermanager.Fetch(sparse)
        self.assertGreater(data.GetNumberOfPoints(), 0)
        self.assertIsNotNone(data.GetPointData().GetArray("Obscurance"))


class Errors(unittest.TestCase):
    """Bad input gives ParaView's error message, never a crash."""

    def setUp(self):
        load_plugin()
        self.messages = vtkStringOutputWindow()
        self.previous = vtkOutputWindow.GetInstance()
        vtkOutputWindow.SetInstance(self.messages)

    def tearDown(self):
        vtkOutputWindow.SetInstance(self.previous)
        delete_everything()

    def test_non_image_input(self):
        obscurance = simple.Obscurance(Input=simple.Sphere())
        obscurance.UpdatePipeline()
        self.assertIn("vtkImageData", self.messages.GetOutput())

    def test_wrong_number_of_directions(self):
        source = vessels()
        obscurance = simple.Obscurance(Input=source)
        obscurance.DensityArray = ["POINTS", "scalars"]
        obscurance.GetProperty("NumberOfDirections").SetData(13)  # outside the enumeration
        obscurance.UpdatePipeline()
        self.assertIn("13", self.messages.GetOutput())
        self.assertIn("directions", self.messages.GetOutput().lower())

    def test_visible_voxels_only_needs_an_opacity_function(self):
        obscurance = simple.Obscurance(Input=vessels(), VisibleVoxelsOnly=1)
        obscurance.DensityArray = ["POINTS", "scalars"]
        obscurance.UpdatePipeline()
        self.assertIn("VisibleVoxelsOnly", self.messages.GetOutput())
        self.assertIn("OpacityTransferFunction", self.messages.GetOutput())

    def test_preview_of_non_image_input(self):
        preview = simple.ObscurancePreviewapproximate(Input=simple.Sphere())
        preview.UpdatePipeline()
        self.assertIn("vtkImageData", self.messages.GetOutput())

    def test_preview_bad_parameters(self):
        source = vessels()
        preview = simple.ObscurancePreviewapproximate(Input=source, DensityMode="Opacity")
        preview.DensityArray = ["POINTS", "scalars"]
        preview.UpdatePipeline()  # no opacity function
        self.assertIn("OpacityTransferFunction", self.messages.GetOutput())
        self.assertEqual(servermanager.Fetch(preview).GetNumberOfPoints(), 0)
        start = len(self.messages.GetOutput())
        preview.DensityMode = "Intensity"
        preview.GetProperty("NumberOfDirections").SetData(13)  # outside the enumeration
        preview.UpdatePipeline()
        self.assertIn("13", self.messages.GetOutput()[start:])
        self.assertIn("directions", self.messages.GetOutput()[start:].lower())

    def test_missing_obscurance_array_renders_plain(self):
        source = vessels()
        view = simple.CreateRenderView(ViewSize=SIZE)
        display = simple.Show(source, view)
        display.SetRepresentationType("Obscurance Volume")
        simple.ColorBy(display, ("POINTS", "scalars"))
        display.ObscuranceArrayName = "NoSuchArray"
        simple.Render(view)
        display.UpdatePropertyInformation()
        self.assertEqual(display.SMProxy.GetProperty("ShadingActive").GetElement(0), 0)
        reason = display.SMProxy.GetProperty("ShadingRefusalReason").GetElement(0)
        self.assertIn("NoSuchArray", reason)
        self.assertIn("NoSuchArray", self.messages.GetOutput())


class Rendering(unittest.TestCase):
    """The Obscurance Volume multiplies ParaView's volume shading by the obscurance."""

    def setUp(self):
        self.op = load_plugin()
        self.source = vessels()
        self.view = simple.CreateRenderView(ViewSize=SIZE)
        self.view.OrientationAxesVisibility = 0
        self.view.UseColorPaletteForBackground = 0
        self.view.Background = [0.0, 0.0, 0.0]  # black: the image is the volume's colour alone
        self.opacity = simple.GetOpacityTransferFunction("scalars")
        set_points(self.opacity, [(0.0, 0.0), (80.0, 0.0), (220.0, 0.6), (255.0, 0.9)])
        lut = simple.GetColorTransferFunction("scalars")
        lut.AutomaticRescaleRangeMode = "Never"
        lut.RGBPoints = [0, 0.9, 0.4, 0.3, 255, 1.0, 0.9, 0.8]

    def tearDown(self):
        delete_everything()

    def show(self, source, representation, **properties):
        display = simple.Show(source, self.view)
        display.SetRepresentationType(representation)
        simple.ColorBy(display, ("POINTS", "scalars"))
        display.ScalarOpacityFunction = self.opacity
        for name, value in properties.items():
            setattr(display, name, value)
        return display

    def capture(self, name):
        self.view.CameraPosition = [62.0, -22.0, 52.0]
        self.view.CameraFocalPoint = [19.5, 19.5, 19.5]
        self.view.CameraViewUp = [0.0, 0.0, 1.0]
        path = os.path.join(ARGS.output, name + ".png")
        simple.SaveScreenshot(path, self.view, ImageResolution=SIZE)
        reader = vtkPNGReader()
        reader.SetFileName(path)
        reader.Update()
        image = reader.GetOutput()
        pixels = vtk_to_numpy(image.GetPointData().GetScalars()).astype(np.float64)
        return pixels[:, :3]

    def picture_obscurance(self, spectral=False):
        """The obscurance the pictures show: the rendering's own opacity as the density."""
        obscurance = simple.Obscurance(Input=self.source, NumberOfDirections=42,
                                       AutomaticMaxDistance=0, MaxDistance=14.0)
        obscurance.DensityArray = ["POINTS", "scalars"]
        obscurance.DensityMode = "Opacity"
        obscurance.OpacityFunction = self.opacity
        if spectral:
            colours = simple.CreateLookupTable(ColorSpace="RGB", Discretize=0,
                RGBPoints=[0, 0.1, 0.3, 1.0, 140, 1.0, 0.2, 0.1, 255, 1.0, 0.9, 0.2])
            obscurance.ColorFunction = colours
        obscurance.UpdatePipeline()
        return obscurance

    def constant_obscurance(self, value):
        calculator = simple.Calculator(Input=self.source, ResultArrayName="Obscurance",
                                       Function="%r" % value)
        calculator.UpdatePipeline()
        return calculator

    def render_pair(self, source, name, **properties):
        """`source` as an Obscurance Volume with the shading off and on, same view and mapper."""
        display = self.show(source, "Obscurance Volume", ObscuranceShading=0)
        plain = self.capture(name + "-plain")
        display.ObscuranceShading = 1
        for key, value in properties.items():
            setattr(display, key, value)
        shaded = self.capture(name)
        self.assertShadingActive(display)
        simple.Hide(source, self.view)
        covered = plain.max(axis=1) > 8  # the volume's pixels
        self.assertGreater(covered.sum(), 2000, "the volume covers too few pixels")
        return plain, shaded, covered

    def assertShadingActive(self, display):
        display.UpdatePropertyInformation()
        active = display.SMProxy.GetProperty("ShadingActive").GetElement(0)
        reason = display.SMProxy.GetProperty("ShadingRefusalReason").GetElement(0)
        self.assertEqual(active, 1, "obscurance shading refused: %s" % reason)

    def test_shading_off_is_paraviews_volume(self):
        display = self.show(self.source, "Volume")
        stock = self.capture("plain-volume")
        display.SetRepresentationType("Obscurance Volume")
        display.ObscuranceShading = 0
        ours = self.capture("plain-obscurance-volume")
        covered = stock.max(axis=1) > 8
        self.assertGreater(covered.sum(), 2000)
        difference = np.abs(ours - stock)
        self.assertLess(difference.mean(), 0.5)
        self.assertLessEqual(np.percentile(difference, 99), 2.0)

    def test_constant_half_halves_the_image(self):
        plain, shaded, covered = self.render_pair(self.constant_obscurance(0.5), "constant-half")
        difference = np.abs(shaded[covered] - 0.5 * plain[covered]).mean()
        self.assertLess(difference, 1.0, "mean |shaded - plain / 2| = %.2f levels" % difference)

    def test_ambient_only_darkens_less_than_modulate(self):
        # Lit, with the headlight: ParaView's light kit gives volumes no ambient light (its
        # lights' ambient colours are black), so Ambient Only has a term to multiply only
        # with the headlight and a non-zero Ambient.
        self.view.UseLight = 0
        headlight = simple.CreateLight()
        headlight.Coords = "Headlight"
        self.view.AdditionalLights = [headlight]
        display = self.show(self.constant_obscurance(0.5), "Obscurance Volume",
                            Shade=1, Ambient=0.5, Diffuse=0.5, ObscuranceShading=0)
        plain = self.capture("shaded-plain")
        display.ObscuranceShading = 1
        modulated = self.capture("shaded-constant-half")
        display.AmbientOnly = 1
        ambient = self.capture("shaded-constant-half-ambient-only")
        self.assertShadingActive(display)
        covered = plain.max(axis=1) > 8
        self.assertLess(ambient[covered].mean(), plain[covered].mean() - 2.0)
        self.assertGreater(ambient[covered].mean(), modulated[covered].mean() + 2.0)

    def test_constant_one_changes_nothing(self):
        plain, shaded, covered = self.render_pair(self.constant_obscurance(1.0), "constant-one")
        self.assertLess(np.abs(shaded - plain).mean(), 0.05)
        self.assertLessEqual(np.abs(shaded - plain).max(), 1.0)

    def test_low_above_the_value_is_black(self):
        plain, shaded, covered = self.render_pair(self.constant_obscurance(0.5), "low-above",
                                                  Low=0.6)
        self.assertEqual(shaded[covered].max(), 0.0)

    def test_real_obscurance_darkens_and_never_brightens(self):
        obscurance = self.picture_obscurance()
        plain, shaded, covered = self.render_pair(obscurance, "obscurance-volume")
        self.assertLessEqual((shaded - plain).max(), 1.0, "a pixel got brighter")
        self.assertLess(shaded[covered].mean(), plain[covered].mean() - 5.0)

    def test_spectral_differs_from_modulate(self):
        obscurance = self.picture_obscurance(spectral=True)
        display = self.show(obscurance, "Obscurance Volume")
        modulate = self.capture("modulate")
        display.ShadingMode = "Spectral"
        spectral = self.capture("spectral")
        self.assertShadingActive(display)
        # Colour bleeding: the occluders' colours (red to yellow, little blue) tint what they
        # occlude, so blue loses against red where Modulate keeps the grey obscurance.
        covered = modulate.max(axis=1) > 8
        red, blue = 0, 2
        ratio = lambda image: image[covered, blue].mean() / image[covered, red].mean()
        self.assertLess(ratio(spectral), 0.97 * ratio(modulate),
                        "blue/red %.3f (spectral) vs %.3f" % (ratio(spectral), ratio(modulate)))

    def test_low_high_and_obscurance_only(self):
        obscurance = self.picture_obscurance()
        display = self.show(obscurance, "Obscurance Volume")
        full = self.capture("lowhigh-0-1")
        display.Low = 0.4
        display.High = 0.6
        split = self.capture("lowhigh-0.4-0.6")
        covered = full.max(axis=1) > 8
        self.assertGreater(np.abs(split - full)[covered].mean(), 2.0)
        display.ShadingMode = "Obscurance Only"
        grey = self.capture("obscurance-only")
        channels = grey[grey.max(axis=1) > 8]
        self.assertLess(np.abs(channels[:, 0] - channels[:, 2]).max(), 2.0, "not grey")

    def test_saliency_map_and_best_view(self):
        obscurance = self.picture_obscurance()
        saliency = simple.Saliency(Input=obscurance)
        saliency.ObscuranceArray = ["POINTS", "Obscurance"]
        saliency.UpdatePipeline()
        display = self.show(saliency, "Obscurance Volume", SaliencyOpacityMode="Threshold Gain",
                            SaliencyThreshold=0.3, SaliencyGain=2.0)
        salient = self.capture("saliency-opacity")
        display.SaliencyOpacityMode = "Off"
        plain = self.capture("saliency-off")
        covered = plain.max(axis=1) > 8
        self.assertGreater(np.abs(salient - plain)[covered].mean(), 2.0)
        # The saliency map itself, and the most salient view of it.
        display.SaliencyOpacityMode = "Off"
        simple.ColorBy(display, ("POINTS", "Saliency"))
        saliency_opacity = simple.GetOpacityTransferFunction("Saliency")
        set_points(saliency_opacity, [(0.0, 0.0), (0.15, 0.0), (1.0, 0.8)])
        display.ScalarOpacityFunction = saliency_opacity
        simple.GetColorTransferFunction("Saliency").ApplyPreset("Inferno (matplotlib)", True)
        self.capture("saliency-map")
        views = simple.ViewpointSaliency(Input=saliency, OpacityFunction=self.opacity,
                                         NumberOfViewpoints=42)
        views.Scalars = ["POINTS", "scalars"]
        simple.ColorBy(display, ("POINTS", "scalars"))
        display.ScalarOpacityFunction = self.opacity
        self.op.place_camera(views, "most", self.view)
        simple.SaveScreenshot(os.path.join(ARGS.output, "best-view.png"), self.view,
                              ImageResolution=SIZE)
        self.op.place_camera(views, "least", self.view)
        simple.SaveScreenshot(os.path.join(ARGS.output, "worst-view.png"), self.view,
                              ImageResolution=SIZE)


def main():
    global ARGS
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--references", required=True)
    parser.add_argument("--output", required=True)
    parser.add_argument("-k", dest="pattern", default=None, help="run the tests matching this")
    ARGS, rest = parser.parse_known_args()
    os.makedirs(ARGS.output, exist_ok=True)
    loader = unittest.TestLoader()
    if ARGS.pattern:
        loader.testNamePatterns = ["*%s*" % ARGS.pattern]
    suite = loader.loadTestsFromModule(sys.modules[__name__])
    if suite.countTestCases() == 0:
        print("no test matches", ARGS.pattern)
        return 1
    result = unittest.TextTestRunner(verbosity=2).run(suite)
    return 0 if result.wasSuccessful() else 1


if __name__ == "__main__":
    sys.exit(main())
