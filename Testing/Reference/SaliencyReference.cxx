// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SaliencyReference.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace SaliencyReference
{
namespace
{
int Clamp(int value, int lo, int hi)
{
  return std::min(hi, std::max(lo, value));
}

std::size_t Index(const int extent[6], int x, int y, int z)
{
  const std::size_t nx = extent[1] - extent[0] + 1;
  const std::size_t ny = extent[3] - extent[2] + 1;
  return (x - extent[0]) + nx * ((y - extent[2]) + ny * (z - extent[4]));
}

bool Inside(const int extent[6], const int q[3])
{
  for (int j = 0; j < 3; ++j)
  {
    if (q[j] < extent[2 * j] || q[j] > extent[2 * j + 1])
    {
      return false;
    }
  }
  return true;
}
}

double Weight(int function, double distance)
{
  switch (function)
  {
    case 0:
      return distance;
    case 1:
      return 1.0 / distance;
    default:
      return 1.0;
  }
}

std::array<double, 3> Normalization(int radius, int function, const std::array<double, 3>& spacing)
{
  std::array<double, 3> m = { { 0, 0, 0 } };
  for (int dz = -radius; dz <= radius; ++dz)
    for (int dy = -radius; dy <= radius; ++dy)
      for (int dx = -radius; dx <= radius; ++dx)
      {
        if (dx == 0 && dy == 0 && dz == 0)
        {
          continue;
        }
        const double r[3] = { dx * spacing[0], dy * spacing[1], dz * spacing[2] };
        const double w = Weight(function, std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]));
        for (int j = 0; j < 3; ++j)
        {
          m[j] += w * r[j] * r[j];
        }
      }
  return m;
}

Result Saliency(const std::vector<double>& obscurance, const int extent[6],
  const std::array<double, 3>& spacing, const Parameters& p)
{
  Result result;
  const std::array<double, 3> m = Normalization(p.Radius, p.Weight, spacing);
  for (int z = extent[4]; z <= extent[5]; ++z)
    for (int y = extent[2]; y <= extent[3]; ++y)
      for (int x = extent[0]; x <= extent[1]; ++x)
      {
        std::array<double, 3> g = { { 0, 0, 0 } };
        for (int dz = -p.Radius; dz <= p.Radius; ++dz)
          for (int dy = -p.Radius; dy <= p.Radius; ++dy)
            for (int dx = -p.Radius; dx <= p.Radius; ++dx)
            {
              if (dx == 0 && dy == 0 && dz == 0)
              {
                continue; // r = 0: no contribution
              }
              const double r[3] = { dx * spacing[0], dy * spacing[1], dz * spacing[2] };
              const double w = Weight(p.Weight, std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]));
              const double o = obscurance[Index(extent, Clamp(x + dx, extent[0], extent[1]),
                Clamp(y + dy, extent[2], extent[3]), Clamp(z + dz, extent[4], extent[5]))];
              for (int j = 0; j < 3; ++j)
              {
                g[j] += w * o * r[j];
              }
            }
        if (p.Normalize)
        {
          for (int j = 0; j < 3; ++j)
          {
            g[j] /= m[j];
          }
        }
        const double s = 2.0 * std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
        result.Gradient.push_back(g);
        result.Saliency.push_back(s);
        result.Maximum = std::max(result.Maximum, s);
      }
  if (p.Scale)
  {
    for (double& s : result.Saliency)
    {
      s = result.Maximum > 0.0 ? s / result.Maximum : 0.0;
    }
  }
  return result;
}

View Viewpoint(const std::vector<double>& alpha, const std::vector<double>& saliency,
  const int extent[6], const std::array<double, 3>& spacing, const std::array<double, 3>& u,
  double areaThreshold)
{
  // The line definition of vtkImageObscurance, re-derived here.
  double v[3];
  for (int j = 0; j < 3; ++j)
  {
    v[j] = u[j] / spacing[j];
  }
  int major = 0;
  for (int j = 1; j < 3; ++j)
  {
    if (std::abs(v[j]) > std::abs(v[major]))
    {
      major = j;
    }
  }
  const int step = v[major] > 0 ? 1 : -1;
  double slope[3];
  for (int j = 0; j < 3; ++j)
  {
    slope[j] = v[j] / v[major];
  }
  auto offset = [&](int j, int t)
  { return j == major ? t : static_cast<int>(std::floor(t * slope[j] + 0.5)); };

  View view;
  std::map<std::pair<int, int>, double> rays; // key -> prod(1 - alpha) over the line
  for (int z = extent[4]; z <= extent[5]; ++z)
    for (int y = extent[2]; y <= extent[3]; ++y)
      for (int x = extent[0]; x <= extent[1]; ++x)
      {
        const int p[3] = { x, y, z };
        int key[3];
        for (int j = 0; j < 3; ++j)
        {
          key[j] = j == major ? 0 : p[j] - offset(j, p[major]);
        }
        // Walk towards the viewer until the line leaves the extent along the major axis.
        double transmittance = 1.0;
        for (int k = 1;; ++k)
        {
          int q[3];
          q[major] = p[major] + step * k;
          if (q[major] < extent[2 * major] || q[major] > extent[2 * major + 1])
          {
            break;
          }
          for (int j = 0; j < 3; ++j)
          {
            if (j != major)
            {
              q[j] = key[j] + offset(j, q[major]);
            }
          }
          if (Inside(extent, q))
          {
            transmittance *= 1.0 - alpha[Index(extent, q[0], q[1], q[2])];
          }
        }
        const std::size_t id = Index(extent, x, y, z);
        view.VoxelSaliency += saliency[id] * alpha[id] * transmittance;
        const int a = major == 0 ? 1 : 0;
        const int b = major == 2 ? 1 : 2;
        auto found = rays.emplace(std::make_pair(key[a], key[b]), 1.0).first;
        found->second *= 1.0 - alpha[id];
      }
  int covered = 0;
  for (const auto& ray : rays)
  {
    covered += (1.0 - ray.second > areaThreshold) ? 1 : 0;
  }
  double pixel = std::abs(u[major]);
  for (int j = 0; j < 3; ++j)
  {
    if (j != major)
    {
      pixel *= spacing[j];
    }
  }
  view.PixelArea = pixel;
  view.Saliency = view.VoxelSaliency * pixel;
  view.ProjectedArea = covered * pixel;
  return view;
}
}
