/**
 * @class   vtkObscuranceLineGeometry
 * @brief   The Bresenham lines of one direction over one extent (private).
 *
 * For a world direction u and spacing s: v = u / s, the major axis m = argmax |v_j|
 * (lowest index on ties), and the two minor axes a < b.  Voxel i lies on the line with key
 * o_j = i_j - floor(i_m * slope_j + 0.5); position t along the major axis of that line is
 * the voxel (t, o_a + Off_a(t), o_b + Off_b(t)) in (m, a, b) order.  The same lines serve u
 * and -u: only the sweep order along t differs.
 *
 * Offsets are tabulated for the global major-axis indices [Lo, Hi] of the extent, so that a
 * piece of a streamed volume uses exactly the lines of the whole volume.
 */
#ifndef vtkObscuranceLineGeometry_h
#define vtkObscuranceLineGeometry_h

#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

struct vtkObscuranceLineGeometry
{
  int Major = 0;           ///< m
  int Minor[2] = { 1, 2 }; ///< a, b
  double Slope[2] = { 0, 0 };
  int Lo = 0, Hi = -1;          ///< global major-axis range covered by Offset
  std::vector<int> Offset[2];   ///< floor(t * slope + 0.5) for t in [Lo, Hi]

  /// Major axis of a world direction for the given spacing (lowest index on ties).
  static int MajorAxis(const glm::dvec3& v)
  {
    int m = 0;
    for (int j = 1; j < 3; ++j)
    {
      if (std::abs(v[j]) > std::abs(v[m]))
      {
        m = j;
      }
    }
    return m;
  }

  void Build(const glm::dvec3& direction, const glm::dvec3& spacing, int lo, int hi)
  {
    const glm::dvec3 v = direction / spacing;
    this->Major = MajorAxis(v);
    this->Minor[0] = this->Major == 0 ? 1 : 0;
    this->Minor[1] = this->Major == 2 ? 1 : 2;
    this->Lo = lo;
    this->Hi = hi;
    for (int c = 0; c < 2; ++c)
    {
      this->Slope[c] = v[this->Minor[c]] / v[this->Major];
      this->Offset[c].resize(static_cast<std::size_t>(hi - lo + 1));
      for (int t = lo; t <= hi; ++t)
      {
        this->Offset[c][t - lo] = static_cast<int>(std::floor(t * this->Slope[c] + 0.5));
      }
    }
  }

  int OffsetAt(int c, int t) const { return this->Offset[c][t - this->Lo]; }

  /// Smallest and largest offset for t in [t0, t1] (offsets are monotonic in t).
  void OffsetRange(int c, int t0, int t1, int& minOffset, int& maxOffset) const
  {
    minOffset = std::min(this->OffsetAt(c, t0), this->OffsetAt(c, t1));
    maxOffset = std::max(this->OffsetAt(c, t0), this->OffsetAt(c, t1));
  }

  /**
   * Narrows [t0, t1] to the positions where key + Offset_c(t) lies in [lo, hi].  The result
   * is an interval because the offsets are monotonic; t0 > t1 when it is empty.
   */
  void Clip(int c, int key, int lo, int hi, int& t0, int& t1) const
  {
    if (t0 > t1)
    {
      return;
    }
    const int* first = this->Offset[c].data() + (t0 - this->Lo);
    const int* last = this->Offset[c].data() + (t1 - this->Lo) + 1;
    const int* begin;
    const int* end;
    if (this->Slope[c] >= 0)
    {
      begin = std::lower_bound(first, last, lo - key);
      end = std::upper_bound(first, last, hi - key);
    }
    else
    {
      begin = std::lower_bound(first, last, hi - key, std::greater<int>());
      end = std::upper_bound(first, last, lo - key, std::greater<int>());
    }
    const int base = t0;
    t0 = base + static_cast<int>(begin - first);
    t1 = base + static_cast<int>(end - first) - 1;
  }
};

#endif
