#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Error-against-run-time report for vtkImageObscurance.

Runs Benchmarks/ErrorVsRuntime (or reads a JSON file it wrote) and writes
docs/error-vs-runtime.md, a log-log plot docs/error-vs-runtime.png and the raw numbers
docs/error-vs-runtime.json.  With --images it also renders each volume with the `obscurance`
program at each direction count and at 2562 directions (same view, 256 x 256 pixels,
obscurance mode) and compares the images over the visible pixels: mean and 99th percentile
of the absolute pixel difference and the PSNR, against the obscurance's run time in the same
program run (docs/error-vs-runtime-image.json and .png).  Needs an X display (xvfb-run -a).

    /usr/bin/python3 scripts/error_vs_runtime.py --build-dir ../build
    /usr/bin/python3 scripts/error_vs_runtime.py --input results.json   # no new run
    xvfb-run -a /usr/bin/python3 scripts/error_vs_runtime.py --input docs/error-vs-runtime.json \
        --images --build-dir build                       # new image run, old voxel numbers
    /usr/bin/python3 scripts/error_vs_runtime.py --input docs/error-vs-runtime.json \
        --image-input docs/error-vs-runtime-image.json   # the report again, no run

Needs matplotlib (Debian: python3-matplotlib).  The 2562-direction reference takes about a
minute per 256^3 volume on two cores; --quick uses 642 directions as the reference instead.
"""

import argparse
import datetime
import json
import math
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

REPO = pathlib.Path(__file__).resolve().parent.parent
METRICS = [("rmse", "RMSE", "o", "-"), ("p99_abs", "99th percentile", "s", "--"),
           ("max_abs", "maximum", "^", ":")]
# Error levels used by the interpretation (a choice, explained in the report): an error of 0.02
# in O changes the shading by 2%, about the smallest brightness step a viewer notices; 0.05
# is visible side by side but leaves the impression of shape unchanged.
FINAL_LEVEL = 0.02
EDIT_LEVEL = 0.05
# The same two uses in what the viewer sees (8-bit levels of the rendered image, 99th
# percentile over the visible pixels): 3 levels (about 1%) is below what shows in a smooth
# gradient, so a final image at that level looks like the reference; 10 levels (4%) shows
# only side by side, with the shadows in the same places: enough while editing.
FINAL_PIXELS = 3.0
EDIT_PIXELS = 10.0
IMAGE_SIZE = 256
REFERENCE_DIRECTIONS = 2562
# The views of the gallery (scripts/gallery.py), so that the pictures are those a user sees.
IMAGE_SCENES = [
    ("aneurism", ["{data}/aneurism.vti", "--preset", "angiography"],
     ["--azimuth", "20", "--elevation", "10", "--zoom", "1.3"]),
    ("stanford_cthead", ["{data}/stanford_cthead.vti", "--preset", "ct-bone"],
     ["--azimuth", "-30", "--elevation", "-10", "--roll", "180", "--zoom", "1.2"]),
    ("cube128", ["--phantom", "cube", "--phantom-size", "128"],
     ["--azimuth", "135", "--elevation", "30"]),
]


def parse_arguments():
    parser = argparse.ArgumentParser(
        description="Obscurance error against a 2562-direction result, per direction count, "
                    "against run time: runs ErrorVsRuntime and writes the Markdown report.")
    parser.add_argument("--build-dir", default=os.environ.get("OBSCURANCE_BUILD_DIR"),
                        help="build folder holding bin/ErrorVsRuntime (default: "
                             "$OBSCURANCE_BUILD_DIR, else ../build-bench, ../build, build)")
    parser.add_argument("--program", help="path of the ErrorVsRuntime program")
    parser.add_argument("--input", help="read this JSON from ErrorVsRuntime instead of running it")
    parser.add_argument("--output-dir", default=str(REPO / "docs"),
                        help="where the report goes (default docs/ of the repository)")
    parser.add_argument("--data", help="folder with the .vti volumes (passed on)")
    parser.add_argument("--volumes", help="comma-separated volumes (passed on)")
    parser.add_argument("--repeat", type=int, help="timed runs per count (passed on)")
    parser.add_argument("--quick", action="store_true",
                        help="one run per count and a 642-direction reference (passed on)")
    parser.add_argument("--images", action="store_true",
                        help="also measure the rendered images' error (runs `obscurance`)")
    parser.add_argument("--image-input",
                        help="read the image measurements from this JSON instead of running")
    return parser.parse_args()


def find_program(args):
    if args.program:
        candidates = [pathlib.Path(args.program)]
    elif args.build_dir:
        candidates = [pathlib.Path(args.build_dir) / "bin" / "ErrorVsRuntime"]
    else:
        candidates = [REPO.parent / "build-bench" / "bin" / "ErrorVsRuntime",
                      REPO.parent / "build" / "bin" / "ErrorVsRuntime",
                      REPO / "build" / "bin" / "ErrorVsRuntime"]
    for candidate in candidates:
        if candidate.is_file() and os.access(candidate, os.X_OK):
            return candidate
    sys.exit("error_vs_runtime.py: ErrorVsRuntime not found (looked for "
             + ", ".join(str(c) for c in candidates)
             + "); build it (ninja ErrorVsRuntime) or pass --build-dir / --program")


def run_program(args):
    program = find_program(args)
    with tempfile.TemporaryDirectory() as folder:
        output = pathlib.Path(folder) / "results.json"
        command = [str(program), "--json", str(output)]
        for option, value in (("--data", args.data), ("--volumes", args.volumes),
                              ("--repeat", args.repeat)):
            if value is not None:
                command += [option, str(value)]
        if args.quick:
            command.append("--quick")
        print("running:", " ".join(command), flush=True)
        completed = subprocess.run(command)
        if completed.returncode != 0 or not output.is_file():
            sys.exit(f"error_vs_runtime.py: ErrorVsRuntime failed (exit {completed.returncode})")
        return json.loads(output.read_text())


def find_obscurance(args):
    build = pathlib.Path(args.build_dir) if args.build_dir else REPO / "build"
    exe = build / "bin" / "obscurance"
    if not (exe.is_file() and os.access(exe, os.X_OK)):
        sys.exit(f"error_vs_runtime.py: {exe} not found; build it or pass --build-dir")
    return exe


def run_images(args, counts):
    """Renders every scene at each count and at the reference; returns the measurements."""
    sys.path.insert(0, str(REPO / "scripts"))
    import gallery_measures as measures
    exe = find_obscurance(args)
    data = args.data or str(REPO.parent / "shared" / "data")
    load = os.getloadavg()[0]
    out = {"program": "obscurance (Applications/CommandLine), one run per image",
           "machine": {"date": datetime.datetime.now(datetime.timezone.utc)
                       .strftime("%Y-%m-%d %H:%M UTC"),
                       "logical_cores": os.cpu_count(), "load_average_at_start": load,
                       "note": "a shared, loaded 2-core machine without a GPU (Mesa llvmpipe):"
                               " times are single runs and carry the load's noise"},
           "settings": {"size": IMAGE_SIZE, "mode": "obscurance", "jittering": True,
                        "reference_directions": REFERENCE_DIRECTIONS,
                        "final_pixels": FINAL_PIXELS, "edit_pixels": EDIT_PIXELS,
                        "percentile": 99},
           "volumes": []}
    with tempfile.TemporaryDirectory() as work:
        for name, source, camera in IMAGE_SCENES:
            source = [a.format(data=data) for a in source]
            if source[0].endswith(".vti") and not os.path.exists(source[0]):
                print(f"skipped {name}: {source[0]} not found", flush=True)
                continue
            rows = {}
            for count in list(counts) + [REFERENCE_DIRECTIONS]:
                png = os.path.join(work, f"{name}-{count}.png")
                report = os.path.join(work, f"{name}-{count}.json")
                command = [str(exe)] + source + camera + [
                    "--directions", str(count), "--size", str(IMAGE_SIZE), "--mode",
                    "obscurance", "--png", png, "--report-json", report, "--quiet"]
                print("running:", " ".join(command), flush=True)
                if subprocess.run(command).returncode != 0:
                    sys.exit(f"error_vs_runtime.py: obscurance failed on {name}")
                timings = json.loads(pathlib.Path(report).read_text())["timings"]
                seconds = sum(t["seconds"] for t in timings
                              if t["step"].startswith("obscurance"))
                rows[count] = (png, seconds)
            reference = measures.load(rows[REFERENCE_DIRECTIONS][0])
            results = []
            for count in counts:
                image = measures.load(rows[count][0])
                d = measures.difference(image, reference,
                                        measures.visible(image, reference))
                results.append({"directions": count, "obscurance_s": rows[count][1],
                                "mean_abs": d["mean"], "p99_abs": d["p99"],
                                "psnr_db": d["psnr_db"], "visible_pixels": d["pixels"]})
            out["volumes"].append({"name": name, "synthetic": not source[0].endswith(".vti"),
                                   "command": " ".join(["obscurance"] + [
                                       os.path.relpath(a, REPO.parent) if os.path.isabs(a)
                                       else a for a in source + camera]),
                                   "reference_obscurance_s": rows[REFERENCE_DIRECTIONS][1],
                                   "results": results})
    return out


def plot_images(images, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    figure, (left, right) = plt.subplots(1, 2, figsize=(12, 5.5), dpi=100)
    for v, volume in enumerate(images["volumes"]):
        colour = colours[v % len(colours)]
        rows = volume["results"]
        times = [r["obscurance_s"] for r in rows]
        for key, label, marker, style in (("p99_abs", "99th percentile", "s", "--"),
                                          ("mean_abs", "mean", "o", "-")):
            values = [max(r[key], 0.05) for r in rows]  # log scale: no zeros
            left.plot(times, values, marker=marker, linestyle=style, color=colour,
                      label=f"{volume['name']}: {label}")
            for r, t, e in zip(rows, times, values):
                left.annotate(str(r["directions"]), (t, e), textcoords="offset points",
                              xytext=(4, 4), fontsize=7, color=colour)
        psnr = [min(r["psnr_db"], 80) for r in rows]
        right.plot(times, psnr, marker="o", color=colour, label=volume["name"])
        for r, t, e in zip(rows, times, psnr):
            right.annotate(str(r["directions"]), (t, e), textcoords="offset points",
                           xytext=(4, 4), fontsize=7, color=colour)
    for level in (FINAL_PIXELS, EDIT_PIXELS):
        left.axhline(level, color="grey", linewidth=0.6, linestyle="-.")
    left.set_xscale("log")
    left.set_yscale("log")
    left.set_xlabel("obscurance run time (s, one run, loaded 2-core machine)")
    left.set_ylabel("|pixel - pixel at %d directions| (8-bit levels)"
                    % images["settings"]["reference_directions"])
    left.set_title("Rendered image's error over the visible pixels\n(labels: directions; "
                   "dash-dot: %g and %g levels)" % (FINAL_PIXELS, EDIT_PIXELS))
    left.grid(True, which="both", linewidth=0.3)
    left.legend(fontsize=7, loc="lower left")
    right.set_xscale("log")
    right.set_xlabel("obscurance run time (s)")
    right.set_ylabel("PSNR (dB) against %d directions" % images["settings"]["reference_directions"])
    right.set_title("PSNR over the visible pixels")
    right.grid(True, which="both", linewidth=0.3)
    right.legend(fontsize=7, loc="lower right")
    figure.tight_layout()
    figure.savefig(path)
    plt.close(figure)


def image_section(images, plot_name):
    """The image-space part of the report, its recommendation computed from the numbers."""
    reference = images["settings"]["reference_directions"]
    m = images["machine"]
    out = ["## What the viewer sees: the rendered image's error", "",
           f"Each volume rendered by the `obscurance` program in the obscurance mode (eq. 5), "
           f"{images['settings']['size']} x {images['settings']['size']} pixels, the "
           f"gallery's view and transfer function, jittered rays, with the obscurance at each "
           f"count and at {reference} directions; the images are compared over the visible "
           "pixels (those that differ from the background in either image): mean and 99th "
           "percentile of the absolute difference (8-bit levels, largest channel), and the "
           "PSNR.  Times are the obscurance step of the same program runs, one run each: "
           f"{m['note']}; measured {m['date']}, load average "
           f"{m['load_average_at_start']:.2f} at the start.  Raw numbers: "
           "`error-vs-runtime-image.json`.", "",
           "<!-- numbers from: error-vs-runtime-image.json -->",
           f"![image error against run time]({plot_name})", "",
           "<!-- numbers from: error-vs-runtime-image.json -->",
           "| volume | directions | obscurance s | mean abs | p99 abs | PSNR dB |",
           "|---|---:|---:|---:|---:|---:|"]
    for volume in images["volumes"]:
        for r in volume["results"]:
            out.append(f"| {volume['name']} | {r['directions']} | {r['obscurance_s']:.2f} | "
                       f"{r['mean_abs']:.2f} | {r['p99_abs']:.1f} | {r['psnr_db']:.1f} |")
        out.append(f"| {volume['name']} | {reference} (reference) | "
                   f"{volume['reference_obscurance_s']:.2f} | | | |")
    out += ["", "<!-- numbers from: error-vs-runtime-image.json -->"]
    edit_counts, final_counts = [], []
    for volume in images["volumes"]:
        rows = volume["results"]
        edit = smallest(rows, lambda r: r["p99_abs"] <= EDIT_PIXELS)
        final = smallest(rows, lambda r: r["p99_abs"] <= FINAL_PIXELS)
        edit_counts.append(edit["directions"] if edit else None)
        final_counts.append(final["directions"] if final else None)
        text = f"- **{volume['name']}**: "
        text += (f"{edit['directions']} directions keep 99% of the visible pixels within "
                 f"{EDIT_PIXELS:g} levels of the {reference}-direction image "
                 f"({edit['obscurance_s']:.2f} s)" if edit else
                 f"no measured count keeps 99% of the visible pixels within {EDIT_PIXELS:g} "
                 "levels")
        text += (f"; {final['directions']} directions within {FINAL_PIXELS:g} levels "
                 f"({final['obscurance_s']:.2f} s, PSNR {final['psnr_db']:.1f} dB)." if final
                 else f"; no measured count keeps them within {FINAL_PIXELS:g} levels.")
        out.append(text)
    images["recommendation"] = {}
    out += ["", "<!-- numbers from: error-vs-runtime-image.json -->", "### Recommendation", ""]
    # A 99th percentile of integer pixel differences moves in whole levels: a count one level
    # above the final limit is reported as such, with its PSNR, rather than skipped.
    near_counts = []
    for volume in images["volumes"]:
        near = smallest(volume["results"], lambda r: r["p99_abs"] <= FINAL_PIXELS + 1)
        near_counts.append(near["directions"] if near else None)
    if None in edit_counts or None in final_counts or None in near_counts:
        out.append("Not every volume reaches both levels at the measured counts: see the table.")
        out.append("")
        return out
    edit, final, near = max(edit_counts), max(final_counts), max(near_counts)
    near_psnr = [r["psnr_db"] for v in images["volumes"] for r in v["results"]
                 if r["directions"] == near]
    images["recommendation"] = {"editing_directions": edit, "final_directions": near,
                                "strict_final_directions": final,
                                "final_psnr_db_min": round(min(near_psnr), 1),
                                "final_psnr_db_max": round(max(near_psnr), 1)}
    text = (f"On these volumes: **{edit} directions while editing** (every volume's rendering "
            f"within {EDIT_PIXELS:g} levels of the reference at the 99th percentile)")
    if near < final:
        text += (f"; **{near} directions for final images**: their 99th percentile is at most "
                 f"one level above the {FINAL_PIXELS:g}-level limit (a percentile of integer "
                 f"pixel differences moves in whole levels) and their PSNR is "
                 f"{min(near_psnr):.1f}-{max(near_psnr):.1f} dB; **{final} directions** where "
                 f"every volume must stay within the {FINAL_PIXELS:g} levels.")
    else:
        text += (f"; **{final} directions for final images** (within {FINAL_PIXELS:g} levels, "
                 f"PSNR {min(near_psnr):.1f}-{max(near_psnr):.1f} dB).")
    out.append(text)
    out += ["", "<!-- not measured: the reasons for the two levels, chosen before the run -->",
            f"The levels are a choice made before the run: {FINAL_PIXELS:g} of 255 levels "
            "(about 1% of the range) is below what shows in a smooth gradient, so a final "
            f"image there looks like the reference; {EDIT_PIXELS:g} levels (4%) show only side "
            "by side, with the shadows in the same places.  The rendered image's error is "
            "smaller than the voxel error of the same count: the shading multiplies O by "
            "colours below 1, and only the voxels the transfer function shows count.  Fewer "
            "directions than recommended for editing still give the shadows in the right "
            "places, faster: the viewer uses 12 while a slider moves."]
    out.append("")
    return out


def plot(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    figure, axes = plt.subplots(figsize=(9, 6.5), dpi=110)
    for v, volume in enumerate(results["volumes"]):
        colour = colours[v % len(colours)]
        rows = volume["results"]
        times = [r["time_median_s"] for r in rows]
        for key, name, marker, style in METRICS:
            errors = [max(r[key], 1e-7) for r in rows]  # log scale: no zeros
            label = f"{volume['name']}{' (synthetic)' if volume['synthetic'] else ''}: {name}"
            axes.plot(times, errors, marker=marker, linestyle=style, color=colour, label=label)
            for r, t, e in zip(rows, times, errors):
                axes.annotate(str(r["directions"]), (t, e), textcoords="offset points",
                              xytext=(4, 4), fontsize=7, color=colour)
    for level, text in ((FINAL_LEVEL, str(FINAL_LEVEL)), (EDIT_LEVEL, str(EDIT_LEVEL))):
        axes.axhline(level, color="grey", linewidth=0.6, linestyle="-.")
        axes.text(0.005, level, " " + text, transform=axes.get_yaxis_transform(),
                  fontsize=7, color="grey", verticalalignment="bottom")
    axes.set_xscale("log")
    axes.set_yscale("log")
    axes.set_xlabel("run time (s, median, " + results["machine"]["cpu"] + ", "
                    + str(results["machine"]["smp_threads"]) + " threads)")
    reference = results["settings"]["reference_directions"]
    axes.set_ylabel(f"|O - O_{reference}|")
    axes.set_title(f"Obscurance error against {reference} directions vs run time\n"
                   "(labels: number of directions; Intensity, SquareRoot, dmax 64)")
    axes.grid(True, which="both", linewidth=0.3)
    axes.legend(fontsize=7, ncol=1, loc="lower left")
    figure.tight_layout()
    figure.savefig(path)
    plt.close(figure)


def smallest(rows, predicate):
    for r in sorted(rows, key=lambda r: r["directions"]):
        if predicate(r):
            return r
    return None


def interpretation(results):
    """Findings computed from the numbers, so the text stays true when they change."""
    reference = results["settings"]["reference_directions"]
    lines = []
    for volume in results["volumes"]:
        rows = volume["results"]
        edit = smallest(rows, lambda r: r["p99_abs"] <= EDIT_LEVEL)
        final = smallest(rows, lambda r: r["p99_abs"] <= FINAL_LEVEL)
        parts = [f"- **{volume['name']}**"
                 + (" (synthetic)" if volume["synthetic"] else "") + ": "]
        if edit:
            parts.append(f"{edit['directions']} directions keep 99% of the voxels within "
                         f"{EDIT_LEVEL} of the {reference}-direction result "
                         f"({edit['time_median_s']:.2f} s); ")
        else:
            parts.append(f"no measured count keeps 99% of the voxels within {EDIT_LEVEL}; ")
        if final:
            parts.append(f"{final['directions']} directions keep them within {FINAL_LEVEL} "
                         f"({final['time_median_s']:.2f} s).")
        else:
            parts.append(f"no measured count keeps them within {FINAL_LEVEL}.")
        worst = max(rows, key=lambda r: r["directions"])
        parts.append(f" The largest single-voxel error at {worst['directions']} directions is "
                     f"{worst['max_abs']:.3f}.")
        lines.append("".join(parts))
    # How the RMSE falls per icosphere level (4x the directions, about 4x the time).
    rates = []
    for volume in results["volumes"]:
        rows = sorted(volume["results"], key=lambda r: r["directions"])
        for a, b in zip(rows, rows[1:]):
            if a["rmse"] > 0 and b["rmse"] > 0 and b["directions"] < reference:
                rates.append(a["rmse"] / b["rmse"])
    largest = max((r["directions"] for v in results["volumes"] for r in v["results"]),
                  default=0)
    if rates:
        rates.sort()
        median = rates[len(rates) // 2]
        results.setdefault("report", {}).update({
            "rmse_ratio_per_level_min": round(min(rates), 1),
            "rmse_ratio_per_level_max": round(max(rates), 1),
            "rmse_ratio_per_level_median": round(median, 1),
            "error_exponent": round(math.log(median, 4), 2), "directions_per_level": 4})
        lines.append(f"- Each icosphere level (about 4x the directions and 4x the time) divides "
                     f"the RMSE by {min(rates):.1f} to {max(rates):.1f} (median {median:.1f}), "
                     f"so the error falls roughly like time^-{math.log(median, 4):.2f}.  The "
                     f"direction set is fixed, so the error of a count is a deterministic "
                     f"bias, the same on every run, not noise that averages out.  The "
                     f"{reference}-direction result has an error of its own, by the same trend "
                     f"about 1/{median:.1f} of the {largest}-direction error: the figures for "
                     f"{largest} directions may understate the true error by up to that "
                     f"fraction.")
    # The filter's documentation: 12 while editing, 42 for a final image, 162 high quality.
    for count, use in ((12, "while editing"), (42, "for a final image")):
        p99 = [r["p99_abs"] for v in results["volumes"] for r in v["results"]
               if r["directions"] == count]
        if p99:
            lines.append(f"- vtkImageObscurance's documentation suggests {count} directions "
                         f"{use}; here their 99th percentile is {min(p99):.3f} to "
                         f"{max(p99):.3f}, "
                         + ("within" if max(p99) <= (EDIT_LEVEL if count == 12 else FINAL_LEVEL)
                            else "above")
                         + f" the {EDIT_LEVEL if count == 12 else FINAL_LEVEL} level used "
                         "here for that purpose.")
    lines.append("- The errors are over all voxels, empty background included; a rendering "
                 "shows only the voxels that the transfer function makes visible, whose error "
                 "can be larger or smaller than these figures.")
    return lines


def markdown(results, image_name, images=None, image_plot=None):
    machine = results["machine"]
    settings = results["settings"]
    reference = settings["reference_directions"]
    counts = sorted({r["directions"] for v in results["volumes"] for r in v["results"]})
    counts_text = ", ".join(str(c) for c in counts[:-1]) + " and " + str(counts[-1]) \
        if len(counts) > 1 else str(counts[0])
    out = ["<!-- all numbers from: error-vs-runtime.json -->",
           "# Obscurance error against run time", "",
           "How many directions does the obscurance need?  For each volume the obscurance O at "
           f"{counts_text} directions is compared with a {reference}-direction result over "
           "all voxels: RMSE, 99th percentile and maximum of the absolute difference.  Times "
           f"are medians of {settings['repeat']} runs of the whole filter."
           + ("  The last section compares the rendered images instead, what a viewer sees, "
              "and ends with the recommended counts." if images else ""), "",
           f"Settings: {settings['density']} density, {settings['distance_function']} rho, "
           f"dmax {settings['max_distance']:g} (world units).", "",
           f"Machine: {machine['cpu']}, {machine['logical_cores']} logical cores, "
           f"{machine['memory_gib']:.0f} GiB, {machine['os']}; VTK {machine['vtk']}, SMP "
           f"{machine['smp_backend']} with {machine['smp_threads']} threads; measured "
           f"{machine['date']} (load average {machine['load_average_at_start']:.2f} at the "
           "start: a shared machine, so times carry some noise).", "",
           "Generated by `scripts/error_vs_runtime.py` (which runs `Benchmarks/ErrorVsRuntime`); "
           "the raw numbers are in `error-vs-runtime.json`.", ""]
    synthetic = [v for v in results["volumes"] if v["synthetic"]]
    if synthetic:
        out.append("Synthetic volumes: " + "; ".join(
            f"{v['name']} = {v['source']}" for v in synthetic) + ".")
        out.append("")
    for note in results.get("notes", []):
        out.append(f"> {note}")
        out.append("")
    out += [f"![error against run time]({image_name})", "", "## Numbers", "",
            "| volume | size | directions | time (s) | RMSE | p99 abs | max abs |",
            "|---|---|---:|---:|---:|---:|---:|"]
    for volume in results["volumes"]:
        for r in volume["results"]:
            out.append(f"| {volume['name']} | {volume['dimensions']} {volume['scalar_type']} | "
                       f"{r['directions']} | {r['time_median_s']:.3f} | {r['rmse']:.5f} | "
                       f"{r['p99_abs']:.5f} | {r['max_abs']:.5f} |")
        out.append(f"| {volume['name']} | | {reference} (reference) | "
                   f"{volume['reference_time_s']:.3f} | | | |")
    out += ["", "## Reading it", ""]
    out += interpretation(results)
    ratios = [r["max_abs"] / r["p99_abs"] for v in results["volumes"] for r in v["results"]
              if r["p99_abs"] > 0]
    out += ["", f"The levels {FINAL_LEVEL} and {EDIT_LEVEL} are a choice, not a measurement: "
            f"O multiplies the shading, so an error of {FINAL_LEVEL} changes a voxel's "
            "brightness by 2%, about the smallest step a viewer notices (final images); "
            f"{EDIT_LEVEL} is visible side by side, which we take as good enough while editing "
            "a transfer function."]
    results.setdefault("report", {}).update({
        "final_level_percent": round(FINAL_LEVEL * 100), "percentile": 99})
    if ratios:
        results["report"].update({"max_over_p99_min": round(min(ratios), 1),
                                  "max_over_p99_max": round(max(ratios), 1)})
        out[-1] += (f"  The maximum error is {min(ratios):.1f} to {max(ratios):.1f} times the "
                    "99th percentile: the worst voxels are a small minority.")
    out.append("")
    if images:
        out += image_section(images, image_plot)
    return "\n".join(out)


def main():
    args = parse_arguments()
    if args.input:
        path = pathlib.Path(args.input)
        if not path.is_file():
            sys.exit(f"error_vs_runtime.py: {path} not found")
        results = json.loads(path.read_text())
    else:
        results = run_program(args)
    if not results.get("volumes"):
        sys.exit("error_vs_runtime.py: the results hold no volume")
    output = pathlib.Path(args.output_dir)
    output.mkdir(parents=True, exist_ok=True)
    image = output / "error-vs-runtime.png"
    plot(results, image)
    raw = output / "error-vs-runtime.json"
    images = None
    if args.image_input:
        images = json.loads(pathlib.Path(args.image_input).read_text())
    elif args.images:
        counts = sorted({r["directions"] for v in results["volumes"] for r in v["results"]})
        images = run_images(args, counts)
    image_plot = output / "error-vs-runtime-image.png"
    if images:
        plot_images(images, image_plot)
    report = output / "error-vs-runtime.md"
    report.write_text(markdown(results, image.name, images, image_plot.name))
    # The derived figures the text prints are kept with the numbers they come from.
    raw.write_text(json.dumps(results, indent=2) + "\n")
    if images:
        (output / "error-vs-runtime-image.json").write_text(json.dumps(images, indent=2) + "\n")
    print(f"wrote {report}, {image} and {raw}")


if __name__ == "__main__":
    main()
