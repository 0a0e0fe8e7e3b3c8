#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Renders the gallery of the paper's figures with the `obscurance` program.

Writes OUTPUT/gallery.md and its images in OUTPUT/gallery/ (default OUTPUT: the repository's
docs/ folder): plain vs obscurance shading; the four rho functions; dmax 8/64/256 and
12/42/162 directions (Fig. 5); low/high (Fig. 1); spectral obscurance; saliency maps and the
most and least salient views (Figs. 6, 7).  The scenes are the built-in phantoms (cube,
vessels) and, when the shared data folder has them, aneurism.vti and stanford_cthead.vti.
Needs an X display (scripts/demo.sh runs it under Xvfb when there is none).

    scripts/gallery.py [--build DIR] [--output DIR] [--size N] [--data DIR] [--quick]
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import gallery_measures as measures  # noqa: E402


def import_library(build):
    """The build's vtkobscurance: the gallery asks the library for its settings' names."""
    import glob
    sys.path[:0] = glob.glob(os.path.join(build, "lib", "python3*", "dist-packages"))
    import vtkobscurance
    return vtkobscurance


class Gallery:
    def __init__(self, args):
        self.exe = os.path.join(args.build, "bin", "obscurance")
        self.out = os.path.abspath(args.output)
        self.images = os.path.join(self.out, "gallery")
        # Volumes and reports of the runs: large, kept out of the output folder.
        self.work = tempfile.mkdtemp(prefix="obscurance-gallery-")
        self.size = args.size
        self.phantom = args.phantom_size
        self.lines = []
        self.renderer = ""
        # Every number the page prints, with the run it comes from (gallery/gallery.json).
        self.record = {"runs": {}, "measures": {}}
        # The machine's load: a gallery timed on a loaded machine is refused by the docs test
        # 'docs: the gallery was timed on an idle machine' (Testing/Docs/check_gallery_load.py).
        self.load = {"cores": os.cpu_count(), "start": list(os.getloadavg()),
                     "max_1min": os.getloadavg()[0]}

    def run(self, name, arguments):
        """Runs the program; returns its JSON report."""
        report = os.path.join(self.work, name + ".json")
        self.load["max_1min"] = max(self.load["max_1min"], os.getloadavg()[0])
        command = [self.exe] + arguments + ["--report-json", report, "--size", str(self.size),
                                            "--no-progress"]
        print("$ " + " ".join(os.path.relpath(a, ROOT) if a.startswith(ROOT) else a
                              for a in command), flush=True)
        result = subprocess.run(command, capture_output=True, text=True)
        if result.returncode != 0:
            sys.stderr.write(result.stdout + result.stderr)
            shutil.rmtree(self.work, ignore_errors=True)
            raise SystemExit("obscurance failed (status %d)" % result.returncode)
        with open(report) as f:
            data = json.load(f)
        self.record["runs"][name] = {"timings": data["timings"],
                                     "total_seconds": data["total_seconds"],
                                     "obscurance_seconds": round(self.seconds(data, "obscurance"), 2)}
        return data

    def png(self, name):
        return os.path.join(self.images, name + ".png")

    @staticmethod
    def seconds(report, prefix):
        return sum(t["seconds"] for t in report["timings"] if t["step"].startswith(prefix))

    def table(self, cells):
        """One markdown table row of images with their captions underneath."""
        self.lines.append("| " + " | ".join(c[1] for c in cells) + " |")
        self.lines.append("|" + "---|" * len(cells))
        self.lines.append("| " + " | ".join(
            "![%s](gallery/%s.png)" % (c[1], c[0]) for c in cells) + " |")
        self.lines.append("")

    def text(self, *paragraphs):
        for p in paragraphs:
            self.lines.append(p)
            self.lines.append("")


