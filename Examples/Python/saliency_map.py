#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Colour-coded saliency map of a volume (Ruiz et al. 2008, Fig. 6), rendered to a PNG.

The volume's obscurance (vtkImageObscurance) gives its saliency (vtkImageSaliency, the
obscurance gradient scaled to [0, 1]); vtkViewpointSaliency ranks the viewpoints and places
the camera at the chosen one.  The left panel shows the volume coloured by saliency from
blue (0) to red (1), with the rendering's own opacity (Fig. 6 b, d, f); the right panel, with
--modulated, the same view with the opacity modulated by the saliency (Fig. 6 c, e, g and
Fig. 7, through vtkImageSaliencyOpacity).

Without a display, run it under Xvfb:

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" python3 saliency_map.py -o saliency.png

PYTHONPATH must hold the vtkobscurance package (<build>/lib/python3.11/dist-packages).
"""
import argparse
import os
import sys

from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkImagingCore import vtkImageAppendComponents, vtkImageCast
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
from vtkmodules.vtkRenderingCore import (
    vtkColorTransferFunction,
    vtkRenderer,
    vtkRenderWindow,
    vtkVolume,
    vtkVolumeProperty,
    vtkWindowToImageFilter,
)
from vtkmodules.vtkRenderingVolume import vtkGPUVolumeRayCastMapper

# Register the OpenGL implementations of the render window and the volume mapper.
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401

import vtkobscurance
# The input flags and reader that every example shares (obscurance_figures.py, next to this).
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import obscurance_figures as figures  # noqa: E402
from obscurance_figures import add_input_arguments, read_input  # noqa: E402


def make_volume(args):
    """The volume and an opacity transfer function suited to it."""
    opacity = vtkPiecewiseFunction()
    if args.input:
        image = read_input(args)
        if image.GetPointData().GetArray("scalars"):
            image.GetPointData().SetActiveScalars("scalars")
        lo, hi = image.GetPointData().GetScalars().GetRange()
        opacity.AddPoint(lo, 0.0)
        opacity.AddPoint(lo + 0.25 * (hi - lo), 0.0)
        opacity.AddPoint(hi, 0.6)
        return image, opacity
    if args.phantom == "cube":
        source = vtkobscurance.vtkImageCubePhantomSource()
        opacity.AddPoint(0, 0.0)
        opacity.AddPoint(0.5, 0.0)
        opacity.AddPoint(1, 1.0)
        opacity.AddPoint(3, 1.0)
    elif args.phantom == "spheres":
        source = vtkobscurance.vtkImageConcentricSpheresSource()
        opacity.AddPoint(0, 0.0)
        opacity.AddPoint(64, 0.05)
        opacity.AddPoint(128, 0.2)
        opacity.AddPoint(255, 0.9)
    else:
        source = vtkobscurance.vtkImageVesselTreeSource()
        opacity.AddPoint(0, 0.0)
        opacity.AddPoint(40, 0.0)
        opacity.AddPoint(220, 0.8)
    source.SetSize(args.size)
    source.Update()
    return source.GetOutput(), opacity


def blue_to_red():
    """Saliency colours: blue, cyan, green, yellow, red (hue interpolation)."""
    colours = vtkColorTransferFunction()
    colours.SetColorSpaceToHSV()
    colours.HSVWrapOff()
    colours.AddRGBPoint(0.0, 0.0, 0.0, 1.0)
    colours.AddRGBPoint(1.0, 1.0, 0.0, 0.0)
    return colours


def panel(colour_image, opacity_image, opacity, colours):
    """A volume whose first component (saliency) gives the colour and whose second gives
    the opacity (dependent components)."""
    casts = []
    for image in (colour_image, opacity_image):
        cast = vtkImageCast()
        cast.SetInputData(image)
        cast.SetOutputScalarTypeToFloat()
        casts.append(cast)
    append = vtkImageAppendComponents()
    append.AddInputConnection(casts[0].GetOutputPort())
    append.AddInputConnection(casts[1].GetOutputPort())
    mapper = vtkGPUVolumeRayCastMapper()
    mapper.SetInputConnection(append.GetOutputPort())
    mapper.SetBlendModeToComposite()
    # Half-voxel steps and jittered ray starts: no wood-grain bands (docs/banding.md).
    mapper.AutoAdjustSampleDistancesOff()
    mapper.SetSampleDistance(0.5 * min(colour_image.GetSpacing()))
    mapper.SetUseJittering(1)
    prop = vtkVolumeProperty()
    prop.IndependentComponentsOff()
    prop.SetColor(colours)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOff()
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    return volume


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", default="saliency_map.png", help="PNG to write")
    parser.add_argument("--phantom", choices=("cube", "spheres", "vessels"), default="vessels",
                        help="synthetic volume (default: vessels)")
    add_input_arguments(parser)  # --input FILE and the obscurance program's input flags
    parser.add_argument("--size", type=int, default=96, help="phantom size N (N^3 voxels)")
    parser.add_argument("--directions", type=figures.direction_count,
                        default=figures.DEFAULT_DIRECTIONS, help=figures.directions_help())
    parser.add_argument("--viewpoints", type=figures.direction_count, default=42,
                        help=figures.directions_help("candidate viewpoints", 42))
    parser.add_argument("--view", choices=("most", "least", "per-area"), default="most",
                        help="most salient, least salient or most salient per unit area view")
    parser.add_argument("--modulated", choices=("none", "multiply", "threshold"),
                        default="multiply",
                        help="second panel: opacity x saliency, or threshold 0.2 (with --gain)")
    parser.add_argument("--gain", type=float, default=1.0, help="gain of the threshold mode")
    parser.add_argument("--width", type=int, default=512, help="panel width and height")
    args = parser.parse_args(argv)

    image, opacity = make_volume(args)
    obscurance = vtkobscurance.vtkImageObscurance()
    obscurance.SetInputData(image)
    obscurance.SetNumberOfDirections(args.directions)
    saliency = vtkobscurance.vtkImageSaliency()
    saliency.SetInputConnection(obscurance.GetOutputPort())
    saliency.Update()

    views = vtkobscurance.vtkViewpointSaliency()
    views.SetInputData(image)
    views.SetSaliencyInputConnection(saliency.GetOutputPort())
    views.SetOpacityTransferFunction(opacity)
    views.SetNumberOfViewpoints(args.viewpoints)
    views.Update()
    chosen = {"most": views.GetMostSalientView(), "least": views.GetLeastSalientView(),
              "per-area": views.GetMostSalientPerUnitAreaView()}[args.view]
    if chosen < 0:
        print("viewpoint saliency failed", file=sys.stderr)
        return 1
    direction = [0.0, 0.0, 0.0]
    views.GetViewpointDirection(chosen, direction)
    table = views.GetOutput()
    print("%s salient view %d of %d: direction (%.3f, %.3f, %.3f), S(v) = %.4g, area %.4g"
          % (args.view, chosen, views.GetNumberOfViews(), *direction,
             table.GetValueByName(chosen, "Saliency").ToDouble(),
             table.GetValueByName(chosen, "ProjectedArea").ToDouble()))

    colours = blue_to_red()
    panels = [panel(saliency.GetOutput(), image, opacity, colours)]
    if args.modulated != "none":
        modulation = vtkobscurance.vtkImageSaliencyOpacity()
        modulation.SetInputData(image)
        modulation.SetSaliencyInputConnection(saliency.GetOutputPort())
        modulation.SetOpacityTransferFunction(opacity)
        if args.modulated == "threshold":
            modulation.SetModeToThresholdGain()
            modulation.SetGain(args.gain)
        modulation.Update()
        identity = vtkPiecewiseFunction()  # the modulated opacity is the opacity
        identity.AddPoint(0.0, 0.0)
        identity.AddPoint(1.0, 1.0)
        panels.append(panel(saliency.GetOutput(), modulation.GetOutput(), identity, colours))

    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(args.width * len(panels), args.width)
    for i, volume in enumerate(panels):
        renderer = vtkRenderer()
        renderer.SetViewport(i / len(panels), 0.0, (i + 1) / len(panels), 1.0)
        renderer.SetBackground(0.1, 0.1, 0.1)
        renderer.AddVolume(volume)
        views.PlaceCamera(renderer.GetActiveCamera(), chosen)
        renderer.ResetCameraClippingRange()
        if i == 0:
            bar = vtkScalarBarActor()
            bar.SetLookupTable(colours)
            bar.SetTitle("saliency")
            bar.SetNumberOfLabels(3)
            bar.SetPosition(0.86, 0.2)
            bar.SetWidth(0.1)
            bar.SetHeight(0.6)
            renderer.AddActor2D(bar)
        window.AddRenderer(renderer)
    window.Render()

    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.SetFileName(args.output)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    print("wrote", args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
