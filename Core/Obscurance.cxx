// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "obscurance/Obscurance.h"

#include "obscurance/Directions.h"

#include "Kernel/ObscuranceAccumulators.h"
#include "Kernel/ObscuranceBundleLayout.h" // MaxIndex
#include "Kernel/ObscuranceDenseSweep.h"
#include "Kernel/ObscuranceScalarTypes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <new>
#include <sstream>
#include <vector>

// The kernel lives in private headers (Kernel/): the density and colour sources, the rho
// tables, the paper's line sweep, the constant-line skipping, the bundle layout and sweep,
// and the accumulators.  This file checks the request and runs the kernel for its type.

namespace obscurance
{
namespace
{
/// Why the extents cannot be used, or empty.
std::string CheckExtents(const int inExtent[6], const int outExtent[6])
{
  std::ostringstream message;
  for (int j = 0; j < 3; ++j)
  {
    if (inExtent[2 * j] > inExtent[2 * j + 1] || outExtent[2 * j] > outExtent[2 * j + 1])
    {
      message << "Input has no voxels (zero-length axis " << j << ")";
      return message.str();
    }
    if (outExtent[2 * j] < inExtent[2 * j] || outExtent[2 * j + 1] > inExtent[2 * j + 1])
    {
      return "Input extent does not cover the requested output extent";
    }
    // Line keys and windows are sums of up to three indices in int: keep them in range.
    if (inExtent[2 * j] < -MaxIndex || inExtent[2 * j + 1] > MaxIndex)
    {
      message << "Input extent [" << inExtent[2 * j] << ", " << inExtent[2 * j + 1] << "] on axis "
              << j << " exceeds the supported indices +-" << MaxIndex;
      return message.str();
    }
  }
  return std::string();
}

/// Why the options cannot be used for this input, or empty.
std::string CheckOptions(const ImageView& input, const ObscuranceOptions& options, double dmax)
{
  std::ostringstream message;
  if (!IsValidDirectionCount(options.NumberOfDirections))
  {
    message << "NumberOfDirections must be " << DirectionCountsText() << ", not "
            << options.NumberOfDirections;
    return message.str();
  }
  for (int j = 0; j < 3; ++j)
  {
    if (!(input.Spacing[j] > 0.0) || !std::isfinite(input.Spacing[j]))
    {
      message << "Input spacing must be positive and finite, got (" << input.Spacing[0] << ", "
              << input.Spacing[1] << ", " << input.Spacing[2] << ")";
      return message.str();
    }
  }
  if (!(dmax > 0.0) || !std::isfinite(dmax))
  {
    message << "MaxDistance must be positive and finite, got " << dmax;
    return message.str();
  }
  if (options.DistanceFunction < AllOrNothing || options.DistanceFunction > SquareRoot)
  {
    message << "DistanceFunction must be 0 to 3, not " << options.DistanceFunction;
    return message.str();
  }
  if (options.DensityMode != Intensity && options.DensityMode != Opacity)
  {
    message << "DensityMode must be 0 (Intensity) or 1 (Opacity), not " << options.DensityMode;
    return message.str();
  }
  if (options.DensityMode == Opacity && !options.Opacity)
  {
    return "DensityMode is Opacity but no OpacityTransferFunction is set";
  }
  if (options.VisibleVoxelsOnly && !options.Opacity)
  {
    return "VisibleVoxelsOnly needs an OpacityTransferFunction (what is visible)";
  }
  if (options.Opacity)
  {
    const std::string problem = options.Opacity->Check();
    if (!problem.empty())
    {
      return "OpacityTransferFunction: " + problem;
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    if (!std::isfinite(options.Ambient[c]))
    {
      return "AmbientColor must be finite";
    }
  }
  if (!input.Scalars)
  {
    return "No input scalars";
  }
  if (input.Stride < 1)
  {
    message << "The scalars' stride must be at least 1, got " << input.Stride;
    return message.str();
  }
  return std::string();
}

/// The range of a scalar component, NaN ignored (as vtkDataArray::GetRange).
template <typename T>
void ScalarRange(const T* scalars, Index voxels, int stride, double range[2])
{
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (Index i = 0; i < voxels; ++i)
  {
    const double v = static_cast<double>(scalars[i * stride]);
    if (v == v)
    {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  range[0] = lo;
  range[1] = hi;
}

} // namespace

Index NumberOfVoxels(const int extent[6])
{
  Index voxels = 1;
  for (int j = 0; j < 3; ++j)
  {
    voxels *= std::max<Index>(0, static_cast<Index>(extent[2 * j + 1]) - extent[2 * j] + 1);
  }
  return voxels;
}

ObscuranceResult ComputeObscurance(
  const ImageView& input, const int outExtent[6], const ObscuranceOptions& options)
{
  // Validate.
  ObscuranceResult result;
  result.Error = CheckExtents(input.Extent, outExtent);
  if (!result.Error.empty())
  {
    return result;
  }
  const double dmax =
    options.AutomaticMaxDistance ? AutomaticMaxDistance(input.Spacing) : options.MaxDistance;
  result.MaxDistance = dmax;
  result.Error = CheckOptions(input, options, dmax);
  if (!result.Error.empty())
  {
    return result;
  }

  // Allocate: fixed-point sums first; they become the float outputs in place.
  const Index inVoxels = NumberOfVoxels(input.Extent);
  const Index outVoxels = NumberOfVoxels(outExtent);
  const bool colourOn = static_cast<bool>(options.Colour);
  result.Obscurance.reset(static_cast<float*>(AllocateAccumulators(outVoxels)));
  if (colourOn)
  {
    result.Spectral.reset(static_cast<float*>(AllocateAccumulators(3 * outVoxels)));
  }
  if (!result.Obscurance || (colourOn && !result.Spectral))
  {
    result.Obscurance.reset();
    result.Spectral.reset();
    result.Error = "Cannot allocate the output for " + std::to_string(outVoxels) + " voxels";
    return result;
  }

  const std::vector<Vector3> directions = GenerateDirections(options.NumberOfDirections);
  Dispatcher dispatcher;
  SweepSettings& settings = dispatcher.Settings;
  std::copy(input.Extent, input.Extent + 6, settings.InExtent);
  std::copy(outExtent, outExtent + 6, settings.OutExtent);
  settings.Directions = &directions;
  std::copy(input.Spacing, input.Spacing + 3, settings.Spacing);
  settings.MaxDistance = dmax;
  settings.Function = options.DistanceFunction;
  settings.ColourTable = nullptr;
  settings.Ambient = options.Ambient;
  settings.Obscurance = reinterpret_cast<std::uint32_t*>(result.Obscurance.get());
  settings.Spectral = reinterpret_cast<std::int32_t*>(result.Spectral.get());
  settings.ObscuranceScale = ObscuranceScaleFor(directions.size());
  settings.SpectralScale = 1.0;
  settings.Progress = options.Progress ? &options.Progress : nullptr;
  dispatcher.Mode = options.DensityMode;
  dispatcher.Opacity = options.Opacity;
  dispatcher.Colour = colourOn ? &options.Colour : nullptr;
  dispatcher.Stride = input.Stride;
  dispatcher.VisibleOnly = options.VisibleVoxelsOnly;

  // Sweep.
  bool completed = false;
  try
  {
    completed = ForScalarType(input.Type, input.Scalars,
      [&](auto scalars)
      {
        if (options.VisibleVoxelsOnly)
        {
          if (options.DataRange)
          {
            std::copy(options.DataRange, options.DataRange + 2, dispatcher.DataRange);
          }
          else
          {
            ScalarRange(scalars, inVoxels, input.Stride, dispatcher.DataRange);
          }
        }
        return dispatcher.Run(scalars, inVoxels);
      });
  }
  catch (const std::bad_alloc&)
  {
    // Per-voxel opacities or colours of a wide-type input.
    result.Obscurance.reset();
    result.Spectral.reset();
    result.Error =
      "Cannot allocate the working memory for " + std::to_string(inVoxels) + " input voxels";
    return result;
  }
  result.NumberOfNaNVoxels = dispatcher.NaNCount;
  if (!completed)
  {
    result.Obscurance.reset();
    result.Spectral.reset();
    result.Aborted = true;
    return result;
  }

  // Convert: the sums hold sum(1 - rho) (and sum(ambient - rho C)); the results are one
  // (the ambient colour) minus their means.
  ConvertAccumulators(result.Obscurance.get(), result.Spectral.get(), outVoxels, directions.size(),
    settings.ObscuranceScale, settings.SpectralScale, options.Ambient);
  return result;
}
} // namespace obscurance
