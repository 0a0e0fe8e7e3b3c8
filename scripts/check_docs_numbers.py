#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Checks that every measured figure in the Markdown docs comes from a committed JSON file.

A measured figure is a number with a unit of time (s, ms, us, min), a ratio written 2.07x or
2.07×, a percentage, or a size in KiB/MiB/GiB/MB/GB; ranges (0.21-0.23 s, 76.3 .. 76.8) count
both ends.  Numbers written as dimensions (4 x 4 x 4, 200 x 200) are not figures.

Each Markdown block (the lines between blank lines: a paragraph, a table, a list) that holds a
figure must be covered by a marker, an HTML comment that the rendered page does not show:

    <!-- numbers from: benchmarks/obscurance.json, error-vs-runtime.json -->
        (on the line before the block, or inside it) every figure of the block, and every
        number in a table cell of its own, must equal, at its printed precision, a number
        in one of these JSON files (paths relative to the Markdown file); s and ms, %
        and fractions, bytes and MB or MiB are converted.
    <!-- all numbers from: gallery.json -->
        the same for every block below it in the file that has no marker of its own.
    <!-- not measured: REASON -->
        the block's figures are settings, limits, arithmetic or quotations (the reason says
        which); they are not checked.

    /usr/bin/python3 scripts/check_docs_numbers.py [--exclude FILE.md] [FILE.md ...]
        # default: README.md, Rendering/README.md and docs/*.md

A figure printed with few digits can match an unrelated number of its JSON by chance: the
check catches stale, invented and mistyped figures, not every slip of a digit.

Exit status 0 when every figure is backed, 1 otherwise (each failure names file, line and
figure), 2 on a marker that names a missing or unreadable JSON file.
"""

import argparse
import json
import math
import pathlib
import re
import sys

REPO = pathlib.Path(__file__).resolve().parent.parent

NUMBER = r"\d+(?:\.\d+)?(?:e[-+]?\d+)?"
# Units that make a number a measurement.  x and × only when attached (2.07x), so that
# "64 × the smallest spacing" and "4 x 3 x 2" are not ratios.
FIGURE = re.compile(
    r"(?<![\w.^/#-])(?P<a>" + NUMBER + r")"
    r"(?:(?P<sep>\s*(?:-|–|\.\.|to)\s*)(?P<b>" + NUMBER + r"))?"
    r"(?:(?P<attached>x|×)(?![\w\d])|\s?(?P<unit>%|ms|us|µs|s|min|KiB|MiB|GiB|MB|GB)(?![\w\d]))")
CELL_NUMBER = re.compile(r"^\*{0,2}[+-]?(" + NUMBER + r")(?:\s*(?:\.\.|-|–)\s*(" + NUMBER +
                         r"))?\s*(?:x|×|%|s|ms|MiB|GiB)?\*{0,2}$")
MARKER = re.compile(r"<!--\s*(all numbers from|numbers from|not measured)\s*:\s*(.*?)\s*-->")
SCALES = (1.0, 1e3, 1e-3, 1e2, 1e-2, 1e-6, 2.0 ** -20)  # s/ms, %, bytes/MB and MiB


def json_numbers(value, out):
    """Every number in a JSON document: numeric leaves and numbers inside strings."""
    if isinstance(value, bool):
        return
    if isinstance(value, (int, float)):
        if math.isfinite(value):
            out.append(float(value))
    elif isinstance(value, str):
        out.extend(float(m) for m in re.findall(NUMBER, value))
    elif isinstance(value, dict):
        for v in value.values():
            json_numbers(v, out)
    elif isinstance(value, list):
        for v in value:
            json_numbers(v, out)


def decimals(text):
    if "e" in text:
        mantissa, exponent = text.split("e")
        return decimals(mantissa) - int(exponent)
    return len(text.split(".")[1]) if "." in text else 0


def backed(text, numbers):
    """True when some JSON number, printed at the figure's precision, is the figure."""
    value = float(text)
    half = 0.5 * 10.0 ** -decimals(text) * (1 + 1e-9)
    return any(abs(n * s - value) <= half for n in numbers for s in SCALES)


def blocks(lines):
    """(first line number, lines) of each block; fenced code is skipped."""
    block, start, fenced = [], 0, False
    for number, line in enumerate(lines, 1):
        if line.lstrip().startswith("```"):
            fenced = not fenced
            if block:
                yield start, block
            block = []
            continue
        if fenced:
            continue
        if line.strip() == "":
            if block:
                yield start, block
            block = []
        else:
            if not block:
                start = number
            block.append(line)
    if block:
        yield start, block


