// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   ObscuranceVisibleVoxels.h
 * @brief  The voxels a volume rendering through an opacity function can see, as line bits.
 *
 * Private to Obscurance::Filters (vtkImageObscurance::VisibleVoxelsOnly).  A ray caster
 * interpolates the scalars first and looks the opacity up afterwards, so a sample between
 * voxels can be visible where no voxel is (a narrow opacity band between two voxel values).
 * A voxel therefore counts as seen when the scalar range of its 3 x 3 x 3 neighbourhood (which
 * holds every cell it is a corner of) meets a stretch of the opacity function that is not zero
 * everywhere, widened by 1/256 of the data range for the renderer's sampled lookup table.
 * Every sample that a rendering with the function can see then reads only such voxels; the
 * test is conservative (it may count a voxel that no sample sees), never the other way.
 */
#ifndef ObscuranceVisibleVoxels_h
#define ObscuranceVisibleVoxels_h

#include "ObscuranceConstantLines.h"
#include "ObscuranceLineGeometry.h"

#include "obscurance/PiecewiseFunction.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

namespace
{
/// The scalar intervals where an opacity function may be above zero, merged and sorted.
class OpacityIntervals
{
public:
  /// `margin`: how far each interval is widened on both sides.
  void Build(const obscurance::PiecewiseFunction* opacity, double margin)
  {
    this->Intervals.clear();
    const int n = opacity ? opacity->GetSize() : 0;
    const double infinity = std::numeric_limits<double>::infinity();
    std::vector<std::pair<double, double>> raw;
    double previous[4] = { 0, 0, 0, 0 };
    for (int i = 0; i < n; ++i)
    {
      double node[4]; // x, y, midpoint, sharpness
      opacity->GetNodeValue(i, node);
      if (node[1] > 0.0)
      {
        raw.emplace_back(node[0], node[0]);
      }
      // Between two nodes the curve (any midpoint and sharpness) is above zero somewhere
      // only if one of them is.
      if (i > 0 && (previous[1] > 0.0 || node[1] > 0.0))
      {
        raw.emplace_back(previous[0], node[0]);
      }
      std::copy(node, node + 4, previous);
    }
    if (n > 0 && opacity->GetClamping())
    {
      double first[4], last[4];
      opacity->GetNodeValue(0, first);
      opacity->GetNodeValue(n - 1, last);
      if (first[1] > 0.0)
      {
        raw.emplace_back(-infinity, first[0]);
      }
      if (last[1] > 0.0)
      {
        raw.emplace_back(last[0], infinity);
      }
    }
    std::sort(raw.begin(), raw.end());
    for (auto interval : raw)
    {
      interval.first -= margin;
      interval.second += margin;
      if (!this->Intervals.empty() && interval.first <= this->Intervals.back().second)
      {
        this->Intervals.back().second = std::max(this->Intervals.back().second, interval.second);
      }
      else
      {
        this->Intervals.push_back(interval);
      }
    }
  }

  /// Whether the function may be above zero somewhere in [lo, hi].
  bool Meets(double lo, double hi) const
  {
    if (this->Intervals.size() == 1) // the usual case: one band or ramp
    {
      return this->Intervals[0].first <= hi && this->Intervals[0].second >= lo;
    }
    // The first interval that does not end before lo.
    auto it = std::lower_bound(this->Intervals.begin(), this->Intervals.end(), lo,
      [](const std::pair<double, double>& interval, double value)
      { return interval.second < value; });
    return it != this->Intervals.end() && it->first <= hi;
  }

