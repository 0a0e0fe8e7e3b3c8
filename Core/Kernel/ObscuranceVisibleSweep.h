// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   ObscuranceVisibleSweep.h
 * @brief  The sweep of VisibleVoxelsOnly: only the voxels that are seen or can occlude one.
 *
 * Private to the core.  With VisibleVoxelsOnly only the seen voxels of the output extent
 * (the queries) need their obscurance, and a voxel can occlude a query only if it is denser
 * than the least dense query.  Every other voxel is left out: it occludes no query and
 * nobody asks for it, so the nearest occluders of the queries do not change.  The rest (the
 * active voxels, one bit each) is swept slice by slice along the major axis: at each
 * position the lines of a sheet (one key along the second minor axis, a range of keys
 * along the first) cross one row of the volume, whose active voxels are found 64 at a time;
 * each line keeps the paper's nearest-occluder stack, cut to the reach of dmax.  The input,
 * the bits and the accumulators are read row by row, and the cost follows the active
 * voxels, not the lines they sit on.
 */
#ifndef ObscuranceVisibleSweep_h
#define ObscuranceVisibleSweep_h

#include "ObscuranceBundleLayout.h"
#include "ObscuranceConstantLines.h"
#include "ObscuranceLineGeometry.h"
#include "ObscuranceLineSweep.h" // IsNaN
#include "ObscuranceOcclusionTables.h"
#include "ObscurancePlatform.h"

#include "obscurance/Parallel.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <vector>

// Internal linkage, like the rest of the kernel: these headers are included into one
// translation unit each, and the inliner then treats the kernel as that unit's own code.
namespace
{
/// A voxel on its line's stack, waiting for a denser one ahead.
template <typename D>
struct WaitingVoxel
{
  D Density;
  std::uint32_t Position; // major-axis position, from the input's first
  std::uint32_t Behind;   // position of the nearest denser voxel behind (or NoVoxel), with
                          // QueryBit where its obscurance is asked for
};

constexpr std::uint32_t QueryBit = 0x80000000u;
constexpr std::uint32_t NoVoxel = 0x7fffffffu; // above every position (MaxIndex)

/**
 * One thread's stacks for the lines of a sheet: a ring of Capacity (a power of two) entries
 * per line, padded by a cache line so that the rings do not share cache sets.  A stack that
 * empties starts again at slot 0.  The ends of every line are kept together, in the order a
 * row visits the lines, with the oldest entry's position and the top's density, so that a
 * voxel that pops nothing and waits for nothing reads no entry of the ring.
 */
template <typename D>
struct SheetStacks
{
  struct Ends
  {
    std::uint32_t Bottom, Top; // counted modulo 2^32; the slot is the count & (Capacity - 1)
    std::uint32_t Oldest;      // position of the bottom entry (when not empty)
    D TopDensity;              // density of the top entry (when not empty)
  };
  std::unique_ptr<WaitingVoxel<D>[]> Entries;
  std::size_t Allocated = 0;
  std::size_t Stride = 0;  // entries from one line's ring to the next
  std::vector<Ends> Stack; // per line
  void Reset(std::size_t lines, std::size_t capacity)
  {
    this->Stride = capacity + 64 / sizeof(WaitingVoxel<D>) + 1;
    if (lines * this->Stride > this->Allocated)
    {
      this->Allocated = lines * this->Stride;
      this->Entries.reset(new WaitingVoxel<D>[this->Allocated]); // untouched until used
    }
    this->Stack.assign(lines, Ends{ 0u, 0u, 0u, D() });
  }
};

/// The fixed-point deficit between positions p and q of a line (0 when p == q).
struct MatrixDeficits
{
  const std::uint32_t* Matrix;
  std::size_t Size;
  std::uint32_t operator()(std::uint32_t p, std::uint32_t q) const
  {
    return this->Matrix[p * this->Size + q];
  }
};

/// The same from the per-step table, for lines too long for the matrix.
struct TableDeficits
{
  const RhoTable* Rho;
  const int* OffsetA; // from the input's first major-axis position
  const int* OffsetB;
  std::uint32_t operator()(std::uint32_t p, std::uint32_t q) const
  {
    if (p == q)
    {
      return 0;
    }
    const int pi = static_cast<int>(p), qi = static_cast<int>(q);
    return this->Rho
      ->Lookup(std::abs(qi - pi), std::abs(this->OffsetA[qi] - this->OffsetA[pi]),
        std::abs(this->OffsetB[qi] - this->OffsetB[pi]))
      .Deficit;
  }
};

/**
 * Sweeps the active voxels of one direction pair, sheet by sheet.  Work items are
 * (second-axis key, chunk of first-axis keys); different items hold different lines and
 * therefore write different accumulators.
 */
template <typename Density, typename Deficits>
class VisibleSweep
{
public:
  using D = typename Density::Type;
  const DirectionPair* Pair;
  Density GetDensity;
  Deficits Deficit;
  const ConstantLines<std::uint8_t>* Active;  // queries and the voxels that can occlude one
  const ConstantLines<std::uint8_t>* Visible; // seen (queries where in the output, not NaN)
  std::uint32_t* Obscurance;                  // fixed-point sums over the output extent
  int Reach;                                  // largest number of steps within dmax
  std::size_t Capacity;                       // ring size: a power of two above Reach
  int KeyA0, ChunkLines, Chunks;              // first-axis keys: KeyA0 + chunk * ChunkLines ...
  int KeyA1;
  int KeyB0;
  obscurance::ThreadLocal<SheetStacks<D>> Stacks;