def figures(block_lines, start):
    """(line number, text of the figure, the numbers to check) in a block."""
    found = []
    for offset, line in enumerate(block_lines):
        text = MARKER.sub("", line)
        text = re.sub(r"`[^`]*`", "", text)           # code spans: names, not figures
        text = re.sub(r"\]\([^)]*\)", "]", text)       # link targets
        for m in FIGURE.finditer(text):
            values = [m.group("a")] + ([m.group("b")] if m.group("b") else [])
            found.append((start + offset, m.group(0), values))
    return found


def measured_table(block_lines):
    """A table whose header names a unit of measurement: its numeric cells are figures."""
    header = block_lines[0] if block_lines[0].lstrip().startswith("|") else ""
    return bool(re.search(r"(?<![\w`])(s|ms|MiB|GiB|MB|%|x|time|seconds)(?![\w`])", header))


def cell_numbers(block_lines, start):
    """Numbers that fill a table cell on their own (a measured column)."""
    found = []
    for offset, line in enumerate(block_lines):
        if not line.lstrip().startswith("|") or re.match(r"^\s*\|[\s:|-]+\|\s*$", line):
            continue
        for cell in line.strip().strip("|").split("|"):
            m = CELL_NUMBER.match(cell.strip())
            if m:
                found.append((start + offset, cell.strip(), [g for g in m.groups() if g]))
    return found


class Checker:
    def __init__(self):
        self.cache = {}
        self.failures = []
        self.checked = 0

    def load(self, markdown, names, line):
        numbers = []
        for name in (n.strip() for n in names.split(",") if n.strip()):
            path = (markdown.parent / name).resolve()
            if path not in self.cache:
                try:
                    found = []
                    json_numbers(json.loads(path.read_text()), found)
                    self.cache[path] = found
                except (OSError, ValueError) as error:
                    print(f"{markdown}:{line}: cannot read {name}: {error}", file=sys.stderr)
                    sys.exit(2)
            numbers.extend(self.cache[path])
        return numbers

    def check_file(self, path):
        lines = path.read_text().splitlines()
        shown = path.relative_to(REPO) if path.is_relative_to(REPO) else path
        file_source = None
        pending = None  # a marker on a line of its own applies to the next block
        for start, block in blocks(lines):
            markers = [(kind, arg) for line in block for kind, arg in MARKER.findall(line)]
            for kind, arg in markers:
                if kind == "all numbers from":
                    file_source = self.load(path, arg, start)
            if all(MARKER.fullmatch(line.strip()) for line in block):
                for kind, arg in markers:
                    if kind != "all numbers from":
                        pending = (kind, arg, start)
                continue
            own = [(k, a, start) for k, a in markers if k != "all numbers from"]
            marker = own[0] if own else pending
            pending = None
            found = figures(block, start)
            if marker and marker[0] == "not measured":
                if not marker[1]:
                    self.failures.append(f"{shown}:{marker[2]}: 'not measured' without a reason")
                continue
            if marker:
                numbers = self.load(path, marker[1], marker[2])
            elif file_source is not None:
                numbers = file_source
            else:
                if measured_table(block):
                    found += cell_numbers(block, start)
                for line, figure, _ in found:
                    self.failures.append(f"{shown}:{line}: '{figure}' has no source (add "
                                         "<!-- numbers from: FILE.json --> or "
                                         "<!-- not measured: why -->)")
                continue
            found += cell_numbers(block, start)
            for line, figure, values in found:
                self.checked += 1
                for value in values:
                    if not backed(value, numbers):
                        self.failures.append(f"{shown}:{line}: '{figure}': {value} is in none "
                                             "of the block's JSON files")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("files", nargs="*", type=pathlib.Path,
                        help="Markdown files (default: README.md, Rendering/README.md, docs/*.md)")
    parser.add_argument("--exclude", action="append", default=[], type=pathlib.Path,
                        help="leave this file out (may be repeated)")
    args = parser.parse_args()
    files = args.files or [REPO / "README.md", REPO / "Rendering" / "README.md"] + sorted(
        (REPO / "docs").glob("*.md"))
    excluded = {p.resolve() for p in args.exclude}
    files = [p for p in files if p.resolve() not in excluded]
    checker = Checker()
    for path in files:
        checker.check_file(path.resolve())
    checker.failures = list(dict.fromkeys(checker.failures))  # a table cell is found twice
    for failure in checker.failures:
        print(failure)
    print(f"{len(files)} files, {checker.checked} figures checked against their JSON, "
          f"{len(checker.failures)} problems")
    return 1 if checker.failures else 0


if __name__ == "__main__":
    sys.exit(main())
