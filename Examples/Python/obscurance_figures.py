# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""What the figure examples share: the volume (a phantom, or any input the obscurance program
reads, through the same vtkObscuranceVolumeReader and the same flags), transfer functions, the
obscurance computation and an offscreen grid of volume renderings written as PNGs.

Not a script: plain_vs_obscurance.py, distance_functions.py, fig5_dmax_directions.py,
fig1_low_high.py, spectral_obscurance.py and saliency_views.py import it (it sits next to
them).  Each panel is written as <output>/<name>.png and the whole grid, with captions, as
<output>/<figure>.png.
"""
import argparse
import os
import sys

from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkImagingCore import vtkExtractVOI
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (
    vtkColorTransferFunction,
    vtkRenderer,
    vtkRenderWindow,
    vtkTextActor,
    vtkVolume,
    vtkVolumeProperty,
    vtkWindowToImageFilter,
)
from vtkmodules.vtkRenderingVolume import vtkGPUVolumeRayCastMapper

# Register the OpenGL implementations of the render window and the volume mapper, and the
# FreeType text renderer of the captions.
import vtkmodules.vtkRenderingFreeType  # noqa: F401
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401

import vtkobscurance

PHANTOMS = ("cube", "spheres", "vessels")
# The library's definitions (vtkImageObscurance's static methods), not copies of them.
RHO_NAMES = vtkobscurance.DISTANCE_FUNCTIONS
DIRECTION_COUNTS = vtkobscurance.DIRECTION_COUNTS
DEFAULT_DIRECTIONS = vtkobscurance.DEFAULT_NUMBER_OF_DIRECTIONS


def direction_count(text):
    """argparse type: a number of directions that vtkImageObscurance accepts."""
    if not text.isdigit() or not vtkobscurance.vtkImageObscurance.IsValidNumberOfDirections(
            int(text)):
        raise argparse.ArgumentTypeError("%s is not one of %s" % (
            text, ", ".join(str(n) for n in DIRECTION_COUNTS)))
    return int(text)


def directions_help(what="obscurance directions", default=DEFAULT_DIRECTIONS):
    """The help text of a number-of-directions option."""
    return "%s: %s (default %d)" % (
        what, vtkobscurance.vtkImageObscurance.GetValidDirectionCountsAsString(), default)


PRESETS = vtkobscurance.vtkObscuranceTransferFunctionPresets
PRESET_NAMES = tuple(PRESETS.GetPresetName(i) for i in range(PRESETS.GetNumberOfPresets()))


def triple(kind):
    """argparse type: X,Y,Z of `kind` (int or float)."""
    def parse(text):
        parts = text.split(",")
        try:
            values = [kind(p) for p in parts]
        except ValueError:
            values = []
        if len(values) != 3:
            raise argparse.ArgumentTypeError("expected X,Y,Z, got '%s'" % text)
        return values
    return parse


def add_input_arguments(parser):
    """The input flags of the obscurance program: --input and the DICOM and raw options."""
    parser.add_argument("--input", metavar="FILE",
                        help="a volume instead of a phantom: .vti, .pvti, .mha/.mhd, "
                             ".nrrd/.nhdr, .vdb, a DICOM folder, or raw data with --raw-dims (e.g. "
                             "../shared/data/aneurism.vti)")
    parser.add_argument("--dicom-series", metavar="N|UID",
                        help="which series of a DICOM folder: its number or SeriesInstanceUID")
    parser.add_argument("--raw-dims", type=triple(int), metavar="X,Y,Z",
                        help="voxels per axis (makes --input a raw file)")
    parser.add_argument("--raw-type", default="uint8",
                        choices=("uint8", "int8", "uint16", "int16", "uint32", "int32",
                                 "float32", "float64"), help="raw voxel type (default uint8)")
    parser.add_argument("--raw-spacing", type=triple(float), metavar="X,Y,Z",
                        help="raw voxel size (default 1,1,1)")
    parser.add_argument("--raw-origin", type=triple(float), metavar="X,Y,Z",
                        help="raw origin (default 0,0,0)")
    parser.add_argument("--raw-endian", choices=("little", "big"), default="little",
                        help="raw byte order (default little)")
    parser.add_argument("--raw-header-bytes", type=int, default=0, metavar="N",
                        help="bytes to skip at the start of a raw file (default 0)")


def make_reader(args):
    """A vtkObscuranceVolumeReader for --input and the raw and DICOM flags, not yet updated,
    for a pipeline that asks for pieces of it (obscurance_mpi.py); its errors are quiet (its
    GetErrorMessage() says it all)."""
    reader = vtkobscurance.vtkObscuranceVolumeReader()
    reader.SetFileName(args.input)
    if args.raw_dims:
        reader.SetRawDimensions(*args.raw_dims)
        reader.SetRawScalarTypeFromName(args.raw_type)
        if args.raw_spacing:
            reader.SetRawSpacing(*args.raw_spacing)
        if args.raw_origin:
            reader.SetRawOrigin(*args.raw_origin)
        reader.SetRawBigEndian(args.raw_endian == "big")
        reader.SetRawHeaderBytes(args.raw_header_bytes)
    if args.dicom_series:
        reader.SetDICOMSeries(args.dicom_series)
    # The reader's message says it all; VTK's own report of the same error is not needed.
    reader.AddObserver("ErrorEvent", lambda *unused: None)
    reader.GetExecutive().AddObserver("ErrorEvent", lambda *unused: None)
    return reader


def read_input(args):
    """The --input volume, read by vtkObscuranceVolumeReader; exits with its message (and
    status 2, as the obscurance program) when it cannot be read."""
    reader = make_reader(args)
    reader.Update()
    if reader.GetErrorMessage():
        sys.stderr.write("error: %s\n" % reader.GetErrorMessage())
        raise SystemExit(2)
    image = reader.GetOutput()
    point_data = image.GetPointData()
    if point_data.GetScalars() is None and point_data.GetNumberOfArrays() > 0:
        point_data.SetActiveScalars(point_data.GetArrayName(0))
    if point_data.GetScalars() is None:
        sys.stderr.write("error: %s has no point scalars\n" % args.input)
        raise SystemExit(2)
    return image


def add_common_arguments(parser, phantom="cube", output="out"):
    """The input flags (add_input_arguments), --phantom, --volume, --preset, --size and
    --output."""
    add_input_arguments(parser)
    parser.add_argument("--phantom", choices=PHANTOMS, default=phantom,
                        help="synthetic volume when there is no --input (default %s)" % phantom)
    parser.add_argument("--volume", type=int, default=96, metavar="N",
                        help="phantom size: N^3 voxels (default 96)")
    parser.add_argument("--preset", choices=PRESET_NAMES,
                        help="transfer functions (vtkObscuranceTransferFunctionPresets; "
                             "default: the phantom's own, ct-bone for --input; use "
                             "angiography for the aneurism)")
    parser.add_argument("--size", type=int, default=384, metavar="PIXELS",
                        help="width and height of each panel (default 384)")
    parser.add_argument("--output", default=output, metavar="DIR",
                        help="folder for the PNGs (default %s)" % output)


def check_common_arguments(parser, args):
    """Reject what would otherwise fail deep inside VTK."""
    if args.input and not os.path.exists(args.input):
        parser.error("no such file or folder: %s" % args.input)
    if args.raw_dims and not args.input:
        parser.error("--raw-dims needs --input")
    if not 16 <= args.volume <= 1024:
        parser.error("--volume must be in [16, 1024]")
    if not 32 <= args.size <= 4096:
        parser.error("--size must be in [32, 4096]")
    if not os.environ.get("DISPLAY"):
        parser.error('no X display: run under xvfb-run -a -s "-screen 0 1280x1024x24 -noreset"')
    os.makedirs(args.output, exist_ok=True)


def load_volume(args):
    """(image, look): the --input volume or the phantom, and the name of its transfer
    functions: --preset, else the phantom's own look (cube, spheres, vessels), else ct-bone
    (as the obscurance command-line program does)."""
    if args.input:
        return read_input(args), args.preset or "ct-bone"
    source = {"cube": vtkobscurance.vtkImageCubePhantomSource,
              "spheres": vtkobscurance.vtkImageConcentricSpheresSource,
              "vessels": vtkobscurance.vtkImageVesselTreeSource}[args.phantom]()
    source.SetSize(args.volume)
    source.Update()
    return source.GetOutput(), args.preset or args.phantom


def transfer_functions(look, scalar_range, white=False):
    """(colour, opacity) for a look: a preset of vtkObscuranceTransferFunctionPresets
    (placed on scalar_range as that class's Automatic mode does), or a phantom's own: cube
    (the paper's Fig. 4 walls: left green, right blue, floor white), spheres, vessels.
    white: every colour white (Fig. 1 c)."""
    colour = vtkColorTransferFunction()
    opacity = vtkPiecewiseFunction()
    if look in PRESET_NAMES:
        presets = PRESETS()
        presets.SetPresetFromName(look)
        presets.SetScalarRange(*scalar_range)
        if not presets.Build(opacity, colour):
            raise SystemExit("cannot place the %s preset on the range %s" % (look, scalar_range))
    else:
        points = {
            "cube": [(0, (0, 0, 0), 0), (0.5, None, 0), (1, (0.1, 0.8, 0.1), 1),
                     (2, (0.1, 0.2, 0.9), 1), (3, (1, 1, 1), 1)],
            "spheres": [(0, None, 0), (32, None, 0), (64, (0.9, 0.7, 0.5), 0.05),
                        (128, (0.8, 0.3, 0.3), 0.2), (255, (1, 1, 0.9), 1)],
            "vessels": [(0, (0, 0, 0), 0), (40, None, 0), (60, (0.9, 0.35, 0.25), None),
                        (100, None, 0.8), (220, (1, 0.9, 0.8), None), (255, None, 1)],
        }[look]
        for value, rgb, alpha in points:
            if rgb is not None:
                colour.AddRGBPoint(value, *rgb)
            if alpha is not None:
                opacity.AddPoint(value, alpha)
    if white:
        for i in range(colour.GetSize()):
            node = [0.0] * 6
            colour.GetNodeValue(i, node)
            if any(node[1:4]):
                node[1:4] = [1.0, 1.0, 1.0]
                colour.SetNodeValue(i, node)
    return colour, opacity


def obscurance(image, directions=DEFAULT_DIRECTIONS, max_distance=None, rho="SquareRoot", opacity=None,
               colour=None):
    """vtkImageObscurance's output.  With an opacity function the density is the opacity
    (as the paper does for the CT body), else the intensity; with a colour function the
    output also holds the spectral obscurance.  max_distance None: the filter's automatic
    dmax (64 times the smallest spacing)."""
    f = vtkobscurance.vtkImageObscurance()
    f.SetInputData(image)
    f.SetNumberOfDirections(directions)
    if max_distance is not None:
        f.SetMaxDistance(max_distance)
    f.SetDistanceFunction(vtkobscurance.distance_function_from_name(rho))
    if opacity is not None:
        f.SetDensityModeToOpacity()
        f.SetOpacityTransferFunction(opacity)
    if colour is not None:
        f.SetColorTransferFunction(colour)
    f.Update()
    if f.GetOutput().GetPointData().GetArray(vtkobscurance.OBSCURANCE_ARRAY_NAME) is None:
        raise SystemExit("the obscurance computation failed (see the error above)")
    return f.GetOutput()


class Panel:
    """One volume rendering of the grid: an image with its transfer functions and,
    optionally, obscurance shading (vtkObscuranceVolumeShading, with the obscurance_image,
    mode, low and high given).  shading is then the vtkObscuranceVolumeShading, for any
    further setting."""

    def __init__(self, name, caption, image, colour, opacity, obscurance_image=None,
                 mode="modulate", low=0.0, high=1.0, shade=True, nearest=False,
                 dependent=False):
        self.name = name
        self.caption = caption
        self.mapper = vtkGPUVolumeRayCastMapper()
        self.mapper.SetInputData(image)
        # A fixed step: the automatic one changes with the window's frame rate.
        # Half-voxel steps and jittered ray starts: no wood-grain bands (docs/banding.md).
        self.mapper.AutoAdjustSampleDistancesOff()
        self.mapper.SetSampleDistance(0.5 * min(image.GetSpacing()))
        self.mapper.SetUseJittering(1)
        prop = vtkVolumeProperty()
        prop.SetColor(colour)
        prop.SetScalarOpacity(opacity)
        if nearest:  # label volumes: no blended colours between labels
            prop.SetInterpolationTypeToNearest()
        else:
            prop.SetInterpolationTypeToLinear()
        prop.SetShade(shade)
        if dependent:  # two components: colour from the first, opacity from the second
            prop.IndependentComponentsOff()
        self.volume = vtkVolume()
        self.volume.SetMapper(self.mapper)
        self.volume.SetProperty(prop)
        self.shading = None
        if obscurance_image is not None:
            self.shading = vtkobscurance.vtkObscuranceVolumeShading()
            self.shading.SetVolume(self.volume)
            self.shading.SetObscuranceImage(obscurance_image)
            self.shading.SetMode({"modulate": 0, "spectral": 1, "obscurance": 2}[mode])
            self.shading.SetLowHigh(low, high)


def place_camera(camera, image, preset):
    """A view that shows the scene: the cube's open corner, a CT or MRI from the front
    (head up for the usual axial stacks), the other volumes from above and aside."""
    cx, cy, cz = image.GetCenter()
    camera.SetFocalPoint(cx, cy, cz)
    if preset == "cube":
        camera.SetPosition(cx + 3.0, cy + 2.4, cz + 2.0)
        camera.SetViewUp(0.0, 0.0, 1.0)
    elif preset in ("ct-bone", "ct-soft-tissue", "mri"):
        camera.SetPosition(cx, cy - 1.0, cz)
        camera.SetViewUp(0.0, 0.0, -1.0)
        camera.Azimuth(30.0)
        camera.Elevation(30.0)
    else:
        camera.SetPosition(cx, cy, cz + 1.0)
        camera.SetViewUp(0.0, 1.0, 0.0)
        camera.Elevation(-70.0)
        camera.Azimuth(30.0)
    camera.OrthogonalizeViewUp()


def _write_png(image, voi, path):
    crop = vtkExtractVOI()
    crop.SetInputData(image)
    crop.SetVOI(*voi)
    writer = vtkPNGWriter()
    writer.SetInputConnection(crop.GetOutputPort())
    writer.SetFileName(path)
    writer.Write()
    if writer.GetErrorCode():
        raise SystemExit("could not write %s" % path)


def render_grid(panels, columns, size, output, figure, image, preset, cameras=None):
    """Renders the panels row by row in one offscreen window (all share one camera unless
    `cameras` gives a function(panel_index, camera) placing each), writes each panel without
    caption as <output>/<panel.name>.png and the grid with captions as <output>/<figure>.png.
    Returns the paths, panels first."""
    rows = (len(panels) + columns - 1) // columns
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(columns * size, rows * size)
    shared = None
    captions = []
    for i, panel in enumerate(panels):
        row, col = divmod(i, columns)
        renderer = vtkRenderer()
        # Row 0 at the top: VTK's viewport origin is the bottom left.
        renderer.SetViewport(col / columns, 1 - (row + 1) / rows,
                             (col + 1) / columns, 1 - row / rows)
        renderer.SetBackground(0.08, 0.08, 0.1)
        renderer.AddVolume(panel.volume)
        if cameras is not None:
            cameras(i, renderer.GetActiveCamera())
            renderer.ResetCameraClippingRange()
        elif shared is None:
            shared = renderer.GetActiveCamera()
            place_camera(shared, image, preset)
            renderer.ResetCamera()
            shared.Zoom(1.3 if preset in ("vessels", "angiography") else 1.1)
        else:
            renderer.SetActiveCamera(shared)
        text = vtkTextActor()
        text.SetInput(panel.caption)
        text.GetTextProperty().SetFontSize(max(10, size // 24))
        text.SetPosition(6, 6)
        text.VisibilityOff()
        renderer.AddActor2D(text)
        captions.append(text)
        window.AddRenderer(renderer)
    window.Render()
    for panel in panels:
        if panel.shading is not None and not panel.shading.IsActive():
            raise SystemExit("obscurance shading refused for %s: %s"
                             % (panel.name, panel.shading.GetRefusalReason()))

    def grab():
        capture = vtkWindowToImageFilter()
        capture.SetInput(window)
        capture.ReadFrontBufferOff()
        capture.Update()
        return capture.GetOutput()

    paths = []
    shot = grab()
    height = rows * size
    for i, panel in enumerate(panels):
        row, col = divmod(i, columns)
        y0 = height - (row + 1) * size
        path = os.path.join(output, panel.name + ".png")
        _write_png(shot, (col * size, (col + 1) * size - 1, y0, y0 + size - 1, 0, 0), path)
        paths.append(path)
    for text in captions:
        text.VisibilityOn()
    window.Render()
    path = os.path.join(output, figure + ".png")
    _write_png(grab(), (0, columns * size - 1, 0, height - 1, 0, 0), path)
    paths.append(path)
    for p in paths:
        print("wrote", p)
    return paths
