// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ObscuranceReference.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <tuple>

namespace ObscuranceReference
{
namespace
{
using Vec = std::array<double, 3>;

Vec Normalised(const Vec& v)
{
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return { { v[0] / n, v[1] / n, v[2] / n } };
}

double Dot(const Vec& a, const Vec& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double Rho(int function, double d, double dmax)
{
  switch (function)
  {
    case 0:
      return 0.0;
    case 1:
      return d / dmax;
    case 2:
      return 1.0 - std::exp(-d / dmax);
    default:
      return std::sqrt(d / dmax);
  }
}

template <typename T>
void Run(vtkImageData* input, const T* scalars, int components, const Parameters& p, Result& r)
{
  const int* ext = input->GetExtent();
  const double* sp = input->GetSpacing();
  const int dims[3] = { ext[1] - ext[0] + 1, ext[3] - ext[2] + 1, ext[5] - ext[4] + 1 };
  const vtkIdType n = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];

  // Density per voxel, kept in the compared type.
  std::vector<T> intensity;
  std::vector<float> opacity;
  if (p.OpacityMode)
  {
    opacity.resize(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      const double value = static_cast<double>(scalars[i * components + p.Component]);
      opacity[i] = std::isnan(value) ? std::numeric_limits<float>::quiet_NaN()
                                     : static_cast<float>(p.Opacity->GetValue(value));
    }
  }
  else
  {
    intensity.resize(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      intensity[i] = scalars[i * components + p.Component];
    }
  }
  auto greater = [&](vtkIdType q, vtkIdType i)
  { return p.OpacityMode ? opacity[q] > opacity[i] : intensity[q] > intensity[i]; };
  auto linear = [&](const int g[3])
  {
    return (g[0] - ext[0]) +
      static_cast<vtkIdType>(dims[0]) *
      ((g[1] - ext[2]) + static_cast<vtkIdType>(dims[1]) * (g[2] - ext[4]));
  };

  int oext[6];
  for (int j = 0; j < 6; ++j)
  {
    oext[j] = p.UseOutputExtent ? p.OutputExtent[j] : ext[j];
  }
  const int odims[3] = { oext[1] - oext[0] + 1, oext[3] - oext[2] + 1, oext[5] - oext[4] + 1 };
  const vtkIdType on = static_cast<vtkIdType>(odims[0]) * odims[1] * odims[2];
  const auto directions = Directions(p.NumberOfDirections);
  const double nd = static_cast<double>(directions.size());
  r.Obscurance.assign(on, 0.0);
  if (p.Colour)
  {
    r.SpectralObscurance.assign(3 * on, 0.0);
  }

  vtkSMPTools::For(0, on,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType oi = begin; oi < end; ++oi)
      {
        const int i[3] = { oext[0] + static_cast<int>(oi % odims[0]),
          oext[2] + static_cast<int>((oi / odims[0]) % odims[1]),
          oext[4] + static_cast<int>(oi / (static_cast<vtkIdType>(odims[0]) * odims[1])) };
        const vtkIdType self = linear(i);
        double sum = 0.0;
        double colour[3] = { 0, 0, 0 };
        for (const Vec& u : directions)
        {
          const double v[3] = { u[0] / sp[0], u[1] / sp[1], u[2] / sp[2] };
          int m = 0;
          for (int j = 1; j < 3; ++j)
          {
            if (std::abs(v[j]) > std::abs(v[m]))
            {
              m = j;
            }
          }
          const int sigma = v[m] > 0 ? 1 : -1;
          double slope[3];
          int key[3];
          for (int j = 0; j < 3; ++j)
          {
            slope[j] = v[j] / v[m];
            key[j] = i[j] - static_cast<int>(std::floor(i[m] * slope[j] + 0.5));
          }
          double contribution = 1.0;
          const double* occluderColour = nullptr;
          double rgb[3];
          for (int k = 1;; ++k)
          {
            int q[3];
            q[m] = i[m] + sigma * k;
            bool inside = true;
            for (int j = 0; j < 3; ++j)
            {
              if (j != m)
              {
                q[j] = key[j] + static_cast<int>(std::floor(q[m] * slope[j] + 0.5));
              }
              inside = inside && q[j] >= ext[2 * j] && q[j] <= ext[2 * j + 1];
            }
            if (!inside)
            {
              break;
            }
            const vtkIdType qi = linear(q);
            if (greater(qi, self))
            {
              double d2 = 0.0;
              for (int j = 0; j < 3; ++j)
              {
                const double dj = sp[j] * (q[j] - i[j]);
                d2 += dj * dj;
              }
              const double d = std::sqrt(d2);
              if (d <= p.MaxDistance)
              {
                contribution = Rho(p.DistanceFunction, d, p.MaxDistance);
                if (p.Colour)
                {
                  p.Colour->GetColor(
                    static_cast<double>(scalars[qi * components + p.Component]), rgb);
                  occluderColour = rgb;
                }
              }
              break;
            }
          }
          sum += contribution;
          if (p.Colour)
          {
            for (int c = 0; c < 3; ++c)
            {
              colour[c] += occluderColour ? contribution * occluderColour[c] : p.Ambient[c];
            }
          }
        }
        r.Obscurance[oi] = sum / nd;
        if (p.Colour)
        {
          for (int c = 0; c < 3; ++c)
          {
            r.SpectralObscurance[3 * oi + c] = colour[c] / nd;
          }
        }
      }
    });
}
} // namespace

