// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// One fuzz target per parser: a file Fuzz<Name>.cxx defines
//
//   OBSCURANCE_FUZZ_TARGET(Name)(const std::uint8_t* data, std::size_t size) { ... return 0; }
//
// Built for libFuzzer (scripts/fuzz.sh, clang) it is LLVMFuzzerTestOneInput; built into the
// regression driver (any compiler, ctest "fuzz: ...") it is ObscuranceFuzz<Name>, run on
// every seed and every input kept in regressions/.  A target must accept any bytes: a crash,
// a hang, a leak or a sanitizer report is a bug in the parser.
#ifndef ObscuranceFuzzTarget_h
#define ObscuranceFuzzTarget_h

#include <cstddef>
#include <cstdint>

#ifdef OBSCURANCE_LIBFUZZER
#define OBSCURANCE_FUZZ_TARGET(name) extern "C" int LLVMFuzzerTestOneInput
#else
#define OBSCURANCE_FUZZ_TARGET(name) int ObscuranceFuzz##name
#endif

#endif
