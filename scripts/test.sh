#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Builds (scripts/setup.sh) and runs the whole test suite; the exit status is ctest's.
# Without an X display the tests run under Xvfb (the rendering tests need one).
#
#   scripts/test.sh                 # all tests
#   scripts/test.sh -R render       # extra arguments go to ctest
#   scripts/test.sh --sanitize      # AddressSanitizer + UndefinedBehaviorSanitizer build
#                                   # (build-asan/, or OBSCURANCE_ASAN_BUILD_DIR) running the
#                                   # unit, stability and fuzz-regression tests
#   scripts/test.sh --valgrind      # valgrind memcheck on small runs of every part
#                                   # (scripts/memcheck.sh)
#
# The sanitizer build leaves out what cannot run instrumented: the Python tests (an
# uninstrumented python3 would need libasan preloaded, and then reports CPython's own
# allocations) and the rendering tests (Mesa llvmpipe is not instrumented, and its JIT and
# leak reports drown ours).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

mode=normal
case "${1:-}" in
  --sanitize) mode=sanitize; shift ;;
  --valgrind) mode=valgrind; shift ;;
esac

if [ "$mode" = sanitize ]; then
  build=${OBSCURANCE_ASAN_BUILD_DIR:-$root/build-asan}
  OBSCURANCE_SETUP_PACKAGES_ONLY=1 "$root/scripts/setup.sh"
  flags="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=undefined,float-cast-overflow -fno-omit-frame-pointer"
  # -O1 -g1 rather than RelWithDebInfo's -O2 -g: the instrumented filters' template
  # instantiations dominate the build, and -O1 with line tables only (enough for the
  # sanitizers' stack traces) compiles them much faster (docs/robustness.md, section 3).
  # The test drivers at -O0: they compute little themselves, and compile twice as fast.
  # Configured every time (a second when nothing changed) so that a changed flag applies.
  cmake -S "$root" -B "$build" -G Ninja -DPython3_EXECUTABLE=/usr/bin/python3 \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" \
    "-DCMAKE_C_FLAGS=$flags" "-DCMAKE_CXX_FLAGS=$flags" -DOBSCURANCE_TEST_COMPILE_OPTIONS=-O0 \
    "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" \
    "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined" >/dev/null
  # Only what runs instrumented (the Python modules, the renderers' tests, the examples,
  # the benchmarks and the command-line program are not built).
  cmake --build "$build" -j2 --target ObscuranceUnitTests ObscuranceStabilityTests \
    ObscuranceFuzzRegressions
  # Allocation failures are tested: a failed malloc must return null, not abort.
  export ASAN_OPTIONS=${ASAN_OPTIONS:-allocator_may_return_null=1:detect_leaks=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
  # OpenVDB's own leaks on corrupt files (see the file).
  export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/Testing/Fuzz/lsan.supp}
  status=0
  ctest --test-dir "$build" -j2 --output-on-failure -R '^(unit:|stability:|fuzz: regressions)' \
    "$@" || status=$?
  "$root/scripts/skip-reasons.sh" "$build/Testing/Temporary/LastTest.log"
  exit "$status"
fi

build=${OBSCURANCE_BUILD_DIR:-$root/build}
"$root/scripts/setup.sh"

if [ "$mode" = valgrind ]; then
  OBSCURANCE_SETUP_EXTRA=valgrind OBSCURANCE_SETUP_PACKAGES_ONLY=1 "$root/scripts/setup.sh"
  # Small runs of every part under memcheck (errors and definite leaks fail): the [valgrind]
  # stability and unit cases, the obscurance program, the shading class (scripts/memcheck.sh
  # lists them; docs/robustness.md, section 3).  The shading renders: under Xvfb without a
  # display.
  if [ -z "${DISPLAY:-}" ]; then
    exec xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$root/scripts/memcheck.sh" "$build"
  fi
  exec "$root/scripts/memcheck.sh" "$build"
fi

ctest=(ctest --test-dir "$build" -j2 --output-on-failure "$@")
status=0
if [ -z "${DISPLAY:-}" ]; then
  # -noreset: Xvfb resets when its last client leaves, and a client connecting then aborts.
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "${ctest[@]}" || status=$?
else
  "${ctest[@]}" || status=$?
fi
# ctest lists skipped tests without their reason: print each one's "SKIPPED: ..." (or
# "SKIP: ...") line from the log.
"$root/scripts/skip-reasons.sh" "$build/Testing/Temporary/LastTest.log"
exit "$status"
