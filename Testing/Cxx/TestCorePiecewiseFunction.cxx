// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The core's own arithmetic against the libraries it replaces: obscurance::PiecewiseFunction
// against vtkPiecewiseFunction::GetValue, and obscurance::Vector3 against GLM, bit for bit.
#include "obscurance/PiecewiseFunction.h"
#include "obscurance/Vector3.h"

#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace
{
bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

/// A random function given to both: nodes anywhere in [-100, 100], some at the same x as
/// another (AllowDuplicateScalars), midpoints and sharpnesses at and between the limits.
void RandomFunction(std::mt19937& random, vtkPiecewiseFunction* vtk,
  obscurance::PiecewiseFunction& core, bool duplicates, bool logScale)
{
  std::uniform_real_distribution<double> x(logScale ? 0.01 : -100.0, 100.0), unit(0.0, 1.0);
  std::uniform_int_distribution<int> count(0, 8), choice(0, 5);
  vtk->RemoveAllPoints();
  vtk->SetAllowDuplicateScalars(duplicates);
  vtk->SetClamping(choice(random) % 2);
  vtk->SetUseLogScale(logScale);
  const int n = count(random);
  double last = 1.0;
  for (int i = 0; i < n; ++i)
  {
    const double at = duplicates && i > 0 && choice(random) == 0 ? last : x(random);
    const double limits[] = { 0.0, 1.0, 0.005, 0.995, 0.5 };
    const double midpoint = choice(random) == 0 ? limits[choice(random) % 5] : unit(random);
    const double sharpness = choice(random) == 0 ? limits[choice(random) % 5] : unit(random);
    vtk->AddPoint(at, unit(random), midpoint, sharpness);
    last = at;
  }
  std::vector<obscurance::PiecewiseFunction::Node> nodes;
  for (int i = 0; i < vtk->GetSize(); ++i)
  {
    double node[4];
    vtk->GetNodeValue(i, node);
    nodes.push_back({ node[0], node[1], node[2], node[3] });
  }
  core.SetNodes(nodes);
  core.Clamping = vtk->GetClamping() != 0;
  core.UseLogScale = logScale;
}
} // namespace

TEST_CASE("core piecewise function: the same values as vtkPiecewiseFunction, bit for bit")
{
  std::mt19937 random(20261225);
  std::uniform_real_distribution<double> x(-120.0, 120.0), positive(0.001, 120.0);
  vtkNew<vtkPiecewiseFunction> vtk;
  obscurance::PiecewiseFunction core;
  int compared = 0;
  for (int function = 0; function < 400; ++function)
  {
    const bool duplicates = function % 3 == 0;
    const bool logScale = function % 5 == 0;
    RandomFunction(random, vtk, core, duplicates, logScale);
    REQUIRE(core.Check().empty());
    std::vector<double> at;
    for (int i = 0; i < 200; ++i)
    {
      at.push_back(logScale ? positive(random) : x(random));
    }
    for (int i = 0; i < vtk->GetSize(); ++i) // the nodes themselves, and just beside them
    {
      double node[4];
      vtk->GetNodeValue(i, node);
      at.push_back(node[0]);
      at.push_back(std::nextafter(node[0], -1e300));
      at.push_back(std::nextafter(node[0], 1e300));
    }
    if (!logScale)
    {
      at.push_back(std::numeric_limits<double>::quiet_NaN());
      at.push_back(std::numeric_limits<double>::infinity());
      at.push_back(-std::numeric_limits<double>::infinity());
      at.push_back(1e308); // 0.5 * (x + x) overflows, in VTK too
    }
    for (double value : at)
    {
      const double expected = vtk->GetValue(value);
      const double got = core.GetValue(value);
      INFO("function " << function << " at " << value << ": VTK " << expected << ", core " << got);
      CHECK((SameBits(expected, got) || (std::isnan(expected) && std::isnan(got))));
      ++compared;
    }
  }
  CHECK(compared > 80000);
}

TEST_CASE("core piecewise function: AddPoint keeps the nodes sorted, refuses bad nodes")
{
  obscurance::PiecewiseFunction f;
  CHECK(f.AddPoint(10, 1));
  CHECK(f.AddPoint(0, 0));
  CHECK(f.AddPoint(10, 0.5)); // replaces
  REQUIRE(f.GetSize() == 2);
  CHECK(f.GetNodes()[0].X == 0);
  CHECK(f.GetNodes()[1].Y == 0.5);
  CHECK_FALSE(f.AddPoint(5, 1, 1.5, 0));
  CHECK_FALSE(f.AddPoint(5, 1, 0.5, -0.1));
  CHECK_FALSE(f.AddPoint(std::numeric_limits<double>::quiet_NaN(), 1));
  CHECK(f.GetSize() == 2);
  CHECK(f.GetValue(5) == 0.25);
  f.SetNodes({ { 1, 0, 0.5, 0 }, { 0, 1, 0.5, 0 } });
  CHECK(f.Check() == "the nodes are not sorted by x");
  f.SetNodes({ { 0, std::numeric_limits<double>::infinity(), 0.5, 0 } });
  CHECK(f.Check() == "node 0 is not finite");
}

TEST_CASE("core vectors: the same bits as GLM's normalize, distance and division")
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> value(-10.0, 10.0), spacing(0.01, 5.0);
  for (int i = 0; i < 20000; ++i)
  {
    const obscurance::Vector3 a(value(random), value(random), value(random));
    const obscurance::Vector3 b(value(random), value(random), value(random));
    const obscurance::Vector3 s(spacing(random), spacing(random), spacing(random));
    const glm::dvec3 ga(a.x, a.y, a.z), gb(b.x, b.y, b.z), gs(s.x, s.y, s.z);
    const obscurance::Vector3 n = obscurance::Normalize(a + b);
    const glm::dvec3 gn = glm::normalize(ga + gb);
    const obscurance::Vector3 d = a / s;
    const glm::dvec3 gd = ga / gs;
    for (int c = 0; c < 3; ++c)
    {
      CHECK(SameBits(n[c], gn[c]));
      CHECK(SameBits(d[c], gd[c]));
      CHECK(SameBits((-a)[c], (-ga)[c]));
    }
    CHECK(SameBits(obscurance::Distance(a, b), glm::distance(ga, gb)));
  }
}
