#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""The low and high thresholds of obscurance shading (Ruiz et al. 2008, section 5.1, Fig. 1).

The obscurance O is remapped before it shades a sample: O < low becomes 0 (black), O > high
becomes 1 (unobscured), values in between keep their value.  Raising low turns more of the
volume black (more contrast); lowering high leaves more of it at its own colour; low = high
splits the volume into black and unshaded.  The default panels are the paper's: low = 0,
high = 1 (a); low = 0.4, high = 0.6 (b); low = 0.6, high = 0.7 with every colour white (c).
Low and high are shader uniforms: changing them needs no new obscurance computation, which
is what makes them interactive (see ObscuranceViewer).

Each setting is LOW:HIGH or LOW:HIGH:white.  Writes <output>/low<L>-high<H>.png per panel
and the row with captions, <output>/fig1_low_high.png.  Without a display, run it under Xvfb:

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" python3 fig1_low_high.py --output out \\
        --settings 0:1 0.5:1 0:0.5 0.5:0.5

PYTHONPATH must hold the vtkobscurance package (<build>/lib/python3.11/dist-packages).
"""
import argparse
import sys

from vtkmodules.vtkCommonCore import vtkVersion

import vtkobscurance

import obscurance_figures as figures


def setting(text):
    """argparse type: LOW:HIGH or LOW:HIGH:white, 0 <= LOW <= HIGH <= 1."""
    parts = text.split(":")
    try:
        if len(parts) not in (2, 3) or (len(parts) == 3 and parts[2] != "white"):
            raise ValueError
        low, high = float(parts[0]), float(parts[1])
    except ValueError:
        raise argparse.ArgumentTypeError("%r is not LOW:HIGH or LOW:HIGH:white" % text)
    if not 0.0 <= low <= high <= 1.0:
        raise argparse.ArgumentTypeError("%r: need 0 <= LOW <= HIGH <= 1" % text)
    return low, high, len(parts) == 3


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    figures.add_common_arguments(parser, phantom="spheres", output="out/fig1_low_high")
    parser.add_argument("--settings", type=setting, nargs="+",
                        default=[(0.0, 1.0, False), (0.4, 0.6, False), (0.6, 0.7, True)],
                        metavar="LOW:HIGH[:white]",
                        help="one panel per setting (default 0:1 0.4:0.6 0.6:0.7:white)")
    parser.add_argument("--directions", type=figures.direction_count,
                        default=figures.DEFAULT_DIRECTIONS, help=figures.directions_help())
    args = parser.parse_args(argv)
    figures.check_common_arguments(parser, args)

    image, preset = figures.load_volume(args)
    colour, opacity = figures.transfer_functions(preset, image.GetScalarRange())
    white, _ = figures.transfer_functions(preset, image.GetScalarRange(), white=True)
    # One obscurance for every panel: low and high only change the shading.
    o = figures.obscurance(image, args.directions, opacity=opacity)
    panels = []
    for low, high, is_white in args.settings:
        panels.append(figures.Panel(
            "low%g-high%g%s" % (low, high, "-white" if is_white else ""),
            "low %g, high %g%s" % (low, high, ", white" if is_white else ""), image,
            white if is_white else colour, opacity, o, low=low, high=high,
            nearest=preset == "cube"))
    print("VTK %s, vtkobscurance %s" % (vtkVersion.GetVTKVersion(), vtkobscurance.__version__))
    figures.render_grid(panels, len(panels), args.size, args.output, "fig1_low_high", image,
                        preset)
    return 0


if __name__ == "__main__":
    sys.exit(main())
