// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "obscurance/Saliency.h"

#include "Kernel/ObscuranceScalarTypes.h"
#include "Kernel/SaliencyInputs.h"
#include "Kernel/SaliencyKernel.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <sstream>
#include <type_traits>
#include <vector>

// The voxel saliency (the kernel in Kernel/SaliencyKernel.h: the cube's sums split by its
// symmetries, slice by slice) and the saliency-driven opacity.

namespace obscurance
{
namespace
{
/// A float buffer of `count` values (null when there is no memory).
FloatBuffer AllocateFloats(Index count)
{
  return FloatBuffer(
    static_cast<float*>(std::malloc(static_cast<std::size_t>(count) * sizeof(float))));
}

/// True when the scale is the whole extent's maximum (every voxel must be computed).
bool NeedsWholeExtent(const SaliencyOptions& options)
{
  return options.ScaleToUnitRange && !(options.ScaleMaximum > 0.0);
}

bool Covers(const int outer[6], const int inner[6])
{
  for (int j = 0; j < 3; ++j)
  {
    if (inner[2 * j] < outer[2 * j] || inner[2 * j + 1] > outer[2 * j + 1])
    {
      return false;
    }
  }
  return true;
}

/// Divides the saliencies of the output voxels by the scale, clamped to 1 (see RequestData
/// of vtkImageSaliency): `in` covers `target`, `out` covers `outExtent`.
void ScaleToUnitRange(
  const float* in, const int target[6], float* out, const int outExtent[6], double scaleMaximum)
{
  // Dividing by the maximum itself (not multiplying by its inverse) makes it exactly 1.
  // A fixed ScaleMaximum may be below some values: those are clamped to 1.
  const float maximum = static_cast<float>(scaleMaximum);
  const bool zero = !(maximum > 0.0f);
  const auto scaled = [zero, maximum](float value)
  { return zero ? 0.0f : std::min(1.0f, value / maximum); };
  const int nx = outExtent[1] - outExtent[0] + 1;
  const int ny = outExtent[3] - outExtent[2] + 1;
  const Index tx = target[1] - target[0] + 1;
  const Index ty = target[3] - target[2] + 1;
  if (std::equal(target, target + 6, outExtent))
  {
    ParallelFor(0, NumberOfVoxels(outExtent),
      [&](Index begin, Index end)
      {
        for (Index id = begin; id < end; ++id)
        {
          out[id] = scaled(in[id]);
        }
      });
    return;
  }
  // Rows of the piece inside the whole extent's buffer.
  ParallelFor(0, static_cast<Index>(ny) * (outExtent[5] - outExtent[4] + 1),
    [&](Index begin, Index end)
    {
      for (Index row = begin; row < end; ++row)
      {
        const Index y = row % ny + outExtent[2] - target[2];
        const Index z = row / ny + outExtent[4] - target[4];
        const float* source = in + (outExtent[0] - target[0]) + tx * (y + ty * z);
        float* destination = out + row * nx;
        for (int i = 0; i < nx; ++i)
        {
          destination[i] = scaled(source[i]);
        }
      }
    });
}

/// Calls rowFunction(source, row) in parallel for every x row of `out`: `row` numbers the
/// rows of `out` (y fastest), `source` is the index of the row's first voxel in `extent`.
template <typename RowFunction>
void ForEachOutputRow(const int extent[6], const int out[6], RowFunction rowFunction)
{
  const Index inNx = extent[1] - extent[0] + 1;
  const Index inNxy = inNx * (extent[3] - extent[2] + 1);
  const int ny = out[3] - out[2] + 1;
  const int nz = out[5] - out[4] + 1;
  ParallelFor(0, static_cast<Index>(ny) * nz,
    [&](Index begin, Index end)
    {
      for (Index row = begin; row < end; ++row)
      {
        const int y = out[2] + static_cast<int>(row % ny);
        const int z = out[4] + static_cast<int>(row / ny);
        rowFunction((out[0] - extent[0]) + inNx * (y - extent[2]) + inNxy * (z - extent[4]), row);
      }
    });
}

/// The opacity of every output voxel from the volume's scalars (a table for 8/16-bit types).
template <typename T>
void EvaluateOpacity(const T* values, const ImageView& volume, const PiecewiseFunction& function,
  const int out[6], float* opacity)
{
  constexpr bool tabulate = std::is_integral<T>::value && sizeof(T) <= 2;
  std::vector<float> table;
  long lowest = 0;
  if constexpr (tabulate)
  {
    lowest = static_cast<long>(std::numeric_limits<T>::lowest());
    const long count = static_cast<long>(std::numeric_limits<T>::max()) - lowest + 1;
    table.resize(static_cast<std::size_t>(count));
    for (long v = 0; v < count; ++v)
    {
      table[v] = static_cast<float>(function.GetValue(static_cast<double>(v + lowest)));
    }
  }
  const int stride = volume.Stride;
  const int nx = out[1] - out[0] + 1;
  ForEachOutputRow(volume.Extent, out,
    [&](Index source, Index row)
    {
      float* o = opacity + row * nx;
      for (int i = 0; i < nx; ++i)
      {
        const double value = static_cast<double>(values[(source + i) * stride]);
        if constexpr (tabulate)
        {
          o[i] = table[static_cast<long>(value) - lowest];
        }
        else
        {
          o[i] = std::isnan(value) ? 0.0f : static_cast<float>(function.GetValue(value));
        }
      }
    });
}

/// Modulates the opacities in place by the saliency of the same voxels.
template <typename T>
void Modulate(const T* values, const ImageView& saliency, const SaliencyOpacityOptions& options,
  const int out[6], float* opacity)
{
  const int stride = saliency.Stride;
  const int nx = out[1] - out[0] + 1;
  ForEachOutputRow(saliency.Extent, out,
    [&](Index source, Index row)
    {
      float* o = opacity + row * nx;
      for (int i = 0; i < nx; ++i)
      {
        o[i] = static_cast<float>(
          ModulateOpacity(o[i], static_cast<double>(values[(source + i) * stride]), options.Mode,
            options.Threshold, options.Gain));
      }
    });
}
} // namespace

const char* SaliencyWeightFunctionName(int function)
{
  switch (function)
  {
    case DistanceWeight:
      return "Distance";
    case InverseDistanceWeight:
      return "InverseDistance";
    default:
      return "Uniform";
  }
}

bool ComputeSaliencyNormalization(
  int radius, int weightFunction, const double spacing[3], double normalization[3])
{
  if (radius < 1 || radius > MaxSaliencyRadius)
  {
    return false;
  }
  for (int j = 0; j < 3; ++j)
  {
    if (!(spacing[j] > 0.0) || !std::isfinite(spacing[j]))
    {
      return false;
    }
    normalization[j] = 0.0;
  }
  for (int dz = -radius; dz <= radius; ++dz)
    for (int dy = -radius; dy <= radius; ++dy)
      for (int dx = -radius; dx <= radius; ++dx)
      {
        const double r[3] = { dx * spacing[0], dy * spacing[1], dz * spacing[2] };
        const double w = Weight(weightFunction, std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]));
        for (int j = 0; j < 3; ++j)
        {
          normalization[j] += w * r[j] * r[j];
        }
      }
  return true;
}

