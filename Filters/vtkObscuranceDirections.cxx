#include "vtkObscuranceDirections.h"

#include <glm/geometric.hpp>

#include <array>
#include <cmath>
#include <map>
#include <utility>

bool vtkObscuranceDirections::IsValidCount(int count)
{
  return LevelForCount(count) >= 0;
}

int vtkObscuranceDirections::LevelForCount(int count)
{
  int n = 12;
  for (int level = 0; level <= 4; ++level, n = 4 * (n - 2) + 2)
  {
    if (count == n)
    {
      return level;
    }
  }
  return -1;
}

std::vector<glm::dvec3> vtkObscuranceDirections::Generate(int count)
{
  const int levels = LevelForCount(count);
  if (levels < 0)
  {
    return {};
  }

  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<glm::dvec3> vertices = {
    { 0, 1, phi }, { 0, -1, phi }, { 0, 1, -phi }, { 0, -1, -phi },
    { 1, phi, 0 }, { -1, phi, 0 }, { 1, -phi, 0 }, { -1, -phi, 0 },
    { phi, 0, 1 }, { -phi, 0, 1 }, { phi, 0, -1 }, { -phi, 0, -1 } };
  for (auto& v : vertices)
  {
    v = glm::normalize(v);
  }

  // Faces: the 20 triangles are the vertex triples at mutual edge length 2 (unnormalised).
  std::vector<std::array<int, 3>> faces;
  const double edge = glm::distance(vertices[0], vertices[1]);
  auto isEdge = [&](int a, int b) {
    return std::abs(glm::distance(vertices[a], vertices[b]) - edge) < 1e-9;
  };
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
    auto midpoint = [&](int a, int b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto found = midpoints.find(key);
      if (found != midpoints.end())
      {
        return found->second;
      }
      vertices.push_back(glm::normalize(vertices[a] + vertices[b]));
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
  std::vector<glm::dvec3> paired;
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
      const double d = glm::distance(vertices[i], -vertices[j]);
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
