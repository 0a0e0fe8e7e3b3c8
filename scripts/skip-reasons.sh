#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Prints the reason of every skipped test in a ctest log (build/Testing/Temporary/LastTest.log),
# which ctest's own summary lists without it: the "SKIPPED: <reason>" line of the project's
# skips (OBSCURANCE_SKIP in Testing/Cxx/ObscuranceTestSkip.h, obscurance_add_skipped_test in
# cmake/ObscuranceTesting.cmake) or the "SKIP: <reason>" line of the tests that exit 77.
#   scripts/skip-reasons.sh build/Testing/Temporary/LastTest.log
set -euo pipefail
log=${1:?usage: skip-reasons.sh LastTest.log}
[ -f "$log" ] || exit 0
awk '
  /^[0-9]+\/[0-9]+ Test: / { name = $0; sub(/^[0-9]+\/[0-9]+ Test: /, "", name); done = 0; next }
  !done && /^ *SKIP(PED)?: / {
    reason = $0; sub(/^ *SKIP(PED)?: /, "", reason)
    lines[++n] = "  " name ": " reason; done = 1
  }
  END {
    if (n) { print "Skipped tests and why:"; for (i = 1; i <= n; ++i) print lines[i] }
  }
' "$log"
