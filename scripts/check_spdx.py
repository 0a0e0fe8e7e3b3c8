#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Fails unless every source file that git tracks names the project's licence in its first lines.

Source files are C++ (.h, .cxx), GLSL, Python, CMake, shell and the ParaView XML.  Usage:
  check_spdx.py [ROOT]            check the tree under ROOT (default: this script's project)
  check_spdx.py --files F...      check the named files only (the test of the checker uses it)
"""
import os
import subprocess
import sys

LICENSE_LINE = "SPDX-License-Identifier: BSD-3-Clause"
COPYRIGHT_LINE = "SPDX-FileCopyrightText: "
SOURCE_SUFFIXES = (".h", ".cxx", ".glsl", ".py", ".py.in", ".cmake", ".cmake.in", ".sh", ".xml")
SOURCE_NAMES = ("CMakeLists.txt", "run")  # run: .ci/run
HEAD_LINES = 4  # a shebang, then the two SPDX lines


def is_source(path):
    name = os.path.basename(path)
    return name in SOURCE_NAMES or name.endswith(SOURCE_SUFFIXES)


def problems(path):
    with open(path, encoding="utf-8", errors="replace") as handle:
        head = [handle.readline() for _ in range(HEAD_LINES)]
    text = "".join(head)
    missing = [line for line in (COPYRIGHT_LINE, LICENSE_LINE) if line not in text]
    return ["%s: no '%s' in its first %d lines" % (path, line.strip(), HEAD_LINES)
            for line in missing]


def tracked_files(root, keep):
    """The files git tracks under ROOT (that exist) whose path `keep` accepts; check_format.py
    lists the C++ files through it too."""
    listed = subprocess.run(["git", "-C", root, "ls-files"], check=True,
                            capture_output=True, text=True).stdout.splitlines()
    return [os.path.join(root, path) for path in listed if keep(path)
            and os.path.exists(os.path.join(root, path))]


def tracked_sources(root):
    return tracked_files(root, is_source)


def main(argv):
    if argv[:1] == ["--files"]:
        files = argv[1:]
    else:
        root = argv[0] if argv else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        files = tracked_sources(root)
    if not files:
        print("FAIL: no source files found")
        return 1
    found = [message for path in files for message in problems(path)]
    for message in found:
        print("FAIL: " + message)
    print("%d source files checked, %d without the licence lines" % (len(files), len(found)))
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
