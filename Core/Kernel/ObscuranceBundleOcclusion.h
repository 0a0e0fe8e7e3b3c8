// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   ObscuranceBundleOcclusion.h
 * @brief  What a line sweep's occlusions add to a bundle's deficit buffers.
 *
 * Private to Obscurance::Filters.  The Occlusion types of ObscuranceLineSweep.h for the
 * dense filter: TabledOcclusion reads the RhoTable (lines too long for a matrix),
 * MatrixOcclusion the OcclusionMatrix (a run occluded by one voxel reads a contiguous row).
 * Both add the fixed-point deficit 1 - rho and, with colour, ambient - rho C, behind first,
 * then ahead, so that the float colour sums round alike.  Only the part of a run within
 * reach of its occluders gets anything (ReachedParts).
 *
 * `Sweep` is the PairSweep of ObscuranceBundleSweep.h: its direction pair, colour table
 * and ambient colour, and where its buffers keep a line's voxels and colours.
 */
#ifndef ObscuranceBundleOcclusion_h
#define ObscuranceBundleOcclusion_h

#include "ObscuranceBundleLayout.h"
#include "ObscuranceOcclusionTables.h"
#include "ObscurancePlatform.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

// Internal linkage, like the rest of the kernel: these headers are included into one
// translation unit each, and the inliner then treats the kernel as that unit's own code.
namespace
{
/**
 * The parts of a run [first, last] within `reach` steps of its occluders `behind` and `ahead`
 * (-1: none): behind occludes [first, BehindTo], ahead [AheadFrom, last], each empty when its
 * occluder is missing or too far.  Beyond the reach no voxel gets a deficit.
 */
struct ReachedParts
{
  int BehindTo, AheadFrom;

  ReachedParts(int first, int last, int behind, int ahead, int reach)
    : BehindTo(behind >= 0 ? std::min(last, behind + reach) : first - 1)
    , AheadFrom(ahead >= 0 ? std::max(first, ahead - reach) : last + 1)
  {
  }
};

template <typename Sweep>
struct LineBuffers
{
  using D = typename Sweep::D;
  static constexpr bool WithColour = Sweep::WithColour;

  const Sweep* Owner;
  const BundleBuffers<D>* Buffers;
  std::size_t Base;       // slot of window position 0
  std::uint32_t* Deficit; // of window position 0, contiguous along the line
  float* ColourDeficit;   // of window position 0, stride ColourStride; null without colour
  std::size_t ColourStride;

  LineBuffers(const Sweep* sweep, BundleBuffers<D>& buf, const LineSpan& span, int lo, int j)
    : Owner(sweep)
    , Buffers(&buf)
    , Base(Sweep::Slot(span, lo, j, 0))
    , Deficit(buf.Deficit.data() + Sweep::DeficitSlot(buf, j, span.W0 - lo))
    , ColourDeficit(
        WithColour ? buf.ColourDeficit.data() + sweep->ColourSlot(j, span.W0 - lo) : nullptr)
    , ColourStride(sweep->ColourRowStride)
  {
  }

  /// Colour table entry of the voxel at window position k.
  const float* ColourOf(int k) const
  {
    return this->Owner->ColourTable +
      3 *
      this->Owner->ColourAt(*this->Buffers, this->Base + static_cast<std::size_t>(k) * BundleSize);
  }

  void Colour(int at, int by, float rho, float occluded) const
  {
    const float* rgb = this->ColourOf(by);
    float* colourDeficit = this->ColourDeficit + static_cast<std::size_t>(at) * this->ColourStride;
    for (int c = 0; c < 3; ++c)
    {
      colourDeficit[c] += this->Owner->AmbientF[c] * occluded - rho * rgb[c];
    }
  }
};

/// Occlusions by the RhoTable, for lines too long for an OcclusionMatrix.
template <typename Sweep>
struct TabledOcclusion : LineBuffers<Sweep>
{
  using LineBuffers<Sweep>::WithColour;

  const int* OffsetA; // by window position
  const int* OffsetB;

  TabledOcclusion(
    const Sweep* sweep, BundleBuffers<typename Sweep::D>& buf, const LineSpan& span, int lo, int j)
    : LineBuffers<Sweep>(sweep, buf, span, lo, j)
    , OffsetA(sweep->Pair->Line.Offset[0].data() + (span.W0 - sweep->Pair->Line.Lo))
    , OffsetB(sweep->Pair->Line.Offset[1].data() + (span.W0 - sweep->Pair->Line.Lo))
  {
  }

  /// Voxels [first, last] (window positions) occluded by `behind` and `ahead` (-1: none);
  /// behind first, as MatrixOcclusion, so that the colour sums round alike.
  void Run(int first, int last, int behind, int ahead) const
  {
    const ReachedParts parts(first, last, behind, ahead, this->Owner->Pair->Rho.GetMaxSteps());
    this->AddPart(first, parts.BehindTo, behind); // each part empty without its occluder
    this->AddPart(parts.AheadFrom, last, ahead);
  }

