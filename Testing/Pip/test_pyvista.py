# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Rendering test of the PyVista helpers (add_obscurance_volume, shade_volume) on pip's VTK.

PyVista screenshots (200x200) of a 48^3 volume with and without obscurance: O = 0.5 gives
128/255 of the plain image over the volume's pixels, O = 1 the plain image; a numpy
obscurance indexed [z, y, x] and the same one flat in x-fastest order give the same image;
the returned shading changes the next render; the default (smart) mapper is refused.
Prints one line per check; exits 0 when all pass, 1 otherwise, 77 (SKIPPED) without PyVista.

Run under Xvfb:  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" python test_pyvista.py
It uses the installed package vtkobscurance when it imports, else the source folder
$VTKOBSCURANCE_PYTHON_DIR (default: ../../Python/vtkobscurance from this file).
"""

import importlib
import os
import sys
import types

try:
    import pyvista as pv
except ImportError as error:
    print("SKIPPED: pyvista is not importable (%s)" % error)
    sys.exit(77)
import numpy as np


def import_helpers():
    """vtkobscurance.pyvista: from the installed package, or from the source folder loaded
    as a package without its __init__.py (which imports the compiled module)."""
    try:
        import vtkobscurance  # noqa: F401 (installed?)
        name = "vtkobscurance"
    except ImportError:
        here = os.path.dirname(os.path.abspath(__file__))
        source = os.environ.get("VTKOBSCURANCE_PYTHON_DIR") or os.path.join(
            here, "..", "..", "Python", "vtkobscurance")
        name = "_vtkobscurance_source"
        package = types.ModuleType(name)
        package.__path__ = [os.path.abspath(source)]
        sys.modules[name] = package
    return importlib.import_module(name + ".pyvista")


helpers = import_helpers()

N = 48
SIZE = (200, 200)
HALF = 128.0 / 255.0
# As in test_shading.py: 8-bit texels and 8-bit pixels put O = 0.5 at 0.502 .. 0.503.
RATIO_TOLERANCE = 0.01
VOLUME = dict(scalars="density", cmap="gray", opacity=[0.0, 0.0, 0.2, 0.5], clim=(0, 255),
              show_scalar_bar=False)

failures = []
passes = []


def check(name, ok, detail):
    print("%s %s: %s" % ("PASS" if ok else "FAIL", name, detail))
    sys.stdout.flush()
    (passes if ok else failures).append(name)


def make_grid():
    grid = pv.ImageData(dimensions=(N, N, N))
    x = np.linspace(-1, 1, N)
    X, Y, Z = np.meshgrid(x, x, x, indexing="ij")
    density = 255 * np.clip(1 - np.sqrt(X ** 2 + Y ** 2 + Z ** 2), 0, 1)
    grid.point_data["density"] = density.ravel(order="F").astype(np.float32)
    return grid


def screenshot(add):
    """A screenshot of a new plotter after add(plotter); returns (image, add's result)."""
    plotter = pv.Plotter(off_screen=True, window_size=SIZE)
    plotter.background_color = "black"
    result = add(plotter)
    image = plotter.screenshot(return_img=True).astype(np.float64)
    return image, result, plotter


def volume_ratio(image, plain):
    """Mean over the volume's pixels (those not black in the plain image), image / plain."""
    mask = plain.sum(axis=2) > 0
    return image[mask].mean() / plain[mask].mean(), int(mask.sum())


def main():
    import vtk

    print("VTK %s, PyVista %s, helpers from %s" % (vtk.vtkVersion.GetVTKVersion(),
                                                   pv.__version__, helpers.__file__))
    grid = make_grid()
    plain, _, plotter = screenshot(lambda p: p.add_volume(grid, mapper="gpu", **VOLUME))
    plotter.close()
    check("plain screenshot has a volume", plain.mean() > 2, "mean %.4f" % plain.mean())

    for value, expected in ((0.5, HALF), (1.0, 1.0)):
        obscurance = np.full(grid.dimensions, value)
        image, shading, plotter = screenshot(
            lambda p: helpers.add_obscurance_volume(p, grid, obscurance, **VOLUME))
        r, pixels = volume_ratio(image, plain)
        ok = abs(r - expected) <= RATIO_TOLERANCE if value < 1 else np.abs(image - plain).max() == 0
        check("add_obscurance_volume, O = %g" % value, ok and shading.IsActive(),
              "ratio over %d volume pixels %.4f (expected %.4f), max |difference| to plain %.1f"
              % (pixels, r, expected, np.abs(image - plain).max()))
        if value == 0.5:
            shading.SetLowHigh(0.6, 1.0)
            plotter.render()  # PyVista does not see the shading change: render again
            black = plotter.screenshot(return_img=True).astype(np.float64)
            check("the returned shading changes the next render (Low 0.6: black)",
                  black.max() == 0, "max %.1f" % black.max())
        plotter.close()

    # An ImageData obscurance with the grid's own array, on an actor from add_volume.
    shaded_grid = grid.copy()
    shaded_grid.point_data["Obscurance"] = np.full(grid.n_points, 0.5, np.float32)

    def shade_existing(p):
        actor = p.add_volume(shaded_grid, mapper="gpu", **VOLUME)
        return helpers.shade_volume(actor, shaded_grid)

    image, shading, plotter = screenshot(shade_existing)
    r, pixels = volume_ratio(image, plain)
    check("shade_volume with an ImageData obscurance, O = 0.5", abs(r - HALF) <= RATIO_TOLERANCE,
          "ratio %.4f over %d pixels" % (r, pixels))
    plotter.close()

    # Orientation: a ramp along x as a [z, y, x] array and as a flat x-fastest array.
    ramp = np.linspace(0.2, 1.0, N)
    along_x = np.broadcast_to(ramp[None, None, :], (N, N, N))
    flat_x = np.tile(ramp, N * N)
    along_z = np.broadcast_to(ramp[:, None, None], (N, N, N))
    images = {}
    for name, values in (("x", along_x), ("x flat", flat_x), ("z", along_z)):
        images[name], _, plotter = screenshot(
            lambda p: helpers.add_obscurance_volume(p, grid, values, **VOLUME))
        plotter.close()
    same = np.abs(images["x"] - images["x flat"]).max()
    other = np.abs(images["x"] - images["z"]).max()
    check("numpy obscurance: [z, y, x] array and x-fastest flat array agree",
          same == 0 and other > 10,
          "max |difference| %.1f (ramp along z instead: %.1f)" % (same, other))

    try:
        _, _, plotter = screenshot(lambda p: helpers.shade_volume(
            p.add_volume(grid, mapper="smart", **VOLUME), np.full(grid.dimensions, 0.5)))
        plotter.close()
        check("the smart mapper is refused", False, "no error")
    except ValueError as error:
        check("the smart mapper is refused", "mapper='gpu'" in str(error), str(error))

    print("%d passed, %d failed" % (len(passes), len(failures)))
    if failures:
        print("FAILED: " + "; ".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
