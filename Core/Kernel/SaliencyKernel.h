// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   SaliencyKernel.h
 * @brief  The saliency's kernel: the weighted neighbourhood sums, slice by slice and row by row.
 *
 * Private to the core, included by Saliency.cxx only (whose -fno-math-errno lets the square
 * roots vectorise).  Internal linkage: the inliner treats the kernel as that translation
 * unit's own code.
 */
#ifndef SaliencyKernel_h
#define SaliencyKernel_h

#include "ObscurancePlatform.h"

#include "obscurance/Parallel.h"
#include "obscurance/Saliency.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <vector>

namespace
{
constexpr int MaxRadius = obscurance::MaxSaliencyRadius;

double Weight(int function, double distance)
{
  switch (function)
  {
    case obscurance::DistanceWeight:
      return distance;
    case obscurance::InverseDistanceWeight:
      return distance > 0.0 ? 1.0 / distance : 0.0;
    default:
      return 1.0;
  }
}

/// Where each per-slice field of the decomposition (see Kernel) lies among a slice's fields.
struct Fields
{
  /// Rx_c, c = 0..R (for A); Py_c, c = 0..R (for B); Qz_c, c = 1..R (for C).
  static int Count(int radius) { return 3 * radius + 2; }
  static int Rx(int c) { return c; }
  static int Py(int radius, int c) { return radius + 1 + c; }
  static int Qz(int radius, int c) { return 2 * radius + 1 + c; }
};

/**
 * The kernel split by the cube's symmetries.  With a = |dx|, b = |dy|, c = |dz| and
 * W(a, b, c) = w(|r|), the sums over the cube are, per slice z + dz (c = |dz|),
 *   Rx_c = sum_{dy, dx} W dx O,  Py_c = sum_{dy, dx} W dy O,  Qz_c = sum_{dy, dx} W O,
 * and then A = sx sum_dz Rx_c, B = sy sum_dz Py_c, C = sz sum_dz dz Qz_c.  Each input
 * slice's fields serve the 2R + 1 output slices around it.
 */
struct Kernel
{
  int Radius = 2;
  float W[MaxRadius + 1][MaxRadius + 1][MaxRadius + 1] = {}; // [c][b][a]
  double Scale[3] = { 1, 1, 1 }; // s_j, divided by M_jj when normalising

