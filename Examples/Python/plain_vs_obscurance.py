#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Plain volume rendering next to obscurance shading (Ruiz et al. 2008, eq. 5).

Three panels of the same view: VTK's plain Blinn-Phong shading (plain.png), the same shading
multiplied by the obscurance (obscurance.png, vtkObscuranceVolumeShading in Modulate mode)
and the obscurance volume itself (obscurance-only.png, grey, with the volume's opacity), and
the three side by side with captions (plain_vs_obscurance.png).  The cube phantom's concave
corner shows the contact shadow that obscurance adds.

Without a display, run it under Xvfb:

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" python3 plain_vs_obscurance.py --output out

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
    figures.add_common_arguments(parser, phantom="cube", output="out/plain_vs_obscurance")
    parser.add_argument("--directions", type=figures.direction_count,
                        default=figures.DEFAULT_DIRECTIONS, help=figures.directions_help())
    parser.add_argument("--dmax", type=float,
                        help="maximum occluder distance, world units (default: 64 voxels)")
    parser.add_argument("--rho", choices=figures.RHO_NAMES, default=figures.RHO_NAMES[
                            figures.vtkobscurance.vtkImageObscurance.SquareRoot],
                        help="distance function (default SquareRoot)")
    parser.add_argument("--density", choices=("opacity", "intensity"), default="opacity",
                        help="what occludes: the transfer function's opacity (default) or "
                             "the raw intensity")
    args = parser.parse_args(argv)
    figures.check_common_arguments(parser, args)

    image, preset = figures.load_volume(args)
    colour, opacity = figures.transfer_functions(preset, image.GetScalarRange())
    obscurance = figures.obscurance(image, args.directions, args.dmax, args.rho,
                                    opacity if args.density == "opacity" else None)
    nearest = preset == "cube"
    panels = [
        figures.Panel("plain", "plain", image, colour, opacity, nearest=nearest),
        figures.Panel("obscurance", "obscurance (%s, %d dirs)" % (args.rho, args.directions),
                      image, colour, opacity, obscurance, nearest=nearest),
        figures.Panel("obscurance-only", "obscurance volume", image, colour, opacity,
                      obscurance, mode="obscurance", nearest=nearest),
    ]
    print("VTK %s, vtkobscurance %s" % (vtkVersion.GetVTKVersion(), vtkobscurance.__version__))
    figures.render_grid(panels, 3, args.size, args.output, "plain_vs_obscurance", image, preset)
    return 0


if __name__ == "__main__":
    sys.exit(main())
