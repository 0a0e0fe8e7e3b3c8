// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   ViewpointSaliencyKernel.h
 * @brief  The viewpoint saliency's kernel: opacities, and the rays of a batch of views swept
 *         row by row.
 *
 * Private to the core, included by ViewpointSaliency.cxx only.  Internal linkage: the
 * inliner treats the kernel as that translation unit's own code.
 */
#ifndef ViewpointSaliencyKernel_h
#define ViewpointSaliencyKernel_h

#include "ObscuranceLineGeometry.h"
#include "ObscurancePlatform.h"

#include "obscurance/Parallel.h"
#include "obscurance/PiecewiseFunction.h"
#include "obscurance/Vector3.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

namespace
{
/// Views that share a pass over the data (bounded so that their rays stay cache-sized).
constexpr std::size_t ViewsPerBatch = 8;

/// Fills the opacities from the volume's scalars (a table for 8/16-bit types).
template <typename T>
void FillOpacity(const T* values, int stride, const obscurance::PiecewiseFunction& function,
  std::vector<float>& alpha)
{
  using obscurance::Index;
  const Index n = static_cast<Index>(alpha.size());
  auto opacity = [&function](double value)
  {
    if (std::isnan(value))
    {
      return 0.0f;
    }
    return static_cast<float>(std::min(1.0, std::max(0.0, function.GetValue(value))));
  };
  if constexpr (std::is_integral<T>::value && sizeof(T) <= 2)
  {
    const long lowest = static_cast<long>(std::numeric_limits<T>::lowest());
    const long count = static_cast<long>(std::numeric_limits<T>::max()) - lowest + 1;
    std::vector<float> table(static_cast<std::size_t>(count));
    for (long v = 0; v < count; ++v)
    {
      table[v] = opacity(static_cast<double>(v + lowest));
    }
    obscurance::ParallelFor(0, n,
      [&](Index begin, Index end)
      {
        for (Index i = begin; i < end; ++i)
        {
          alpha[i] = table[static_cast<long>(values[i * stride]) - lowest];
        }
      });
  }
  else
  {
    obscurance::ParallelFor(0, n,
      [&](Index begin, Index end)
      {
        for (Index i = begin; i < end; ++i)
        {
          alpha[i] = opacity(static_cast<double>(values[i * stride]));
        }
      });
  }
}

/// Fills alpha S from the saliency (NaN and negative saliencies count as 0).
template <typename T>
void FillWeighted(
  const T* values, int stride, const std::vector<float>& alpha, std::vector<float>& weighted)
{
  using obscurance::Index;
  obscurance::ParallelFor(0, static_cast<Index>(alpha.size()),
    [&](Index begin, Index end)
    {
      for (Index i = begin; i < end; ++i)
      {
        const double s = static_cast<double>(values[i * stride]);
        weighted[i] = s > 0.0 ? alpha[i] * static_cast<float>(s) : 0.0f;
      }
    });
}

/**
 * The volume in one memory layout, with axis Axes[0] fastest.  Every view sweeps a layout
 * whose fastest axis is its first minor axis, so that the voxels of a row belong to
 * consecutive rays.
 */
struct Layout
{
  int Axes[3];
  int Size[3];                  // voxels along Axes[0], Axes[1], Axes[2]
  std::vector<float> Alpha;     // alpha, Axes[0] fastest
  std::vector<float> Weighted;  // alpha S, same layout
  std::vector<int> First, Last; // per row (Axes[1], Axes[2]): the range with opacity > 0
};

/// One view's geometry: rays, key tables and sweep directions.
struct View
{
  double U[3];
  const Layout* Data = nullptr;
  int Width[2] = { 0, 0 };                      // keys along the minor axes a, b
  bool Descending[3] = { false, false, false }; // per layout axis: start from the high end
  std::vector<obscurance::Index> Key[3];        // per layout axis 1, 2: key contributions
  obscurance::Index Base = 0;
  double PixelArea = 0.0;
  int Group = 0; // layout and sweep directions: views of a group share a pass
};

/**
 * Composites voxels lo..hi of a row into their rays (t[i] is voxel i's ray) and returns
 * sum alpha S T.  Transmittances are floats: they are read and written once per voxel and
 * view, and halving them halves the memory traffic that bounds the sweep.  Eight partial
 * sums keep the additions independent, so that they pipeline and vectorise.
 */
OBSCURANCE_AVX2_CLONES double SweepRow(
  const float* alpha, const float* weighted, float* t, int lo, int hi)
{
  float partial[8] = { 0, 0, 0, 0, 0, 0, 0, 0 };
  double sum = 0.0;
  int i = lo;
  while (i + 7 <= hi)
  {
    // Flush the float partial sums to double every 64 voxels to bound their rounding.
    const int stop = std::min(hi - 7, i + 64);
    for (; i <= stop; i += 8)
    {
      for (int l = 0; l < 8; ++l)
      {
        const float before = t[i + l];
        partial[l] += weighted[i + l] * before;
        t[i + l] = before - before * alpha[i + l];
      }
    }
    for (float& p : partial)
    {
      sum += p;
      p = 0.0f;
    }
  }
  for (; i <= hi; ++i)
  {
    const float before = t[i];
    sum += static_cast<double>(weighted[i]) * before;
    t[i] = before - before * alpha[i];
  }
  return sum;
}

/// Accumulates a batch of views of the same group in one sweep of their layout.
void SweepBatch(const std::vector<View*>& batch, double threshold, std::vector<double>& saliency,
  std::vector<double>& area, const std::vector<std::size_t>& index, const std::atomic<bool>& abort)
{
  const Layout& layout = *batch[0]->Data;
  const View& lead = *batch[0]; // the sweep order, shared by the batch
  std::vector<std::vector<float>> transmittance(batch.size());
  std::vector<double> sums(batch.size(), 0.0);
  for (std::size_t v = 0; v < batch.size(); ++v)
  {
    transmittance[v].assign(
      static_cast<std::size_t>(batch[v]->Width[0]) * batch[v]->Width[1], 1.0f);
  }
  const int n1 = layout.Size[1];
  const int n2 = layout.Size[2];
  for (int s2 = 0; s2 < n2; ++s2)
  {
    if (abort)
    {
      return;
    }
    const int k = lead.Descending[2] ? n2 - 1 - s2 : s2;
    for (int s1 = 0; s1 < n1; ++s1)
    {
      const int j = lead.Descending[1] ? n1 - 1 - s1 : s1;
      const std::size_t row = static_cast<std::size_t>(j) + static_cast<std::size_t>(n1) * k;
      const int lo = layout.First[row];
      const int hi = layout.Last[row];
      if (lo > hi)
      {
        continue;
      }
      // Along the fastest axis every voxel is on its own ray: any order is front to back.
      const std::size_t start = row * layout.Size[0];
      const float* alpha = layout.Alpha.data() + start;
      const float* weighted = layout.Weighted.data() + start;
      for (std::size_t v = 0; v < batch.size(); ++v)
      {
        const View& view = *batch[v];
        float* t = transmittance[v].data() + view.Base + view.Key[1][j] + view.Key[2][k];
        sums[v] += SweepRow(alpha, weighted, t, lo, hi);
      }
    }
  }
  for (std::size_t v = 0; v < batch.size(); ++v)
  {
    obscurance::Index covered = 0;
    for (float t : transmittance[v])
    {
      covered += (1.0 - static_cast<double>(t) > threshold) ? 1 : 0;
    }
    saliency[index[v]] = sums[v];
    area[index[v]] = static_cast<double>(covered) * batch[v]->PixelArea;
  }
}

/// The range of each row's voxels with opacity > 0 (empty rows: First > Last).
void FindRowRanges(Layout& layout)
{
  const std::size_t rows = static_cast<std::size_t>(layout.Size[1]) * layout.Size[2];
  layout.First.resize(rows);
  layout.Last.resize(rows);
  using obscurance::Index;
  obscurance::ParallelFor(0, static_cast<Index>(rows),
    [&](Index begin, Index end)
    {
      for (obscurance::Index row = begin; row < end; ++row)
      {
        const float* alpha = layout.Alpha.data() + row * layout.Size[0];
        int lo = 0;
        int hi = layout.Size[0] - 1;
        while (lo <= hi && !(alpha[lo] > 0.0f))
        {
          ++lo;
        }
        while (hi >= lo && !(alpha[hi] > 0.0f))
        {
          --hi;
        }
        layout.First[row] = lo;
        layout.Last[row] = hi;
      }
    });
}

/// The y-fastest layout (y, x, z) from the x-fastest one, slice by slice.
void Transpose(const Layout& in, Layout& out)
{
  const int nx = in.Size[0];
  const int ny = in.Size[1];
  const int nz = in.Size[2];
  const int axes[3] = { 1, 0, 2 };
  std::copy(axes, axes + 3, out.Axes);
  out.Size[0] = ny;
  out.Size[1] = nx;
  out.Size[2] = nz;
  out.Alpha.resize(in.Alpha.size());
  out.Weighted.resize(in.Weighted.size());
  const std::size_t plane = static_cast<std::size_t>(nx) * ny;
  using obscurance::Index;
  obscurance::ParallelFor(0, nz,
    [&](Index begin, Index end)
    {
      for (obscurance::Index z = begin; z < end; ++z)
      {
        for (const auto& arrays :
          { std::make_pair(&in.Alpha, &out.Alpha), std::make_pair(&in.Weighted, &out.Weighted) })
        {
          const float* source = arrays.first->data() + z * plane;
          float* destination = arrays.second->data() + z * plane;
          for (int x = 0; x < nx; ++x)
          {
            for (int y = 0; y < ny; ++y)
            {
              destination[static_cast<std::size_t>(x) * ny + y] =
                source[static_cast<std::size_t>(y) * nx + x];
            }
          }
        }
      }
    });
}

/// Rays, key tables and sweep order of one view.
void SetUpView(const obscurance::Vector3& u, const int extent[6], const double spacing[3],
  const Layout* layouts[3], View& view)
{
  const obscurance::Vector3 s(spacing[0], spacing[1], spacing[2]);
  ObscuranceLineGeometry line;
  const int m = ObscuranceLineGeometry::MajorAxis(u / s);
  line.Build(u, s, extent[2 * m], extent[2 * m + 1]);
  const int a = line.Minor[0];
  const int b = line.Minor[1];
  for (int j = 0; j < 3; ++j)
  {
    view.U[j] = u[j];
  }
  view.Data = layouts[a];
  const Layout& layout = *view.Data;

  // Keys o_j = i_j - Off_j(i_m) over the extent, shifted to start at 0.
  int minOff[2], maxOff[2], lo[2];
  for (int c = 0; c < 2; ++c)
  {
    line.OffsetRange(c, extent[2 * m], extent[2 * m + 1], minOff[c], maxOff[c]);
    const int axis = line.Minor[c];
    lo[c] = extent[2 * axis] - maxOff[c];
    view.Width[c] = extent[2 * axis + 1] - minOff[c] - lo[c] + 1;
  }
  const obscurance::Index wa = view.Width[0];
  // Layout axis 0 is a: its local index i adds i to the key.
  view.Base = extent[2 * a] - lo[0] - wa * lo[1];
  for (int l = 1; l < 3; ++l)
  {
    const int axis = layout.Axes[l];
    const int n = layout.Size[l];
    view.Key[l].resize(n);
    for (int i = 0; i < n; ++i)
    {
      const int g = extent[2 * axis] + i;
      view.Key[l][i] = axis == m
        ? -static_cast<obscurance::Index>(line.OffsetAt(0, g)) - wa * line.OffsetAt(1, g)
        : wa * g;
    }
  }
  // Towards the viewer, coordinate j moves with the sign of v_j: sweep from that side.
  const obscurance::Vector3 v = u / s;
  for (int l = 0; l < 3; ++l)
  {
    view.Descending[l] = v[layout.Axes[l]] > 0.0;
  }
  view.PixelArea = spacing[a] * spacing[b] * std::abs(u[m]);
  view.Group = 8 * a + 4 * (view.Descending[2] ? 1 : 0) + 2 * (view.Descending[1] ? 1 : 0);
}
} // namespace

#endif
