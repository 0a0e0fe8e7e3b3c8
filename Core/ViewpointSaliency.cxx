// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "obscurance/ViewpointSaliency.h"

#include "obscurance/Directions.h"

#include "Kernel/ObscuranceScalarTypes.h"
#include "Kernel/SaliencyInputs.h"
#include "Kernel/ViewpointSaliencyKernel.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <new>
#include <sstream>
#include <thread>
#include <vector>

// The views' rays composited front to back (Kernel/ViewpointSaliencyKernel.h); this file
// checks the request, lays the opacities out, groups the views and ranks them.

namespace obscurance
{
namespace
{
/// The x-fastest layout of alpha and alpha S, a y-fastest copy when some view has major
/// axis x, and each row's visible range.
void BuildLayouts(const ImageView& volume, const ImageView& saliency,
  const PiecewiseFunction& opacity, bool majorX, Layout& layoutX, Layout& layoutY)
{
  const int* e = volume.Extent;
  const int dims[3] = { e[1] - e[0] + 1, e[3] - e[2] + 1, e[5] - e[4] + 1 };
  const std::size_t n = static_cast<std::size_t>(NumberOfVoxels(e));
  const int xFirst[3] = { 0, 1, 2 };
  std::copy(xFirst, xFirst + 3, layoutX.Axes);
  std::copy(dims, dims + 3, layoutX.Size);
  layoutX.Alpha.resize(n);
  layoutX.Weighted.resize(n);
  ForScalarType(volume.Type, volume.Scalars,
    [&](auto values)
    {
      FillOpacity(values, volume.Stride, opacity, layoutX.Alpha);
      return true;
    });
  ForScalarType(saliency.Type, saliency.Scalars,
    [&](auto values)
    {
      FillWeighted(values, saliency.Stride, layoutX.Alpha, layoutX.Weighted);
      return true;
    });
  if (majorX)
  {
    Transpose(layoutX, layoutY);
    FindRowRanges(layoutY);
  }
  FindRowRanges(layoutX);
}

/// Batches of at most ViewsPerBatch views of the same group (a shared pass each).
std::vector<std::vector<std::size_t>> Batches(const std::vector<View>& views)
{
  std::map<int, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < views.size(); ++i)
  {
    groups[views[i].Group].push_back(i);
  }
  std::vector<std::vector<std::size_t>> batches;
  for (const auto& group : groups)
  {
    for (std::size_t begin = 0; begin < group.second.size(); begin += ViewsPerBatch)
    {
      const std::size_t end = std::min(group.second.size(), begin + ViewsPerBatch);
      batches.emplace_back(group.second.begin() + begin, group.second.begin() + end);
    }
  }
  return batches;
}

/// The columns and the best views from the sums of each view.
void Rank(const std::vector<View>& views, const std::vector<double>& viewSaliency,
  const std::vector<double>& viewArea, ViewpointSaliencyResult& result)
{
  double best = -1.0, worst = 0.0, bestDensity = -1.0;
  for (std::size_t i = 0; i < views.size(); ++i)
  {
    const double image = viewSaliency[i] * views[i].PixelArea;
    const double density = viewArea[i] > 0.0 ? image / viewArea[i] : 0.0;
    result.Directions.insert(result.Directions.end(), views[i].U, views[i].U + 3);
    result.Saliency.push_back(image);
    result.VoxelSaliency.push_back(viewSaliency[i]);
    result.ProjectedArea.push_back(viewArea[i]);
    result.SaliencyPerUnitArea.push_back(density);
    if (image > best)
    {
      best = image;
      result.MostSalientView = static_cast<int>(i);
    }
    if (i == 0 || image < worst)
    {
      worst = image;
      result.LeastSalientView = static_cast<int>(i);
    }
    if (density > bestDensity)
    {
      bestDensity = density;
      result.MostSalientPerUnitAreaView = static_cast<int>(i);
    }
  }
}
} // namespace