  bool Empty() const { return this->Intervals.empty(); }
  std::size_t Size() const { return this->Intervals.size(); }
  /// The first interval's start and the last one's end.
  double First() const { return this->Intervals.front().first; }
  double Last() const { return this->Intervals.back().second; }

private:
  std::vector<std::pair<double, double>> Intervals;
};

/// The type ranges are taken in: the scalars' own for integers up to 32 bits (exact, and
/// narrow enough to vectorise), double otherwise (as the opacity function is evaluated).
template <typename T>
using RangeType =
  typename std::conditional<std::is_integral<T>::value && sizeof(T) <= 4, T, double>::type;

/// Nothing to do with a row of the mask (FindVisibleVoxels' default).
struct IgnoreRows
{
  void operator()(int, int, const std::uint8_t*) const {}
};

/**
 * Sets `visible` (a ConstantLines mask over `box`) to the voxels a rendering through
 * `opacity` can see.  `scalars` holds the box's voxels, `stride` values apart.  NaN voxels
 * do not widen a neighbourhood's range (a renderer shows nothing where they are).  Each row
 * is also shown to `rowDone(y, z, bytes)` (box coordinates, one 0/1 byte per voxel).
 */
template <typename T, typename RowDone = IgnoreRows>
void FindVisibleVoxels(const SweepBox& box, const T* scalars, int stride,
  const obscurance::PiecewiseFunction* opacity, double dataRange[2],
  ConstantLines<std::uint8_t>& visible, RowDone rowDone = RowDone())
{
  using W = RangeType<T>;
  OpacityIntervals intervals;
  const double span = dataRange[1] - dataRange[0];
  intervals.Build(opacity, std::isfinite(span) && span > 0 ? span / 256.0 : 0.0);
  // One interval (a band or a ramp, the usual case) in W: lo <= B and hi >= A.
  const bool single = intervals.Size() == 1;
  // Beyond every value (infinities for double: an infinite scalar is a value too).
  const W highest = std::numeric_limits<W>::has_infinity ? std::numeric_limits<W>::infinity()
                                                         : std::numeric_limits<W>::max();
  const W lowest = std::numeric_limits<W>::has_infinity ? -std::numeric_limits<W>::infinity()
                                                        : std::numeric_limits<W>::lowest();
  W atLeast = lowest, atMost = highest; // hi >= atLeast and lo <= atMost
  bool never = intervals.Empty();
  if (single)
  {
    const double first = intervals.First(), last = intervals.Last();
    if constexpr (std::is_integral<W>::value)
    {
      // Integers: hi >= A where hi >= ceil(A), lo <= B where lo <= floor(B); all exact in
      // double for values of 32 bits.
      const double tLow = static_cast<double>(std::numeric_limits<T>::lowest());
      const double tHigh = static_cast<double>(std::numeric_limits<T>::max());
      never = never || std::ceil(first) > tHigh || std::floor(last) < tLow;
      if (!never)
      {
        atLeast = first <= tLow ? lowest : static_cast<W>(std::ceil(first));
        atMost = last >= tHigh ? highest : static_cast<W>(std::floor(last));
      }
    }
    else
    {
      atLeast = first;
      atMost = last;
    }
  }
  int size[3];
  for (int j = 0; j < 3; ++j)
  {
    size[j] = box.Hi(j) - box.Lo(j) + 1;
  }
  const std::int64_t strideY = box.Stride[1], strideZ = box.Stride[2];
  // Rows come in y order within a slice on each thread: the ranges over z - 1 .. z + 1 of
  // rows y - 1, y and y + 1 are kept from one row to the next, one new row each time.
  struct Window
  {
    int Y = -2, Z = -1;
    std::vector<W> Lows[3], Highs[3]; // rows y - 1, y, y + 1 (over z - 1 .. z + 1)
    std::vector<W> Low, High;         // over the three rows
  };
  const int nx = size[0];
  auto rangeOverZ = [&](int y, int z, std::vector<W>& lows, std::vector<W>& highs)
  {
    lows.resize(static_cast<std::size_t>(nx));
    highs.resize(static_cast<std::size_t>(nx));
    W* lo = lows.data();
    W* hi = highs.data();
    std::fill(lo, lo + nx, highest);
    std::fill(hi, hi + nx, lowest);
    if (y < 0 || y >= size[1])
    {
      return;
    }
    for (int zz = std::max(0, z - 1); zz <= std::min(size[2] - 1, z + 1); ++zz)
    {
      const T* row = scalars + (zz * strideZ + y * strideY) * stride;
      if (std::is_integral<T>::value && stride == 1)
      {
        for (int x = 0; x < nx; ++x) // vectorised
        {
          lo[x] = std::min(lo[x], static_cast<W>(row[x]));
          hi[x] = std::max(hi[x], static_cast<W>(row[x]));
        }
        continue;
      }
      for (int x = 0; x < nx; ++x)
      {
        const T value = row[x * stride];
        if (value == value) // not NaN
        {
          const W v = static_cast<W>(value);
          lo[x] = std::min(lo[x], v);
          hi[x] = std::max(hi[x], v);
        }
      }
    }
  };
  visible.BuildFromRows(box,
    [&](int y, int z, std::uint8_t* bytes)
    {
      if (never)
      {
        std::fill(bytes, bytes + nx, 0);
        rowDone(y, z, bytes);
        return;
      }
      thread_local Window window;
      if (window.Z != z || window.Y != y - 1 ||
        window.Lows[0].size() != static_cast<std::size_t>(nx))
      {
        for (int k = 0; k < 3; ++k)
        {
          rangeOverZ(y - 1 + k, z, window.Lows[k], window.Highs[k]);
        }
      }
      else
      {
        std::swap(window.Lows[0], window.Lows[1]);
        std::swap(window.Highs[0], window.Highs[1]);
        std::swap(window.Lows[1], window.Lows[2]);
        std::swap(window.Highs[1], window.Highs[2]);
        rangeOverZ(y + 1, z, window.Lows[2], window.Highs[2]);
      }
      window.Y = y;
      window.Z = z;
      // Over the three rows, then over x - 1 .. x + 1.
      window.Low.resize(static_cast<std::size_t>(nx) + 2);
      window.High.resize(static_cast<std::size_t>(nx) + 2);
      W* low = window.Low.data() + 1;
      W* high = window.High.data() + 1;
      {
        const W* l0 = window.Lows[0].data();
        const W* l1 = window.Lows[1].data();
        const W* l2 = window.Lows[2].data();
        const W* h0 = window.Highs[0].data();
        const W* h1 = window.Highs[1].data();
        const W* h2 = window.Highs[2].data();
        for (int x = 0; x < nx; ++x)
        {
          low[x] = std::min(l0[x], std::min(l1[x], l2[x]));
          high[x] = std::max(h0[x], std::max(h1[x], h2[x]));
        }
      }
      low[-1] = low[nx] = highest;
      high[-1] = high[nx] = lowest;
      for (int x = 0; x < nx; ++x)
      {
        const W lo = std::min(low[x - 1], std::min(low[x], low[x + 1]));
        const W hi = std::max(high[x - 1], std::max(high[x], high[x + 1]));
        if (single)
        {
          bytes[x] = lo <= hi && lo <= atMost && hi >= atLeast ? 1 : 0;
        }
        else
        {
          bytes[x] =
            lo <= hi && intervals.Meets(static_cast<double>(lo), static_cast<double>(hi)) ? 1 : 0;
        }
      }
      rowDone(y, z, bytes);
    });
}
} // namespace

#endif
