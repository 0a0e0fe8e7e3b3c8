// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   ViewpointSaliency.h
 * @brief  The saliency of viewpoints (Ruiz et al. 2008, eq. 6) and the most salient views,
 *         on plain arrays.
 *
 * vtkViewpointSaliency (VTK, ParaView) and the pip package's numpy function call
 * ComputeViewpointSaliency.  For each direction u of the icosphere, every orthographic ray
 * is composited front to back along the obscurance's voxel lines: S(v) is the image-plane
 * integral of the composited voxel saliency; vtkViewpointSaliency.h defines each column.
 * The results do not depend on the thread count.
 */
#ifndef obscurance_ViewpointSaliency_h
#define obscurance_ViewpointSaliency_h

#include "obscurance/Obscurance.h" // ImageView
#include "obscurance/PiecewiseFunction.h"

#include <functional>
#include <string>
#include <vector>

namespace obscurance
{
constexpr int DefaultNumberOfViewpoints = 162;

/// vtkViewpointSaliency's parameters, with its defaults.
struct ViewpointSaliencyOptions
{
  /// K: 12, 42, 162, 642 or 2562 (the obscurance's directions, Directions.h).
  int NumberOfViewpoints = DefaultNumberOfViewpoints;
  /// A ray counts in ProjectedArea when its accumulated opacity is greater than this; [0, 1].
  double AreaOpacityThreshold = 0.0;
  /// alpha of a scalar, clamped to [0, 1] (required).  Not owned; must outlive the call.
  const PiecewiseFunction* Opacity = nullptr;
  /// Told the fraction done (0.1 once the opacities are ready, then after each batch of
  /// views), from the calling thread; returning false stops the computation.
  std::function<bool(double)> Progress;
};

/// One entry per view, in the order of GenerateDirections(NumberOfViewpoints).
struct ViewpointSaliencyResult
{
  /// u, 3 per view: the unit vector from the volume's centre towards the viewer.
  std::vector<double> Directions;
  /// The composited saliency integrated over the image plane (world units squared).
  std::vector<double> Saliency;
  /// sum_p S(p) w(p): eq. 6 read literally.
  std::vector<double> VoxelSaliency;
  /// The image area of the rays whose opacity exceeds AreaOpacityThreshold.
  std::vector<double> ProjectedArea;
  /// Saliency / ProjectedArea (0 where the area is 0).
  std::vector<double> SaliencyPerUnitArea;
  /// The views of largest Saliency, smallest Saliency and largest SaliencyPerUnitArea
  /// (ties: the lowest index); -1 without a result.
  int MostSalientView = -1;
  int LeastSalientView = -1;
  int MostSalientPerUnitAreaView = -1;
  bool Aborted = false;
  std::string Error;
};

/**
 * Why the request cannot be computed (the count, no opacity, empty axes, different
 * extents, the spacing), in vtkViewpointSaliency's words; empty when it can.
 */
std::string CheckViewpointSaliencyRequest(const int volumeExtent[6], const int saliencyExtent[6],
  const double spacing[3], const ViewpointSaliencyOptions& options);

/**
 * The saliency of every viewpoint of the volume `volume` (its opacity through
 * options.Opacity) whose voxel saliency is `saliency` (same extent; the volume's spacing).
 */
ViewpointSaliencyResult ComputeViewpointSaliency(
  const ImageView& volume, const ImageView& saliency, const ViewpointSaliencyOptions& options);
} // namespace obscurance

#endif