std::vector<Vec> Directions(int count)
{
  int levels = -1;
  for (int k = 0, n = 12; k <= 4; ++k, n = 4 * n - 6)
  {
    if (n == count)
    {
      levels = k;
    }
  }
  if (levels < 0)
  {
    throw std::invalid_argument("not an icosphere count");
  }
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec> vertices;
  for (int s1 : { -1, 1 })
  {
    for (int s2 : { -1, 1 })
    {
      vertices.push_back(Normalised({ { 0.0, 1.0 * s1, phi * s2 } }));
      vertices.push_back(Normalised({ { 1.0 * s1, phi * s2, 0.0 } }));
      vertices.push_back(Normalised({ { phi * s2, 0.0, 1.0 * s1 } }));
    }
  }
  // Neighbours on the icosahedron have the largest dot product below 1.
  double neighbour = -2.0;
  for (std::size_t j = 1; j < vertices.size(); ++j)
  {
    neighbour = std::max(neighbour, Dot(vertices[0], vertices[j]));
  }
  std::vector<std::array<Vec, 3>> faces;
  for (std::size_t a = 0; a < 12; ++a)
    for (std::size_t b = a + 1; b < 12; ++b)
      for (std::size_t c = b + 1; c < 12; ++c)
        if (std::abs(Dot(vertices[a], vertices[b]) - neighbour) < 1e-9 &&
          std::abs(Dot(vertices[b], vertices[c]) - neighbour) < 1e-9 &&
          std::abs(Dot(vertices[a], vertices[c]) - neighbour) < 1e-9)
          faces.push_back({ { vertices[a], vertices[b], vertices[c] } });
  auto mid = [](const Vec& x, const Vec& y) {
    return Normalised({ { x[0] + y[0], x[1] + y[1], x[2] + y[2] } });
  };
  for (int level = 0; level < levels; ++level)
  {
    std::vector<std::array<Vec, 3>> next;
    for (const auto& f : faces)
    {
      const Vec ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      next.push_back({ { f[0], ab, ca } });
      next.push_back({ { f[1], bc, ab } });
      next.push_back({ { f[2], ca, bc } });
      next.push_back({ { ab, bc, ca } });
    }
    faces.swap(next);
  }
  // Unique vertices of the refined faces (rounded coordinates as the identity).
  std::map<std::tuple<long long, long long, long long>, Vec> unique;
  for (const auto& f : faces)
    for (const Vec& v : f)
      unique.emplace(std::make_tuple(std::llround(v[0] * 1e9), std::llround(v[1] * 1e9),
                       std::llround(v[2] * 1e9)),
        v);
  std::vector<Vec> result;
  for (const auto& entry : unique)
    result.push_back(entry.second);
  return result;
}

Result Compute(vtkImageData* input, const Parameters& parameters)
{
  vtkDataArray* scalars = input->GetPointData()->GetScalars();
  if (!scalars)
  {
    throw std::invalid_argument("input has no point scalars");
  }
  Result result;
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(Run(input, static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
      scalars->GetNumberOfComponents(), parameters, result));
    default:
      throw std::invalid_argument("unsupported scalar type");
  }
  return result;
}

LineOccluders NearestOccluders(const std::vector<double>& density)
{
  const int n = static_cast<int>(density.size());
  LineOccluders result;
  result.Behind.assign(density.size(), -1);
  result.Ahead.assign(density.size(), -1);
  for (int k = 0; k < n; ++k)
  {
    if (std::isnan(density[k]))
    {
      continue;
    }
    for (int q = k - 1; q >= 0 && result.Behind[k] < 0; --q)
    {
      if (density[q] > density[k]) // false for NaN
      {
        result.Behind[k] = q;
      }
    }
    for (int q = k + 1; q < n && result.Ahead[k] < 0; ++q)
    {
      if (density[q] > density[k])
      {
        result.Ahead[k] = q;
      }
    }
  }
  return result;
}
}
