// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   ObscuranceOcclusionTables.h
 * @brief  rho tabulated per step of a direction pair, and the occlusion matrix built from it.
 *
 * Private to Obscurance::Filters.  Along the lines of one direction pair the distance of an
 * occluder depends only on how many steps it is away and on the two minor-axis offsets, so
 * the contribution rho(d) is tabulated once per pair (RhoTable), and for lines short enough
 * once per pair of positions (OcclusionMatrix).  Both hold the fixed-point deficit
 * round((1 - rho) scale) that the accumulators sum exactly.
 */
#ifndef ObscuranceOcclusionTables_h
#define ObscuranceOcclusionTables_h

#include "ObscuranceDistanceFunction.h"
#include "ObscuranceLineGeometry.h"
#include "ObscurancePlatform.h"

#include "obscurance/Parallel.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

// Internal linkage, like the rest of the kernel: these headers are included into one
// translation unit each, and the inliner then treats the kernel as that unit's own code.
namespace
{
/**
 * Tabulated contributions for one direction pair.  Two voxels of a line `steps` apart along
 * the major axis differ by floor(steps |slope_c|) or one more on each minor axis, so four
 * entries per step cover every distance; rounding corner cases fall back to direct
 * evaluation.  An entry holds the fixed-point deficit 1 - rho (exact integer sums, no
 * float-to-integer conversion per voxel) and, for colour bleeding, rho and whether the
 * occluder counts at all: beyond dmax the direction is open and contributes nothing.
 */
class RhoTable
{
public:
  struct Entry
  {
    std::uint32_t Deficit; // round((1 - rho) * scale), 0 beyond dmax
    float Rho;             // 0 beyond dmax
    float Occluded;        // 1 within dmax, 0 beyond
  };

  void Build(const ObscuranceLineGeometry& line, const double spacing[3], double dmax, int function,
    int maxSteps, double scale)
  {
    this->Line = &line;
    this->DMax = dmax;
    this->Function = function;
    this->Scale = scale;
    for (int c = 0; c < 3; ++c)
    {
      this->Spacing[c] = spacing[c];
    }
    this->MaxSteps = maxSteps;
    // One extra step, all open, for every distance beyond maxSteps.
    const std::size_t steps = static_cast<std::size_t>(maxSteps) + 2;
    this->Base[0].resize(steps);
    this->Base[1].resize(steps);
    this->Entries.resize(4 * steps);
    this->ExactRho.resize(4 * steps);
    for (int s = 0; s <= maxSteps + 1; ++s)
    {
      for (int c = 0; c < 2; ++c)
      {
        this->Base[c][s] = static_cast<int>(std::floor(s * std::abs(line.Slope[c])));
      }
      for (int e = 0; e < 4; ++e)
      {
        const double rho = s > maxSteps
          ? -1.0
          : this->EvaluateRho(s, this->Base[0][s] + (e >> 1), this->Base[1][s] + (e & 1));
        this->ExactRho[4 * s + e] = rho;
        this->Entries[4 * s + e] = this->EntryOf(rho);
      }
    }
  }

  int GetMaxSteps() const { return this->MaxSteps; }

  /**
   * The tables, for the innermost loop: with s = min(steps, maxSteps + 1), ea = da -
   * Base(0)[s] and eb = db - Base(1)[s], the entry is Entries()[4 s + 2 ea + eb] when ea and
   * eb are 0 or 1 or s > maxSteps (then ea = eb = 0 is used); otherwise call Evaluate.
   */
  const int* GetBase(int c) const { return this->Base[c].data(); }
  const Entry* GetEntries() const { return this->Entries.data(); }

  /// The entry of an occluder `steps` positions away and (da, db) off the line's axis.
  Entry Lookup(int steps, int da, int db) const
  {
    const int s = std::min(steps, this->MaxSteps + 1);
    const int ea = da - this->Base[0][s];
    const int eb = db - this->Base[1][s];
    if (((ea | eb) & ~1) == 0 || s > this->MaxSteps)
    {
      return this->Entries[4 * s + (s > this->MaxSteps ? 0 : 2 * ea + eb)];
    }
    return this->Evaluate(steps, da, db);
  }

