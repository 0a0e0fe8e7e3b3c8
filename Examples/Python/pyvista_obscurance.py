#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""A CT shaded with obscurance in PyVista, with pip's vtk: plain and shaded side by side.

    pip install . pyvista        # from a checkout, in a venv (docs/python.md)
    python pyvista_obscurance.py --volume stanford_cthead.vti --output ct.png

The obscurance is computed from the same opacity the renderer uses (the volume's scalar
opacity function), so what is transparent does not occlude; then
vtkobscurance.pyvista.add_obscurance_volume draws the volume with it (Modulate: the colour
times the obscurance).  Without --volume, a synthetic head (a skull shell around a brain,
with a cavity) stands in.  Without a display, run it under Xvfb:

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" python pyvista_obscurance.py ...
"""
import argparse
import sys

import numpy as np
import pyvista as pv

import vtkobscurance
from vtkobscurance.pyvista import add_obscurance_volume


def synthetic_head(n):
    """A [z, y, x] int16 volume: soft tissue (100), a skull shell (1000), a brain (300)."""
    z, y, x = np.mgrid[0:n, 0:n, 0:n] / (n - 1.0) * 2.0 - 1.0
    r = np.sqrt(x * x + (y * 1.1) ** 2 + (z * 1.2) ** 2)
    volume = np.where(r < 0.95, 100, 0).astype(np.int16)
    volume[(r > 0.78) & (r < 0.9)] = 1000
    volume[r < 0.75] = 300
    volume[(np.abs(x) < 0.25) & (y > 0.3) & (r < 0.95)] = 0  # an opening, for the shadows
    return volume, (1.0, 1.0, 1.0)


def read_volume(path):
    grid = pv.read(path)
    nx, ny, nz = grid.dimensions
    values = np.asarray(grid.active_scalars).reshape(nz, ny, nx)
    return values, tuple(grid.spacing)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--volume", help="a .vti CT (default: a synthetic head)")
    parser.add_argument("--size", type=int, default=96, help="the synthetic head's size")
    parser.add_argument("--directions", type=int, default=vtkobscurance.DEFAULT_NUMBER_OF_DIRECTIONS,
                        choices=vtkobscurance.DIRECTION_COUNTS)
    parser.add_argument("--clim", type=float, nargs=2,
                        help="the colour and opacity range (default: the 85th percentile to "
                             "the maximum)")
    parser.add_argument("--window", type=int, nargs=2, default=(1000, 500))
    parser.add_argument("--output", default="pyvista_obscurance.png")
    args = parser.parse_args(argv)

    values, spacing = read_volume(args.volume) if args.volume else synthetic_head(args.size)
    grid = pv.ImageData(dimensions=values.shape[::-1], spacing=spacing)
    grid.point_data["density"] = values.ravel()  # [z, y, x] flattened: x fastest, VTK's order
    clim = args.clim or (float(np.percentile(values, 85)), float(values.max()))
    options = dict(scalars="density", cmap="copper", clim=clim, opacity="sigmoid_10",
                   shade=True, show_scalar_bar=False, mapper="gpu")

    plotter = pv.Plotter(off_screen=True, shape=(1, 2), window_size=tuple(args.window),
                         border=False)
    plotter.set_background("black")
    plotter.subplot(0, 0)
    plain = plotter.add_volume(grid, **options)
    plotter.add_text("plain", font_size=10, color="white")
    # The opacity the renderer uses is the density that occludes.
    opacity = plain.GetProperty().GetScalarOpacity()
    obscurance = vtkobscurance.obscurance(values, spacing=spacing, directions=args.directions,
                                          density_mode="Opacity", opacity=opacity,
                                          visible_voxels_only=True)
    plotter.subplot(0, 1)
    options.pop("mapper")
    add_obscurance_volume(plotter, grid, obscurance, **options)
    plotter.add_text("obscurance (%d directions)" % args.directions, font_size=10,
                     color="white")
    plotter.link_views()
    plotter.camera_position = "xz"
    plotter.camera.up = (0.0, 0.0, -1.0)
    plotter.camera.azimuth = 30
    plotter.camera.elevation = 10
    plotter.camera.zoom(1.3)
    plotter.screenshot(args.output)
    print("wrote", args.output, "mean obscurance of the visible voxels %.3f"
          % float(obscurance[obscurance < 1].mean() if (obscurance < 1).any() else 1.0))
    return 0


if __name__ == "__main__":
    sys.exit(main())
