// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Brute-force voxel saliency and viewpoint saliency, written straight from the definitions in
// docs/user-guide.md (vtkImageSaliency, vtkViewpointSaliency) and independent of the filters' code
// (no slice decomposition, no sweeps: every voxel's neighbourhood and every voxel's line to the
// viewer are walked explicitly, in double precision).  Slow on purpose; for small volumes.
#ifndef SaliencyReference_h
#define SaliencyReference_h

#include <array>
#include <vector>

namespace SaliencyReference
{
struct Parameters
{
  int Radius = 2;
  int Weight = 0; // vtkImageSaliency::WeightFunctions
  bool Normalize = true;
  bool Scale = true;
};

struct Result
{
  std::vector<double> Saliency;                // one per voxel, x fastest
  std::vector<std::array<double, 3>> Gradient; // [A, B, C], normalised or not
  double Maximum = 0.0;                        // unscaled maximum
};

/// The weight w(d) of a neighbour at world distance d > 0.
double Weight(int function, double distance);

/// M_jj = sum_k w_k r_kj^2 over the (2R + 1)^3 cube.
std::array<double, 3> Normalization(int radius, int function, const std::array<double, 3>& spacing);

/// Saliency of every voxel of `obscurance` (x fastest over `extent`), borders clamped.
Result Saliency(const std::vector<double>& obscurance, const int extent[6],
  const std::array<double, 3>& spacing, const Parameters& parameters);

struct View
{
  double VoxelSaliency = 0.0; // sum_p S(p) alpha(p) prod_front (1 - alpha)
  double PixelArea = 0.0;     // image area of one ray: s_a s_b |u_m|
  double Saliency = 0.0;      // VoxelSaliency x PixelArea
  double ProjectedArea = 0.0; // covered rays x PixelArea
};

/**
 * S(v) and the projected area for the viewer in direction u (unit, towards the viewer),
 * from per-voxel opacity and saliency (x fastest over `extent`).
 */
View Viewpoint(const std::vector<double>& alpha, const std::vector<double>& saliency,
  const int extent[6], const std::array<double, 3>& spacing, const std::array<double, 3>& u,
  double areaThreshold = 0.0);
}

#endif