  void operator()(std::int64_t item0, std::int64_t item1)
  {
    SheetStacks<D>& stacks = this->Stacks.Local();
    for (std::int64_t item = item0; item < item1; ++item)
    {
      const int keyB = this->KeyB0 + static_cast<int>(item / this->Chunks);
      const int keyA0 = this->KeyA0 + static_cast<int>(item % this->Chunks) * this->ChunkLines;
      this->SweepSheet(stacks, keyB, keyA0, std::min(this->KeyA1, keyA0 + this->ChunkLines - 1));
    }
  }

private:
  /// What the innermost loop uses, as locals (nothing it reads can alias its stores).
  struct Sheet
  {
    WaitingVoxel<D>* Ring;
    std::size_t RingStride;
    std::uint32_t Mask;
    std::uint32_t Reach;
    typename SheetStacks<D>::Ends* Ends;
    std::uint32_t* Out;           // accumulator of line 0 at OutDelta's position 0
    const std::int64_t* OutDelta; // by input position
    std::int64_t OutStrideA;
    Deficits Deficit;
  };

  void SweepSheet(SheetStacks<D>& stacks, int keyB, int keyA0, int keyA1)
  {
    const DirectionPair& pair = *this->Pair;
    const ObscuranceLineGeometry& line = pair.Line;
    const SweepBox& in = pair.In;
    const SweepBox& out = pair.Out;
    const int m = line.Major, a = line.Minor[0], b = line.Minor[1];
    // Positions where the sheet's lines are in the input, and those within reach of the
    // output positions (the only ones whose voxels can be queries or their occluders).
    int t0 = in.Lo(m), t1 = in.Hi(m);
    line.Clip(1, keyB, in.Lo(b), in.Hi(b), t0, t1);
    int u0 = out.Lo(m), u1 = out.Hi(m);
    line.Clip(1, keyB, out.Lo(b), out.Hi(b), u0, u1);
    if (t0 > t1 || u0 > u1)
    {
      return;
    }
    t0 = std::max(t0, u0 - this->Reach);
    t1 = std::min(t1, u1 + this->Reach);
    const int lines = keyA1 - keyA0 + 1;
    stacks.Reset(static_cast<std::size_t>(lines), this->Capacity);
    Sheet sheet;
    sheet.Ring = stacks.Entries.get();
    sheet.RingStride = stacks.Stride;
    sheet.Mask = static_cast<std::uint32_t>(this->Capacity - 1);
    sheet.Reach = static_cast<std::uint32_t>(this->Reach);
    sheet.Ends = stacks.Stack.data();
    sheet.Out = this->Obscurance + static_cast<std::int64_t>(keyB - out.Lo(b)) * out.Stride[b] +
      static_cast<std::int64_t>(keyA0 - out.Lo(a)) * out.Stride[a];
    // OutDelta is indexed from the output's first position; a query's position is in it.
    sheet.OutDelta = pair.OutDelta.data() - (out.Lo(m) - in.Lo(m));
    sheet.OutStrideA = out.Stride[a];
    sheet.Deficit = this->Deficit;

    const int lastA = in.Hi(a) - in.Lo(a);
    const int outA0 = out.Lo(a) - in.Lo(a), outA1 = out.Hi(a) - in.Lo(a);
    const std::int64_t strideA = in.Stride[a];
    const Density density = this->GetDensity;
    for (int t = t0; t <= t1; ++t)
    {
      const int offsetA = line.OffsetAt(0, t);
      const int rowB = keyB + line.OffsetAt(1, t) - in.Lo(b);
      const int rowT = t - in.Lo(m);
      const bool outputRow = t >= out.Lo(m) && t <= out.Hi(m) && rowB + in.Lo(b) >= out.Lo(b) &&
        rowB + in.Lo(b) <= out.Hi(b);
      // The row's voxels (box coordinate along a) that belong to the chunk's lines.
      const int r0 = std::max(0, keyA0 + offsetA - in.Lo(a));
      const int r1 = std::min(lastA, keyA1 + offsetA - in.Lo(a));
      if (r0 > r1)
      {
        continue;
      }
      const std::uint64_t* active = RowBits(*this->Active, m, rowT, rowB);
      const std::uint64_t* visible = RowBits(*this->Visible, m, rowT, rowB);
      const std::int64_t rowVoxel = static_cast<std::int64_t>(rowT) * in.Stride[m] +
        static_cast<std::int64_t>(rowB) * in.Stride[b];
      if (m != 0 && t + PrefetchRows <= t1)
      {
        this->PrefetchRow(line, keyB, keyA0, keyA1, t + PrefetchRows);
      }
      // Line of the row's voxel r: r + in.Lo(a) - offsetA - keyA0.
      const int lineOfZero = in.Lo(a) - offsetA - keyA0;
      const int q0 = outputRow ? std::max(r0, outA0) : 1, q1 = outputRow ? std::min(r1, outA1) : 0;
      const std::uint32_t position = static_cast<std::uint32_t>(rowT);
      for (int w = r0 >> 6; w <= r1 >> 6; ++w)
      {
        std::uint64_t bits = active[w] & RangeMask(w, r0, r1);
        const std::uint64_t queries = q0 <= q1 ? visible[w] & RangeMask(w, q0, q1) : 0;
        while (bits)
        {
          const int j = ObscurancePlatform::LowestBit64(bits);
          bits &= bits - 1;
          const int r = (w << 6) + j;
          const D value = density(rowVoxel + r * strideA);
          const bool query = ((queries >> j) & 1) && !IsNaN(value);
          Push(sheet, r + lineOfZero, position, value, query);
        }
      }
    }
    // What is still waiting has no denser voxel ahead.
    for (int k = 0; k < lines; ++k)
    {
      const WaitingVoxel<D>* ring = sheet.Ring + k * sheet.RingStride;
      for (std::uint32_t e = sheet.Ends[k].Bottom; e != sheet.Ends[k].Top; ++e)
      {
        const WaitingVoxel<D>& waiting = ring[e & sheet.Mask];
        Finish(sheet, k, waiting, waiting.Position);
      }
    }
  }

