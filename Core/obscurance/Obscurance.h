// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   Obscurance.h
 * @brief  The exact obscurance of a volume, on plain arrays: the core of every front end.
 *
 * vtkImageObscurance (VTK, ParaView) and the pip package's numpy functions both call
 * ComputeObscurance; docs/obscurance.md has the definition (the paper's section 3) and how
 * the line sweep evaluates it exactly.  No VTK header is needed: the input is a strided view
 * of one scalar component, the outputs are float buffers that the caller adopts.
 */
#ifndef obscurance_Obscurance_h
#define obscurance_Obscurance_h

#include "obscurance/Parallel.h"
#include "obscurance/PiecewiseFunction.h"
#include "obscurance/Settings.h"

#include <cstdlib>
#include <functional>
#include <memory>
#include <string>

namespace obscurance
{
/// The scalar types the core reads (each VTK type maps to the one of its size and sign).
enum class ScalarType
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Int64,
  UInt64,
  Float32,
  Float64
};

/// A read-only view of one scalar component of a volume, x fastest (VTK's layout).
struct ImageView
{
  /// The first voxel's value of the component used.
  const void* Scalars = nullptr;
  ScalarType Type = ScalarType::Float32;
  /// Values from one voxel to the next (the array's number of components), at least 1.
  int Stride = 1;
  /// The voxels' index ranges: x0, x1, y0, y1, z0, z1, inclusive.
  int Extent[6] = { 0, -1, 0, -1, 0, -1 };
  /// World distance between neighbouring voxels; positive and finite.
  double Spacing[3] = { 1.0, 1.0, 1.0 };
};

/// What to compute (vtkImageObscurance's parameters, with the same defaults).
struct ObscuranceOptions
{
  /// 12, 42, 162, 642 or 2562 (Directions.h).
  int NumberOfDirections = DefaultNumberOfDirections;
  /// dmax: AutomaticMaxDistance(spacing) when on, else MaxDistance (positive, finite).
  bool AutomaticMaxDistance = true;
  double MaxDistance = 0.0;
  int DistanceFunction = DefaultDistanceFunction;
  int DensityMode = Intensity;
  /// The opacity of a scalar: the density in Opacity mode, and what is visible for
  /// VisibleVoxelsOnly.  Not owned; must outlive the call.
  const PiecewiseFunction* Opacity = nullptr;
  /// The colour of a scalar, RGB: set for spectral obscurance.  Called from several threads.
  std::function<void(double, double*)> Colour;
  /// The ambient colour of the spectral obscurance (finite).
  double Ambient[3] = { 1.0, 1.0, 1.0 };
  /// Exact only where a rendering through Opacity can see (1 and the ambient colour
  /// elsewhere); needs Opacity.
  bool VisibleVoxelsOnly = false;
  /// The scalars' range (NaN ignored), if the caller knows it; computed when null.
  const double* DataRange = nullptr;
  /// Told the fraction done after each direction pair, from the calling thread; returning
  /// false stops the computation (ObscuranceResult::Aborted).
  std::function<bool(double)> Progress;
};

/// Releases what the core allocated with malloc (what vtkFloatArray's FREE mode expects).
struct FreeDeleter
{
  void operator()(void* p) const { std::free(p); }
};
using FloatBuffer = std::unique_ptr<float[], FreeDeleter>;

struct ObscuranceResult
{
  /// Obscurance in [0, 1], one per output voxel, x fastest.
  FloatBuffer Obscurance;
  /// Spectral obscurance, RGB per output voxel; null without a Colour function.
  FloatBuffer Spectral;
  /// Input voxels whose scalar is NaN (they never occlude and get obscurance 1).
  Index NumberOfNaNVoxels = 0;
  /// The dmax used (resolved when automatic).
  double MaxDistance = 0.0;
  /// Progress returned false: no result, no error.
  bool Aborted = false;
  /// Why nothing was computed (bad input, no memory); empty otherwise.
  std::string Error;
};

/// Voxels in an extent (0 when an axis is empty).
Index NumberOfVoxels(const int extent[6]);

/**
 * The obscurance of the voxels of `outExtent` (within the input's extent) from the whole
 * input: exact, and the same for any thread count.  Occluders farther than dmax do not
 * count, so an input extent that reaches dmax beyond `outExtent` gives an exact piece.
 */
ObscuranceResult ComputeObscurance(
  const ImageView& input, const int outExtent[6], const ObscuranceOptions& options);
} // namespace obscurance

#endif
