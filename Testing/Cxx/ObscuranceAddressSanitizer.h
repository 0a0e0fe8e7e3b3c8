// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// OBSCURANCE_ASAN is defined when AddressSanitizer instruments this translation unit (gcc
// defines __SANITIZE_ADDRESS__, clang answers __has_feature): tests whose allocations ASan
// handles differently (operator new aborts instead of throwing, huge mappings) check it.
#ifndef ObscuranceAddressSanitizer_h
#define ObscuranceAddressSanitizer_h

#if defined(__SANITIZE_ADDRESS__)
#define OBSCURANCE_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define OBSCURANCE_ASAN 1
#endif
#endif

#endif