  /// Rows ahead whose input voxels are prefetched (rows of a sheet are a slice apart).
  static constexpr int PrefetchRows = 2;

  /// Prefetches the input voxels of the sheet's row at position t (major axis y or z).
  void PrefetchRow(const ObscuranceLineGeometry& line, int keyB, int keyA0, int keyA1, int t) const
  {
    const SweepBox& in = this->Pair->In;
    const int m = line.Major, b = line.Minor[1];
    const int rowB = keyB + line.OffsetAt(1, t) - in.Lo(b);
    const int r0 = std::max(0, keyA0 + line.OffsetAt(0, t) - in.Lo(0));
    const int r1 = std::min(in.Hi(0) - in.Lo(0), keyA1 + line.OffsetAt(0, t) - in.Lo(0));
    const std::int64_t rowVoxel = static_cast<std::int64_t>(t - in.Lo(m)) * in.Stride[m] +
      static_cast<std::int64_t>(rowB) * in.Stride[b];
    for (int r = r0; r <= r1; r += 16)
    {
      ObscurancePlatform::PrefetchRead(this->GetDensity.Address(rowVoxel + r));
    }
    ObscurancePlatform::PrefetchRead(this->GetDensity.Address(rowVoxel + r1));
  }

  /// Section 3.1's step for one voxel at position `t` of line k of the sheet.
  static OBSCURANCE_ALWAYS_INLINE void Push(
    Sheet& sheet, int k, std::uint32_t t, D density, bool query)
  {
    WaitingVoxel<D>* ring = sheet.Ring + k * sheet.RingStride;
    typename SheetStacks<D>::Ends ends = sheet.Ends[k];
    std::uint32_t behind = NoVoxel;
    if (ends.Bottom != ends.Top)
    {
      // Beyond the reach nothing ahead can occlude the oldest ones any more.
      if (ends.Oldest + sheet.Reach < t)
      {
        do
        {
          const WaitingVoxel<D>& oldest = ring[ends.Bottom & sheet.Mask];
          Finish(sheet, k, oldest, oldest.Position);
          ++ends.Bottom;
        } while (
          ends.Bottom != ends.Top && ring[ends.Bottom & sheet.Mask].Position + sheet.Reach < t);
        if (ends.Bottom != ends.Top)
        {
          ends.Oldest = ring[ends.Bottom & sheet.Mask].Position;
        }
      }
      // This voxel is the nearest occluder ahead of the lighter ones on top.
      if (ends.Bottom != ends.Top && ends.TopDensity < density)
      {
        do
        {
          --ends.Top;
          Finish(sheet, k, ring[ends.Top & sheet.Mask], t);
        } while (ends.Bottom != ends.Top && ring[(ends.Top - 1) & sheet.Mask].Density < density);
      }
      if (ends.Bottom != ends.Top)
      {
        // Both read, one chosen without a branch (which way it goes follows the data).
        const WaitingVoxel<D>& below = ring[(ends.Top - 1) & sheet.Mask];
        const std::uint32_t inherited = below.Behind & ~QueryBit;
        const std::uint32_t denser = below.Position;
        behind = below.Density > density ? denser : inherited;
      }
    }
    if (ends.Bottom == ends.Top)
    {
      ends.Bottom = ends.Top = 0;
      ends.Oldest = t;
    }
    if (query)
    {
      // Its accumulator is written when it leaves the stack, mostly a few rows later.
      ObscurancePlatform::PrefetchWrite(sheet.Out + OutputVoxel(sheet, k, t));
    }
    ring[ends.Top & sheet.Mask] = WaitingVoxel<D>{ density, t, behind | (query ? QueryBit : 0u) };
    ++ends.Top;
    ends.TopDensity = density;
    sheet.Ends[k] = ends;
  }

