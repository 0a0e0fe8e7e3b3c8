// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Numerical stability of vtkImageSaliency (docs/robustness.md): constant and nearly constant
// fields (variations down to 1e-30), tiny and huge spacings, values at the float limits.
#include "ObscuranceTestUtilities.h"
#include "SaliencyReference.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageSaliency.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <random>
#include <vector>

using ObscuranceTest::MakeImage;

namespace
{
std::vector<double> Values(vtkImageData* image)
{
  vtkDataArray* a = image->GetPointData()->GetScalars();
  std::vector<double> v(a->GetNumberOfTuples());
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    v[i] = a->GetTuple1(i);
  }
  return v;
}

/// A float "Obscurance" field base + amplitude * uniform(-1, 1), seeded.
vtkSmartPointer<vtkImageData> Field(const int extent[6], double base, double amplitude,
  unsigned seed, const double spacing[3] = nullptr)
{
  auto engine = std::make_shared<std::mt19937>(seed);
  auto image = MakeImage(
    extent, VTK_FLOAT,
    [=](int, int, int, int)
    { return base + amplitude * std::uniform_real_distribution<double>(-1.0, 1.0)(*engine); },
    1, spacing);
  image->GetPointData()->GetScalars()->SetName("Obscurance");
  return image;
}

/**
 * Runs the filter (scaled to [0, 1] or not), checks finiteness and range, and compares with
 * the reference relative to the reference's maximum.  Returns the filter's maximum.
 */
double Check(vtkImageData* image, bool scale, int weight = vtkImageSaliency::Distance)
{
  vtkNew<vtkImageSaliency> filter;
  ObscuranceTest::EventCounter events(filter);
  filter->SetInputData(image);
  filter->SetScaleToUnitRange(scale);
  filter->SetWeightFunction(weight);
  filter->Update();
  INFO("scale " << scale << ", weight " << weight << ", error '" << events.LastError << "'");
  REQUIRE(events.Errors == 0);
  CHECK(events.Warnings == 0); // finite input: no non-finite voxel
  vtkDataArray* s = filter->GetOutput()->GetPointData()->GetArray("Saliency");
  REQUIRE(s);
  SaliencyReference::Parameters p;
  p.Weight = weight;
  p.Scale = scale;
  const double* sp = image->GetSpacing();
  const auto reference =
    SaliencyReference::Saliency(Values(image), image->GetExtent(), { { sp[0], sp[1], sp[2] } }, p);
  const double unit = scale || reference.Maximum == 0.0 ? 1.0 : reference.Maximum;
  double worst = 0.0;
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
  {
    const double v = s->GetTuple1(i);
    REQUIRE(std::isfinite(v));
    REQUIRE(v >= 0.0);
    if (scale)
    {
      REQUIRE(v <= 1.0);
    }
    worst = std::max(worst, std::abs(v - reference.Saliency[i]) / unit);
  }
  INFO("reference maximum " << reference.Maximum << ", filter maximum "
                            << filter->GetSaliencyMaximum());
  CHECK(worst <= 1e-4);
  if (reference.Maximum == 0.0)
  {
    CHECK(filter->GetSaliencyMaximum() == 0.0);
  }
  else
  {
    CHECK(std::abs(filter->GetSaliencyMaximum() - reference.Maximum) <= 1e-4 * reference.Maximum);
  }
  return filter->GetSaliencyMaximum();
}
}

TEST_CASE("saliency of constant fields is exactly 0", "[stability][saliency][valgrind]")
{
  // The double-precision reference is not exactly 0 here (rounding, ~1e-16 of the value):
  // the filter is, because its value offset makes the loaded field exactly 0.
  const int extent[6] = { 0, 9, 0, 8, 0, 7 };
  for (double value : { 0.0, 1.0, 0.3, 1e-30, -1e30, double(FLT_MAX), double(-FLT_MAX),
         double(std::numeric_limits<float>::denorm_min()) })
    for (bool scale : { true, false })
    {
      INFO("value " << value << ", scale " << scale);
      auto image = Field(extent, value, 0.0, 1);
      vtkNew<vtkImageSaliency> filter;
      ObscuranceTest::EventCounter events(filter);
      filter->SetInputData(image);
      filter->SetScaleToUnitRange(scale);
      filter->OutputGradientOn();
      filter->Update();
      CHECK(events.Errors == 0);
      CHECK(events.Warnings == 0);
      CHECK(filter->GetSaliencyMaximum() == 0.0);
      vtkDataArray* s = filter->GetOutput()->GetPointData()->GetArray("Saliency");
      vtkDataArray* g = filter->GetOutput()->GetPointData()->GetArray("ObscuranceGradient");
      REQUIRE(s);
      REQUIRE(g);
      for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
      {
        REQUIRE(s->GetTuple1(i) == 0.0);
        for (int j = 0; j < 3; ++j)
          REQUIRE(g->GetComponent(i, j) == 0.0);
      }
    }
}

TEST_CASE("saliency of nearly constant fields", "[stability][saliency]")
{
  const int extent[6] = { 0, 9, 0, 8, 0, 7 };
  // Variations of 1e-30 (and down to the float denormals' neighbourhood) around 0: the
  // squares of such gradients underflow single precision.
  for (double amplitude : { 1e-30, 1e-36, 1e-20, 1e-10 })
  {
    INFO("amplitude " << amplitude);
    auto image = Field(extent, 0.0, amplitude, 2);
    for (bool scale : { true, false })
      for (int weight : { vtkImageSaliency::Distance, vtkImageSaliency::Uniform })
        CHECK(Check(image, scale, weight) > 0.0);
  }
  // Small variations around 0.5, as large as float can hold them (1e-30 around 0.5 rounds
  // to a constant field, which the test above covers).
  for (double amplitude : { 1e-6, 1e-4 })
  {
    INFO("0.5 + amplitude " << amplitude);
    auto image = Field(extent, 0.5, amplitude, 3);
    CHECK(Check(image, true) > 0.0);
  }
  // Large values near the float limit: the squares overflow single precision.
  auto big = Field(extent, 0.0, 1e30, 4);
  CHECK(Check(big, true) > 0.0);
}

TEST_CASE("saliency with tiny, huge and 1000:1 spacings", "[stability][saliency]")
{
  const int extent[6] = { 0, 9, 0, 8, 0, 7 };
  struct Spacing
  {
    double S[3];
  };
  for (const Spacing& s : { Spacing{ { 1e-9, 1e-9, 1e-9 } }, Spacing{ { 1e9, 1e9, 1e9 } },
         Spacing{ { 1, 1, 1000 } }, Spacing{ { 1e-3, 1, 1 } } })
  {
    INFO("spacing " << s.S[0] << " " << s.S[1] << " " << s.S[2]);
    auto image = Field(extent, 0.5, 0.5, 5, s.S);
    for (int weight :
      { vtkImageSaliency::Distance, vtkImageSaliency::InverseDistance, vtkImageSaliency::Uniform })
    {
      CHECK(Check(image, true, weight) > 0.0);
    }
  }
}