  /// Voxels [first, last] occluded by `by`.
  void AddPart(int first, int last, int by) const
  {
    for (int i = first; i <= last; ++i)
    {
      const RhoTable::Entry e = this->Owner->Pair->Rho.Lookup(std::abs(by - i),
        std::abs(this->OffsetA[by] - this->OffsetA[i]),
        std::abs(this->OffsetB[by] - this->OffsetB[i]));
      this->Deficit[i] += e.Deficit;
      if (WithColour)
      {
        this->Colour(i, by, e.Rho, e.Occluded);
      }
    }
  }
};

/// Occlusions by the OcclusionMatrix: a run occluded by one voxel reads a contiguous row.
template <typename Sweep>
struct MatrixOcclusion : LineBuffers<Sweep>
{
  using LineBuffers<Sweep>::WithColour;

  std::size_t Size;   // of the matrix
  std::size_t Origin; // cell of window positions (0, 0)
  // Copies of what every Run reads, so that it does not follow pointers each time.
  const std::uint32_t* Table; // the matrix's deficits
  int Reach;

  MatrixOcclusion(
    const Sweep* sweep, BundleBuffers<typename Sweep::D>& buf, const LineSpan& span, int lo, int j)
    : LineBuffers<Sweep>(sweep, buf, span, lo, j)
    , Size(static_cast<std::size_t>(sweep->Pair->Matrix.GetSize()))
    , Table(sweep->Pair->Matrix.GetDeficit())
    , Reach(sweep->Pair->Rho.GetMaxSteps())
  {
    const std::size_t w =
      static_cast<std::size_t>(span.W0 - sweep->Pair->In.Lo(sweep->Pair->Line.Major));
    this->Origin = w * this->Size + w;
  }

  /// Row of occluder `by` (a window position), indexed by window position.
  std::size_t Row(int by) const { return this->Origin + static_cast<std::size_t>(by) * this->Size; }

  /// Voxel `at` occluded by voxel `by`.
  void Voxel(int at, int by) const
  {
    const std::size_t cell = this->Row(by) + static_cast<std::size_t>(at);
    this->Deficit[at] += this->Table[cell];
    if (WithColour)
    {
      const OcclusionMatrix& matrix = this->Owner->Pair->Matrix;
      this->Colour(at, by, matrix.GetRho()[cell], matrix.GetOccluded()[cell]);
    }
  }

  /// Voxels [first, last] occluded by `behind` and `ahead` (-1: none).  The colour sums
  /// add behind first, then ahead, like the TabledOcclusion, so that floats round alike.
  /// Inlined into the run sweep (GCC leaves it out of line in the core's translation unit).
  OBSCURANCE_ALWAYS_INLINE void Run(int first, int last, int behind, int ahead) const
  {
    // Only voxels within reach of an occluder get a deficit (the table is zero beyond).
    const ReachedParts parts(first, last, behind, ahead, this->Reach);
    const int behindTo = parts.BehindTo, aheadFrom = parts.AheadFrom;
    if (behind >= 0 && ahead >= 0 && aheadFrom <= behindTo + 1) // together, all of the run
    {
      const std::uint32_t* table = this->Table;
      const std::uint32_t* OBSCURANCE_RESTRICT fromBehind = table + this->Row(behind);
      const std::uint32_t* OBSCURANCE_RESTRICT fromAhead = table + this->Row(ahead);
      std::uint32_t* OBSCURANCE_RESTRICT deficit = this->Deficit;
      for (int i = first; i <= last; ++i)
      {
        deficit[i] += fromBehind[i] + fromAhead[i]; // contiguous: vectorised
      }
    }
    else
    {
      if (behind >= 0)
      {
        this->AddRow(first, behindTo, behind);
      }
      if (ahead >= 0)
      {
        this->AddRow(aheadFrom, last, ahead);
      }
    }
    if (WithColour)
    {
      if (behind >= 0)
      {
        this->ColourRun(first, behindTo, behind);
      }
      if (ahead >= 0)
      {
        this->ColourRun(aheadFrom, last, ahead);
      }
    }
  }

  /// Deficits of voxels [first, last] occluded by `by` alone.
  void AddRow(int first, int last, int by) const
  {
    const std::uint32_t* OBSCURANCE_RESTRICT from = this->Table + this->Row(by);
    std::uint32_t* OBSCURANCE_RESTRICT deficit = this->Deficit;
    for (int i = first; i <= last; ++i)
    {
      deficit[i] += from[i];
    }
  }

  void ColourRun(int first, int last, int by) const
  {
    const OcclusionMatrix& matrix = this->Owner->Pair->Matrix;
    const float* OBSCURANCE_RESTRICT rho = matrix.GetRho() + this->Row(by);
    const float* OBSCURANCE_RESTRICT occluded = matrix.GetOccluded() + this->Row(by);
    const float* rgb = this->ColourOf(by);
    const float ambient[3] = { this->Owner->AmbientF[0], this->Owner->AmbientF[1],
      this->Owner->AmbientF[2] };
    const float colour[3] = { rgb[0], rgb[1], rgb[2] };
    float* OBSCURANCE_RESTRICT colourDeficit = this->ColourDeficit;
    const std::size_t stride = this->ColourStride;
    for (int i = first; i <= last; ++i)
    {
      float* cd = colourDeficit + static_cast<std::size_t>(i) * stride;
      for (int c = 0; c < 3; ++c)
      {
        cd[c] += ambient[c] * occluded[i] - rho[i] * colour[c];
      }
    }
  }
};
} // namespace

#endif