  /// Adds a query's deficits of this pair, both ways, to its accumulator.
  static OBSCURANCE_ALWAYS_INLINE void Finish(
    const Sheet& sheet, int k, const WaitingVoxel<D>& waiting, std::uint32_t ahead)
  {
    if (!(waiting.Behind & QueryBit))
    {
      return;
    }
    const std::uint32_t p = waiting.Position;
    const std::uint32_t behind = waiting.Behind & ~QueryBit;
    // The deficit of a voxel with itself is 0: "no occluder behind" reads that one.
    sheet.Out[OutputVoxel(sheet, k, p)] +=
      sheet.Deficit(p, ahead) + sheet.Deficit(p, behind != NoVoxel ? behind : p);
  }

  /// The accumulator of line k's voxel at input position p (an output voxel), from Out.
  static std::int64_t OutputVoxel(const Sheet& sheet, int k, std::uint32_t p)
  {
    return k * sheet.OutStrideA + sheet.OutDelta[p];
  }

  /// Bits of word w that are within [r0, r1].
  static std::uint64_t RangeMask(int w, int r0, int r1)
  {
    const int lo = std::max(0, r0 - (w << 6)), hi = std::min(63, r1 - (w << 6));
    if (lo > hi)
    {
      return 0;
    }
    const std::uint64_t upTo = hi == 63 ? ~std::uint64_t(0) : (std::uint64_t(1) << (hi + 1)) - 1;
    return upTo & ~((std::uint64_t(1) << lo) - 1);
  }

  /// The bits of the row at major-axis position rowT and second minor coordinate rowB.
  static const std::uint64_t* RowBits(
    const ConstantLines<std::uint8_t>& bits, int m, int rowT, int rowB)
  {
    // Major axis z: rows (y = rowB, z = rowT) along x; y: (y = rowT, z = rowB) along x;
    // x: (x = rowT, z = rowB) along y.
    return m == 2 ? bits.RowAlongX(rowB, rowT)
      : m == 1    ? bits.RowAlongX(rowT, rowB)
                  : bits.RowAlongY(rowT, rowB);
  }
};
} // namespace

#endif
