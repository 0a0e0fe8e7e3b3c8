// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   ObscuranceBundleSweep.h
 * @brief  The sweep of one direction pair, bundle by bundle: gather, sweep, scatter.
 *
 * Private to Obscurance::Filters.  This is the cache-level part of vtkImageObscurance: the
 * algorithm itself is the line sweep of ObscuranceLineSweep.h; here the lines are
 * processed BundleSize at a time so that the input and the accumulators move in whole
 * cache lines (ObscuranceBundleLayout.h), and only the lines and the stretches of lines
 * that can hold an occlusion are read (ObscuranceConstantLines.h).
 */
#ifndef ObscuranceBundleSweep_h
#define ObscuranceBundleSweep_h

#include "ObscuranceBundleLayout.h"
#include "ObscuranceBundleOcclusion.h"
#include "ObscuranceConstantLines.h"
#include "ObscuranceLineGeometry.h"
#include "ObscuranceLineSweep.h"
#include "ObscurancePlatform.h"

#include "obscurance/Parallel.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>

// Internal linkage, like the rest of the kernel: these headers are included into one
// translation unit each, and the inliner then treats the kernel as that unit's own code.
namespace
{
/**
 * Sweeps every line of one direction pair that meets the output extent, for a range of
 * keys along the second minor axis.  Lines with different keys share no voxel, so
 * threads write disjoint accumulator entries.
 *
 * A bundle (up to BundleSize lines of adjacent keys along the first minor axis) goes
 * through five steps, SweepBundle: the lines' windows (FindWindows), the lines that can
 * hold an occlusion at all (FindCandidates), the copy of their voxels into the bundle
 * buffers (Gather), the paper's stack sweep of each line (SweepLines, through
 * ObscuranceLineSweep.h) and the addition of the deficits to the accumulators
 * (ScatterBundle), after which the buffers are zeroed again (ResetDeficits).
 */
template <typename Density, typename Colours, bool SpectralOn, bool ByDensity>
class PairSweep
{
public:
  using D = typename Density::Type;
  /// Spectral obscurance is computed.
  static constexpr bool WithColour = SpectralOn;
  /// A voxel's colour index is its density (8/16-bit intensities): no colour gather.
  static constexpr bool ColourByDensity = ByDensity;
  const DirectionPair* Pair;
  Density GetDensity;
  Colours GetColour;
  const float* ColourTable; // RGB per colour index
  float AmbientF[3];
  std::uint32_t* Obscurance; // fixed-point deficit sums, output extent
  std::int32_t* Spectral;    // fixed-point colour deficit sums, 3 per voxel
  double ObscuranceScale;    // fixed-point units per unit of deficit
  double SpectralScale;
  int KeyRange[2]; // first minor axis keys
  const ConstantLines<D>* Constant;
  const ConstantLines<std::uint8_t>* Visible = nullptr; // VisibleVoxelsOnly: lines worth sweeping
  D Common;                                             // the most common value
  bool ByRuns; // sweep run by run (most neighbours equal), else voxel by voxel
  // Colour deficits of line j at bundle row r: ColourDeficit[j * LineStride + r * RowStride].
  // Row-major like the others, except along x where lines are scattered line by line.
  std::size_t ColourLineStride = 3, ColourRowStride = 3 * BundleSize;
  obscurance::ThreadLocal<BundleBuffers<D>> Buffers;

  void operator()(std::int64_t keyB0, std::int64_t keyB1)
  {
    const DirectionPair& p = *this->Pair;
    const int m = p.Line.Major;
    BundleBuffers<D>& buf = this->Buffers.Local();
    buf.Reserve(static_cast<std::size_t>(p.In.Hi(m) - p.In.Lo(m) + 1), WithColour,
      WithColour && !ColourByDensity);

    if (m == 0)
    {
      // Lines along x with neighbouring keys along z share the cache lines of their voxels
      // (a line changes slice every few voxels): sweep those one after the other.
      for (int keyA = this->KeyRange[0]; keyA <= this->KeyRange[1]; keyA += BundleSize)
      {
        for (int keyB = static_cast<int>(keyB0); keyB < keyB1; ++keyB)
        {
          this->SweepBundle(buf, keyA, keyB, std::min(BundleSize, this->KeyRange[1] - keyA + 1));
        }
      }
      return;
    }
    for (int keyB = static_cast<int>(keyB0); keyB < keyB1; ++keyB)
    {
      for (int keyA = this->KeyRange[0]; keyA <= this->KeyRange[1]; keyA += BundleSize)
      {
        this->SweepBundle(buf, keyA, keyB, std::min(BundleSize, this->KeyRange[1] - keyA + 1));
      }
    }
  }

