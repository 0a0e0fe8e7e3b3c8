// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   Preview.h
 * @brief  APPROXIMATE obscurance for interaction: the exact obscurance of a coarser density.
 *
 * The core of vtkImageObscurancePreview (its class documentation has the definition, and
 * docs/benchmarks/clinical.md the error against the exact obscurance).  The input's voxels
 * are averaged in blocks of f^3 (the last block of an axis may be thinner), their densities
 * first (scalars, or their opacities), in double in memory order, rounded to float; the
 * obscurance of that coarse density is then computed exactly (Intensity mode) on the coarse
 * grid, with the same directions, rho and dmax in world units.
 */
#ifndef obscurance_Preview_h
#define obscurance_Preview_h

#include "obscurance/Obscurance.h"

namespace obscurance
{
constexpr int MinimumShrinkFactor = 2;
constexpr int MaximumShrinkFactor = 8;
constexpr int DefaultShrinkFactor = 2;
/// The preview's default number of directions (it is for moving sliders).
constexpr int DefaultPreviewDirections = 12;

/// The coarse grid of a fine one: extent 0 .. ceil(n / f) - 1, spacing f times the fine
/// one, origin at the centre of the first block (along the direction matrix, row-major).
struct CoarseGrid
{
  int Extent[6];
  double Spacing[3];
  double Origin[3];
};
CoarseGrid CoarseGridOf(const int fineExtent[6], const double spacing[3], const double origin[3],
  const double direction[9], int shrinkFactor);

struct PreviewOptions
{
  /// Block size f, MinimumShrinkFactor to MaximumShrinkFactor.
  int ShrinkFactor = DefaultShrinkFactor;
  int NumberOfDirections = DefaultPreviewDirections;
  /// dmax: AutomaticMaxDistance of the fine spacing when on, else MaxDistance.
  bool AutomaticMaxDistance = true;
  double MaxDistance = 0.0;
  int DistanceFunction = DefaultDistanceFunction;
  /// Intensity: blocks average the scalars; Opacity: the scalars' opacities.
  int DensityMode = Intensity;
  const PiecewiseFunction* Opacity = nullptr;
  std::function<bool(double)> Progress;
};

struct PreviewResult
{
  /// The coarse obscurance (its Obscurance buffer holds one value per coarse voxel), with
  /// the error or abort of the whole preview.
  ObscuranceResult Obscurance;
  /// The coarse density the obscurance is exact for, one float per coarse voxel.
  FloatBuffer CoarseDensity;
  /// The coarse grid's number of voxels along x, y, z.
  int CoarseDimensions[3] = { 0, 0, 0 };
};

/// The preview of `input` (its whole extent).  Messages as vtkImageObscurancePreview's.
PreviewResult ComputePreview(const ImageView& input, const PreviewOptions& options);
} // namespace obscurance

#endif
