#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# valgrind memcheck on small runs of every part of the project (scripts/test.sh --valgrind):
#   - the stability cases tagged [valgrind] (ObscuranceStabilityTests);
#   - the unit cases tagged [valgrind] (ObscuranceUnitTests): sparse obscurance (and its
#     .vdb), viewpoint saliency, saliency-driven opacity, the VDB reader and writer;
#   - the obscurance program on a 16^3 phantom: obscurance, spectral obscurance, saliency and
#     the best of 12 viewpoints, written to .vdb (when built with OpenVDB) and rendered into
#     a 32x32 PNG with the spectral obscurance shading (vtkObscuranceVolumeShading on VTK's
#     GPU mapper, Mesa llvmpipe); the .vdb read back and written to .vti; a missing input
#     refused with status 2.  The reports in VTK's, Mesa's and X's own code are suppressed
#     (Testing/valgrind.supp; --keep-debuginfo names the frames of Mesa's driver, which is
#     unloaded before the leak check).
# Errors and definite leaks fail a run; TBB's worker threads keep their stacks until exit,
# hence "possible" leaks are not counted (docs/robustness.md, section 3).
#   scripts/memcheck.sh BUILD_DIR    (with an X display: xvfb-run -a scripts/memcheck.sh ...)
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:?usage: memcheck.sh BUILD_DIR}
bin=$build/bin
work=$build/Testing/Temporary/memcheck
rm -rf "$work"
mkdir -p "$work"
# 99: memcheck found something, whatever the program's own status.
valgrind=(valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite
  --show-leak-kinds=definite --keep-debuginfo=yes --suppressions="$root/Testing/valgrind.supp")
# One llvmpipe thread, no shader disk cache: less work under memcheck, nothing written to $HOME.
export LP_NUM_THREADS=0 MESA_SHADER_CACHE_DISABLE=true
failures=0
runs=0

# run NAME EXPECTED_STATUS COMMAND...: the command under memcheck; passes when it exits with
# EXPECTED_STATUS (memcheck's findings give 99).
run() {
  local name=$1 expected=$2
  shift 2
  runs=$((runs + 1))
  local slug=${name//[^A-Za-z0-9.]/-}
  local log="$work/$slug.log" start status
  start=$(date +%s)
  "${valgrind[@]}" --log-file="$log.valgrind" "$@" >"$log" 2>&1
  status=$?
  local seconds=$(($(date +%s) - start))
  local errors lost
  errors=$(grep -ho 'ERROR SUMMARY: [0-9,]* errors' "$log.valgrind" | tail -1)
  lost=$(grep -ho 'definitely lost: [0-9,]* bytes' "$log.valgrind" | tail -1)
  local verdict=ok
  if [ "$status" != "$expected" ]; then
    verdict="FAILED (status $status, expected $expected; see $log and $log.valgrind)"
    failures=$((failures + 1))
  fi
  printf '%-32s %4ss  %-26s %-32s %s\n' "$name" "$seconds" "${errors:-no summary}" \
    "${lost:-definitely lost: 0 bytes}" "$verdict"
  # Cases that could not run under memcheck (OBSCURANCE_SKIP) say so.
  local skipped
  while IFS= read -r skipped; do
    echo "    skipped: ${skipped#SKIPPED: }"
  done < <(grep '^SKIPPED: ' "$log" || true)
}

run "stability [valgrind]" 0 "$bin/ObscuranceStabilityTests" "[valgrind]"
run "unit [valgrind]" 0 "$bin/ObscuranceUnitTests" "[valgrind]"

cli_output=$work/phantom.vti
if grep -q '^OBSCURANCE_USE_OPENVDB:BOOL=ON' "$build/CMakeCache.txt"; then
  cli_output=$work/phantom.vdb
fi
# Renders: needs an X display (scripts/test.sh runs this script under Xvfb when there is none).
run "obscurance program and shading" 0 "$bin/obscurance" --phantom vessels --phantom-size 16 \
  --directions 12 --spectral --saliency --viewpoints 12 --best-view --quiet \
  --output "$cli_output" --png "$work/phantom.png" --size 32 --mode spectral
if [ "$cli_output" != "$work/phantom.vti" ]; then
  run "obscurance program, .vdb input" 0 "$bin/obscurance" "$cli_output" \
    --use-input-obscurance --quiet --output "$work/from-vdb.vti"
fi
run "obscurance program, bad input" 2 "$bin/obscurance" "$work/missing.vti" \
  --output "$work/missing-out.vti"

echo
echo "memcheck: $runs runs, $failures failed"
[ "$failures" = 0 ]