def scenes(args):
    """(name, title, source, look, camera) for every scene present: `source` reads or makes
    the volume, `look` is its transfer function (a phantom's own look is recorded in the
    .vti the program writes, so reruns from that file need none)."""
    n = str(args.phantom_size)
    found = [
        ("cube", "cube phantom (%s^3, labels 0..3, Fig. 4)" % n,
         ["--phantom", "cube", "--phantom-size", n], [],
         ["--azimuth", "135", "--elevation", "30"]),
        ("vessels", "vessel-tree phantom with an aneurysm (%s^3, uint8)" % n,
         ["--phantom", "vessels", "--phantom-size", n], [],
         ["--azimuth", "20", "--elevation", "10", "--zoom", "1.3"]),
    ]
    data = args.data
    if data and os.path.exists(os.path.join(data, "aneurism.vti")):
        found.append(("aneurism", "aneurism.vti (256^3 rotational angiography, uint8)",
                      [os.path.join(data, "aneurism.vti")], ["--preset", "angiography"],
                      ["--azimuth", "20", "--elevation", "10", "--zoom", "1.3"]))
    if data and os.path.exists(os.path.join(data, "stanford_cthead.vti")):
        found.append(("cthead", "stanford_cthead.vti (256x256x113 CT, uint16, spacing 1,1,2)",
                      [os.path.join(data, "stanford_cthead.vti")], ["--preset", "ct-bone"],
                      # Its slices run from the top of the head down: --roll 180.
                      ["--azimuth", "-30", "--elevation", "-10", "--roll", "180",
                       "--zoom", "1.2"]))
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.environ.get("OBSCURANCE_BUILD_DIR",
                                                          os.path.join(ROOT, "build")))
    parser.add_argument("--output", default=os.path.join(ROOT, "docs"),
                        help="folder for gallery.md and gallery/ (default docs/)")
    parser.add_argument("--size", type=int, default=320, help="image size in pixels")
    parser.add_argument("--phantom-size", type=int, default=128, help="phantom voxels per axis")
    parser.add_argument("--data", default=os.path.join(ROOT, "..", "shared", "data"),
                        help="folder with the real volumes (optional)")
    parser.add_argument("--quick", action="store_true",
                        help="phantoms only, 48^3, 12 directions (a smoke test)")
    args = parser.parse_args()
    if args.quick:
        args.data, args.phantom_size = None, 48
    g = Gallery(args)
    if not os.path.exists(g.exe):
        raise SystemExit("no %s: build the project first (scripts/setup.sh)" % g.exe)
    library = import_library(args.build)
    os.makedirs(g.images, exist_ok=True)
    started = time.time()
    all_scenes = scenes(args)
    directions = "12" if args.quick else str(library.DEFAULT_NUMBER_OF_DIRECTIONS)

    g.lines.append("<!-- all numbers from: gallery/gallery.json -->")
    g.text("# Gallery",
           "Made by `scripts/demo.sh` (which runs `scripts/gallery.py`): every image is one "
           "run of the `obscurance` program, whose command line is given in "
           "`docs/gallery/commands.txt`. Images %dx%d, GPU ray casting "
           "(`vtkGPUVolumeRayCastMapper`, half-voxel steps, jittered ray starts against "
           "wood-grain bands: [banding.md](banding.md)) with obscurance shading "
           "(`vtkObscuranceVolumeShading`); obscurance by `vtkImageObscurance`. Unless a "
           "caption says otherwise: %s directions, dmax 64 voxels, rho = sqrt(d/dmax), "
           "intensity densities. Seconds are wall-clock times of this run, whole program "
           "runs on a %d-core machine without a GPU (Mesa llvmpipe; the load is given at the "
           "end): compare them within a table; the benchmarks time the filters alone." %
           (args.size, args.size, directions, os.cpu_count()))
    commands = []
    real_run = g.run

    def logged(name, arguments):
        # Paths relative to the repository; WORK is the run's temporary folder.
        commands.append(" ".join(["obscurance"] + [
            "WORK/" + os.path.relpath(a, g.work) if a.startswith(g.work)
            else os.path.relpath(a, ROOT) if os.path.isabs(a) else a for a in arguments]))
        return real_run(name, arguments)
    g.run = logged

    # 1. What VTK gives, then obscurance, every scene; each run also writes its volume.
    g.text("## Plain shading vs obscurance shading",
           "What a VTK 9.1 user has today: the GPU ray caster unshaded (VTK's default, first "
           "column) and with Blinn-Phong shading (second); VTK 9.1's volume property and GPU "
           "mapper have no volumetric shadow, scattering or ambient-occlusion option (the "
           "installed headers have none), so these are its alternatives. Then the same view "
           "with the shaded colour multiplied by the obscurance (eq. 5) and the obscurance "
           "alone.")
    volumes = {}
    for name, title, source, look, camera in all_scenes:
        volumes[name] = os.path.join(g.work, name + ".vti")
        # The CT head is the README's picture: plain, obscurance and spectral side by side.
        modes = "plain,obscurance,obscurance-only" + (",spectral" if name == "cthead" else "")
        r = g.run(name, source + look + camera + [
            "--directions", directions, "--saliency", "--spectral", "--viewpoints", "42",
            "--output", volumes[name], "--png", g.png(name), "--mode", modes])
        g.run(name + "-unshaded", [volumes[name]] + look + camera + [
            "--no-shading", "--png", g.png(name + "-unshaded"), "--mode", "plain"])
        shaded = measures.difference(measures.load(g.png(name + "-plain")),
                                     measures.load(g.png(name + "-obscurance")))
        g.record["measures"][name + "-plain-vs-obscurance"] = shaded
        g.text("### %s" % title,
               "Obscurance %.2f s, spectral obscurance included; transfer function: %s. The "
               "obscurance changes the shaded image by %.1f grey levels on average over the "
               "visible pixels (99th percentile %.0f)." %
               (g.record["runs"][name]["obscurance_seconds"], r["transfer_function"],
                shaded["mean"], shaded["p99"]) +
               (" The horizontal terraces on the skull are the CT's slices, 2 voxels apart "
                "along z: they stay with jittered rays and with a much finer ray step, so they "
                "are in the data, not sampling bands ([banding.md](banding.md))."
                if name == "cthead" else ""))
        g.table([(name + "-unshaded", "VTK default (unshaded)"),
                 (name + "-plain", "VTK Blinn-Phong"),
                 (name + "-obscurance", "obscurance (eq. 5)"),
                 (name + "-obscurance-only", "obscurance only")] +
                ([(name + "-spectral", "spectral obscurance")] if name == "cthead" else []))
    sweep_name, sweep_title, sweep_source, sweep_look, sweep_camera = next(
        s for s in reversed(all_scenes) if s[0] in ("aneurism", "vessels"))
    sweep_source = sweep_source + sweep_look

    def apart_text(prefix, tags):
        result = measures.panels_apart([g.png(t) for t in tags])
        g.record["measures"][prefix] = result
        neighbours = [p for p in result["pairs"] if p["b"] == p["a"] + 1]
        return ("Neighbouring panels differ by %s grey levels on average over the visible "
                "pixels (99th percentiles %s)." % (
                    ", ".join("%.1f" % p["mean"] for p in neighbours),
                    ", ".join("%.0f" % p["p99"] for p in neighbours)))

    # 2. The four rho functions, at a dmax of an eighth of the volume: with the default 64
    # voxels most occluders are near (d << dmax), where the four functions nearly agree.
    rho_dmax = str(max(2, (256 if sweep_name == "aneurism" else args.phantom_size) // 8))
    cells, tags = [], []
    formulas = ("rho = 0", "d/dmax", "1 - exp(-d/dmax)", "sqrt(d/dmax)")
    for function, formula in enumerate(formulas):
        rho = library.DISTANCE_FUNCTION_OPTION_NAMES[function]  # the --rho value
        label = "%s (%s)" % (("square root" if rho == "sqrt" else rho), formula)
        g.run("rho-" + rho, sweep_source + sweep_camera + [
            "--directions", directions, "--rho", rho, "--dmax", rho_dmax,
            "--png", g.png("rho-" + rho),
            "--mode", "obscurance-only"])
        cells.append(("rho-" + rho, "%s, %.2f s" %
                      (label, g.record["runs"]["rho-" + rho]["obscurance_seconds"])))
        tags.append("rho-" + rho)
    g.text("## The four rho functions",
           "%s, obscurance only, dmax %s voxels (an eighth of the volume: with 64 most "
           "occluders are much nearer than dmax, where the four functions nearly agree). "
           "All-or-nothing counts only unoccluded directions (ambient occlusion); linear, "
           "exponential and square root let far occluders count less (vicinity shading), "
           "square root the least, so its image is the lightest; linear and exponential are "
           "close by definition (1 - exp(-x) = x - x^2/2 + ...). %s" %
           (sweep_title, rho_dmax, apart_text("rho", tags)))
    g.table(cells)

    # 3. Fig. 5: dmax and the number of directions.
    cells, tags = [], []
    for dmax in ("8", "64", "256"):
        g.run("dmax-" + dmax, sweep_source + sweep_camera + [
            "--directions", directions, "--dmax", dmax, "--png", g.png("dmax-" + dmax),
            "--mode", "obscurance-only"])
        cells.append(("dmax-" + dmax, "dmax %s, %.2f s" %
                      (dmax, g.record["runs"]["dmax-" + dmax]["obscurance_seconds"])))
        tags.append("dmax-" + dmax)
    dmax_text = apart_text("dmax", tags)
    dmax_cells = cells
    cells, tags = [], []
    for count in ("12", "42", "162"):
        g.run("directions-" + count, sweep_source + sweep_camera + [
            "--directions", count, "--png", g.png("directions-" + count),
            "--mode", "obscurance-only"])
        cells.append(("directions-" + count, "%s directions, %.2f s" %
                      (count, g.record["runs"]["directions-" + count]["obscurance_seconds"])))
        tags.append("directions-" + count)
    g.text("## dmax and the number of directions (Fig. 5)",
           "%s, obscurance only. Top: dmax 8, 64 and 256 voxels at %s directions: a small "
           "dmax shows only creases, a large one darkens whole regions. %s Bottom: 12, 42 and "
           "162 directions at dmax 64: few directions give streaks. %s The cost grows with the "
           "directions and hardly with dmax." %
           (sweep_title, directions, dmax_text, apart_text("directions", tags)))
    g.table(dmax_cells)
    g.table(cells)

    # 4. Fig. 1: low/high.
    lh_name, lh_title, _, lh_look, lh_camera = all_scenes[-1]
    cells, values = [], []
    for low, high in (("0", "1"), ("0.3", "0.7"), ("0.5", "0.5")):
        tag = "lowhigh-%s-%s" % (low, high)
        g.run(tag, [volumes[lh_name], "--use-input-obscurance"] + lh_look + lh_camera + [
            "--png", g.png(tag), "--mode", "low-high", "--low", low, "--high", high])
        values.append(measures.contrast(g.png(tag)))
        cells.append((tag, "low %s, high %s" % (low, high)))
    g.record["measures"]["lowhigh_contrast"] = values
    g.text("## Low and high thresholds (Fig. 1)",
           "%s, obscurance shading: obscurance below Low becomes 0 (black), above High 1 "
           "(unshaded); between them it keeps its value. Raising Low and lowering "
           "High raises the contrast; Low = High is a hard split into shadowed and lit. RMS "
           "contrast (standard deviation of the luminance over the visible pixels): %s grey "
           "levels." % (lh_title, ", ".join("%.1f" % v for v in values)))
    g.table(cells)

    # 5. Spectral obscurance: a scene where coloured occluders tint their neighbours.
    tf = os.path.join(ROOT, "scripts", "cube-colour-bleeding.tf")
    cube_name = all_scenes[0][0]
    cube_source, cube_camera = all_scenes[0][2], all_scenes[0][4]
    r = g.run("bleeding", cube_source + cube_camera + [
        "--tf", tf, "--density", "opacity", "--directions", directions,
        "--png", g.png("bleeding"), "--mode", "plain,obscurance,spectral"])
    g.run("spectral-" + cube_name, [volumes[cube_name], "--use-input-obscurance"] +
          cube_camera + ["--png", g.png("spectral-" + cube_name), "--mode", "spectral"])
    tint = measures.colour_bleeding(g.png("bleeding-plain"), g.png("bleeding-spectral"))
    control = measures.colour_bleeding(g.png(cube_name + "-plain"),
                                       g.png("spectral-" + cube_name))
    g.record["measures"]["bleeding"] = tint
    g.record["measures"]["bleeding_control"] = control

    def shown(value):
        return "unmeasured" if value is None else "%.3f" % value

    g.text("## Spectral obscurance (colour bleeding)",
           "The shaded colour times the RGB spectral obscurance: an occluder tints what it "
           "occludes with its own colour (white where nothing occludes). The cube phantom "
           "with `scripts/cube-colour-bleeding.tf` and `--density opacity`: the green and blue "
           "walls are denser than the white floor, so they occlude it and the floor next to "
           "the blue wall takes a blue tint (obscurance %.2f s). Measured: the floor's "
           "blue/red ratio within 0.06 image widths of the blue wall, over the same ratio far "
           "from both walls, in the spectral image and divided by the same in the plain one: "
           "%s (1 is no tint). The tint is subtle because eq. 3 weighs an occluder's colour by "
           "rho(d), small for the nearest occluders, which cover most of the floor's view of "
           "a wall. Last, the "
           "phantom's own look, where the floor is the densest label, is occluded by nothing "
           "and stays white: %s." % (g.record["runs"]["bleeding"]["obscurance_seconds"],
                                     shown(tint["tint"]), shown(control["tint"])))
    g.table([("bleeding-plain", "plain"), ("bleeding-obscurance", "grey obscurance"),
             ("bleeding-spectral", "spectral obscurance"),
             ("spectral-" + cube_name, "spectral, phantom's own look")])

    # 6. Figs. 6 and 7: saliency.
    sal_name, sal_title, sal_look = sweep_name, sweep_title, sweep_look
    g.text("## Saliency (Figs. 6 and 7)",
           "%s. The saliency (the obscurance gradient's magnitude, `vtkImageSaliency`) "
           "coloured from blue (0) to red (1) with the rendering's opacity, seen from the most "
           "and the least salient of 42 viewpoints (`vtkViewpointSaliency`), and the "
           "obscurance-shaded volume from both; last, the opacity modulated by the saliency "
           "(threshold 0.2, Fig. 7)." % sal_title)
    for view in ("best", "worst"):
        g.run("saliency-" + view, [volumes[sal_name], "--use-input-obscurance"] + sal_look + [
            "--%s-view" % view, "--viewpoints", "42", "--zoom", "1.4",
            "--png", g.png("saliency-" + view),
            "--mode", "saliency-map,obscurance,saliency"])
    g.table([("saliency-best-saliency-map", "saliency, most salient view"),
             ("saliency-worst-saliency-map", "saliency, least salient view"),
             ("saliency-best-obscurance", "obscurance, most salient view"),
             ("saliency-worst-obscurance", "obscurance, least salient view"),
             ("saliency-best-saliency", "opacity x saliency (threshold-gain), most salient")])

    g.record["total_seconds"] = round(time.time() - started)
    g.record["size"] = args.size
    g.load["end"] = list(os.getloadavg())
    g.load["max_1min"] = max(g.load["max_1min"], g.load["end"][0])
    g.record["load"] = g.load
    g.text("Total time for the gallery: %d s. The 1-minute load average was at most %.2f on "
           "%d cores during the run." % (g.record["total_seconds"], g.load["max_1min"],
                                          g.load["cores"]))
    with open(os.path.join(g.images, "commands.txt"), "w") as f:
        f.write("\n".join(commands) + "\n")
    with open(os.path.join(g.images, "gallery.json"), "w") as f:
        json.dump(g.record, f, indent=1)
        f.write("\n")
    # Only the images and the command list are kept; the volumes and reports are large.
    shutil.rmtree(g.work)
    for leftover in os.listdir(g.images):
        if leftover.endswith(".png") and not any(
                "gallery/%s)" % leftover in line for line in g.lines):
            os.remove(os.path.join(g.images, leftover))
    with open(os.path.join(g.out, "gallery.md"), "w") as f:
        f.write("\n".join(g.lines))
    print(os.path.join(g.out, "gallery.md"))


if __name__ == "__main__":
    main()
