// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Brute-force obscurance, written straight from the definition in docs/obscurance.md and
// independent of the filter's code (its own icosphere, its own line walk, no stack, no
// tables).  Slow on purpose: O(voxels x directions x line length).  Used by the unit tests
// and by the benchmark to prove the fast filter equal to the definition.
#ifndef ObscuranceReference_h
#define ObscuranceReference_h

#include <array>
#include <vector>

class vtkColorTransferFunction;
class vtkImageData;
class vtkPiecewiseFunction;

namespace ObscuranceReference
{
struct Parameters
{
  int NumberOfDirections = 42;
  double MaxDistance = 64.0;
  int DistanceFunction = 3; // vtkImageObscurance::DistanceFunctions
  bool OpacityMode = false;
  vtkPiecewiseFunction* Opacity = nullptr;
  vtkColorTransferFunction* Colour = nullptr;
  std::array<double, 3> Ambient = { { 1.0, 1.0, 1.0 } };
  int Component = 0;
  /// Restrict the result to this extent (default: the whole input extent).
  bool UseOutputExtent = false;
  int OutputExtent[6] = { 0, -1, 0, -1, 0, -1 };
};

struct Result
{
  std::vector<double> Obscurance;         // one per output voxel, x fastest
  std::vector<double> SpectralObscurance; // three per output voxel when a colour is set
};

/// Icosphere directions, k-times subdivided icosahedron (12, 42, 162, 642, 2562).
std::vector<std::array<double, 3>> Directions(int count);

/// The obscurance of every voxel of the input's point scalars (array 0 of point data).
Result Compute(vtkImageData* input, const Parameters& parameters);

/// The nearest occluders of every position of one line: the nearest position before it
/// (Behind) and after it (Ahead) of strictly higher density, -1 where there is none.  NaN
/// neither occludes nor is occluded (both -1).
struct LineOccluders
{
  std::vector<int> Behind;
  std::vector<int> Ahead;
};
LineOccluders NearestOccluders(const std::vector<double>& density);
}

#endif
