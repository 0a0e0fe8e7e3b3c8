// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   ObscuranceAccumulators.h
 * @brief  The fixed-point sums of vtkImageObscurance: scales, allocation, conversion to float.
 *
 * Private to Obscurance::Filters.  Each direction adds an integer deficit to a voxel's sum,
 * so the sums are exact and independent of the order of the directions and of the threads;
 * they are converted to the float outputs in place at the end.
 */
#ifndef ObscuranceAccumulators_h
#define ObscuranceAccumulators_h

#include "ObscurancePlatform.h"

#include "obscurance/Parallel.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

// Internal linkage, like the rest of the kernel: these headers are included into one
// translation unit each, and the inliner then treats the kernel as that unit's own code.
namespace
{
/**
 * The accumulators are fixed point: integer sums are exact and do not depend on the order
 * of the directions.  The scale spends the whole 32-bit range on the largest possible sum,
 * so that even 2562 directions keep the mean within about 1e-9 of the exact value.
 */
inline double ObscuranceScaleFor(std::size_t directions)
{
  const double n = static_cast<double>(directions);
  // Each direction adds at most round(scale) (the tabulated 1 - rho is at most 1); the
  // margin covers that rounding for any number of directions.
  return 4294967295.0 * (1.0 - 1e-5) / n;
}

inline double SpectralScaleFor(
  const std::vector<float>& colours, const double* ambient, std::size_t directions)
{
  double largest = 0.0;
  for (float c : colours)
  {
    largest = std::max(largest, static_cast<double>(std::abs(c)));
  }
  double bound = 0.0; // |ambient - rho C| for one direction
  for (int c = 0; c < 3; ++c)
  {
    bound = std::max(bound, std::abs(ambient[c]) + largest);
  }
  const double n = static_cast<double>(directions);
  return bound > 0.0 ? 2147483647.0 * (1.0 - 1e-5) / (n * bound) : 1.0;
}

/// A zero-filled buffer of `values` accumulators that becomes a vtkFloatArray's storage
/// once the sums are converted (4 bytes a value either way); null when out of memory.
inline void* AllocateAccumulators(std::int64_t values)
{
  return ObscurancePlatform::AllocateZeroed(static_cast<std::size_t>(values) * sizeof(float));
}

/**
 * Turns the sums into the outputs, in place: `sums` holds sum(1 - rho) in units of
 * 1 / obscuranceScale and becomes the float obscurance 1 - mean; `colourSums` (3 per
 * voxel, may be null) holds sum(ambient - rho C) in units of 1 / spectralScale and becomes
 * ambient - mean.  Through memcpy, to stay within the aliasing rules.
 */
inline void ConvertAccumulators(void* sums, void* colourSums, std::int64_t voxels,
  std::size_t directions, double obscuranceScale, double spectralScale, const double ambient[3])
{
  const double nd = static_cast<double>(directions);
  const double obscuranceUnit = 1.0 / (obscuranceScale * nd);
  const double colourUnit = 1.0 / (spectralScale * nd);
  char* o = static_cast<char*>(sums);
  char* w = static_cast<char*>(colourSums);
  obscurance::ParallelFor(0, voxels,
    [&](std::int64_t begin, std::int64_t end)
    {
      // Locals: the byte stores below could otherwise alias every captured value.
      char* const out = o + 4 * begin;
      char* const colourOut = w ? w + 12 * begin : nullptr;
      const double unit = obscuranceUnit, cUnit = colourUnit;
      const double base[3] = { ambient[0], ambient[1], ambient[2] };
      const std::int64_t n = end - begin;
      // Vectorised: in chunks through local arrays, the sums converted in two signed halves,
      // and negative results (rounding) cleared by their sign bit, without a branch.
      constexpr std::int64_t Chunk = 256;
      std::uint32_t chunkSums[Chunk];
      std::int32_t values[Chunk];
      for (std::int64_t i0 = 0; i0 < n; i0 += Chunk)
      {
        const int count = static_cast<int>(std::min(Chunk, n - i0));
        std::memcpy(chunkSums, out + 4 * i0, 4 * count);
        for (int i = 0; i < count; ++i)
        {
          const double mean = static_cast<std::int32_t>(chunkSums[i] >> 1) * (2 * unit) +
            static_cast<std::int32_t>(chunkSums[i] & 1) * unit;
          const float open = static_cast<float>(1.0 - mean);
          std::int32_t bits;
          std::memcpy(&bits, &open, 4);
          values[i] = bits & ~(bits >> 31);
        }
        std::memcpy(out + 4 * i0, values, 4 * count);
      }
      for (std::int64_t i = 0; colourOut && i < n; ++i)
      {
        for (int c = 0; c < 3; ++c)
        {
          std::int32_t colourSum;
          std::memcpy(&colourSum, colourOut + 4 * (3 * i + c), 4);
          const float colour = static_cast<float>(base[c] - colourSum * cUnit);
          std::memcpy(colourOut + 4 * (3 * i + c), &colour, 4);
        }
      }
    });
}
} // namespace

#endif
