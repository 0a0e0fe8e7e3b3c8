#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Refuses a gallery timed on a loaded machine: docs/gallery/gallery.json must record the
machine's load (scripts/gallery.py writes it) and its highest 1-minute load average during the
run must not exceed the number of cores.  The times in the gallery's captions come from that
run, and a time measured at a load above the core count is not a figure.

    check_gallery_load.py [GALLERY_JSON]
"""
import json
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def problems(record):
    load = record.get("load")
    if not isinstance(load, dict):
        return ["no 'load' recorded: regenerate the gallery with scripts/gallery.py"]
    found = []
    for key in ("cores", "max_1min", "start", "end"):
        if key not in load:
            found.append("the load has no '%s'" % key)
    if found:
        return found
    if not (isinstance(load["cores"], int) and load["cores"] > 0):
        return ["the core count %r is not a positive integer" % (load["cores"],)]
    highest = max([load["max_1min"], load["start"][0], load["end"][0]])
    if highest > load["cores"]:
        found.append("timed at a 1-minute load of %.2f on %d cores: regenerate it on an idle "
                     "machine" % (highest, load["cores"]))
    return found


def main(argv):
    path = argv[0] if argv else os.path.join(ROOT, "docs", "gallery", "gallery.json")
    with open(path) as handle:
        record = json.load(handle)
    found = problems(record)
    for message in found:
        print("FAIL: %s: %s" % (path, message))
    if not found:
        load = record["load"]
        print("ok: %s timed at a 1-minute load of at most %.2f on %d cores"
              % (path, load["max_1min"], load["cores"]))
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
