#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Small versions of the gallery's scenes: does each picture show its effect?

    check_gallery_effects.py --exe PATH --work DIR FIGURE [--json FILE]

FIGURE is one of:
  bleeding    the cube phantom set up for colour bleeding (scripts/cube-colour-bleeding.tf,
              --density opacity): the floor's blue/red ratio near the blue wall against far
              from it, in the spectral image over the plain one, must be above 1.04 (the
              gallery's 320-pixel render of the same scene at 128^3 measures about 1.09); with the phantom's own look (the floor densest,
              never occluded by the walls) it must stay below 1.02, which shows that the
              measure sees the scene and not the renderer.
  rho         the four rho functions at dmax 8 (the gallery's rho row uses a dmax of an eighth
              of the volume, where the functions differ most); dmax: 2, 16, 64 voxels (the
              gallery's 8/64/256 of a 256^3 volume, scaled to the 64^3 phantom); directions:
              12, 42, 162.  Every pair of panels must differ by a mean of at least 1 grey level
              over the visible pixels, and by more than 3 times the renderer's run-to-run noise
              (the same panel rendered twice).  rho also needs the 99th percentile of each
              pair with all-or-nothing or square root at 8 levels or more (visible side by
              side); linear and exponential are close by definition (1 - exp(-x) = x - x^2/2
              + ..., at most 0.37 apart on [0, 1]), so they need only the mean.
  lowhigh     low/high 0/1, 0.3/0.7, 0.5/0.5 (Fig. 1): the RMS contrast must grow by at
              least 10% from one to the next.

Scenes: phantoms only (no data needed), 64^3, 128 x 128 pixels.  Exit status 0 when every
check holds, 1 otherwise; every measure is printed.
"""
import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import gallery_measures as measures  # noqa: E402

FAILURES = []


def check(condition, message):
    print(("ok:   " if condition else "FAIL: ") + message, flush=True)
    if not condition:
        FAILURES.append(message)


class Scene:
    def __init__(self, exe, work):
        self.exe, self.work = exe, work
        os.makedirs(work, exist_ok=True)

    def render(self, name, arguments):
        png = os.path.join(self.work, name + ".png")
        command = [self.exe] + arguments + ["--size", "128", "--png", png, "--quiet"]
        result = subprocess.run(command, capture_output=True, text=True)
        if result.returncode != 0:
            sys.stderr.write(" ".join(command) + "\n" + result.stdout + result.stderr)
            raise SystemExit("FAIL: obscurance exited with %d" % result.returncode)
        return png


def bleeding(scene):
    cube = ["--phantom", "cube", "--phantom-size", "64", "--azimuth", "135", "--elevation", "30"]
    tf = ["--tf", os.path.join(ROOT, "scripts", "cube-colour-bleeding.tf"),
          "--density", "opacity"]
    out = {}
    for look, extra in (("bleeding", tf), ("own", [])):
        plain = scene.render("cube-%s-plain" % look, cube + extra + ["--mode", "plain"])
        spectral = scene.render("cube-%s-spectral" % look, cube + extra + ["--mode", "spectral"])
        out[look] = measures.colour_bleeding(plain, spectral)
        print(look, json.dumps(out[look]))
    tint, control = out["bleeding"]["tint"], out["own"]["tint"]
    check(tint is not None and tint > 1.04,
          "colour bleeding: the floor near the blue wall is bluer by %s (needs > 1.04)" % tint)
    check(control is not None and control < 1.02,
          "control: with the phantom's own look the tint is %s (needs < 1.02)" % control)
    return out


def apart(scene, name, base, variants, p99_needed=None, p99_pairs=()):
    paths = [scene.render("%s-%d" % (name, i), base + v) for i, v in enumerate(variants)]
    again = scene.render("%s-0-again" % name, base + variants[0])
    result = measures.panels_apart(paths, (paths[0], again))
    print(name, json.dumps(result))
    floor = max(1.0, 3.0 * result["noise_mean"])
    for pair in result["pairs"]:
        check(pair["mean"] >= floor,
              "%s: panels %d and %d differ by %.2f levels on average (needs >= %.2f: 1 level "
              "and 3x the run-to-run noise %.2f)" % (name, pair["a"], pair["b"], pair["mean"], floor,
                                           result["noise_mean"]))
        if p99_needed is not None and (pair["a"] in p99_pairs or pair["b"] in p99_pairs):
            check(pair["p99"] >= p99_needed,
                  "%s: panels %d and %d: 99th percentile %.1f levels (needs >= %g)" %
                  (name, pair["a"], pair["b"], pair["p99"], p99_needed))
    return result


def vessels():
    return ["--phantom", "vessels", "--phantom-size", "64", "--azimuth", "20", "--elevation",
            "10", "--zoom", "1.3", "--mode", "obscurance-only"]


def lowhigh(scene):
    base = ["--phantom", "vessels", "--phantom-size", "64", "--azimuth", "20", "--elevation",
            "10", "--zoom", "1.3", "--mode", "low-high"]
    values = []
    for low, high in (("0", "1"), ("0.3", "0.7"), ("0.5", "0.5")):
        png = scene.render("lowhigh-%s-%s" % (low, high), base + ["--low", low, "--high", high])
        values.append(measures.contrast(png))
    print("lowhigh contrast", values)
    check(values[1] >= 1.1 * values[0] and values[2] >= 1.1 * values[1],
          "low/high: RMS contrast %.1f -> %.1f -> %.1f levels (each needs +10%%)" % tuple(values))
    return {"contrast": values}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--exe", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--json")
    parser.add_argument("figure", choices=["bleeding", "rho", "dmax", "directions", "lowhigh"])
    args = parser.parse_args()
    scene = Scene(args.exe, os.path.join(args.work, args.figure))
    if args.figure == "bleeding":
        result = bleeding(scene)
    elif args.figure == "rho":
        result = apart(scene, "rho", vessels() + ["--dmax", "8"], [["--rho", r] for r in
                       ("all-or-nothing", "linear", "exponential", "sqrt")], p99_needed=8,
                       p99_pairs=(0, 3))
    elif args.figure == "dmax":
        # 64^3 at spacing 1: the gallery's 8/64/256 of 256 voxels are 2/16/64 here.
        result = apart(scene, "dmax", vessels(), [["--dmax", d] for d in ("2", "16", "64")])
    elif args.figure == "directions":
        result = apart(scene, "directions", vessels(),
                       [["--directions", d] for d in ("12", "42", "162")])
    else:
        result = lowhigh(scene)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(result, f, indent=1)
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
