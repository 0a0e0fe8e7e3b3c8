#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Fuzzes one parser with libFuzzer (clang, AddressSanitizer, UndefinedBehaviorSanitizer).
#
#   scripts/fuzz.sh TARGET SECONDS [libFuzzer options...]   # e.g. scripts/fuzz.sh TransferFunction 600
#   scripts/fuzz.sh --list                                  # the targets
#   scripts/fuzz.sh --keep TARGET                           # minimize the working corpus into
#                                                           # Testing/Fuzz/corpus/TARGET
#
# Builds the targets of Testing/Fuzz into $OBSCURANCE_FUZZ_BUILD_DIR (default build-fuzz/)
# the first time, then runs Fuzz<TARGET> under `nice` on a working corpus (build-fuzz/
# corpus/TARGET, grown from Testing/Fuzz/seeds/TARGET and the kept corpus Testing/Fuzz/
# corpus/TARGET) for SECONDS seconds.  An input that crashes is written to build-fuzz/
# artifacts/TARGET/; keep it as a regression in Testing/Fuzz/regressions/TARGET/ once fixed.
# The last line printed is a summary (target, seconds, executions, corpus size, result).
# Exit status: libFuzzer's (0 when nothing was found), 125 when clang or libFuzzer is
# missing (install clang-14 and libclang-rt-14-dev).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${OBSCURANCE_FUZZ_BUILD_DIR:-$root/build-fuzz}
fuzz=$root/Testing/Fuzz

if [ "${1:-}" = --list ]; then
  sed -n 's/^obscurance_fuzz_target(\([A-Za-z0-9]*\).*/\1/p' "$fuzz/FuzzTargets.cmake"
  exit 0
fi
if [ "${1:-}" = --keep ] && [ $# -eq 2 ]; then
  # libFuzzer's merge: the inputs of the working corpus that add coverage to the kept one.
  target=$2
  kept=$fuzz/corpus/$target
  mkdir -p "$kept"
  before=$(find "$kept" -type f | wc -l)
  "$build/Fuzz$target" -merge=1 -timeout=30 -rss_limit_mb=4096 "$kept" "$build/corpus/$target" \
    >"$build/keep-$target.log" 2>&1
  echo "fuzz keep: target $target, kept corpus $before -> $(find "$kept" -type f | wc -l) files" \
    "($(du -sh "$kept" | cut -f1))"
  exit 0
fi
if [ $# -lt 2 ]; then
  sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
target=$1
seconds=$2
shift 2

# Installs clang when run by hand; in the test suite a missing clang is a skip.
if [ -z "${OBSCURANCE_FUZZ_NO_INSTALL:-}" ]; then
  OBSCURANCE_SETUP_EXTRA=fuzz OBSCURANCE_SETUP_PACKAGES_ONLY=1 "$root/scripts/setup.sh"
fi
clang=""
for candidate in clang++ clang++-16 clang++-15 clang++-14; do
  if command -v "$candidate" >/dev/null; then
    clang=$candidate
    break
  fi
done
if [ -z "$clang" ] || ! echo 'extern "C" int LLVMFuzzerTestOneInput(const char*, long) { return 0; }' |
  "$clang" -x c++ -fsanitize=fuzzer - -o /dev/null 2>/dev/null; then
  echo "fuzz: skipped, no clang with libFuzzer (apt-get install clang-14 libclang-rt-14-dev)"
  exit 125
fi

if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$fuzz" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_COMPILER=$clang" "-DCMAKE_C_COMPILER=${clang/clang++/clang}" >/dev/null
fi
cmake --build "$build" -j2 --target "Fuzz$target" >/dev/null

corpus=$build/corpus/$target
artifacts=$build/artifacts/$target
mkdir -p "$corpus" "$artifacts"
options=(-max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 -malloc_limit_mb=4096
  -print_final_stats=1 -artifact_prefix="$artifacts/")
[ -f "$fuzz/seeds/$target.dict" ] && options+=(-dict="$fuzz/seeds/$target.dict")
# Per-target options, one a line ('#' comments), with the reason in the file.
if [ -f "$fuzz/seeds/$target.options" ]; then
  while read -r option; do
    options+=("$option")
  done < <(sed -e 's/#.*//' -e '/^[[:space:]]*$/d' "$fuzz/seeds/$target.options")
fi
log=$build/fuzz-$target.log
status=0
# The seeds and the regressions join the working corpus; new inputs go to the corpus only.
ASAN_OPTIONS=${ASAN_OPTIONS:-allocator_may_return_null=1:detect_leaks=1} \
  LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$fuzz/lsan.supp} nice "$build/Fuzz$target" "${options[@]}" "$@" "$corpus" "$fuzz/seeds/$target" \
  $( [ -d "$fuzz/regressions/$target" ] && echo "$fuzz/regressions/$target" ) \
  $( [ -d "$fuzz/corpus/$target" ] && echo "$fuzz/corpus/$target" ) >"$log" 2>&1 ||
  status=$?
# Targets run with -ignore_crashes (seeds/TARGET.options) are judged by their reports:
# libFuzzer's status then counts the ignored ones; any sanitizer error other than an absurd
# allocation request fails the run.
if printf '%s\n' "${options[@]}" | grep -qx -- "-ignore_crashes=1"; then
  status=0
fi
if grep -E "ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:|deadly signal" "$log" |
  grep -vqE "out of memory|out-of-memory|allocation-size-too-big|requested allocation size"; then
  [ "$status" -ne 0 ] || status=1
fi
grep -E "^(==|SUMMARY|#[0-9]+ +DONE|stat::)|ERROR" "$log" | tail -n 20 || true
execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
echo "fuzz summary: target $target, $seconds s, ${execs:-?} executions, corpus" \
  "$(find "$corpus" -type f | wc -l) files, exit $status (log $log)"
exit $status
