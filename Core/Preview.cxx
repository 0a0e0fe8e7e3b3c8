// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "obscurance/Preview.h"

#include "obscurance/Directions.h"

#include "Kernel/ObscuranceScalarTypes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>
#include <vector>

namespace obscurance
{
namespace
{
/// Block means of per-voxel densities; `density(value)` maps a scalar to its density.  Each
/// fine row is read once, in order; a block's sum still runs over its voxels in memory order.
template <typename T, typename Density>
void AverageBlocks(const T* scalars, int stride, const int fineDims[3], int f,
  const int coarseDims[3], float* out, const Density& density)
{
  const Index fineSlice = static_cast<Index>(fineDims[0]) * fineDims[1];
  ParallelFor(0, coarseDims[2],
    [&](Index k0, Index k1)
    {
      std::vector<double> sums(static_cast<std::size_t>(coarseDims[0]));
      for (Index K = k0; K < k1; ++K)
      {
        const int z0 = static_cast<int>(f * K), z1 = std::min(fineDims[2], z0 + f);
        for (int J = 0; J < coarseDims[1]; ++J)
        {
          const int y0 = f * J, y1 = std::min(fineDims[1], y0 + f);
          std::fill(sums.begin(), sums.end(), 0.0);
          for (int z = z0; z < z1; ++z)
          {
            for (int y = y0; y < y1; ++y)
            {
              const T* line =
                scalars + (z * fineSlice + static_cast<Index>(y) * fineDims[0]) * stride;
              for (int I = 0, x = 0; I < coarseDims[0]; ++I)
              {
                const int xEnd = std::min(fineDims[0], x + f);
                double sum = sums[I];
                for (; x < xEnd; ++x)
                {
                  sum += density(line[x * stride]);
                }
                sums[I] = sum;
              }
            }
          }
          float* row = out + (K * coarseDims[1] + J) * static_cast<Index>(coarseDims[0]);
          const int rows = (z1 - z0) * (y1 - y0);
          for (int I = 0; I < coarseDims[0]; ++I)
          {
            const int count = rows * (std::min(fineDims[0], f * I + f) - f * I);
            row[I] = static_cast<float>(sums[I] / count);
          }
        }
      }
    });
}

/// The coarse density: the block means of the scalars, or of their opacities (rounded to
/// float per voxel, as the exact filter compares them; 8/16-bit inputs through a table).
template <typename T>
void CoarseDensity(const T* scalars, int stride, const int fineDims[3], int f,
  const int coarseDims[3], float* out, const PiecewiseFunction* opacity)
{
  if (!opacity)
  {
    AverageBlocks(scalars, stride, fineDims, f, coarseDims, out,
      [](T value) { return static_cast<double>(value); });
  }
  else if constexpr (std::is_integral<T>::value && sizeof(T) <= 2)
  {
    const long lowest = static_cast<long>(std::numeric_limits<T>::lowest());
    const long highest = static_cast<long>(std::numeric_limits<T>::max());
    std::vector<float> table(static_cast<std::size_t>(highest - lowest + 1));
    for (long v = lowest; v <= highest; ++v)
    {
      table[static_cast<std::size_t>(v - lowest)] =
        static_cast<float>(opacity->GetValue(static_cast<double>(v)));
    }
    const float* t = table.data();
    AverageBlocks(scalars, stride, fineDims, f, coarseDims, out,
      [t](T value)
      {
        return static_cast<double>(
          t[static_cast<long>(value) - static_cast<long>(std::numeric_limits<T>::lowest())]);
      });
  }
  else
  {
    AverageBlocks(scalars, stride, fineDims, f, coarseDims, out,
      [opacity](T value) {
        return static_cast<double>(
          static_cast<float>(opacity->GetValue(static_cast<double>(value))));
      });
  }
}

std::string CheckPreview(const ImageView& input, const PreviewOptions& options, double dmax)
{
  std::ostringstream message;
  if (options.ShrinkFactor < MinimumShrinkFactor || options.ShrinkFactor > MaximumShrinkFactor)
  {
    message << "ShrinkFactor must be " << MinimumShrinkFactor << " to " << MaximumShrinkFactor
            << ", not " << options.ShrinkFactor;
    return message.str();
  }
  if (!IsValidDirectionCount(options.NumberOfDirections))
  {
    message << "NumberOfDirections must be " << DirectionCountsText() << ", not "
            << options.NumberOfDirections;
    return message.str();
  }
  if (!(dmax > 0.0) || !std::isfinite(dmax))
  {
    message << "MaxDistance must be positive and finite, not " << dmax;
    return message.str();
  }
  if (options.DensityMode == Opacity && !options.Opacity)
  {
    return "The Opacity density mode needs an OpacityTransferFunction";
  }
  if (options.DensityMode != Intensity && options.DensityMode != Opacity)
  {
    message << "DensityMode must be 0 (Intensity) or 1 (Opacity), not " << options.DensityMode;
    return message.str();
  }
  if (!input.Scalars || NumberOfVoxels(input.Extent) == 0)
  {
    return "No point array with one value per voxel to process";
  }
  if (input.Stride < 1)
  {
    message << "The scalars' stride must be at least 1, got " << input.Stride;
    return message.str();
  }
  return std::string();
}
} // namespace

CoarseGrid CoarseGridOf(const int fine[6], const double spacing[3], const double origin[3],
  const double direction[9], int f)
{
  CoarseGrid grid;
  double shift[3];
  for (int c = 0; c < 3; ++c)
  {
    const int n = fine[2 * c + 1] - fine[2 * c] + 1;
    grid.Extent[2 * c] = 0;
    grid.Extent[2 * c + 1] = (n + f - 1) / f - 1;
    grid.Spacing[c] = f * spacing[c];
    shift[c] = (fine[2 * c] + 0.5 * (f - 1)) * spacing[c];
  }
  for (int r = 0; r < 3; ++r)
  {
    grid.Origin[r] = origin[r];
    for (int c = 0; c < 3; ++c)
    {
      grid.Origin[r] += direction[3 * r + c] * shift[c];
    }
  }
  return grid;
}

PreviewResult ComputePreview(const ImageView& input, const PreviewOptions& options)
{
  PreviewResult result;
  const double dmax =
    options.AutomaticMaxDistance ? AutomaticMaxDistance(input.Spacing) : options.MaxDistance;
  result.Obscurance.MaxDistance = dmax;
  result.Obscurance.Error = CheckPreview(input, options, dmax);
  if (!result.Obscurance.Error.empty())
  {
    return result;
  }

  const int f = options.ShrinkFactor;
  const double origin[3] = { 0.0, 0.0, 0.0 };
  const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  const CoarseGrid grid = CoarseGridOf(input.Extent, input.Spacing, origin, identity, f);
  int fineDims[3];
  for (int c = 0; c < 3; ++c)
  {
    fineDims[c] = input.Extent[2 * c + 1] - input.Extent[2 * c] + 1;
    result.CoarseDimensions[c] = grid.Extent[2 * c + 1] + 1;
  }
  const Index coarseVoxels = NumberOfVoxels(grid.Extent);
  result.CoarseDensity.reset(
    static_cast<float*>(std::malloc(static_cast<std::size_t>(coarseVoxels) * sizeof(float))));
  if (!result.CoarseDensity)
  {
    result.Obscurance.Error =
      "Cannot allocate the coarse density for " + std::to_string(coarseVoxels) + " voxels";
    return result;
  }
  const PiecewiseFunction* opacity = options.DensityMode == Opacity ? options.Opacity : nullptr;
  if (opacity)
  {
    const std::string problem = opacity->Check();
    if (!problem.empty())
    {
      result.CoarseDensity.reset();
      result.Obscurance.Error = "OpacityTransferFunction: " + problem;
      return result;
    }
  }
  const bool known = ForScalarType(input.Type, input.Scalars,
    [&](auto scalars)
    {
      CoarseDensity(scalars, input.Stride, fineDims, f, result.CoarseDimensions,
        result.CoarseDensity.get(), opacity);
      return true;
    });
  if (!known)
  {
    result.CoarseDensity.reset();
    result.Obscurance.Error = "Unsupported scalar type";
    return result;
  }

  // The exact obscurance of the coarse density (Intensity: float comparisons), dmax in world
  // units as resolved for the fine grid.
  ImageView coarse;
  coarse.Scalars = result.CoarseDensity.get();
  coarse.Type = ScalarType::Float32;
  std::copy(grid.Extent, grid.Extent + 6, coarse.Extent);
  std::copy(grid.Spacing, grid.Spacing + 3, coarse.Spacing);
  ObscuranceOptions exact;
  exact.NumberOfDirections = options.NumberOfDirections;
  exact.AutomaticMaxDistance = false;
  exact.MaxDistance = dmax;
  exact.DistanceFunction = options.DistanceFunction;
  exact.DensityMode = Intensity;
  exact.Progress = options.Progress;
  result.Obscurance = ComputeObscurance(coarse, grid.Extent, exact);
  if (!result.Obscurance.Error.empty() || result.Obscurance.Aborted)
  {
    result.CoarseDensity.reset();
  }
  return result;
}
} // namespace obscurance
