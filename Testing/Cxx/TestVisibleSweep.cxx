// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The core's sweep of VisibleVoxelsOnly without colour (Core/Kernel/ObscuranceVisibleSweep.h),
// which sweeps only the seen voxels and those that can occlude them: on every seen voxel
// of the output extent it gives the bits of the full computation, and 1 everywhere else.
// The seen voxels are the kernel's own mask (FindVisibleVoxels), whose meaning for a
// renderer TestVisibleVoxelsOnly checks.  Random volumes with many ties and NaN, pieces of
// a volume, anisotropic spacing, every density mode, dmax from a few voxels to beyond the
// volume (stacks as deep as a line), lines too long for the occlusion matrix, 1 to 3 threads.
#include "obscurance/Obscurance.h"
#include "obscurance/Parallel.h"

#include "ObscuranceVisibleVoxels.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace
{
struct Case
{
  int Extent[6];
  int Out[6];
  double Spacing[3];
  int Directions;
  double MaxDistance;
  int DensityMode;
  int Threads;
};

/// Compares a visible-only run with the full one on the kernel's mask of seen voxels;
/// returns how many seen voxels (not NaN) of the output there are.
template <typename T>
long long Check(const std::vector<T>& values, obscurance::ScalarType type, const Case& c,
  const obscurance::PiecewiseFunction& opacity)
{
  obscurance::ImageView view;
  view.Scalars = values.data();
  view.Type = type;
  std::copy(c.Extent, c.Extent + 6, view.Extent);
  std::copy(c.Spacing, c.Spacing + 3, view.Spacing);
  obscurance::ObscuranceOptions options;
  options.NumberOfDirections = c.Directions;
  options.AutomaticMaxDistance = false;
  options.MaxDistance = c.MaxDistance;
  options.DensityMode = c.DensityMode;
  options.Opacity = &opacity;
  obscurance::SetNumberOfThreads(c.Threads);
  const obscurance::ObscuranceResult full = obscurance::ComputeObscurance(view, c.Out, options);
  options.VisibleVoxelsOnly = true;
  const obscurance::ObscuranceResult seen = obscurance::ComputeObscurance(view, c.Out, options);
  obscurance::SetNumberOfThreads(0);
  REQUIRE(full.Error.empty());
  REQUIRE(seen.Error.empty());

  SweepBox box;
  box.Set(c.Extent);
  double range[2] = { std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity() };
  for (T v : values)
  {
    if (v == v)
    {
      range[0] = std::min(range[0], static_cast<double>(v));
      range[1] = std::max(range[1], static_cast<double>(v));
    }
  }
  ConstantLines<std::uint8_t> mask;
  FindVisibleVoxels(box, values.data(), 1, &opacity, range, mask);

  long long computed = 0, wrong = 0, notOne = 0;
  obscurance::Index i = 0;
  for (int z = c.Out[4]; z <= c.Out[5]; ++z)
  {
    for (int y = c.Out[2]; y <= c.Out[3]; ++y)
    {
      for (int x = c.Out[0]; x <= c.Out[1]; ++x, ++i)
      {
        const std::size_t voxel = static_cast<std::size_t>(x - c.Extent[0]) +
          static_cast<std::size_t>(box.Stride[1]) * (y - c.Extent[2]) +
          static_cast<std::size_t>(box.Stride[2]) * (z - c.Extent[4]);
        const bool isNaN = values[voxel] != values[voxel];
        if (mask.IsSet(x - c.Extent[0], y - c.Extent[2], z - c.Extent[4]) && !isNaN)
        {
          ++computed;
          wrong += std::memcmp(&full.Obscurance[i], &seen.Obscurance[i], sizeof(float)) != 0;
        }
        else
        {
          notOne += seen.Obscurance[i] != 1.0f;
        }
      }
    }
  }
  CHECK(wrong == 0);
  CHECK(notOne == 0);
  return computed;
}

obscurance::PiecewiseFunction Band()
{
  // Zero up to 30, a narrow band, zero again, then a ramp: many seen voxels of opacity 0.
  obscurance::PiecewiseFunction opacity;
  opacity.AddPoint(0, 0);
  opacity.AddPoint(30, 0);
  opacity.AddPoint(31.5, 0.6);
  opacity.AddPoint(33, 0);
  opacity.AddPoint(45, 0);
  opacity.AddPoint(60, 0.8, 0.3, 0.2);
  opacity.AddPoint(80, 1);
  return opacity;
}

/// Blobs, plateaus (ties) and noise, in [0, 80]; `sparse`: small blobs in an empty (0)
/// background, a few percent of the voxels (the core sweeps only the voxels that are seen or
/// can occlude one there; in the dense volumes it sweeps every line).
double Value(std::mt19937& random, int x, int y, int z, bool sparse)
{
  std::uniform_real_distribution<double> noise(-4.0, 4.0);
  const double wave = std::sin(0.37 * x) * std::cos(0.29 * y + 0.4 * z);
  if (sparse)
  {
    return wave > 0.8
      ? std::max(0.0, std::min(80.0, std::round(35.0 + 40.0 * (wave - 0.8) / 0.2 + noise(random))))
      : 0.0;
  }
  const double v = std::round(40.0 + 25.0 * wave + noise(random));
  return std::max(0.0, std::min(80.0, v > 58 ? 62.0 : v)); // a plateau of equal values
}
} // namespace

