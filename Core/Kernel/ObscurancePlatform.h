// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   ObscurancePlatform.h
 * @brief  The compiler and operating-system specifics of the obscurance kernels, in one place.
 *
 * Private to Obscurance::Filters.  Every helper has a portable fallback, so that the module
 * compiles with GCC, with Clang and with a compiler that has none of GCC's builtins; the
 * fallbacks compute the same results (only speed differs).  Defining
 * OBSCURANCE_PORTABLE_FALLBACKS selects the fallbacks everywhere (the clang check of
 * Testing/CheckCompilers.cmake compiles the module both ways).
 */
#ifndef ObscurancePlatform_h
#define ObscurancePlatform_h

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/mman.h> // madvise (MADV_HUGEPAGE where the system has it)
#endif

#if !defined(OBSCURANCE_PORTABLE_FALLBACKS) && (defined(__GNUC__) || defined(__clang__))
#define OBSCURANCE_GNU_BUILTINS 1
#elif !defined(OBSCURANCE_PORTABLE_FALLBACKS) && defined(_MSC_VER)
#define OBSCURANCE_MSVC_INTRINSICS 1
#include <intrin.h>
#endif

/// Forces a function (or a lambda, after its parameter list) inline: a sweep's run handler
/// is called from three places, and the compilers give it up once it grows.
#if defined(OBSCURANCE_GNU_BUILTINS)
#define OBSCURANCE_ALWAYS_INLINE __attribute__((always_inline))
#define OBSCURANCE_NOINLINE __attribute__((noinline))
#define OBSCURANCE_RESTRICT __restrict__
#elif defined(OBSCURANCE_MSVC_INTRINSICS)
#define OBSCURANCE_ALWAYS_INLINE
#define OBSCURANCE_NOINLINE __declspec(noinline)
#define OBSCURANCE_RESTRICT __restrict
#else
#define OBSCURANCE_ALWAYS_INLINE
#define OBSCURANCE_NOINLINE
#define OBSCURANCE_RESTRICT
#endif

/// Lets GCC vectorise a loop that reads and writes through separate pointers without alias
/// checks (the saliency row kernels read five rows and write eight fields).
#if defined(OBSCURANCE_GNU_BUILTINS) && !defined(__clang__)
#define OBSCURANCE_IVDEP _Pragma("GCC ivdep")
#else
#define OBSCURANCE_IVDEP
#endif

/// An AVX2 clone of a function besides the baseline one, picked at run time (GCC on x86-64
/// Linux, where the saliency row kernels are most of the work).
#if defined(OBSCURANCE_GNU_BUILTINS) && !defined(__clang__) && defined(__x86_64__) &&              \
  defined(__linux__)
#define OBSCURANCE_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define OBSCURANCE_AVX2_CLONES
#endif

/// True where the bytes of an integer are stored lowest first (the byte-flag packing of
/// ObscuranceConstantLines.h relies on it, and uses a plain loop elsewhere).
#if defined(OBSCURANCE_PORTABLE_FALLBACKS)
#define OBSCURANCE_LITTLE_ENDIAN 0
#elif defined(__BYTE_ORDER__) && defined(__ORDER_LITTLE_ENDIAN__)
#define OBSCURANCE_LITTLE_ENDIAN (__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__)
#elif defined(_M_X64) || defined(_M_IX86) || defined(_M_ARM64)
#define OBSCURANCE_LITTLE_ENDIAN 1
#else
#define OBSCURANCE_LITTLE_ENDIAN 0
#endif

namespace ObscurancePlatform
{
/// Index of the lowest set bit of a non-zero word.
inline int LowestBit(std::uint32_t word)
{
#if defined(OBSCURANCE_GNU_BUILTINS)
  return __builtin_ctz(word);
#elif defined(OBSCURANCE_MSVC_INTRINSICS)
  unsigned long index;
  _BitScanForward(&index, word);
  return static_cast<int>(index);
#else
  int index = 0;
  while (!(word & 1u))
  {
    word >>= 1;
    ++index;
  }
  return index;
#endif
}

/// Index of the lowest set bit of a non-zero 64-bit word.
inline int LowestBit64(std::uint64_t word)
{
#if defined(OBSCURANCE_GNU_BUILTINS)
  return __builtin_ctzll(word);
#elif defined(OBSCURANCE_MSVC_INTRINSICS) && defined(_M_X64)
  unsigned long index;
  _BitScanForward64(&index, word);
  return static_cast<int>(index);
#else
  const std::uint32_t low = static_cast<std::uint32_t>(word);
  return low ? LowestBit(low) : 32 + LowestBit(static_cast<std::uint32_t>(word >> 32));
#endif
}

/// Index of the highest set bit of a non-zero word.
inline int HighestBit(std::uint32_t word)
{
#if defined(OBSCURANCE_GNU_BUILTINS)
  return 31 - __builtin_clz(word);
#elif defined(OBSCURANCE_MSVC_INTRINSICS)
  unsigned long index;
  _BitScanReverse(&index, word);
  return static_cast<int>(index);
#else
  int index = 31;
  while (!(word & 0x80000000u))
  {
    word <<= 1;
    --index;
  }
  return index;
#endif
}

/// Asks for the cache line at `address` to be read soon (a hint: no effect on results).
inline void PrefetchRead(const void* address)
{
#if defined(OBSCURANCE_GNU_BUILTINS)
  __builtin_prefetch(address);
#else
  (void)address;
#endif
}

/// Asks for the cache line at `address` to be written soon (a hint: no effect on results).
inline void PrefetchWrite(const void* address)
{
#if defined(OBSCURANCE_GNU_BUILTINS)
  __builtin_prefetch(address, 1);
#else
  (void)address;
#endif
}

/**
 * A zero-filled buffer of `bytes`, to be released with std::free (it can become a VTK
 * array's storage).  Large buffers are aligned to and advised for 2 MiB pages where the
 * system has them: sweeps along z touch a new 4 KiB page every voxel, which overflows the
 * TLB.  Returns null when the memory is not available.
 */
inline void* AllocateZeroed(std::size_t bytes)
{
#if defined(MADV_HUGEPAGE) && !defined(OBSCURANCE_PORTABLE_FALLBACKS)
  constexpr std::size_t HugePage = std::size_t(2) << 20;
  if (bytes >= HugePage)
  {
    const std::size_t rounded = (bytes + HugePage - 1) / HugePage * HugePage;
    if (void* buffer = std::aligned_alloc(HugePage, rounded))
    {
      madvise(buffer, rounded, MADV_HUGEPAGE); // only advice: failure leaves small pages
      std::memset(buffer, 0, bytes);
      return buffer;
    }
  }
#endif
  return std::calloc(bytes == 0 ? 1 : bytes, 1);
}
}

#endif
