#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""The pages that describe Low/High say what the shader does.

    check_low_high_text.py SOURCE_DIR

The shader's mapping (obscRemap in Rendering/vtkObscuranceVolumeShadingFS.glsl) keeps the
obscurances between Low and High as they are.  Each description of the mapping in the
gallery (docs/gallery.md and scripts/gallery.py, which writes it) must say so, and none may
say they are stretched.  Exit status 1 with the offending text, else 0.
"""
import pathlib
import re
import sys


def main():
    root = pathlib.Path(sys.argv[1])
    shader = (root / "Rendering/vtkObscuranceVolumeShadingFS.glsl").read_text()
    remap = re.search(r"float obscRemap\(float o\)\s*\{\s*return (.*?);\s*\}", shader, re.S)
    if not remap:
        print("FAIL: obscRemap not found in the shader")
        return 1
    keeps = re.sub(r"\s+", "", remap.group(1)) == "o<obsc_low?0.0:(o>obsc_high?1.0:o)"
    if not keeps:
        print("FAIL: obscRemap changed (%s): update this check and the pages" % remap.group(1))
        return 1
    failures = 0
    for page in ("docs/gallery.md", "scripts/gallery.py"):
        text = re.sub(r"\"\s*\"|\s+", " ", (root / page).read_text())
        described = [m.group(0) for m in re.finditer(r"below Low becomes 0[^.]*\.[^.]*\.", text)]
        if not described:
            print("FAIL: %s no longer describes Low/High ('below Low becomes 0 ...')" % page)
            failures += 1
        for sentence in described:
            if "stretch" in sentence or "keep" not in sentence:
                print("FAIL: %s: %r (the shader keeps the values between Low and High)"
                      % (page, sentence))
                failures += 1
            else:
                print("ok: %s: %r" % (page, sentence))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