  /// Where the colour deficits of line j at bundle row `row` are.
  std::size_t ColourSlot(int j, int row) const
  {
    return static_cast<std::size_t>(j) * this->ColourLineStride +
      static_cast<std::size_t>(row) * this->ColourRowStride;
  }

  /// Where line j's deficit at bundle row `row` is (line by line, ObscuranceBundleLayout.h).
  static std::size_t DeficitSlot(const BundleBuffers<D>& buf, int j, int row)
  {
    return static_cast<std::size_t>(j) * buf.Rows + static_cast<std::size_t>(row);
  }

  /// Where line j's voxel at window position k is, in the bundle buffers.
  static std::size_t Slot(const LineSpan& span, int lo, int j, int k)
  {
    return static_cast<std::size_t>(span.W0 - lo + k) * BundleSize + j;
  }

  /// Index of the colour of the voxel at `slot` in the colour table.
  std::int64_t ColourAt(const BundleBuffers<D>& buf, std::size_t slot) const
  {
    if constexpr (ColourByDensity)
    {
      return static_cast<std::int64_t>(buf.Density[slot]) -
        static_cast<std::int64_t>(std::numeric_limits<D>::lowest());
    }
    else
    {
      return buf.Colour[slot];
    }
  }

private:
  /// The bundle rows (major-axis positions) that the steps of SweepBundle work on.
  struct Rows
  {
    int Lo, Hi;                     // every window of the bundle
    int FullLo, FullHi;             // where every line's window is (none: FullLo > FullHi)
    int FullOutLo, FullOutHi;       // where every line has an output voxel
    int GatherLo, GatherHi;         // what the candidate lines gather
    int FullGatherLo, FullGatherHi; // where every candidate line gathers
  };

  /**
   * The steps that hold per-voxel loops (Gather, SweepLines, ScatterBundle) are kept out of
   * line: each then gets its own register allocation, which executes fewer instructions
   * than one merged function (callgrind, docs/benchmarks/core-readable.md); the calls are
   * per bundle.
   */
  void SweepBundle(BundleBuffers<D>& buf, int keyA0, int keyB, int count)
  {
    LineSpan spans[BundleSize];
    Rows rows;
    if (!this->FindWindows(spans, keyA0, keyB, count, rows))
    {
      return;
    }
    const std::uint32_t candidates = this->FindCandidates(buf, spans, keyA0, keyB, count, rows);
    if (candidates == 0)
    {
      return;
    }
    this->Gather(buf, spans, candidates, keyA0, keyB, rows);
    int touchedLo, touchedHi;
    this->SweepLines(buf, spans, candidates, count, rows.Lo, touchedLo, touchedHi);
    if (touchedLo <= touchedHi)
    {
      this->ScatterBundle(buf, spans, count, rows.Lo, keyA0, keyB, touchedLo, touchedHi,
        rows.FullOutLo, rows.FullOutHi);
    }
    this->ResetDeficits(buf, spans, count, rows.Lo);
  }