  /**
   * rho itself, in double precision, or -1 beyond dmax (the direction is open): the same
   * values as the entries, for vtkSparseImageObscurance's floating-point deficits.
   */
  double LookupRho(int steps, int da, int db) const
  {
    if (steps > this->MaxSteps)
    {
      return -1.0;
    }
    const int ea = da - this->Base[0][steps];
    const int eb = db - this->Base[1][steps];
    if (((ea | eb) & ~1) == 0)
    {
      return this->ExactRho[4 * steps + 2 * ea + eb];
    }
    return this->EvaluateRho(steps, da, db);
  }

  /// Direct evaluation, for the rare rounding corner cases.
  OBSCURANCE_NOINLINE Entry Evaluate(int steps, int da, int db) const
  {
    return this->EntryOf(this->EvaluateRho(steps, da, db));
  }

private:
  /// The definition: rho of the occluder's distance, -1 beyond dmax.
  double EvaluateRho(int steps, int da, int db) const
  {
    const double d = ObscuranceOccluderDistance(this->Spacing[this->Line->Major],
      this->Spacing[this->Line->Minor[0]], this->Spacing[this->Line->Minor[1]], steps, da, db);
    return d <= this->DMax ? ObscuranceRho(this->Function, d, this->DMax) : -1.0;
  }

  /// The entry of a rho (-1: beyond dmax, open).
  Entry EntryOf(double rho) const
  {
    if (rho < 0.0)
    {
      return Entry{ 0, 0.0f, 0.0f };
    }
    return Entry{ static_cast<std::uint32_t>((1.0 - rho) * this->Scale + 0.5),
      static_cast<float>(rho), 1.0f };
  }

  const ObscuranceLineGeometry* Line = nullptr;
  double Spacing[3] = { 1, 1, 1 };
  double DMax = 1;
  double Scale = 1;
  int Function = 3; // SquareRoot
  int MaxSteps = 0;
  std::vector<int> Base[2];
  std::vector<Entry> Entries;
  std::vector<double> ExactRho; // the rho of each entry, -1 beyond dmax
};

/**
 * The contribution between every two positions P and Q of a direction pair's lines, by
 * major-axis index.  The offsets of a line, and so the occluder distance, depend on P and Q
 * only, not on the line: one table serves all lines.  A sweep then finds an occlusion with
 * one load, and a run of equal voxels occluded by one voxel reads a contiguous row.
 */
class OcclusionMatrix
{
public:
  /// Largest table: beyond it (lines of over about 2000 voxels) sweeps use the RhoTable.
  static constexpr std::size_t MaxBytes = std::size_t(16) << 20;

  /// Tabulates positions [line.Lo, line.Lo + n); leaves the table empty when too large.
  void Build(const RhoTable& rho, const ObscuranceLineGeometry& line, int n, bool colour)
  {
    const std::size_t cells = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
    const std::size_t bytes = cells * (sizeof(std::uint32_t) + (colour ? 2 * sizeof(float) : 0));
    if (bytes > MaxBytes)
    {
      this->Size = 0;
      return;
    }
    this->Size = n;
    this->Deficit.resize(cells);
    this->Rho.resize(colour ? cells : 0);
    this->Occluded.resize(colour ? cells : 0);
    const int* offsetA = line.Offset[0].data();
    const int* offsetB = line.Offset[1].data();
    obscurance::ParallelFor(0, n,
      [&](std::int64_t p0, std::int64_t p1)
      {
        for (std::int64_t p = p0; p < p1; ++p)
        {
          const std::size_t row = static_cast<std::size_t>(p) * n;
          for (int q = 0; q < n; ++q)
          {
            const int steps = std::abs(q - static_cast<int>(p));
            const RhoTable::Entry e = steps == 0
              ? RhoTable::Entry{ 0, 0.0f, 0.0f }
              : rho.Lookup(
                  steps, std::abs(offsetA[q] - offsetA[p]), std::abs(offsetB[q] - offsetB[p]));
            this->Deficit[row + q] = e.Deficit;
            if (colour)
            {
              this->Rho[row + q] = e.Rho;
              this->Occluded[row + q] = e.Occluded;
            }
          }
        }
      });
  }

  int GetSize() const { return this->Size; }
  const std::uint32_t* GetDeficit() const { return this->Deficit.data(); }
  const float* GetRho() const { return this->Rho.data(); }
  const float* GetOccluded() const { return this->Occluded.data(); }

private:
  int Size = 0;
  std::vector<std::uint32_t> Deficit; // [P][Q]: fixed-point 1 - rho, 0 beyond dmax
  std::vector<float> Rho, Occluded;   // [P][Q], for colour bleeding only
};
} // namespace

#endif
