#!/usr/bin/python3
"""Error-against-run-time report for vtkImageObscurance.

Runs Benchmarks/ErrorVsRuntime (or reads a JSON file it wrote) and writes
docs/error-vs-runtime.md, a log-log plot docs/error-vs-runtime.png and the raw numbers
docs/error-vs-runtime.json.

    /usr/bin/python3 scripts/error_vs_runtime.py --build-dir ../build
    /usr/bin/python3 scripts/error_vs_runtime.py --input results.json   # no new run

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


def markdown(results, image_name):
    machine = results["machine"]
    settings = results["settings"]
    reference = settings["reference_directions"]
    counts = sorted({r["directions"] for v in results["volumes"] for r in v["results"]})
    counts_text = ", ".join(str(c) for c in counts[:-1]) + " and " + str(counts[-1]) \
        if len(counts) > 1 else str(counts[0])
    out = ["# Obscurance error against run time", "",
           "How many directions does the obscurance need?  For each volume the obscurance O at "
           f"{counts_text} directions is compared with a {reference}-direction result over "
           "all voxels: RMSE, 99th percentile and maximum of the absolute difference.  Times "
           f"are medians of {settings['repeat']} runs of the whole filter.", "",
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
    if ratios:
        out[-1] += (f"  The maximum error is {min(ratios):.1f} to {max(ratios):.1f} times the "
                    "99th percentile: the worst voxels are a small minority.")
    out.append("")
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
    if not args.input or pathlib.Path(args.input).resolve() != raw.resolve():
        raw.write_text(json.dumps(results, indent=2) + "\n")
    report = output / "error-vs-runtime.md"
    report.write_text(markdown(results, image.name))
    print(f"wrote {report}, {image} and {raw}")


if __name__ == "__main__":
    main()