  /**
   * The windows of the bundle's lines: only occluders within maxSteps of an output voxel
   * matter.  Rows where every line is inside are "full" rows (one branch-free copy).
   * Returns false when no line of the bundle meets the output extent.
   */
  OBSCURANCE_ALWAYS_INLINE bool FindWindows(
    LineSpan* spans, int keyA0, int keyB, int count, Rows& rows) const
  {
    const DirectionPair& p = *this->Pair;
    const ObscuranceLineGeometry& line = p.Line;
    const int m = line.Major;
    const int a = line.Minor[0];
    const int b = line.Minor[1];
    const int maxSteps = p.Rho.GetMaxSteps();
    int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::min();
    int fullLo = std::numeric_limits<int>::min(), fullHi = std::numeric_limits<int>::max();
    int fullOutLo = fullLo, fullOutHi = fullHi;
    for (int j = 0; j < count; ++j)
    {
      LineSpan& span = spans[j];
      span.R0 = span.G0 = 1; // nothing gathered until it is a candidate line
      span.R1 = span.G1 = 0;
      span.S0 = span.D0 = 1; // nothing written or scattered until swept
      span.S1 = span.D1 = 0;
      span.O0 = p.Out.Lo(m);
      span.O1 = p.Out.Hi(m);
      line.Clip(0, keyA0 + j, p.Out.Lo(a), p.Out.Hi(a), span.O0, span.O1);
      line.Clip(1, keyB, p.Out.Lo(b), p.Out.Hi(b), span.O0, span.O1);
      if (span.O0 > span.O1)
      {
        span.W0 = 1;
        span.W1 = 0;
        fullLo = std::numeric_limits<int>::max(); // no full rows in this bundle
        fullOutLo = std::numeric_limits<int>::max();
        continue;
      }
      span.W0 = std::max(p.In.Lo(m), span.O0 - maxSteps);
      span.W1 = std::min(p.In.Hi(m), span.O1 + maxSteps);
      line.Clip(0, keyA0 + j, p.In.Lo(a), p.In.Hi(a), span.W0, span.W1);
      line.Clip(1, keyB, p.In.Lo(b), p.In.Hi(b), span.W0, span.W1);
      lo = std::min(lo, span.W0);
      hi = std::max(hi, span.W1);
      fullLo = std::max(fullLo, span.W0);
      fullHi = std::min(fullHi, span.W1);
      fullOutLo = std::max(fullOutLo, span.O0);
      fullOutHi = std::min(fullOutHi, span.O1);
    }
    rows.Lo = lo;
    rows.Hi = hi;
    rows.FullLo = fullLo;
    rows.FullHi = fullHi;
    rows.FullOutLo = fullOutLo;
    rows.FullOutHi = fullOutHi;
    return lo <= hi;
  }

  /**
   * The lines of the bundle that can hold an occlusion: those with a voxel of another value
   * than the most common one in their window (ObscuranceConstantLines.h).  Where lines
   * are swept run by run, only the stretch from each line's first to its last voxel of
   * another value is gathered: the ends are runs of the common value, known without reading
   * them.  Sets the gathered rows of each candidate line and of the bundle.
   */
  OBSCURANCE_ALWAYS_INLINE std::uint32_t FindCandidates(
    BundleBuffers<D>& buf, LineSpan* spans, int keyA0, int keyB, int count, Rows& rows) const
  {
    const int lo = rows.Lo, hi = rows.Hi;
    const std::uint32_t* rowLines = buf.RowLines.data(); // from row lo
    std::uint32_t candidates =
      this->Constant->CandidateLines(this->Pair->Line, keyA0, keyB, lo, hi, buf.RowLines.data());
    if (count < BundleSize)
    {
      candidates &= (std::uint32_t(1) << count) - 1;
    }
    if (candidates != 0 && this->Visible)
    {
      // A line without a visible voxel only writes voxels nobody sees.
      candidates &= this->Visible->CandidateLines(
        this->Pair->Line, keyA0, keyB, lo, hi, buf.VisibleRowLines.data());
    }
    if (candidates == 0)
    {
      return 0;
    }
    int gatherLo = std::numeric_limits<int>::max(), gatherHi = std::numeric_limits<int>::min();
    int fullGatherLo = std::numeric_limits<int>::min();
    int fullGatherHi = std::numeric_limits<int>::max();
    {
      int first[BundleSize] = {}, last[BundleSize] = {}; // of another value
      {
        std::uint32_t pending = candidates;
        for (int t = lo; pending != 0; ++t)
        {
          for (std::uint32_t now = rowLines[t - lo] & pending; now != 0; now &= now - 1)
          {
            first[ObscurancePlatform::LowestBit(now)] = t;
          }
          pending &= ~rowLines[t - lo];
        }
        pending = candidates;
        for (int t = hi; pending != 0; --t)
        {
          for (std::uint32_t now = rowLines[t - lo] & pending; now != 0; now &= now - 1)
          {
            last[ObscurancePlatform::LowestBit(now)] = t;
          }
          pending &= ~rowLines[t - lo];
        }
      }
      for (std::uint32_t lines = candidates; lines != 0; lines &= lines - 1)
      {
        const int j = ObscurancePlatform::LowestBit(lines);
        LineSpan& span = spans[j];
        span.V0 = std::max(span.W0, first[j]);
        span.V1 = std::min(span.W1, last[j]);
        if (span.V0 > span.V1)
        {
          candidates &= ~(std::uint32_t(1) << j); // only the common value in its window
          continue;
        }
        span.R0 = this->ByRuns ? span.V0 : span.W0;
        span.R1 = this->ByRuns ? span.V1 : span.W1;
        span.G0 = std::max(span.W0, span.R0 - 1);
        span.G1 = std::min(span.W1, span.R1 + 1);
        gatherLo = std::min(gatherLo, span.G0);
        gatherHi = std::max(gatherHi, span.G1);
        fullGatherLo = std::max(fullGatherLo, span.G0);
        fullGatherHi = std::min(fullGatherHi, span.G1);
      }
    }
    rows.GatherLo = gatherLo;
    rows.GatherHi = gatherHi;
    rows.FullGatherLo = fullGatherLo;
    rows.FullGatherHi = fullGatherHi;
    return candidates;
  }

