#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""The most and least salient views and saliency-driven opacity (Ruiz et al. 2008, Figs. 6, 7).

The voxel saliency is the magnitude of the obscurance gradient (vtkImageSaliency); the
saliency of a viewpoint is the saliency its image shows (vtkViewpointSaliency, eq. 6), and
ranking the candidate viewpoints gives the most salient view, the least salient one and the
most salient per unit of projected area.

Fig. 6 (<output>/fig6.png): one column per view (most, least, per unit area); the top row
shows the volume coloured by saliency from blue (0) to red (1) with its own opacity
(fig6-<view>-saliency.png), the bottom row the obscurance-shaded volume with its opacity
multiplied by the saliency (fig6-<view>-multiply.png).
Fig. 7 (<output>/fig7.png): the most salient view with obscurance shading (fig7-original.png),
then with the voxels of saliency below 0.2 made transparent, keeping the opacity of the
others (fig7-threshold-gain1.png) or doubling it (fig7-threshold-gain2.png).  The opacity
modulation runs in the shader (vtkObscuranceVolumeShading's SaliencyOpacityMode); the CPU
filter vtkImageSaliencyOpacity computes the same values.

Without a display, run it under Xvfb:

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" python3 saliency_views.py --output out

PYTHONPATH must hold the vtkobscurance package (<build>/lib/python3.11/dist-packages).
"""
import argparse
import sys

from vtkmodules.vtkImagingCore import vtkImageAppendComponents, vtkImageCast
from vtkmodules.vtkRenderingCore import vtkColorTransferFunction

import vtkobscurance

import obscurance_figures as figures

VIEWS = (("most", "most salient"), ("least", "least salient"),
         ("per-area", "most salient per area"))


def saliency_colours():
    """Blue (0), cyan, green, yellow, red (1): hue interpolation."""
    colours = vtkColorTransferFunction()
    colours.SetColorSpaceToHSV()
    colours.HSVWrapOff()
    colours.AddRGBPoint(0.0, 0.0, 0.0, 1.0)
    colours.AddRGBPoint(1.0, 1.0, 0.0, 0.0)
    return colours


def saliency_and_scalars(saliency, image):
    """A two-component float image: the saliency (colour) and the scalars (opacity)."""
    append = vtkImageAppendComponents()
    for data in (saliency, image):
        cast = vtkImageCast()
        cast.SetInputData(data)
        cast.SetOutputScalarTypeToFloat()
        append.AddInputConnection(cast.GetOutputPort())
    append.Update()
    return append.GetOutput()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    figures.add_common_arguments(parser, phantom="vessels", output="out/saliency_views")
    parser.add_argument("--directions", type=figures.direction_count,
                        default=figures.DEFAULT_DIRECTIONS, help=figures.directions_help())
    parser.add_argument("--viewpoints", type=figures.direction_count, default=42,
                        help=figures.directions_help("candidate viewpoints", 42))
    parser.add_argument("--threshold", type=float, default=0.2,
                        help="Fig. 7 saliency threshold, in [0, 1] (default 0.2)")
    args = parser.parse_args(argv)
    figures.check_common_arguments(parser, args)
    if not 0.0 <= args.threshold <= 1.0:
        parser.error("--threshold must be in [0, 1]")

    image, preset = figures.load_volume(args)
    colour, opacity = figures.transfer_functions(preset, image.GetScalarRange())
    o = figures.obscurance(image, args.directions, opacity=opacity)
    saliency = vtkobscurance.vtkImageSaliency()
    saliency.SetInputData(o)
    saliency.Update()

    views = vtkobscurance.vtkViewpointSaliency()
    views.SetInputData(image)
    views.SetSaliencyInputConnection(saliency.GetOutputPort())
    views.SetOpacityTransferFunction(opacity)
    views.SetNumberOfViewpoints(args.viewpoints)
    views.Update()
    chosen = [views.GetMostSalientView(), views.GetLeastSalientView(),
              views.GetMostSalientPerUnitAreaView()]
    if min(chosen) < 0:
        raise SystemExit("viewpoint saliency failed (see the error above)")
    table = views.GetOutput()
    for (key, label), view in zip(VIEWS, chosen):
        direction = [0.0, 0.0, 0.0]
        views.GetViewpointDirection(view, direction)
        print("%s view %d of %d: direction (%.3f, %.3f, %.3f), S(v) = %.4g, area %.4g"
              % (label, view, views.GetNumberOfViews(), *direction,
                 table.GetValueByName(view, "Saliency").ToDouble(),
                 table.GetValueByName(view, "ProjectedArea").ToDouble()))

    # Fig. 6: saliency colours on top, opacity x saliency below, one column per view.
    coloured = saliency_and_scalars(saliency.GetOutput(), image)
    blue_to_red = saliency_colours()
    panels = []
    for key, label in VIEWS:
        panels.append(figures.Panel("fig6-%s-saliency" % key, label, coloured, blue_to_red,
                                    opacity, shade=False, dependent=True))
    for key, label in VIEWS:
        panel = figures.Panel("fig6-%s-multiply" % key, "opacity x saliency", image, colour,
                              opacity, o)
        panel.shading.SetSaliencyImage(saliency.GetOutput())
        panel.shading.SetSaliencyOpacityModeToMultiply()
        panels.append(panel)

    def fig6_camera(index, camera):
        views.PlaceCamera(camera, chosen[index % 3])

    figures.render_grid(panels, 3, args.size, args.output, "fig6", image, preset, fig6_camera)

    # Fig. 7: the most salient view, original and thresholded.
    panels = [figures.Panel("fig7-original", "original", image, colour, opacity, o)]
    for gain in (1.0, 2.0):
        panel = figures.Panel("fig7-threshold-gain%g" % gain,
                              "S < %g transparent, gain %g" % (args.threshold, gain),
                              image, colour, opacity, o)
        panel.shading.SetSaliencyImage(saliency.GetOutput())
        panel.shading.SetSaliencyOpacityModeToThresholdGain()
        panel.shading.SetSaliencyThreshold(args.threshold)
        panel.shading.SetSaliencyGain(gain)
        panels.append(panel)

    def fig7_camera(index, camera):
        views.PlaceCamera(camera, chosen[0])

    figures.render_grid(panels, 3, args.size, args.output, "fig7", image, preset, fig7_camera)
    return 0


if __name__ == "__main__":
    sys.exit(main())
