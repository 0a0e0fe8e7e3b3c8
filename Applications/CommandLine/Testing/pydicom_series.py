#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the pydicom test series (make_dicom_series.py) with pydicom from the package registry.

    pydicom_series.py VENV OUT

pydicom is not a Debian package the project installs: it goes into its own virtual
environment VENV (made with --system-site-packages, so numpy and VTK stay Debian's), never
into the system Python.  Without network access or pip, the series cannot be written: then
OUT/pydicom-unavailable says why, this exits 77 and the DICOM tests skip visibly.
"""
import os
import shutil
import subprocess
import sys

PYDICOM = "pydicom==3.0.2"


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    venv, out = sys.argv[1], sys.argv[2]
    python = os.path.join(venv, "bin", "python")
    marker = os.path.join(out, "pydicom-unavailable")
    if os.path.isdir(out):
        shutil.rmtree(out)
    os.makedirs(out)
    has = os.path.exists(python) and subprocess.run(
        [python, "-c", "import pydicom"], capture_output=True).returncode == 0
    if not has:
        steps = [[sys.executable, "-m", "venv", "--system-site-packages", venv],
                 [python, "-m", "pip", "install", "--quiet", "--disable-pip-version-check",
                  PYDICOM]]
        for step in steps:
            result = subprocess.run(step, capture_output=True, text=True, timeout=240)
            if result.returncode != 0:
                reason = "%s failed: %s" % (" ".join(step), result.stderr.strip()[-500:])
                with open(marker, "w") as f:
                    f.write(reason + "\n")
                print("SKIP: cannot install %s for the DICOM tests: %s" % (PYDICOM, reason))
                return 77
    here = os.path.dirname(os.path.abspath(__file__))
    return subprocess.run([python, os.path.join(here, "make_dicom_series.py"), out]).returncode


if __name__ == "__main__":
    sys.exit(main())
