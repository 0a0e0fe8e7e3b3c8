// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "obscurance/Directions.h"

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>

namespace obscurance
{

bool IsValidDirectionCount(int count)
{
  return DirectionLevel(count) >= 0;
}

int DirectionLevel(int count)
{
  for (int level = 0; level < NumberOfDirectionCounts; ++level)
  {
    if (count == DirectionCounts[level])
    {
      return level;
    }
  }
  return -1;
}

const char* DirectionCountsText()
{
  static const std::string text = []
  {
    std::string joined;
    for (int i = 0; i < NumberOfDirectionCounts; ++i)
    {
      if (i > 0)
      {
        joined += i + 1 < NumberOfDirectionCounts ? ", " : " or ";
      }
      joined += std::to_string(DirectionCounts[i]);
    }
    return joined;
  }();
  return text.c_str();
}

std::vector<Vector3> GenerateDirections(int count)
{
  const int levels = DirectionLevel(count);
  if (levels < 0)
  {
    return {};
  }

  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vector3> vertices = { { 0, 1, phi }, { 0, -1, phi }, { 0, 1, -phi }, { 0, -1, -phi },
    { 1, phi, 0 }, { -1, phi, 0 }, { 1, -phi, 0 }, { -1, -phi, 0 }, { phi, 0, 1 }, { -phi, 0, 1 },
    { phi, 0, -1 }, { -phi, 0, -1 } };
  for (auto& v : vertices)
  {
    v = Normalize(v);
  }

  // Faces: the 20 triangles are the vertex triples at mutual edge length 2 (unnormalised).
  std::vector<std::array<int, 3>> faces;
  const double edge = Distance(vertices[0], vertices[1]);
  auto isEdge = [&](int a, int b)
  { return std::abs(Distance(vertices[a], vertices[b]) - edge) < 1e-9; };
  for (int a = 0; a < 12; ++a)
  {
    for (int b = a + 1; b < 12; ++b)
    {
      for (int c = b + 1; c < 12; ++c)
      {
        if (isEdge(a, b) && isEdge(b, c) && isEdge(a, c))
        {
          faces.push_back({ a, b, c });
        }
      }
    }
  }

  for (int level = 0; level < levels; ++level)
  {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b)
    {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto found = midpoints.find(key);
      if (found != midpoints.end())
      {
        return found->second;
      }
      vertices.push_back(Normalize(vertices[a] + vertices[b]));
      const int index = static_cast<int>(vertices.size()) - 1;
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<std::array<int, 3>> refined;
    refined.reserve(faces.size() * 4);
    for (const auto& f : faces)
    {
      const int ab = midpoint(f[0], f[1]);
      const int bc = midpoint(f[1], f[2]);
      const int ca = midpoint(f[2], f[0]);
      refined.push_back({ f[0], ab, ca });
      refined.push_back({ f[1], bc, ab });
      refined.push_back({ f[2], ca, bc });
      refined.push_back({ ab, bc, ca });
    }
    faces.swap(refined);
  }

  // Order in antipodal pairs.  The subdivision is centrally symmetric, so every vertex has
  // its exact opposite (up to rounding) in the set.
  std::vector<Vector3> paired;
  paired.reserve(vertices.size());
  std::vector<bool> used(vertices.size(), false);
  for (std::size_t i = 0; i < vertices.size(); ++i)
  {
    if (used[i])
    {
      continue;
    }
    std::size_t opposite = i;
    double best = 1e300;
    for (std::size_t j = 0; j < vertices.size(); ++j)
    {
      const double d = Distance(vertices[i], -vertices[j]);
      if (!used[j] && j != i && d < best)
      {
        best = d;
        opposite = j;
      }
    }
    used[i] = used[opposite] = true;
    paired.push_back(vertices[i]);
    paired.push_back(-vertices[i]); // exact negation, so the pair shares its lines exactly
  }
  return paired;
}
} // namespace obscurance
