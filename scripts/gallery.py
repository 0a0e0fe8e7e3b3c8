#!/usr/bin/env python3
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

    def run(self, name, arguments):
        """Runs the program; returns its JSON report."""
        report = os.path.join(self.work, name + ".json")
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
            return json.load(f)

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
    os.makedirs(g.images, exist_ok=True)
    started = time.time()
    all_scenes = scenes(args)
    directions = "12" if args.quick else "42"

    g.text("# Gallery",
           "Made by `scripts/demo.sh` (which runs `scripts/gallery.py`): every image is one "
           "run of the `obscurance` program, whose command line is given in "
           "`docs/gallery/commands.txt`. Images %dx%d, GPU ray casting "
           "(`vtkGPUVolumeRayCastMapper`, half-voxel steps) with obscurance shading "
           "(`vtkObscuranceVolumeShading`); obscurance by `vtkImageObscurance`. Unless a "
           "caption says otherwise: %s directions, dmax 64 voxels, rho = sqrt(d/dmax), "
           "intensity densities. Seconds are wall-clock times of this run on a shared, "
           "loaded 2-core machine without a GPU (Mesa llvmpipe): compare them within a "
           "table, not with benchmarks." % (args.size, args.size, directions))
    commands = []
    real_run = g.run

    def logged(name, arguments):
        # Paths relative to the repository; WORK is the run's temporary folder.
        commands.append(" ".join(["obscurance"] + [
            "WORK/" + os.path.relpath(a, g.work) if a.startswith(g.work)
            else os.path.relpath(a, ROOT) if os.path.isabs(a) else a for a in arguments]))
        return real_run(name, arguments)
    g.run = logged

    # 1. Plain vs obscurance, every scene; each run also writes its volume for reuse.
    g.text("## Plain shading vs obscurance shading",
           "VTK's Blinn-Phong shading alone (left), the same view with the shaded colour "
           "multiplied by the obscurance (eq. 5, middle) and the obscurance alone (right).")
    volumes = {}
    for name, title, source, look, camera in all_scenes:
        volumes[name] = os.path.join(g.work, name + ".vti")
        r = g.run(name, source + look + camera + [
            "--directions", directions, "--saliency", "--spectral", "--viewpoints", "42",
            "--output", volumes[name], "--png", g.png(name),
            "--mode", "plain,obscurance,obscurance-only"])
        g.text("### %s" % title,
               "Obscurance %.2f s, spectral obscurance included; transfer function: %s." %
               (g.seconds(r, "obscurance"), r["transfer_function"]))
        g.table([(name + "-plain", "plain"), (name + "-obscurance", "obscurance (eq. 5)"),
                 (name + "-obscurance-only", "obscurance only")])
    sweep_name, sweep_title, sweep_source, sweep_look, sweep_camera = next(
        s for s in reversed(all_scenes) if s[0] in ("aneurism", "vessels"))
    sweep_source = sweep_source + sweep_look

    # 2. The four rho functions.
    g.text("## The four rho functions",
           "%s, obscurance only. All-or-nothing counts only unoccluded directions (ambient "
           "occlusion); linear, exponential and square root let far occluders count less "
           "(vicinity shading)." % sweep_title)
    cells = []
    for rho, label in (("all-or-nothing", "all-or-nothing (rho = 0)"),
                       ("linear", "linear (d/dmax)"),
                       ("exponential", "exponential (1 - exp(-d/dmax))"),
                       ("sqrt", "square root (sqrt(d/dmax))")):
        r = g.run("rho-" + rho, sweep_source + sweep_camera + [
            "--directions", directions, "--rho", rho, "--png", g.png("rho-" + rho),
            "--mode", "obscurance-only"])
        cells.append(("rho-" + rho, "%s, %.2f s" % (label, g.seconds(r, "obscurance"))))
    g.table(cells)

    # 3. Fig. 5: dmax and the number of directions.
    g.text("## dmax and the number of directions (Fig. 5)",
           "%s, obscurance only. Top: dmax 8, 64 and 256 voxels at %s directions: a small "
           "dmax shows only creases, a large one darkens whole regions. Bottom: 12, 42 and 162 "
           "directions at dmax 64: few directions give streaks. The cost does not depend on "
           "dmax and grows with the directions." % (sweep_title, directions))
    cells = []
    for dmax in ("8", "64", "256"):
        r = g.run("dmax-" + dmax, sweep_source + sweep_camera + [
            "--directions", directions, "--dmax", dmax, "--png", g.png("dmax-" + dmax),
            "--mode", "obscurance-only"])
        cells.append(("dmax-" + dmax, "dmax %s, %.2f s" % (dmax, g.seconds(r, "obscurance"))))
    g.table(cells)
    cells = []
    for count in ("12", "42", "162"):
        r = g.run("directions-" + count, sweep_source + sweep_camera + [
            "--directions", count, "--png", g.png("directions-" + count),
            "--mode", "obscurance-only"])
        cells.append(("directions-" + count, "%s directions, %.2f s" %
                      (count, g.seconds(r, "obscurance"))))
    g.table(cells)

    # 4. Fig. 1: low/high.
    lh_name, lh_title, _, lh_look, lh_camera = all_scenes[-1]
    g.text("## Low and high thresholds (Fig. 1)",
           "%s, obscurance shading: obscurance below Low becomes 0 (black), above High 1 "
           "(unshaded); between them it keeps its value. Low = High is a hard split into "
           "shadowed and lit." % lh_title)
    cells = []
    for low, high in (("0", "1"), ("0.3", "0.7"), ("0.5", "0.5")):
        tag = "lowhigh-%s-%s" % (low, high)
        g.run(tag, [volumes[lh_name], "--use-input-obscurance"] + lh_look + lh_camera + [
            "--png", g.png(tag), "--mode", "low-high", "--low", low, "--high", high])
        cells.append((tag, "low %s, high %s" % (low, high)))
    g.table(cells)

    # 5. Spectral obscurance.
    g.text("## Spectral obscurance (colour bleeding)",
           "The shaded colour times the RGB spectral obscurance: occluders tint what they "
           "occlude with their own colour (white where nothing occludes).")
    cells = []
    for name, title, _, look, camera in all_scenes[:2]:
        g.run("spectral-" + name, [volumes[name], "--use-input-obscurance"] + look +
              camera + ["--png", g.png("spectral-" + name), "--mode", "spectral"])
        cells.append((name + "-obscurance", "%s: grey obscurance" % name))
        cells.append(("spectral-" + name, "%s: spectral obscurance" % name))
    g.table(cells)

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

    g.text("Total time for the gallery: %.0f s." % (time.time() - started))
    with open(os.path.join(g.images, "commands.txt"), "w") as f:
        f.write("\n".join(commands) + "\n")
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
