# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Runs one of the figure examples of Examples/Python at a small size and checks what its
PNGs show, not only that they exist: each check is a property the figure is meant to
demonstrate (obscurance darkens, rho orders the brightness, dmax darkens, low/high move it,
spectral obscurance tints, saliency thresholds remove voxels).

    TestFigureExamples.py --examples Examples/Python --output DIR EXAMPLE

EXAMPLE is the script's name without .py.  Needs an X display (scripts/test.sh gives one)
and PYTHONPATH holding vtkobscurance.
"""
import argparse
import os
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

SIZE = 96  # panel pixels
BACKGROUND = np.array([0.08, 0.08, 0.1]) * 255

# Small, fast runs; the properties checked hold at any size.
RUNS = {
    "plain_vs_obscurance": ["--phantom", "cube", "--volume", "32", "--directions", "12"],
    "distance_functions": ["--phantom", "cube", "--volume", "32", "--directions", "12",
                           "--mode", "modulate"],
    "fig5_dmax_directions": ["--phantom", "cube", "--volume", "32", "--dmax-values", "2", "8",
                             "32", "--reference-directions", "42", "--directions-values", "12",
                             "162", "--reference-dmax", "8"],
    "fig1_low_high": ["--phantom", "cube", "--volume", "32", "--directions", "12",
                      "--settings", "0:1", "0.8:1", "0:0.8", "0.6:0.6:white"],
    "spectral_obscurance": ["--phantom", "cube", "--volume", "32", "--directions", "12"],
    # Threshold 0.5, not the paper's 0.2: on this small phantom nearly every visible voxel
    # is above 0.2, and the check needs voxels to remove.
    "saliency_views": ["--phantom", "vessels", "--volume", "40", "--directions", "12",
                       "--viewpoints", "12", "--threshold", "0.5"],
}

failures = []


def check(condition, what):
    print(("ok: " if condition else "FAILED: ") + what)
    if not condition:
        failures.append(what)


def read(output, name, width=SIZE, height=SIZE):
    """The PNG as a float array [row, column, channel] (RGB)."""
    path = os.path.join(output, name + ".png")
    if not os.path.isfile(path):
        check(False, "%s exists" % path)
        raise SystemExit(1)
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    check((w, h) == (width, height), "%s is %dx%d (got %dx%d)" % (name, width, height, w, h))
    scalars = vtk_to_numpy(image.GetPointData().GetScalars())
    return scalars.reshape(h, w, -1)[:, :, :3].astype(float)


def foreground(*images):
    """Pixels where any of the images differs from the background."""
    mask = np.zeros(images[0].shape[:2], dtype=bool)
    for image in images:
        mask |= np.abs(image - BACKGROUND).max(axis=2) > 12
    return mask


def mean_luminance(image, mask):
    return float((image[mask] @ np.array([0.2126, 0.7152, 0.0722])).mean())


def saturation(image, mask):
    """Mean of max - min channel over the mask (0 for greys)."""
    pixels = image[mask]
    return float((pixels.max(axis=1) - pixels.min(axis=1)).mean())


def check_plain_vs_obscurance(out):
    plain, shaded, only = (read(out, n) for n in ("plain", "obscurance", "obscurance-only"))
    read(out, "plain_vs_obscurance", 3 * SIZE)
    mask = foreground(plain)
    check(mask.mean() > 0.1, "the cube covers more than 10%% of the panel (%.2f)" % mask.mean())
    lp, lo = mean_luminance(plain, mask), mean_luminance(shaded, mask)
    print("mean luminance: plain %.1f, obscurance %.1f" % (lp, lo))
    check(lo < lp - 3.0, "obscurance darkens the cube")
    check(saturation(only, foreground(only)) < 3.0, "the obscurance volume is grey")


def check_distance_functions(out):
    images = [read(out, n) for n in ("AllOrNothing", "Exponential", "Linear", "SquareRoot")]
    read(out, "distance_functions", 4 * SIZE)
    mask = foreground(*images)
    means = [mean_luminance(i, mask) for i in images]
    print("mean luminance: all-or-nothing %.2f, exponential %.2f, linear %.2f, "
          "square root %.2f" % tuple(means))
    # rho_AON = 0 <= 1 - exp(-x) <= x <= sqrt(x) for x = d / dmax in [0, 1], per voxel.
    check(all(a <= b + 0.3 for a, b in zip(means, means[1:])),
          "brightness grows: all-or-nothing <= exponential <= linear <= square root")
    check(means[0] < means[3] - 2.0, "all-or-nothing is clearly darker than square root")


def check_fig5(out):
    dmax = [read(out, "nd42-dmax%g" % d) for d in (2, 8, 32)]
    coarse, fine = read(out, "nd12-dmax8"), read(out, "nd162-dmax8")
    read(out, "fig5_dmax_directions", 5 * SIZE)
    mask = foreground(*dmax)
    means = [mean_luminance(i, mask) for i in dmax]
    print("mean luminance for dmax 2, 8, 32: %.2f, %.2f, %.2f" % tuple(means))
    check(means[0] >= means[1] - 0.3 and means[1] >= means[2] - 0.3,
          "a larger dmax gives a darker obscurance")
    check(means[0] > means[2] + 2.0, "dmax 2 is clearly lighter than dmax 32")
    difference = float(np.abs(coarse - fine)[foreground(coarse, fine)].mean())
    print("mean difference 12 vs 162 directions: %.2f" % difference)
    check(difference > 0.2, "12 and 162 directions give different obscurances")
    check(saturation(fine, foreground(fine)) < 3.0, "the obscurance volume is grey")


def check_fig1(out):
    base, low, high = (read(out, n) for n in ("low0-high1", "low0.8-high1", "low0-high0.8"))
    split = read(out, "low0.6-high0.6-white")
    read(out, "fig1_low_high", 4 * SIZE)
    mask = foreground(base, low, high)
    lb, ll, lh = (mean_luminance(i, mask) for i in (base, low, high))
    print("mean luminance: 0:1 %.2f, 0.8:1 %.2f, 0:0.8 %.2f" % (lb, ll, lh))
    check(ll < lb - 1.0, "raising low darkens")
    check(lh > lb + 1.0, "lowering high brightens")
    check(saturation(split, foreground(split)) < 3.0, "the white setting is grey")


def check_spectral(out):
    plain, grey, spectral = (read(out, n) for n in ("plain", "modulate", "spectral"))
    read(out, "spectral_obscurance", 3 * SIZE)
    # The white floor: bright grey pixels of the plain rendering.
    floor = (plain.min(axis=2) > 60) & (plain.max(axis=2) - plain.min(axis=2) < 10)
    check(floor.sum() > 50, "the white floor is visible (%d pixels)" % floor.sum())
    sg, ss = saturation(grey, floor), saturation(spectral, floor)
    print("floor saturation: grey obscurance %.2f, spectral %.2f" % (sg, ss))
    check(sg < 3.0, "grey obscurance keeps the floor grey")
    check(ss > sg + 2.0, "spectral obscurance tints the floor (colour bleeding)")


def check_saliency_views(out):
    most, least = read(out, "fig6-most-saliency"), read(out, "fig6-least-saliency")
    read(out, "fig6-per-area-saliency")
    for key in ("most", "least", "per-area"):
        read(out, "fig6-%s-multiply" % key)
    read(out, "fig6", 3 * SIZE, 2 * SIZE)
    mask = foreground(most)
    check(mask.mean() > 0.02, "the vessels are visible in the most salient view")
    reds = (most[mask][:, 0] > most[mask][:, 2] + 20).sum()
    blues = (most[mask][:, 2] > most[mask][:, 0] + 20).sum()
    check(reds > 0 and blues > 0, "saliency colours span blue to red (%d red, %d blue pixels)"
          % (reds, blues))
    difference = float(np.abs(most - least)[foreground(most, least)].mean())
    check(difference > 2.0, "the most and least salient views differ (%.1f)" % difference)
    original, gain1, gain2 = (read(out, n) for n in (
        "fig7-original", "fig7-threshold-gain1", "fig7-threshold-gain2"))
    read(out, "fig7", 3 * SIZE)
    covered = [foreground(i).sum() for i in (original, gain1, gain2)]
    print("covered pixels: original %d, threshold gain 1 %d, gain 2 %d" % tuple(covered))
    check(covered[1] < 0.9 * covered[0], "the threshold makes low-saliency voxels transparent")
    m = foreground(gain1, gain2)
    check(mean_luminance(gain2, m) > mean_luminance(gain1, m) + 0.5,
          "gain 2 makes the salient voxels more opaque")


CHECKS = {
    "plain_vs_obscurance": check_plain_vs_obscurance,
    "distance_functions": check_distance_functions,
    "fig5_dmax_directions": check_fig5,
    "fig1_low_high": check_fig1,
    "spectral_obscurance": check_spectral,
    "saliency_views": check_saliency_views,
}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--examples", required=True, help="the Examples/Python folder")
    parser.add_argument("--output", required=True, help="a scratch folder")
    parser.add_argument("example", choices=sorted(CHECKS))
    args = parser.parse_args()
    out = os.path.join(args.output, args.example)
    # Stale PNGs of an earlier run must not pass for this one's.
    if os.path.isdir(out):
        for name in os.listdir(out):
            if name.endswith(".png"):
                os.remove(os.path.join(out, name))
    command = [sys.executable, os.path.join(args.examples, args.example + ".py"),
               "--size", str(SIZE), "--output", out] + RUNS[args.example]
    print(" ".join(command), flush=True)
    result = subprocess.run(command)
    check(result.returncode == 0, "%s exits with 0 (got %d)" % (args.example, result.returncode))
    if result.returncode == 0:
        CHECKS[args.example](out)
    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
