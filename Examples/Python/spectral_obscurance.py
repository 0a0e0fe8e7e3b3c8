#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Spectral obscurance: colour bleeding from occluders (Ruiz et al. 2008, section 3, Fig. 4).

With a colour transfer function, vtkImageObscurance also computes the spectral obscurance
W: the mean over directions of rho(d) times the colour of the nearest occluder, or the
ambient colour (white) for an open direction.  Shading with W instead of the grey O tints
each surface with the colour of what surrounds it: on the cube phantom the white floor turns
green near the green wall and blue near the blue one.  Three panels of the same view: plain
shading (plain.png), grey obscurance (modulate.png) and spectral obscurance (spectral.png),
and the three with captions, spectral_obscurance.png.

Without a display, run it under Xvfb:

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" python3 spectral_obscurance.py --output out

PYTHONPATH must hold the vtkobscurance package (<build>/lib/python3.11/dist-packages).
"""
import argparse
import sys

from vtkmodules.vtkCommonCore import vtkVersion

import vtkobscurance

import obscurance_figures as figures


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    figures.add_common_arguments(parser, phantom="cube", output="out/spectral_obscurance")
    parser.add_argument("--directions", type=figures.direction_count,
                        default=figures.DEFAULT_DIRECTIONS, help=figures.directions_help())
    parser.add_argument("--dmax", type=float,
                        help="maximum occluder distance, world units (default: 64 voxels)")
    parser.add_argument("--ambient-only", action="store_true",
                        help="multiply only VTK's ambient term (classic ambient occlusion) "
                             "instead of the whole shaded colour (the paper's eq. 5)")
    args = parser.parse_args(argv)
    figures.check_common_arguments(parser, args)

    image, preset = figures.load_volume(args)
    colour, opacity = figures.transfer_functions(preset, image.GetScalarRange())
    # One computation gives both the grey and the spectral obscurance.
    o = figures.obscurance(image, args.directions, args.dmax, "SquareRoot", opacity, colour)
    nearest = preset == "cube"
    panels = [
        figures.Panel("plain", "plain", image, colour, opacity, nearest=nearest),
        figures.Panel("modulate", "obscurance", image, colour, opacity, o, nearest=nearest),
        figures.Panel("spectral", "spectral obscurance", image, colour, opacity, o,
                      mode="spectral", nearest=nearest),
    ]
    for panel in panels[1:]:
        panel.shading.SetAmbientOnly(args.ambient_only)
    print("VTK %s, vtkobscurance %s" % (vtkVersion.GetVTKVersion(), vtkobscurance.__version__))
    figures.render_grid(panels, 3, args.size, args.output, "spectral_obscurance", image, preset)
    return 0


if __name__ == "__main__":
    sys.exit(main())