std::string CheckSaliencyRequest(const int inExtent[6], const double spacing[3],
  const int outExtent[6], const SaliencyOptions& options)
{
  std::ostringstream message;
  const int R = options.NeighborhoodRadius;
  if (R < 1 || R > MaxSaliencyRadius)
  {
    message << "NeighborhoodRadius must be 1 (3^3 voxels) or 2 (5^3 voxels), not " << R;
    return message.str();
  }
  const int* whole = options.WholeExtent ? options.WholeExtent : inExtent;
  const bool wholeVolume = NeedsWholeExtent(options);
  for (int j = 0; j < 3; ++j)
  {
    if (inExtent[2 * j] > inExtent[2 * j + 1] || outExtent[2 * j] > outExtent[2 * j + 1])
    {
      message << "Input has no voxels (zero-length axis " << j << ")";
      return message.str();
    }
    const int lo = wholeVolume ? whole[2 * j] : outExtent[2 * j];
    const int hi = wholeVolume ? whole[2 * j + 1] : outExtent[2 * j + 1];
    const int needLo = std::max(whole[2 * j], lo - R);
    const int needHi = std::min(whole[2 * j + 1], hi + R);
    if (outExtent[2 * j] < whole[2 * j] || outExtent[2 * j + 1] > whole[2 * j + 1] ||
      needLo < inExtent[2 * j] || needHi > inExtent[2 * j + 1])
    {
      return "Input extent does not cover the requested output extent and its halo";
    }
  }
  for (int j = 0; j < 3; ++j)
  {
    if (!(spacing[j] > 0.0) || !std::isfinite(spacing[j]))
    {
      message << "Input spacing must be positive and finite, got (" << spacing[0] << ", "
              << spacing[1] << ", " << spacing[2] << ")";
      return message.str();
    }
  }
  // The VTK class clamps these; the other front ends pass what they are given.
  if (options.WeightFunction < DistanceWeight || options.WeightFunction > UniformWeight)
  {
    message << "WeightFunction must be 0 to 2, not " << options.WeightFunction;
    return message.str();
  }
  if (!(options.ScaleMaximum >= 0.0))
  {
    message << "ScaleMaximum must be 0 or positive, not " << options.ScaleMaximum;
    return message.str();
  }
  return std::string();
}