  /// Copies the gathered voxels of the candidate lines (densities, and colour indices where
  /// they are not the density) into the bundle buffers.
  OBSCURANCE_NOINLINE void Gather(BundleBuffers<D>& buf, const LineSpan* spans,
    std::uint32_t candidates, int keyA0, int keyB, const Rows& rows) const
  {
    const DirectionPair& p = *this->Pair;
    const int m = p.Line.Major;
    const int a = p.Line.Minor[0];
    const int b = p.Line.Minor[1];
    const int lo = rows.Lo;
    const int gatherLo = rows.GatherLo, gatherHi = rows.GatherHi;
    const int fullLo = rows.FullLo, fullHi = rows.FullHi;
    const int fullGatherLo = rows.FullGatherLo, fullGatherHi = rows.FullGatherHi;
    const int candidateLo = ObscurancePlatform::LowestBit(candidates);
    const int candidateHi = ObscurancePlatform::HighestBit(candidates);
    const std::int64_t inBase = static_cast<std::int64_t>(keyA0 - p.In.Lo(a)) * p.In.Stride[a] +
      static_cast<std::int64_t>(keyB - p.In.Lo(b)) * p.In.Stride[b];
    const std::int64_t inStep = p.In.Stride[a];
    if (m == 0)
    {
      // Along x a line is nearly contiguous in memory: copy line by line, a stream the
      // hardware prefetchers follow (row by row, the bundle's lines are 32 streams a row
      // apart, which they do not).
      const std::int64_t* delta = p.InDelta.data() - p.In.Lo(m);
      for (std::uint32_t lines = candidates; lines != 0; lines &= lines - 1)
      {
        const int j = ObscurancePlatform::LowestBit(lines);
        const std::int64_t first = inBase + j * inStep;
        for (int t = spans[j].G0; t <= spans[j].G1; ++t)
        {
          const std::size_t slot = static_cast<std::size_t>(t - lo) * BundleSize + j;
          buf.Density[slot] = this->GetDensity(first + delta[t]);
          if (WithColour && !ColourByDensity)
          {
            buf.Colour[slot] = this->GetColour(first + delta[t]);
          }
        }
      }
    }
    else
    {
      // Across x the lines of a row are adjacent voxels: copy row by row.
      for (int t = gatherLo; t <= gatherHi; ++t)
      {
        const std::int64_t row = inBase + p.InDelta[t - p.In.Lo(m)];
        if (t + PrefetchDistance <= gatherHi)
        {
          const std::int64_t ahead = inBase + p.InDelta[t + PrefetchDistance - p.In.Lo(m)];
          ObscurancePlatform::PrefetchRead(this->GetDensity.Address(ahead + candidateLo * inStep));
          ObscurancePlatform::PrefetchRead(this->GetDensity.Address(ahead + candidateHi * inStep));
        }
        const std::size_t slot = static_cast<std::size_t>(t - lo) * BundleSize;
        D* density = buf.Density.data() + slot;
        std::int64_t* colour = WithColour && !ColourByDensity ? buf.Colour.data() + slot : nullptr;
        const bool full = t >= fullLo && t <= fullHi && t >= fullGatherLo && t <= fullGatherHi;
        for (int j = candidateLo; j <= candidateHi; ++j)
        {
          if (full || (t >= spans[j].G0 && t <= spans[j].G1))
          {
            density[j] = this->GetDensity(row + j * inStep);
            if (WithColour && !ColourByDensity)
            {
              colour[j] = this->GetColour(row + j * inStep);
            }
          }
        }
      }
    }
  }

