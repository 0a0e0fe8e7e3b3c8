// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   ObscuranceLineGeometry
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
#ifndef ObscuranceLineGeometry_h
#define ObscuranceLineGeometry_h

#include "obscurance/Vector3.h"

#include <algorithm>
#include <cmath>
#include <vector>

struct ObscuranceLineGeometry
{
  int Major = 0;           ///< m
  int Minor[2] = { 1, 2 }; ///< a, b
  double Slope[2] = { 0, 0 };
  int Lo = 0, Hi = -1;        ///< global major-axis range covered by Offset
  std::vector<int> Offset[2]; ///< floor(t * slope + 0.5) for t in [Lo, Hi]
  /// Offsets step by 0 or 1 (|slope| <= 1), so each value in [MinOffset, MaxOffset] holds
  /// for a run of positions: its first and last t, for constant-time clipping.
  std::vector<int> FirstT[2], LastT[2];
  int MinOffset[2] = { 0, 0 }, MaxOffset[2] = { 0, 0 };

  /// Major axis of a world direction for the given spacing (lowest index on ties).
  static int MajorAxis(const obscurance::Vector3& v)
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

  void Build(
    const obscurance::Vector3& direction, const obscurance::Vector3& spacing, int lo, int hi)
  {
    const obscurance::Vector3 v = direction / spacing;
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
      this->MinOffset[c] = std::min(this->Offset[c].front(), this->Offset[c].back());
      this->MaxOffset[c] = std::max(this->Offset[c].front(), this->Offset[c].back());
      const std::size_t values =
        static_cast<std::size_t>(this->MaxOffset[c] - this->MinOffset[c] + 1);
      this->FirstT[c].assign(values, hi + 1);
      this->LastT[c].assign(values, lo - 1);
      for (int t = lo; t <= hi; ++t)
      {
        const std::size_t v =
          static_cast<std::size_t>(this->Offset[c][t - lo] - this->MinOffset[c]);
        this->FirstT[c][v] = std::min(this->FirstT[c][v], t);
        this->LastT[c][v] = std::max(this->LastT[c][v], t);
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
    // Offsets wanted: [lo - key, hi - key], within those that occur.
    const int vLo = std::max(lo - key, this->MinOffset[c]);
    const int vHi = std::min(hi - key, this->MaxOffset[c]);
    if (vLo > vHi)
    {
      t1 = t0 - 1;
      return;
    }
    const int* first = this->FirstT[c].data() - this->MinOffset[c];
    const int* last = this->LastT[c].data() - this->MinOffset[c];
    // Increasing offsets run from vLo to vHi along t; decreasing ones from vHi to vLo.
    const bool increasing = this->Slope[c] >= 0;
    t0 = std::max(t0, increasing ? first[vLo] : first[vHi]);
    t1 = std::min(t1, increasing ? last[vHi] : last[vLo]);
  }
};

#endif
