#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""The four distance functions rho(d) of Ruiz et al. 2008 (Fig. 3 and Fig. 4), side by side.

One panel per function, same view, same dmax and directions: all-or-nothing (rho = 0,
ambient occlusion), linear (d / dmax), exponential (1 - exp(-d / dmax)) and square root
(sqrt(d / dmax), the paper's choice).  For every voxel the obscurance grows in that order,
so the images get lighter from left to right.  The default shows the paper's first row of
Fig. 4: the cube phantom (green, blue and white walls) with colour bleeding (spectral
obscurance); --mode modulate gives the third row (obscurance-based Blinn-Phong) and
--mode obscurance the second (the obscurance volume itself).

Writes <output>/<rho>.png for AllOrNothing, Linear, Exponential and SquareRoot, and the row
with captions, <output>/distance_functions.png.  Without a display, run it under Xvfb:

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" python3 distance_functions.py --output out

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
    figures.add_common_arguments(parser, phantom="cube", output="out/distance_functions")
    parser.add_argument("--mode", choices=("spectral", "modulate", "obscurance"),
                        default="spectral",
                        help="spectral: colour bleeding (default, Fig. 4 row 1); modulate: "
                             "obscurance x Blinn-Phong (row 3); obscurance: the volume (row 2)")
    parser.add_argument("--directions", type=figures.direction_count,
                        default=figures.DEFAULT_DIRECTIONS,
                        help=figures.directions_help() + "; the paper uses 162")
    parser.add_argument("--dmax", type=float,
                        help="maximum occluder distance, world units (default: 64 voxels, "
                             "as in the paper)")
    args = parser.parse_args(argv)
    figures.check_common_arguments(parser, args)

    image, preset = figures.load_volume(args)
    colour, opacity = figures.transfer_functions(preset, image.GetScalarRange())
    nearest = preset == "cube"
    panels = []
    for rho in figures.RHO_NAMES:
        o = figures.obscurance(image, args.directions, args.dmax, rho, opacity,
                               colour if args.mode == "spectral" else None)
        panels.append(figures.Panel(rho, rho, image, colour, opacity, o, mode=args.mode,
                                    nearest=nearest))
    print("VTK %s, vtkobscurance %s" % (vtkVersion.GetVTKVersion(), vtkobscurance.__version__))
    figures.render_grid(panels, 4, args.size, args.output, "distance_functions", image, preset)
    return 0


if __name__ == "__main__":
    sys.exit(main())