  /**
   * The paper's sweep of each candidate line (ObscuranceLineSweep.h): run by run where
   * most neighbours are equal, else voxel by voxel (a line of one value is skipped).  Sets
   * the rows each line wrote and the output rows [touchedLo, touchedHi] to scatter.
   */
  OBSCURANCE_NOINLINE void SweepLines(BundleBuffers<D>& buf, LineSpan* spans,
    std::uint32_t candidates, int count, int lo, int& touchedLo, int& touchedHi) const
  {
    using ObscuranceLineSweep::StridedLine;
    using ObscuranceLineSweep::SweepRuns;
    using ObscuranceLineSweep::SweepVoxels;
    const DirectionPair& p = *this->Pair;
    const int maxSteps = p.Rho.GetMaxSteps();
    touchedLo = std::numeric_limits<int>::max();
    touchedHi = std::numeric_limits<int>::min();
    for (int j = 0; j < count; ++j)
    {
      LineSpan& span = spans[j];
      const int n = span.W1 - span.W0 + 1;
      if (n <= 0 || !((candidates >> j) & 1))
      {
        continue;
      }
      const StridedLine<D, BundleSize> density{ buf.Density.data() + Slot(span, lo, j, 0) };
      if (p.Matrix.GetSize() == 0)
      {
        SweepRuns(density, n, span.R0 - span.W0, span.R1 - span.W0, this->Common, buf.Stack,
          TabledOcclusion<PairSweep>(this, buf, span, lo, j));
      }
      else if (this->ByRuns)
      {
        SweepRuns(density, n, span.R0 - span.W0, span.R1 - span.W0, this->Common, buf.Stack,
          MatrixOcclusion<PairSweep>(this, buf, span, lo, j));
      }
      else
      {
        int k = 1;
        while (k < n && density[k] == density[0])
        {
          ++k;
        }
        if (k == n)
        {
          continue; // one value: nothing occluded
        }
        SweepVoxels(density, n, buf.Stack, MatrixOcclusion<PairSweep>(this, buf, span, lo, j));
      }
      {
        // Only voxels within reach of one of another value than the common one can have a
        // deficit: those lie in [V0, V1], and voxels of one value never occlude each other.
        // (A bound, not the exact span: keeping the exact one cost more than it saved.)
        span.D0 = std::max(span.W0, span.V0 - maxSteps);
        span.D1 = std::min(span.W1, span.V1 + maxSteps);
        span.S0 = std::max(span.O0, span.D0);
        span.S1 = std::min(span.O1, span.D1);
        if (span.S0 <= span.S1)
        {
          touchedLo = std::min(touchedLo, span.S0);
          touchedHi = std::max(touchedHi, span.S1);
        }
      }
    }
  }

  /**
   * Adds the deficits of the bundle's lines at output positions [touchedLo, touchedHi] to
   * the accumulators; every line holds all its output positions in [fullOutLo, fullOutHi].
   */
  OBSCURANCE_NOINLINE void ScatterBundle(const BundleBuffers<D>& buf, const LineSpan* spans,
    int count, int lo, int keyA0, int keyB, int touchedLo, int touchedHi, int fullOutLo,
    int fullOutHi)
  {
    const DirectionPair& p = *this->Pair;
    const int m = p.Line.Major;
    const int a = p.Line.Minor[0];
    const int b = p.Line.Minor[1];
    const std::int64_t outBase = static_cast<std::int64_t>(keyA0 - p.Out.Lo(a)) * p.Out.Stride[a] +
      static_cast<std::int64_t>(keyB - p.Out.Lo(b)) * p.Out.Stride[b];
    const std::int64_t outStep = p.Out.Stride[a];
    if (m == 0)
    {
      // Line by line, as gathered; lines never occluded add nothing.
      const std::int64_t* delta = p.OutDelta.data() - p.Out.Lo(m);
      for (int j = 0; j < count; ++j)
      {
        const std::int64_t first = outBase + j * outStep;
        const int o1 = spans[j].S1;
        for (int t = spans[j].S0; t <= o1; ++t)
        {
          if (t + 16 <= o1) // the line changes slice every few voxels: ask early
          {
            ObscurancePlatform::PrefetchWrite(this->Obscurance + first + delta[t + 16]);
            if (WithColour)
            {
              ObscurancePlatform::PrefetchWrite(this->Spectral + 3 * (first + delta[t + 16]));
            }
          }
          this->Scatter(
            buf, DeficitSlot(buf, j, t - lo), this->ColourSlot(j, t - lo), first + delta[t]);
        }
      }
      return;
    }
    // Row by row: the lines of a row are adjacent voxels (lines never occluded add zeros).
    const float colourScale = static_cast<float>(this->SpectralScale);
    for (int t = touchedLo; t <= touchedHi; ++t)
    {
      const std::int64_t row = outBase + p.OutDelta[t - p.Out.Lo(m)];
      if (t + PrefetchDistance <= touchedHi)
      {
        const std::int64_t ahead = outBase + p.OutDelta[t + PrefetchDistance - p.Out.Lo(m)];
        for (int j = 0; j < count; j += 16)
        {
          ObscurancePlatform::PrefetchWrite(this->Obscurance + ahead + j * outStep);
        }
        ObscurancePlatform::PrefetchWrite(this->Obscurance + ahead + (count - 1) * outStep);
        if (WithColour)
        {
          for (int j = 0; j < count; j += 5)
          {
            ObscurancePlatform::PrefetchWrite(this->Spectral + 3 * (ahead + j * outStep));
          }
          ObscurancePlatform::PrefetchWrite(
            this->Spectral + 3 * (ahead + (count - 1) * outStep) + 2);
        }
      }
      const std::size_t slot = static_cast<std::size_t>(t - lo) * BundleSize;
      const std::uint32_t* deficit = buf.Deficit.data() + (t - lo);
      const std::size_t lineStride = buf.Rows;
      const bool full = t >= fullOutLo && t <= fullOutHi;
      if (full && outStep == 1)
      {
        std::uint32_t* out = this->Obscurance + row;
        for (int j = 0; j < count; ++j)
        {
          out[j] += deficit[j * lineStride];
        }
        if (WithColour)
        {
          // Lines never occluded hold zero deficits: the whole row is one contiguous run.
          const float* colourDeficit = buf.ColourDeficit.data() + 3 * slot;
          std::int32_t* spectral = this->Spectral + 3 * row;
          for (int i = 0; i < 3 * count; ++i)
          {
            spectral[i] += Round(colourDeficit[i] * colourScale);
          }
        }
        continue;
      }
      for (int j = 0; j < count; ++j)
      {
        if (t >= spans[j].S0 && t <= spans[j].S1)
        {
          this->Scatter(
            buf, DeficitSlot(buf, j, t - lo), this->ColourSlot(j, t - lo), row + j * outStep);
        }
      }
    }
  }