SaliencyResult ComputeSaliency(
  const ImageView& input, const int outExtent[6], const SaliencyOptions& options)
{
  // Validate.
  SaliencyResult result;
  result.Error = CheckSaliencyRequest(input.Extent, input.Spacing, outExtent, options);
  if (result.Error.empty())
  {
    result.Error = CheckView(input, options.Luminance ? 3 : 1);
  }
  if (!result.Error.empty())
  {
    return result;
  }
  const int* whole = options.WholeExtent ? options.WholeExtent : input.Extent;
  const bool wholeVolume = NeedsWholeExtent(options);
  int target[6];
  std::copy(wholeVolume ? whole : outExtent, (wholeVolume ? whole : outExtent) + 6, target);
  const bool direct = std::equal(target, target + 6, outExtent);

  // Allocate (the whole extent is computed when only a piece is output).
  const Index outVoxels = NumberOfVoxels(outExtent);
  result.Saliency = AllocateFloats(outVoxels);
  if (options.OutputGradient)
  {
    result.Gradient = AllocateFloats(3 * outVoxels);
  }
  std::vector<float> wholeSaliency;
  bool allocated = result.Saliency && (!options.OutputGradient || result.Gradient);
  try
  {
    if (allocated && !direct)
    {
      wholeSaliency.resize(static_cast<std::size_t>(NumberOfVoxels(target)));
    }
  }
  catch (const std::bad_alloc&)
  {
    allocated = false;
  }
  if (!allocated)
  {
    result.Saliency.reset();
    result.Gradient.reset();
    result.Error = "Cannot allocate the saliency of " + std::to_string(outVoxels) + " voxels";
    return result;
  }

  // Sweep the slices.
  float* saliency = direct ? result.Saliency.get() : wholeSaliency.data();
  float maximum = 0.0f;
  bool completed = false;
  try
  {
    completed = ForScalarType(input.Type, input.Scalars,
      [&](auto values)
      {
        using T = std::remove_cv_t<std::remove_pointer_t<decltype(values)>>;
        GradientJob<T> job;
        job.Values = values;
        job.Stride = input.Stride;
        job.Luminance = options.Luminance;
        std::copy(input.Extent, input.Extent + 6, job.InExtent);
        std::copy(whole, whole + 6, job.Whole);
        std::copy(target, target + 6, job.Target);
        std::copy(outExtent, outExtent + 6, job.Out);
        job.K.Build(options.NeighborhoodRadius, options.WeightFunction, input.Spacing,
          options.NormalizeGradient);
        job.Saliency = saliency;
        job.Gradient = result.Gradient.get();
        job.Progress = options.Progress ? &options.Progress : nullptr;
        const bool done = job.Run();
        maximum = job.Maximum;
        result.NumberOfNonFiniteVoxels = job.NonFinite;
        return done;
      });
  }
  catch (const std::bad_alloc&)
  {
    result.Saliency.reset();
    result.Gradient.reset();
    result.Error = "Cannot allocate the working memory of the saliency of " +
      std::to_string(NumberOfVoxels(target)) + " voxels";
    return result;
  }
  if (!completed)
  {
    result.Saliency.reset();
    result.Gradient.reset();
    result.NumberOfNonFiniteVoxels = 0;
    result.Aborted = true;
    return result;
  }
  result.SaliencyMaximum = maximum;

  // Scale.
  if (options.ScaleToUnitRange)
  {
    result.ScaleMaximum = wholeVolume ? static_cast<double>(maximum) : options.ScaleMaximum;
    ScaleToUnitRange(saliency, target, result.Saliency.get(), outExtent, result.ScaleMaximum);
  }
  return result;
}

