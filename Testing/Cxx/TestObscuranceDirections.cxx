// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The icosphere directions of the filter against the reference's independent construction.
#include "ObscuranceReference.h"
#include "vtkDoubleArray.h"
#include "vtkImageObscurance.h"
#include "vtkNew.h"

#include <catch2/catch.hpp>

#include <cmath>

TEST_CASE("icosphere directions: counts, unit length, antipodal pairs, same set as reference")
{
  for (int count : { 12, 42, 162, 642, 2562 })
  {
    vtkNew<vtkDoubleArray> directions;
    REQUIRE(vtkImageObscurance::GetDirections(count, directions));
    REQUIRE(directions->GetNumberOfTuples() == count);
    const auto reference = ObscuranceReference::Directions(count);
    REQUIRE(static_cast<int>(reference.size()) == count);
    for (vtkIdType i = 0; i < count; ++i)
    {
      double u[3];
      directions->GetTuple(i, u);
      CHECK(std::abs(std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) - 1.0) < 1e-12);
      if (i % 2 == 1)
      {
        double w[3];
        directions->GetTuple(i - 1, w);
        CHECK((u[0] == -w[0] && u[1] == -w[1] && u[2] == -w[2]));
      }
      // Each direction is one of the reference's.
      double best = 1e9;
      for (const auto& r : reference)
      {
        best = std::min(best, std::hypot(u[0] - r[0], u[1] - r[1], u[2] - r[2]));
      }
      CHECK(best < 1e-12);
    }
  }
}

TEST_CASE("icosphere directions: the 12 base vertices are the icosahedron's")
{
  vtkNew<vtkDoubleArray> directions;
  REQUIRE(vtkImageObscurance::GetDirections(12, directions));
  const double phi = (1 + std::sqrt(5.0)) / 2;
  const double n = std::sqrt(1 + phi * phi);
  for (vtkIdType i = 0; i < 12; ++i)
  {
    double u[3];
    directions->GetTuple(i, u);
    int zeros = 0, ones = 0, phis = 0;
    for (double c : u)
    {
      zeros += std::abs(c) < 1e-12;
      ones += std::abs(std::abs(c) - 1 / n) < 1e-12;
      phis += std::abs(std::abs(c) - phi / n) < 1e-12;
    }
    CHECK((zeros == 1 && ones == 1 && phis == 1));
  }
}

TEST_CASE("icosphere directions: invalid counts are refused")
{
  vtkNew<vtkDoubleArray> directions;
  for (int count : { -1, 0, 1, 11, 13, 100, 163, 10242 })
  {
    CHECK_FALSE(vtkImageObscurance::GetDirections(count, directions));
    CHECK(directions->GetNumberOfTuples() == 0);
  }
}
