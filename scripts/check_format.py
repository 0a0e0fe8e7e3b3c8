#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Fails when a C++ file that git tracks differs from what clang-format makes of it (.clang-format:
VTK's style).  Prints each file's first differing lines.  Usage:
  check_format.py [--clang-format EXE] [ROOT]        check the tree (default: this project)
  check_format.py [--clang-format EXE] --files F...  check the named files only
  check_format.py [--clang-format EXE] --fix [ROOT]  rewrite the tree's files in place
"""
import difflib
import os
import shutil
import subprocess
import sys

from check_spdx import tracked_files  # the same listing of the tracked files

CXX_SUFFIXES = (".h", ".cxx")


def tracked_cxx(root):
    return tracked_files(root, lambda path: path.endswith(CXX_SUFFIXES))


def formatted(exe, path):
    # --style=file finds the .clang-format above the file, as an editor does.
    return subprocess.run([exe, "--style=file", path], check=True, capture_output=True,
                          text=True).stdout


def main(argv):
    exe = "clang-format-14"
    if argv[:1] == ["--clang-format"]:
        exe, argv = argv[1], argv[2:]
    fix = argv[:1] == ["--fix"]
    if fix:
        argv = argv[1:]
    if shutil.which(exe) is None:
        print("FAIL: %s not found (scripts/setup.sh installs clang-format-14)" % exe)
        return 1
    if argv[:1] == ["--files"]:
        files = argv[1:]
    else:
        root = argv[0] if argv else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        files = tracked_cxx(root)
    if not files:
        print("FAIL: no C++ files found")
        return 1
    unformatted = 0
    for path in files:
        with open(path, encoding="utf-8") as handle:
            text = handle.read()
        wanted = formatted(exe, path)
        if text == wanted:
            continue
        unformatted += 1
        if fix:
            with open(path, "w", encoding="utf-8") as handle:
                handle.write(wanted)
            continue
        diff = list(difflib.unified_diff(text.splitlines(), wanted.splitlines(), path,
                                         "clang-format", n=0, lineterm=""))
        print("FAIL: %s is not formatted:" % path)
        print("\n".join(diff[:12]))
    verb = "rewritten" if fix else "not formatted"
    print("%d C++ files checked, %d %s" % (len(files), unformatted, verb))
    return 0 if fix or unformatted == 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
