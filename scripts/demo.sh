#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Builds (scripts/setup.sh), then renders the gallery of the paper's figures with the
# `obscurance` program (scripts/gallery.py): docs/gallery.md and its images in docs/gallery/.
# The scenes are the cube and vessel phantoms plus, when ../shared/data has them, the
# aneurism and the CT head.  The last line printed is the gallery's path.  Without an X
# display it runs under Xvfb.
#
#   scripts/demo.sh                          # docs/gallery.md, 320x320 images
#   scripts/demo.sh --output /tmp/g --size 256
#   scripts/demo.sh --quick                  # phantoms only, small: a smoke test
#   scripts/demo.sh --help                   # the gallery's options
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export OBSCURANCE_BUILD_DIR=${OBSCURANCE_BUILD_DIR:-$root/build}
"$root/scripts/setup.sh" >&2 # stdout is the gallery's own

gallery=(/usr/bin/python3 "$root/scripts/gallery.py" --build "$OBSCURANCE_BUILD_DIR" "$@")
if [ -z "${DISPLAY:-}" ]; then
  exec xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "${gallery[@]}"
fi
exec "${gallery[@]}"