  void Build(int radius, int function, const double spacing[3], bool normalize)
  {
    this->Radius = radius;
    for (int c = 0; c <= radius; ++c)
      for (int b = 0; b <= radius; ++b)
        for (int a = 0; a <= radius; ++a)
        {
          const double d = std::sqrt(a * a * spacing[0] * spacing[0] +
            b * b * spacing[1] * spacing[1] + c * c * spacing[2] * spacing[2]);
          this->W[c][b][a] = static_cast<float>(Weight(function, d));
        }
    double m[3] = { 1, 1, 1 };
    if (normalize)
    {
      obscurance::ComputeSaliencyNormalization(radius, function, spacing, m);
    }
    for (int j = 0; j < 3; ++j)
    {
      this->Scale[j] = spacing[j] / m[j];
    }
  }
};

/**
 * Stage 1 for one row: the 3R + 2 fields at every x of the row.  rows[dy + R][R + i + dx]
 * is O(x0 + i + dx, y + dy) (clamped); out[f][i] receives field f; scratch holds
 * 2 R (nx + 2 R) floats.
 */
template <int R>
OBSCURANCE_AVX2_CLONES void SliceRow(
  const float* const* rows, int nx, const Kernel& kernel, float* const* out, float* scratch)
{
  float w[R + 1][R + 1][R + 1];
  for (int c = 0; c <= R; ++c)
    for (int b = 0; b <= R; ++b)
      for (int a = 0; a <= R; ++a)
        w[c][b][a] = kernel.W[c][b][a];
  // Rows +b and -b summed (sum[b]) and subtracted (difference[b]), once per row.
  const int width = nx + 2 * R;
  const float* sum[R + 1];
  const float* difference[R + 1];
  sum[0] = rows[R] + R;
  difference[0] = nullptr;
  for (int b = 1; b <= R; ++b)
  {
    float* s = scratch + (2 * b - 2) * static_cast<std::size_t>(width);
    float* d = s + width;
    const float* up = rows[R + b];
    const float* down = rows[R - b];
    for (int i = 0; i < width; ++i)
    {
      s[i] = up[i] + down[i];
      d[i] = up[i] - down[i];
    }
    sum[b] = s + R;
    difference[b] = d + R;
  }
  float* field[3 * R + 2];
  for (int f = 0; f < 3 * R + 2; ++f)
  {
    field[f] = out[f];
  }
  OBSCURANCE_IVDEP
  for (int i = 0; i < nx; ++i)
  {
    // Along x: odd (ox) and even (ex) combinations of the row sums, even ones (ed) of the
    // row differences.
    float ox[R + 1][R + 1];
    float ex[R + 1][R + 1];
    float ed[R + 1][R + 1];
    for (int b = 0; b <= R; ++b)
    {
      ex[b][0] = sum[b][i];
      ed[b][0] = b > 0 ? difference[b][i] : 0.0f;
      for (int a = 1; a <= R; ++a)
      {
        ox[b][a] = sum[b][i + a] - sum[b][i - a];
        ex[b][a] = sum[b][i + a] + sum[b][i - a];
        ed[b][a] = b > 0 ? difference[b][i + a] + difference[b][i - a] : 0.0f;
      }
    }
    for (int c = 0; c <= R; ++c)
    {
      float rx = 0.0f;
      float py = 0.0f;
      float qz = 0.0f;
      for (int b = 0; b <= R; ++b)
      {
        for (int a = 1; a <= R; ++a)
        {
          rx += (w[c][b][a] * a) * ox[b][a];
        }
        if (b > 0)
        {
          float e = w[c][b][0] * ed[b][0];
          for (int a = 1; a <= R; ++a)
          {
            e += w[c][b][a] * ed[b][a];
          }
          py += b * e;
        }
        if (c > 0)
        {
          for (int a = 0; a <= R; ++a)
          {
            qz += w[c][b][a] * ex[b][a];
          }
        }
      }
      field[c][i] = rx;
      field[R + 1 + c][i] = py;
      if (c > 0)
      {
        field[2 * R + 1 + c][i] = qz;
      }
    }
  }
}

/**
 * Stage 2 for one row: the gradient from the fields of the 2R + 1 slices around it, and
 * 2 |gradient|.  Returns the largest bit pattern of the row's saliencies (see below).  Opposite
 * slices are paired first, so that a field symmetric in z (a constant one in particular) cancels
 * exactly.
 */
template <int R>
OBSCURANCE_AVX2_CLONES std::uint32_t CombineRow(const float* const* rx, const float* const* py,
  const float* const* qz, std::size_t offset, int nx, const float scale[3], float* saliency,
  float* gradient)
{
  const float* x[2 * R + 1];
  const float* y[2 * R + 1];
  const float* z[2 * R + 1];
  for (int k = 0; k < 2 * R + 1; ++k)
  {
    x[k] = rx[k] + offset;
    y[k] = py[k] + offset;
    z[k] = k == R ? nullptr : qz[k] + offset;
  }
  const float sx = scale[0];
  const float sy = scale[1];
  const float sz = scale[2];
  OBSCURANCE_IVDEP
  for (int i = 0; i < nx; ++i)
  {
    float a = x[R][i];
    float b = y[R][i];
    float c = 0.0f;
    for (int k = 1; k <= R; ++k)
    {
      a += x[R + k][i] + x[R - k][i];
      b += y[R + k][i] + y[R - k][i];
      c += k * (z[R + k][i] - z[R - k][i]);
    }
    a *= sx;
    b *= sy;
    c *= sz;
    // Squared in double: float squares underflow below 1e-19 (a field varying by 1e-30 would
    // get saliency 0) and overflow above 1e19.
    const double da = a, db = b, dc = c;
    saliency[i] = static_cast<float>(2.0 * std::sqrt(da * da + db * db + dc * dc));
  }
  // Non-negative floats order like their bit patterns as unsigned integers, and infinity
  // and NaN (of either sign) lie above every finite one: an integer maximum (which
  // vectorises) finds both the row maximum and the non-finite values.
  std::uint32_t top = 0;
  for (int i = 0; i < nx; ++i)
  {
    std::uint32_t bits;
    std::memcpy(&bits, saliency + i, sizeof(bits));
    top = std::max(top, bits);
  }
  if (gradient)
  {
    for (int i = 0; i < nx; ++i)
    {
      float a = x[R][i];
      float b = y[R][i];
      float c = 0.0f;
      for (int k = 1; k <= R; ++k)
      {
        a += x[R + k][i] + x[R - k][i];
        b += y[R + k][i] + y[R - k][i];
        c += k * (z[R + k][i] - z[R - k][i]);
      }
      gradient[3 * i] = a * sx;
      gradient[3 * i + 1] = b * sy;
      gradient[3 * i + 2] = c * sz;
    }
  }
  return top;
}

/// The value of a tuple: the component itself, or the luminance of it and the next two.
template <typename T>
inline double TupleValue(const T* values, obscurance::Index tuple, int stride, bool luminance)
{
  const T* v = values + tuple * stride;
  return luminance ? 0.2126 * static_cast<double>(v[0]) + 0.7152 * static_cast<double>(v[1]) +
      0.0722 * static_cast<double>(v[2])
                   : static_cast<double>(v[0]);
}

/// Loads one slice of the input, converted to float, into a padded buffer.
template <typename T>
struct SliceLoader
{
  // Region: rows Y0..Y1 of slice Z; padded columns i = 0..Width-1 hold x = clamp(X0 - R + i).
  int X0, Width, Radius, WholeX[2];
  int Y0, Y1, Z;
  int InExtent[6];
  float* Buffer; // (Y1 - Y0 + 1) rows of Width
  const T* Values;
  int Stride;
  bool Luminance;
  // Subtracted from every value (in double, before the conversion to float): the gradient
  // does not change, and a nearly constant field keeps its small variations in float.
  double Offset = 0.0;

