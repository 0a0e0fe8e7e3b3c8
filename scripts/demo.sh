#!/usr/bin/env bash
# Builds (scripts/setup.sh), then renders the demo scene offscreen and writes PNG images and a
# timing report; the last line printed is the output folder (default <repository>/out/demo).
# Without an X display the demo runs under Xvfb.
#
#   scripts/demo.sh                          # 512x512 images in out/demo
#   scripts/demo.sh --output /tmp/d --size 256
#   scripts/demo.sh --help                   # the demo program's options
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${OBSCURANCE_BUILD_DIR:-$root/build}
"$root/scripts/setup.sh" >&2 # stdout is the demo's own: its report and folder

args=("$@")
case " $* " in
  *" --output "* | *" -o "*) ;;
  *) args=(--output "$root/out/demo" "${args[@]}") ;;
esac

demo=("$build/bin/ObscuranceDemo" "${args[@]}")
if [ -z "${DISPLAY:-}" ]; then
  exec xvfb-run -a -s "-screen 0 1280x1024x24" "${demo[@]}"
fi
exec "${demo[@]}"
