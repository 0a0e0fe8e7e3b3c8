#!/usr/bin/env bash
# Builds (scripts/setup.sh) and runs the whole test suite; the exit status is ctest's.
# Without an X display the tests run under Xvfb (the rendering tests need one).
#
#   scripts/test.sh                 # all tests
#   scripts/test.sh -R render       # extra arguments go to ctest
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${OBSCURANCE_BUILD_DIR:-$root/build}
"$root/scripts/setup.sh"

ctest=(ctest --test-dir "$build" -j2 --output-on-failure "$@")
if [ -z "${DISPLAY:-}" ]; then
  exec xvfb-run -a -s "-screen 0 1280x1024x24" "${ctest[@]}"
fi
exec "${ctest[@]}"
