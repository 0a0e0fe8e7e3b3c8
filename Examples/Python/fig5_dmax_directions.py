#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""The obscurance volume for several dmax and numbers of directions (Ruiz et al. 2008, Fig. 5).

The paper's row: 162 directions with dmax 8, 64 and 256 voxels, then dmax 64 with 12 and 42
directions, the square-root rho throughout, shown as the obscurance itself (grey, with the
volume's opacity: vtkObscuranceVolumeShading's ObscuranceOnly mode).  A larger dmax finds
more occluders, so the images darken as dmax grows; 12 directions are enough while editing,
42 for a final image, 162 for the paper's quality (see docs/error-vs-runtime.md).  The
aneurism of the paper is computed from its intensity (the default here); a CT is better
computed from its opacity (--density opacity).

Writes <output>/nd<N>-dmax<D>.png for each panel and the row with captions,
<output>/fig5_dmax_directions.png.  dmax values are in voxels (times the smallest spacing).
Without a display, run it under Xvfb:

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" python3 fig5_dmax_directions.py \\
        --input ../shared/data/aneurism.vti --preset angiography --output out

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
    figures.add_common_arguments(parser, phantom="vessels", output="out/fig5_dmax_directions")
    parser.add_argument("--dmax-values", type=float, nargs="+", default=[8, 64, 256],
                        metavar="D", help="dmax of the first panels, in voxels (default "
                                          "8 64 256)")
    parser.add_argument("--reference-directions", type=figures.direction_count, default=162,
                        metavar="N", help="directions of the dmax panels (default 162)")
    parser.add_argument("--directions-values", type=figures.direction_count, nargs="*",
                        default=[12, 42], metavar="N",
                        help="directions of the last panels (default 12 42)")
    parser.add_argument("--reference-dmax", type=float, default=64, metavar="D",
                        help="dmax of the direction panels, in voxels (default 64)")
    parser.add_argument("--density", choices=("intensity", "opacity"), default="intensity",
                        help="what occludes: the raw intensity (default, as for the paper's "
                             "aneurism) or the transfer function's opacity")
    args = parser.parse_args(argv)
    figures.check_common_arguments(parser, args)
    if min(args.dmax_values + [args.reference_dmax]) <= 0:
        parser.error("dmax values must be positive")

    image, preset = figures.load_volume(args)
    colour, opacity = figures.transfer_functions(preset, image.GetScalarRange())
    voxel = min(image.GetSpacing())
    settings = [(args.reference_directions, d) for d in args.dmax_values]
    settings += [(n, args.reference_dmax) for n in args.directions_values]
    panels = []
    for directions, dmax in settings:
        o = figures.obscurance(image, directions, dmax * voxel, "SquareRoot",
                               opacity if args.density == "opacity" else None)
        panels.append(figures.Panel("nd%d-dmax%g" % (directions, dmax),
                                    "nd=%d, dmax=%g" % (directions, dmax), image, colour,
                                    opacity, o, mode="obscurance", nearest=preset == "cube"))
    print("VTK %s, vtkobscurance %s" % (vtkVersion.GetVTKVersion(), vtkobscurance.__version__))
    figures.render_grid(panels, len(panels), args.size, args.output, "fig5_dmax_directions",
                        image, preset)
    return 0


if __name__ == "__main__":
    sys.exit(main())