  void Load() const
  {
    using obscurance::Index;
    const Index nx = this->InExtent[1] - this->InExtent[0] + 1;
    const Index ny = this->InExtent[3] - this->InExtent[2] + 1;
    obscurance::ParallelFor(this->Y0, this->Y1 + 1,
      [&](Index begin, Index end)
      {
        for (Index y = begin; y < end; ++y)
        {
          float* out = this->Buffer + (y - this->Y0) * this->Width;
          const Index base =
            ((this->Z - this->InExtent[4]) * ny + (y - this->InExtent[2])) * nx - this->InExtent[0];
          // Columns beyond the whole extent replicate the border voxel.
          const int first = this->X0 - this->Radius;
          const int lo = std::max(0, this->WholeX[0] - first);
          const int hi = std::min(this->Width - 1, this->WholeX[1] - first);
          if (this->Luminance)
          {
            for (int i = lo; i <= hi; ++i)
            {
              out[i] = static_cast<float>(
                TupleValue(this->Values, base + first + i, this->Stride, true) - this->Offset);
            }
          }
          else if (this->Stride == 1) // contiguous: the loop vectorises
          {
            const T* row = this->Values + base + first;
            for (int i = lo; i <= hi; ++i)
            {
              out[i] = static_cast<float>(static_cast<double>(row[i]) - this->Offset);
            }
          }
          else
          {
            for (int i = lo; i <= hi; ++i)
            {
              out[i] = static_cast<float>(
                TupleValue(this->Values, base + first + i, this->Stride, false) - this->Offset);
            }
          }
          std::fill(out, out + lo, out[lo]);
          std::fill(out + hi + 1, out + this->Width, out[hi]);
        }
      });
  }
};

int Clamp(int value, int lo, int hi)
{
  return std::min(hi, std::max(lo, value));
}

/// Everything the slice loop needs.
template <typename T>
struct GradientJob
{
  const T* Values;
  int Stride;
  bool Luminance;
  int InExtent[6];
  int Whole[6];
  int Target[6]; // voxels whose saliency is computed
  int Out[6];    // voxels whose gradient is output
  Kernel K;
  float* Saliency; // Target-sized
  float* Gradient; // Out-sized, 3 components, or null
  const std::function<bool(double)>* Progress = nullptr;
  float Maximum = 0.0f;
  obscurance::Index NonFinite = 0;

