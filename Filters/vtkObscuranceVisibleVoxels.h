/**
 * @file   vtkObscuranceVisibleVoxels.h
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
#ifndef vtkObscuranceVisibleVoxels_h
#define vtkObscuranceVisibleVoxels_h

#include "vtkObscuranceConstantLines.h"
#include "vtkObscuranceLineGeometry.h"

#include "vtkPiecewiseFunction.h"
#include "vtkType.h"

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
  void Build(vtkPiecewiseFunction* opacity, double margin)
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
    // The first interval that does not end before lo.
    auto it = std::lower_bound(this->Intervals.begin(), this->Intervals.end(), lo,
      [](const std::pair<double, double>& interval, double value) { return interval.second < value; });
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
  vtkPiecewiseFunction* opacity, double dataRange[2], ConstantLines<std::uint8_t>& visible)
{
  OpacityIntervals intervals;
  const double span = dataRange[1] - dataRange[0];
  intervals.Build(opacity, std::isfinite(span) && span > 0 ? span / 256.0 : 0.0);
  int size[3];
  for (int j = 0; j < 3; ++j)
  {
    size[j] = box.Hi(j) - box.Lo(j) + 1;
  }
  const vtkIdType strideY = box.Stride[1], strideZ = box.Stride[2];
  visible.BuildFromRows(box, [&](int y, int z, std::uint8_t* bytes) {
    const int nx = size[0];
    if (intervals.Empty())
    {
      std::fill(bytes, bytes + nx, 0);
      return;
    }
    // The range over the 3 x 3 rows around (y, z), then over x - 1 .. x + 1.
    thread_local std::vector<double> lows, highs;
    lows.assign(static_cast<std::size_t>(nx), std::numeric_limits<double>::infinity());
    highs.assign(static_cast<std::size_t>(nx), -std::numeric_limits<double>::infinity());
    for (int zz = std::max(0, z - 1); zz <= std::min(size[2] - 1, z + 1); ++zz)
    {
      for (int yy = std::max(0, y - 1); yy <= std::min(size[1] - 1, y + 1); ++yy)
      {
        const T* row = scalars + (zz * strideZ + yy * strideY) * stride;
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
    }
    for (int x = 0; x < nx; ++x)
    {
      const int x0 = std::max(0, x - 1), x1 = std::min(nx - 1, x + 1);
      double lo = lows[x0], hi = highs[x0];
      for (int xx = x0 + 1; xx <= x1; ++xx)
      {
        lo = std::min(lo, lows[xx]);
        hi = std::max(hi, highs[xx]);
      }
      bytes[x] = lo <= hi && intervals.Meets(lo, hi) ? 1 : 0;
    }
  });
}
} // namespace

#endif