std::string CheckViewpointSaliencyRequest(const int volumeExtent[6], const int saliencyExtent[6],
  const double spacing[3], const ViewpointSaliencyOptions& options)
{
  std::ostringstream message;
  if (!IsValidDirectionCount(options.NumberOfViewpoints))
  {
    message << "NumberOfViewpoints must be " << DirectionCountsText() << ", not "
            << options.NumberOfViewpoints;
    return message.str();
  }
  if (!options.Opacity)
  {
    return "No OpacityTransferFunction: visibility needs the rendering's opacity";
  }
  for (int j = 0; j < 3; ++j)
  {
    if (volumeExtent[2 * j] > volumeExtent[2 * j + 1])
    {
      message << "The volume has no voxels (zero-length axis " << j << ")";
      return message.str();
    }
  }
  if (!std::equal(volumeExtent, volumeExtent + 6, saliencyExtent))
  {
    return "The saliency image's extent differs from the volume's";
  }
  for (int j = 0; j < 3; ++j)
  {
    if (!(spacing[j] > 0.0) || !std::isfinite(spacing[j]))
    {
      message << "Volume spacing must be positive and finite, got (" << spacing[0] << ", "
              << spacing[1] << ", " << spacing[2] << ")";
      return message.str();
    }
  }
  // The VTK class clamps it; the other front ends pass what they are given.
  if (!(options.AreaOpacityThreshold >= 0.0 && options.AreaOpacityThreshold <= 1.0))
  {
    message << "AreaOpacityThreshold must be in [0, 1], not " << options.AreaOpacityThreshold;
    return message.str();
  }
  return std::string();
}

ViewpointSaliencyResult ComputeViewpointSaliency(
  const ImageView& volume, const ImageView& saliency, const ViewpointSaliencyOptions& options)
{
  // Validate.
  ViewpointSaliencyResult result;
  result.Error =
    CheckViewpointSaliencyRequest(volume.Extent, saliency.Extent, volume.Spacing, options);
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

  // Lay out alpha and alpha S, x fastest and, for the views of major axis x, y fastest.
  const int* extent = volume.Extent;
  const double* spacing = volume.Spacing;
  const std::vector<Vector3> directions = GenerateDirections(options.NumberOfViewpoints);
  const Vector3 s(spacing[0], spacing[1], spacing[2]);
  bool majorX = false;
  for (const auto& u : directions)
  {
    majorX = majorX || ObscuranceLineGeometry::MajorAxis(u / s) == 0;
  }
  Layout layoutX, layoutY;
  std::vector<View> views(directions.size());
  try
  {
    BuildLayouts(volume, saliency, *options.Opacity, majorX, layoutX, layoutY);
    const Layout* layouts[3] = { &layoutX, &layoutY, nullptr };
    for (std::size_t i = 0; i < directions.size(); ++i)
    {
      SetUpView(directions[i], extent, spacing, layouts, views[i]);
    }
  }
  catch (const std::bad_alloc&)
  {
    result.Error = "Cannot allocate the working memory for " +
      std::to_string(NumberOfVoxels(extent)) + " voxels";
    return result;
  }
  const std::vector<std::vector<std::size_t>> batches = Batches(views);
  if (options.Progress && !options.Progress(0.1))
  {
    result.Aborted = true;
    return result;
  }

  // Sweep: batches in parallel, progress from the calling thread.
  std::vector<double> viewSaliency(views.size(), 0.0);
  std::vector<double> viewArea(views.size(), 0.0);
  std::atomic<int> done(0);
  std::atomic<bool> abort(false);
  const std::thread::id caller = std::this_thread::get_id();
  const double threshold = options.AreaOpacityThreshold;
  try
  {
    ParallelFor(0, static_cast<Index>(batches.size()),
      [&](Index begin, Index end)
      {
        for (Index b = begin; b < end && !abort; ++b)
        {
          std::vector<View*> batch;
          for (std::size_t i : batches[b])
          {
            batch.push_back(&views[i]);
          }
          SweepBatch(batch, threshold, viewSaliency, viewArea, batches[b], abort);
          done += static_cast<int>(batch.size());
          if (options.Progress && std::this_thread::get_id() == caller &&
            !options.Progress(0.1 + 0.9 * done / static_cast<double>(views.size())))
          {
            abort = true;
          }
        }
      });
  }
  catch (const std::bad_alloc&)
  {
    // The rays' transmittances of a batch (one float per ray and view).
    result.Error = "Cannot allocate the rays of the views of " +
      std::to_string(NumberOfVoxels(extent)) + " voxels";
    return result;
  }
  if (abort)
  {
    result.Aborted = true;
    return result;
  }

  // Rank.
  Rank(views, viewSaliency, viewArea, result);
  return result;
}
} // namespace obscurance