  /// False when the progress callback stopped it.
  bool Run()
  {
    using obscurance::Index;
    const int R = this->K.Radius;
    const int nx = this->Target[1] - this->Target[0] + 1;
    const int ny = this->Target[3] - this->Target[2] + 1;
    const int width = nx + 2 * R;
    const int loadY0 = std::max(this->Whole[2], this->Target[2] - R);
    const int loadY1 = std::min(this->Whole[3], this->Target[3] + R);
    const int zFirst = std::max(this->Whole[4], this->Target[4] - R);
    const int zLast = std::min(this->Whole[5], this->Target[5] + R);
    const int ringSize = 2 * R + 1;
    const int fieldCount = Fields::Count(R);
    const std::size_t plane = static_cast<std::size_t>(nx) * ny;

    std::vector<float> slice(static_cast<std::size_t>(loadY1 - loadY0 + 1) * width);
    std::vector<float> ring(ringSize * fieldCount * plane);
    auto fieldAt = [&](int z, int f)
    { return ring.data() + ((z - zFirst) % ringSize * fieldCount + f) * plane; };

    SliceLoader<T> loader;
    loader.X0 = this->Target[0];
    loader.Width = width;
    loader.Radius = R;
    loader.WholeX[0] = this->Whole[0];
    loader.WholeX[1] = this->Whole[1];
    loader.Y0 = loadY0;
    loader.Y1 = loadY1;
    std::copy(this->InExtent, this->InExtent + 6, loader.InExtent);
    loader.Buffer = slice.data();
    loader.Values = this->Values;
    loader.Stride = this->Stride;
    loader.Luminance = this->Luminance;
    // The first finite value: any value of the field does (the kernel's weights sum to 0).
    const Index tuples = obscurance::NumberOfVoxels(this->InExtent);
    for (Index t = 0; t < tuples; ++t)
    {
      const double v = TupleValue(this->Values, t, this->Stride, this->Luminance);
      if (std::isfinite(v))
      {
        loader.Offset = v;
        break;
      }
    }

    // Merged once per chunk of rows, without a lock: non-negative floats order like their
    // bit patterns, and both the maximum and the count do not depend on the order.
    std::atomic<std::uint32_t> maximum(0);
    std::atomic<Index> nonFinite(0);
    int next = this->Target[4]; // next output slice
    for (int z = zFirst; z <= zLast; ++z)
    {
      loader.Z = z;
      loader.Load();
      this->SliceFields(z, slice.data(), loadY0, width, fieldAt);
      while (next <= this->Target[5] && std::min(this->Whole[5], next + R) <= z)
      {
        this->Combine(next, fieldAt, maximum, nonFinite);
        ++next;
      }
      if (this->Progress &&
        !(*this->Progress)(static_cast<double>(z - zFirst + 1) / (zLast - zFirst + 1)))
      {
        return false;
      }
    }
    const std::uint32_t top = maximum.load();
    std::memcpy(&this->Maximum, &top, sizeof(top));
    this->NonFinite = nonFinite.load();
    return true;
  }

  template <typename FieldAt>
  void SliceFields(int z, const float* slice, int loadY0, int width, FieldAt& fieldAt)
  {
    using obscurance::Index;
    const int R = this->K.Radius;
    const int nx = this->Target[1] - this->Target[0] + 1;
    const int fieldCount = Fields::Count(R);
    obscurance::ParallelFor(this->Target[2], this->Target[3] + 1,
      [&](Index begin, Index end)
      {
        const float* rows[2 * MaxRadius + 1];
        float* out[3 * MaxRadius + 2];
        std::vector<float> scratch(2 * static_cast<std::size_t>(R) * (nx + 2 * R));
        for (Index y = begin; y < end; ++y)
        {
          for (int dy = -R; dy <= R; ++dy)
          {
            const int yy = Clamp(static_cast<int>(y) + dy, this->Whole[2], this->Whole[3]);
            rows[dy + R] = slice + static_cast<std::size_t>(yy - loadY0) * width;
          }
          const std::size_t offset = static_cast<std::size_t>(y - this->Target[2]) * nx;
          for (int f = 0; f < fieldCount; ++f)
          {
            out[f] = fieldAt(z, f) + offset;
          }
          if (R == 2)
          {
            SliceRow<2>(rows, nx, this->K, out, scratch.data());
          }
          else
          {
            SliceRow<1>(rows, nx, this->K, out, scratch.data());
          }
        }
      });
  }

