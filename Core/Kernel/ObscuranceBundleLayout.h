// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   ObscuranceBundleLayout.h
 * @brief  How vtkImageObscurance lays out the lines of a direction pair in memory.
 *
 * Private to Obscurance::Filters: the extents and strides of a sweep, what one direction
 * pair shares between the threads, the bundle size and the per-thread bundle buffers.
 */
#ifndef ObscuranceBundleLayout_h
#define ObscuranceBundleLayout_h

#include "ObscuranceLineGeometry.h"
#include "ObscuranceLineSweep.h"
#include "ObscuranceOcclusionTables.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

// Internal linkage, like the rest of the kernel: these headers are included into one
// translation unit each, and the inliner then treats the kernel as that unit's own code.
namespace
{
/// Extents and strides shared by every line of a direction.
struct SweepBox
{
  int Extent[6];
  std::int64_t Stride[3];

  void Set(const int extent[6])
  {
    std::copy(extent, extent + 6, this->Extent);
    this->Stride[0] = 1;
    this->Stride[1] = extent[1] - extent[0] + 1;
    this->Stride[2] = this->Stride[1] * (extent[3] - extent[2] + 1);
  }
  int Lo(int axis) const { return this->Extent[2 * axis]; }
  int Hi(int axis) const { return this->Extent[2 * axis + 1]; }
};

/// Everything one direction pair needs, shared read-only by the threads.
struct DirectionPair
{
  ObscuranceLineGeometry Line;
  RhoTable Rho;
  OcclusionMatrix Matrix;
  SweepBox In, Out;
  std::vector<std::int64_t> InDelta, OutDelta; // per major-axis position (from In.Lo(m))
};

/**
 * Lines are processed in bundles of adjacent keys along the first minor axis.  At each
 * major-axis position (a row) the voxels of a bundle are adjacent when that axis is x, so
 * the gather and the scatter move whole cache lines per row, instead of one voxel per line
 * at the stride of a slice, which aliases in the caches (power-of-two strides).  Lines
 * along x are themselves nearly contiguous and are copied line by line.  The bundle
 * buffers are row-major (position, then line): a row where every line is inside the
 * volume is one branch-free copy.
 */
constexpr int BundleSize = 32;

/// Rows to prefetch ahead in a bundle's gather and scatter (rows are up to a slice apart).
constexpr int PrefetchDistance = 8;

/// Largest |index| of an input extent: keys, windows and bundle ends (sums of up to three
/// indices) then stay within int.
constexpr int MaxIndex = 1 << 29;

/// Per-thread buffers for one bundle.
template <typename D>
struct BundleBuffers
{
  std::size_t Rows = 0;
  std::vector<D> Density; // [row][line]
  // [line][row]: fixed-point sum of (1 - rho), both ways; a line's deficits are contiguous,
  // so that a run occluded by one voxel adds a matrix row in one vectorised loop.
  std::vector<std::uint32_t> Deficit;
  std::vector<float> ColourDeficit;           // [row][line][rgb] ([line][row][rgb] along x): sum of
                                              // (ambient - rho C)
  std::vector<std::int64_t> Colour;           // [row][line]: where the voxel's colour is
  ObscuranceLineSweep::Stack<D> Stack;        // of the line being swept
  std::vector<std::uint32_t> RowLines;        // [row]: lines with a voxel of another value there
  std::vector<std::uint32_t> VisibleRowLines; // [row]: lines with a visible voxel there
  /// `colour`: spectral output; `colourIndices`: colours looked up by voxel, not by density.
  void Reserve(std::size_t rows, bool colour, bool colourIndices)
  {
    if (this->Rows < rows)
    {
      this->Rows = rows;
      const std::size_t n = rows * BundleSize;
      this->Density.resize(n);
      this->Deficit.assign(n, 0u); // the layout depends on Rows: start from zeros
      this->Colour.resize(colourIndices ? n : 0);
      this->ColourDeficit.resize(colour ? 3 * n : 0);
      this->Stack.Reserve(rows);
      this->RowLines.resize(rows);
      this->VisibleRowLines.resize(rows);
    }
  }
};

/// The part of one line of a bundle that matters: its window and its output positions.
struct LineSpan
{
  int W0, W1; // swept window (global major-axis indices); empty when W0 > W1
  int O0, O1; // output positions within the window
  int V0, V1; // the first and the last voxel of another value than the common one
  int R0, R1; // read and swept: V0 .. V1 where swept run by run, else the whole window
  int G0, G1; // gathered positions: those and their two neighbours (occluders' colours)
  int S0, S1; // scattered output positions: those that can have an occluder within reach
  int D0, D1; // positions whose deficits the sweep wrote (zeroed after the scatter)
};
} // namespace

#endif