double ModulateOpacity(double opacity, double saliency, int mode, double threshold, double gain)
{
  if (std::isnan(opacity) || std::isnan(saliency))
  {
    return 0.0;
  }
  const double alpha = std::min(1.0, std::max(0.0, opacity));
  double result;
  if (mode == ThresholdGainOpacity)
  {
    result = saliency < threshold ? 0.0 : alpha * gain;
  }
  else
  {
    result = alpha * saliency;
  }
  return std::min(1.0, std::max(0.0, result));
}

std::string CheckSaliencyOpacityRequest(const int volumeExtent[6], const int saliencyExtent[6],
  const int outExtent[6], const SaliencyOpacityOptions& options)
{
  std::ostringstream message;
  if (!options.Opacity)
  {
    return "No OpacityTransferFunction: there is no opacity to modulate";
  }
  for (int j = 0; j < 3; ++j)
  {
    if (outExtent[2 * j] > outExtent[2 * j + 1])
    {
      message << "The volume has no voxels (zero-length axis " << j << ")";
      return message.str();
    }
  }
  if (!Covers(volumeExtent, outExtent) || !Covers(saliencyExtent, outExtent))
  {
    return "The volume or the saliency image does not cover the requested extent";
  }
  // The VTK class clamps it; the other front ends pass what they are given.
  if (options.Mode != MultiplyOpacity && options.Mode != ThresholdGainOpacity)
  {
    message << "Mode must be 0 (Multiply) or 1 (ThresholdGain), not " << options.Mode;
    return message.str();
  }
  return std::string();
}

SaliencyOpacityResult ComputeSaliencyOpacity(const ImageView& volume, const ImageView& saliency,
  const int outExtent[6], const SaliencyOpacityOptions& options)
{
  SaliencyOpacityResult result;
  result.Error = CheckSaliencyOpacityRequest(volume.Extent, saliency.Extent, outExtent, options);
  if (result.Error.empty())
  {
    result.Error = CheckView(volume);
  }
  if (result.Error.empty())
  {
    result.Error = CheckView(saliency);
  }
  if (!result.Error.empty())
  {
    return result;
  }
  const Index outVoxels = NumberOfVoxels(outExtent);
  result.ModulatedOpacity = AllocateFloats(outVoxels);
  if (!result.ModulatedOpacity)
  {
    result.Error =
      "Cannot allocate the modulated opacity of " + std::to_string(outVoxels) + " voxels";
    return result;
  }
  float* opacity = result.ModulatedOpacity.get();
  ForScalarType(volume.Type, volume.Scalars,
    [&](auto values)
    {
      EvaluateOpacity(values, volume, *options.Opacity, outExtent, opacity);
      return true;
    });
  if (options.Progress && !options.Progress(0.5))
  {
    result.ModulatedOpacity.reset();
    result.Aborted = true;
    return result;
  }
  ForScalarType(saliency.Type, saliency.Scalars,
    [&](auto values)
    {
      Modulate(values, saliency, options, outExtent, opacity);
      return true;
    });
  return result;
}
} // namespace obscurance