  template <typename FieldAt>
  void Combine(int z, FieldAt& fieldAt, std::atomic<std::uint32_t>& maximum,
    std::atomic<obscurance::Index>& nonFinite)
  {
    using obscurance::Index;
    const int R = this->K.Radius;
    const int nx = this->Target[1] - this->Target[0] + 1;
    const int ny = this->Target[3] - this->Target[2] + 1;
    const float* rx[2 * MaxRadius + 1];
    const float* py[2 * MaxRadius + 1];
    const float* qz[2 * MaxRadius + 1];
    for (int dz = -R; dz <= R; ++dz)
    {
      const int zz = Clamp(z + dz, this->Whole[4], this->Whole[5]);
      const int c = std::abs(dz);
      rx[dz + R] = fieldAt(zz, Fields::Rx(c));
      py[dz + R] = fieldAt(zz, Fields::Py(R, c));
      qz[dz + R] = c > 0 ? fieldAt(zz, Fields::Qz(R, c)) : nullptr;
    }
    const float scale[3] = { static_cast<float>(this->K.Scale[0]),
      static_cast<float>(this->K.Scale[1]), static_cast<float>(this->K.Scale[2]) };
    const bool gradientSlice = this->Gradient && z >= this->Out[4] && z <= this->Out[5];
    float* saliency = this->Saliency + static_cast<std::size_t>(z - this->Target[4]) * nx * ny;
    const int outNx = this->Out[1] - this->Out[0] + 1;
    const int outNy = this->Out[3] - this->Out[2] + 1;

    obscurance::ParallelFor(this->Target[2], this->Target[3] + 1,
      [&](Index begin, Index end)
      {
        float localMaximum = 0.0f;
        Index localNonFinite = 0;
        std::vector<float> g;
        for (Index y = begin; y < end; ++y)
        {
          const std::size_t offset = static_cast<std::size_t>(y - this->Target[2]) * nx;
          const bool gradientRow = gradientSlice && y >= this->Out[2] && y <= this->Out[3];
          g.resize(gradientRow ? 3 * static_cast<std::size_t>(nx) : 0);
          float* row = saliency + offset;
          const std::uint32_t top = R == 2
            ? CombineRow<2>(rx, py, qz, offset, nx, scale, row, gradientRow ? g.data() : nullptr)
            : CombineRow<1>(rx, py, qz, offset, nx, scale, row, gradientRow ? g.data() : nullptr);
          float rowMaximum;
          std::memcpy(&rowMaximum, &top, sizeof(rowMaximum));
          if (top >= 0x7f800000u) // infinite or NaN voxels in the row
          {
            rowMaximum = 0.0f;
            for (int i = 0; i < nx; ++i)
            {
              if (!(row[i] <= std::numeric_limits<float>::max()))
              {
                ++localNonFinite;
                row[i] = 0.0f;
                if (gradientRow)
                {
                  g[3 * i] = g[3 * i + 1] = g[3 * i + 2] = 0.0f;
                }
              }
              rowMaximum = std::max(rowMaximum, row[i]);
            }
          }
          localMaximum = std::max(localMaximum, rowMaximum);
          if (gradientRow)
          {
            const std::size_t id = static_cast<std::size_t>(outNx) *
              ((y - this->Out[2]) + static_cast<std::size_t>(outNy) * (z - this->Out[4]));
            const float* first = g.data() + 3 * (this->Out[0] - this->Target[0]);
            std::copy(first, first + 3 * outNx, this->Gradient + 3 * id);
          }
        }
        std::uint32_t bits;
        std::memcpy(&bits, &localMaximum, sizeof(bits));
        std::uint32_t seen = maximum.load();
        while (bits > seen && !maximum.compare_exchange_weak(seen, bits))
        {
        }
        nonFinite += localNonFinite;
      });
  }
};
} // namespace

#endif
