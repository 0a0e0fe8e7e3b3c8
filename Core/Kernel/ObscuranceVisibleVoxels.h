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
      [](const std::pair<double, double>& interval, double value) {
        return interval.second < value;
      });
    return it != this->Intervals.end() && it->first <= hi;
  }

  bool Empty() const { return this->Intervals.empty(); }

private:
  std::vector<std::pair<double, double>> Intervals;
};

/**
 * Sets `visible` (a ConstantLines mask over `box`) to the voxels a rendering through
 * `opacity` can see.  `scalars` holds the box's voxels, `stride` values apart.  NaN voxels
 * do not widen a neighbourhood's range (a renderer shows nothing where they are).
 */
template <typename T>
void FindVisibleVoxels(const SweepBox& box, const T* scalars, int stride,
  const obscurance::PiecewiseFunction* opacity, double dataRange[2],
  ConstantLines<std::uint8_t>& visible)
{
  OpacityIntervals intervals;
  const double span = dataRange[1] - dataRange[0];
  intervals.Build(opacity, std::isfinite(span) && span > 0 ? span / 256.0 : 0.0);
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
    std::vector<double> Lows[3], Highs[3]; // rows y - 1, y, y + 1 (over z - 1 .. z + 1)
  };
  const int nx = size[0];
  auto rangeOverZ = [&](int y, int z, std::vector<double>& lows, std::vector<double>& highs) {
    lows.assign(static_cast<std::size_t>(nx), std::numeric_limits<double>::infinity());
    highs.assign(static_cast<std::size_t>(nx), -std::numeric_limits<double>::infinity());
    if (y < 0 || y >= size[1])
    {
      return;
    }
    for (int zz = std::max(0, z - 1); zz <= std::min(size[2] - 1, z + 1); ++zz)
    {
      const T* row = scalars + (zz * strideZ + y * strideY) * stride;
      for (int x = 0; x < nx; ++x)
      {
        const double v = static_cast<double>(row[x * stride]);
        if (v == v) // not NaN
        {
          lows[x] = std::min(lows[x], v);
          highs[x] = std::max(highs[x], v);
        }
      }
    }
  };
  visible.BuildFromRows(box, [&](int y, int z, std::uint8_t* bytes) {
    if (intervals.Empty())
    {
      std::fill(bytes, bytes + nx, 0);
      return;
    }
    thread_local Window window;
    if (window.Z != z || window.Y != y - 1 || window.Lows[0].size() != static_cast<std::size_t>(nx))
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
    const double* l0 = window.Lows[0].data();
    const double* l1 = window.Lows[1].data();
    const double* l2 = window.Lows[2].data();
    const double* h0 = window.Highs[0].data();
    const double* h1 = window.Highs[1].data();
    const double* h2 = window.Highs[2].data();
    double loPrevious = std::numeric_limits<double>::infinity();
    double hiPrevious = -loPrevious;
    double loHere = std::min(l0[0], std::min(l1[0], l2[0]));
    double hiHere = std::max(h0[0], std::max(h1[0], h2[0]));
    for (int x = 0; x < nx; ++x)
    {
      double loNext = std::numeric_limits<double>::infinity(), hiNext = -loNext;
      if (x + 1 < nx)
      {
        loNext = std::min(l0[x + 1], std::min(l1[x + 1], l2[x + 1]));
        hiNext = std::max(h0[x + 1], std::max(h1[x + 1], h2[x + 1]));
      }
      const double lo = std::min(loPrevious, std::min(loHere, loNext));
      const double hi = std::max(hiPrevious, std::max(hiHere, hiNext));
      bytes[x] = lo <= hi && intervals.Meets(lo, hi) ? 1 : 0;
      loPrevious = loHere;
      hiPrevious = hiHere;
      loHere = loNext;
      hiHere = hiNext;
    }
  });
}
} // namespace

#endif
