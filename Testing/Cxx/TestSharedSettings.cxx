// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The shared settings that vtkImageObscurance gives the programs and the Python wrapping,
// against their definitions: 10 * 4^k + 2 directions, the four rho functions under every
// spelling a front end uses, the automatic dmax, the filters' defaults.
#include "vtkImageObscurance.h"
#include "vtkImageObscurancePreview.h"
#include "vtkImageSaliency.h"
#include "vtkNew.h"
#include "vtkObscuranceVolumeShading.h"
#include "vtkSparseImageObscurance.h"
#include "vtkViewpointSaliency.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

TEST_CASE("shared settings: the valid direction counts are 10 * 4^k + 2 for k = 0..4")
{
  std::vector<int> expected;
  for (int k = 0, power = 1; k <= 4; ++k, power *= 4)
  {
    expected.push_back(10 * power + 2);
  }
  std::vector<int> listed;
  for (int i = 0; i < vtkImageObscurance::GetNumberOfValidDirectionCounts(); ++i)
  {
    listed.push_back(vtkImageObscurance::GetValidDirectionCount(i));
  }
  CHECK(listed == expected);
  CHECK(vtkImageObscurance::GetValidDirectionCount(-1) == 0);
  CHECK(vtkImageObscurance::GetValidDirectionCount(5) == 0);
  for (int count = -3; count <= 3000; ++count)
  {
    const bool valid = std::find(expected.begin(), expected.end(), count) != expected.end();
    CHECK(vtkImageObscurance::IsValidNumberOfDirections(count) == valid);
  }
  CHECK(std::string(vtkImageObscurance::GetValidDirectionCountsAsString()) ==
    "12, 42, 162, 642 or 2562");
}

TEST_CASE("shared settings: every front end's spelling of rho names one function")
{
  struct Spelling
  {
    const char* Text;
    int Function;
  };
  const Spelling spellings[] = {
    // The enum's names (C++, Python, the pip package), any case.
    { "AllOrNothing", vtkImageObscurance::AllOrNothing },
    { "Linear", vtkImageObscurance::Linear },
    { "Exponential", vtkImageObscurance::Exponential },
    { "SquareRoot", vtkImageObscurance::SquareRoot },
    { "squareroot", vtkImageObscurance::SquareRoot },
    // The command line's (--rho) and the viewer's.
    { "all-or-nothing", vtkImageObscurance::AllOrNothing },
    { "linear", vtkImageObscurance::Linear },
    { "exponential", vtkImageObscurance::Exponential },
    { "sqrt", vtkImageObscurance::SquareRoot },
    { "square root", vtkImageObscurance::SquareRoot },
    // ParaView's labels.
    { "All Or Nothing", vtkImageObscurance::AllOrNothing },
    { "Square Root", vtkImageObscurance::SquareRoot },
  };
  for (const Spelling& s : spellings)
  {
    INFO(s.Text);
    CHECK(vtkImageObscurance::GetDistanceFunctionFromName(s.Text) == s.Function);
  }
  for (const char* other : { "", "cubic", "sqr", "square", "root", "SquareRoots", "-", "all" })
  {
    INFO(other);
    CHECK(vtkImageObscurance::GetDistanceFunctionFromName(other) == -1);
  }
  CHECK(vtkImageObscurance::GetDistanceFunctionFromName(nullptr) == -1);
  // Each name parses back to its function.
  for (int f = vtkImageObscurance::AllOrNothing; f <= vtkImageObscurance::SquareRoot; ++f)
  {
    CHECK(vtkImageObscurance::GetDistanceFunctionFromName(
            vtkImageObscurance::GetDistanceFunctionName(f)) == f);
    CHECK(vtkImageObscurance::GetDistanceFunctionFromName(
            vtkImageObscurance::GetDistanceFunctionOptionName(f)) == f);
  }
  CHECK(std::string(vtkImageObscurance::GetDistanceFunctionOptionNamesAsString()) ==
    "all-or-nothing, linear, exponential or sqrt");
}

TEST_CASE("shared settings: the automatic dmax is 64 times the smallest spacing's magnitude")
{
  const double spacings[][3] = { { 1, 1, 1 }, { 0.5, 2, 3 }, { 2, -0.25, 1 }, { -3, -2, -4 } };
  const double expected[] = { 64, 32, 16, 128 };
  for (int i = 0; i < 4; ++i)
  {
    CHECK(vtkImageObscurance::ComputeAutomaticMaxDistance(spacings[i]) == expected[i]);
  }
}

TEST_CASE("shared settings: the filters start from the library's defaults")
{
  vtkNew<vtkImageObscurance> dense;
  vtkNew<vtkSparseImageObscurance> sparse;
  vtkNew<vtkImageObscurancePreview> preview;
  CHECK(vtkImageObscurance::GetDefaultNumberOfDirections() == 42);
  CHECK(dense->GetNumberOfDirections() == vtkImageObscurance::GetDefaultNumberOfDirections());
  CHECK(sparse->GetNumberOfDirections() == vtkImageObscurance::GetDefaultNumberOfDirections());
  CHECK(preview->GetNumberOfDirections() == 12);
  for (int f :
    { dense->GetDistanceFunction(), sparse->GetDistanceFunction(), preview->GetDistanceFunction() })
  {
    CHECK(f == vtkImageObscurance::SquareRoot);
  }
  const double unit[3] = { 1, 1, 1 };
  CHECK(dense->GetMaxDistance() == vtkImageObscurance::ComputeAutomaticMaxDistance(unit));
  CHECK(sparse->GetMaxDistance() == vtkImageObscurance::ComputeAutomaticMaxDistance(unit));
  CHECK(preview->GetMaxDistance() == vtkImageObscurance::ComputeAutomaticMaxDistance(unit));
  CHECK(preview->GetShrinkFactor() == 2);
  CHECK(std::string(vtkImageObscurance::GetObscuranceArrayName()) == "Obscurance");
  CHECK(std::string(vtkImageObscurance::GetSpectralObscuranceArrayName()) == "SpectralObscurance");
  CHECK(std::string(vtkImageSaliency::GetSaliencyArrayName()) == "Saliency");
  vtkNew<vtkViewpointSaliency> views;
  CHECK(vtkViewpointSaliency::GetDefaultNumberOfViewpoints() == 162);
  CHECK(views->GetNumberOfViewpoints() == vtkViewpointSaliency::GetDefaultNumberOfViewpoints());
  // The shading reads what the filters write.
  vtkNew<vtkObscuranceVolumeShading> shading;
  CHECK(
    std::string(shading->GetObscuranceArrayName()) == vtkImageObscurance::GetObscuranceArrayName());
  CHECK(std::string(shading->GetSpectralObscuranceArrayName()) ==
    vtkImageObscurance::GetSpectralObscuranceArrayName());
  CHECK(std::string(shading->GetSaliencyArrayName()) == vtkImageSaliency::GetSaliencyArrayName());
}