TEST_CASE("visible sweep: the seen voxels equal the full computation, bit for bit")
{
  const obscurance::PiecewiseFunction opacity = Band();
  using obscurance::Intensity;
  using obscurance::Opacity;
  const Case cases[] = {
    { { 0, 22, 0, 18, 0, 16 }, { 0, 22, 0, 18, 0, 16 }, { 1, 1, 1 }, 42, 6, Opacity, 1 },
    { { 0, 22, 0, 18, 0, 16 }, { 0, 22, 0, 18, 0, 16 }, { 1, 1, 1 }, 42, 6, Intensity, 2 },
    { { -3, 20, 4, 25, 1, 15 }, { 2, 14, 6, 21, 3, 12 }, { 1, 1.5, 3.2 }, 162, 9, Opacity, 3 },
    { { -3, 20, 4, 25, 1, 15 }, { 2, 14, 6, 21, 3, 12 }, { 0.7, 1.1, 0.9 }, 42, 9, Intensity, 1 },
    { { 0, 30, 0, 12, 0, 9 }, { 0, 30, 0, 12, 0, 9 }, { 1, 1, 1 }, 12, 1000, Opacity, 2 },
    { { 0, 30, 0, 12, 0, 9 }, { 0, 30, 0, 12, 0, 9 }, { 2, 1, 1 }, 162, 1000, Intensity, 3 },
    { { 0, 2099, 0, 3, 0, 2 }, { 0, 2099, 0, 3, 0, 2 }, { 1, 1, 1 }, 42, 400, Opacity, 2 },
  };
  for (const bool sparse : { true, false })
  {
    for (const Case& c : cases)
    {
      INFO((sparse ? "sparse" : "dense")
        << ", extent " << c.Extent[1] << " x " << c.Extent[3] << " x " << c.Extent[5] << ", "
        << c.Directions << " directions, dmax " << c.MaxDistance << ", mode " << c.DensityMode
        << ", " << c.Threads << " threads");
      const obscurance::Index voxels = obscurance::NumberOfVoxels(c.Extent);
      std::mt19937 random(static_cast<unsigned>(voxels));
      std::vector<std::int16_t> shorts(static_cast<std::size_t>(voxels));
      std::vector<float> floats(static_cast<std::size_t>(voxels));
      std::vector<std::uint8_t> bytes(static_cast<std::size_t>(voxels));
      obscurance::Index i = 0;
      for (int z = c.Extent[4]; z <= c.Extent[5]; ++z)
      {
        for (int y = c.Extent[2]; y <= c.Extent[3]; ++y)
        {
          for (int x = c.Extent[0]; x <= c.Extent[1]; ++x, ++i)
          {
            const double v = Value(random, x, y, z, sparse);
            shorts[i] = static_cast<std::int16_t>(v);
            bytes[i] = static_cast<std::uint8_t>(v);
            floats[i] = random() % 97 == 0 ? std::numeric_limits<float>::quiet_NaN()
                                           : static_cast<float>(v + 0.25 * (random() % 3));
          }
        }
      }
      CHECK(Check(shorts, obscurance::ScalarType::Int16, c, opacity) > 0);
      CHECK(Check(bytes, obscurance::ScalarType::UInt8, c, opacity) > 0);
      CHECK(Check(floats, obscurance::ScalarType::Float32, c, opacity) > 0);
    }
  }
}