  /// Fixed-point value of a colour deficit (rounded half away from zero).
  static std::int32_t Round(float q)
  {
    return static_cast<std::int32_t>(q + (q < 0 ? -0.5f : 0.5f));
  }

  /// Adds the deficits at `deficitSlot` and `colourSlot` to the accumulators of output
  /// voxel `voxel`.
  void Scatter(const BundleBuffers<D>& buf, std::size_t deficitSlot, std::size_t colourSlot,
    std::int64_t voxel)
  {
    this->Obscurance[voxel] += buf.Deficit[deficitSlot];
    if (WithColour)
    {
      const float colourScale = static_cast<float>(this->SpectralScale);
      const float* colourDeficit = buf.ColourDeficit.data() + colourSlot;
      for (int c = 0; c < 3; ++c)
      {
        this->Spectral[3 * voxel + c] += Round(colourDeficit[c] * colourScale);
      }
    }
  }

  /**
   * Zeroes what the sweeps of a bundle wrote, so that every bundle starts from zero
   * deficits (and a row scattered whole adds zeros for the lines not swept).
   */
  void ResetDeficits(BundleBuffers<D>& buf, const LineSpan* spans, int count, int lo)
  {
    const bool alongX = this->Pair->Line.Major == 0;
    int from = std::numeric_limits<int>::max(), to = std::numeric_limits<int>::min();
    for (int j = 0; j < count; ++j)
    {
      const LineSpan& span = spans[j];
      if (span.D0 > span.D1)
      {
        continue;
      }
      from = std::min(from, span.D0);
      to = std::max(to, span.D1);
      std::uint32_t* deficit = buf.Deficit.data() + DeficitSlot(buf, j, span.D0 - lo);
      std::fill(deficit, deficit + (span.D1 - span.D0 + 1), 0u);
      if (WithColour && alongX) // line by line
      {
        float* colour = buf.ColourDeficit.data() + this->ColourSlot(j, span.D0 - lo);
        std::fill(colour, colour + 3 * static_cast<std::size_t>(span.D1 - span.D0 + 1), 0.0f);
      }
    }
    if (WithColour && !alongX && from <= to)
    {
      const std::size_t first = static_cast<std::size_t>(from - lo) * BundleSize;
      const std::size_t last = static_cast<std::size_t>(to - lo + 1) * BundleSize;
      std::fill(buf.ColourDeficit.begin() + 3 * first, buf.ColourDeficit.begin() + 3 * last, 0.0f);
    }
  }
};
} // namespace

#endif
