// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkImageObscurancePreview against its definition: the block means of the per-voxel
// densities, computed here from the definition, on the coarse grid, then vtkImageObscurance of
// that; the preview must equal it bit for bit (values and geometry).
#include "ObscuranceTestUtilities.h"

#include <vtkImageData.h>
#include <vtkImageObscurance.h>
#include <vtkImageObscurancePreview.h>
#include <vtkPiecewiseFunction.h>

#include <catch2/catch.hpp>

#include <cstring>

namespace
{
/// The coarse density by the definition, on the coarse grid (identity direction matrix).
vtkSmartPointer<vtkImageData> ReferenceCoarseDensity(
  vtkImageData* fine, int f, vtkPiecewiseFunction* opacity)
{
  const int* e = fine->GetExtent();
  const double* s = fine->GetSpacing();
  const double* o = fine->GetOrigin();
  int n[3], N[3];
  fine->GetDimensions(n);
  auto coarse = vtkSmartPointer<vtkImageData>::New();
  for (int c = 0; c < 3; ++c)
  {
    N[c] = (n[c] + f - 1) / f;
  }
  coarse->SetDimensions(N);
  coarse->SetSpacing(f * s[0], f * s[1], f * s[2]);
  coarse->SetOrigin(o[0] + (e[0] + 0.5 * (f - 1)) * s[0], o[1] + (e[2] + 0.5 * (f - 1)) * s[1],
    o[2] + (e[4] + 0.5 * (f - 1)) * s[2]);
  coarse->AllocateScalars(VTK_FLOAT, 1);
  vtkDataArray* in = fine->GetPointData()->GetScalars();
  float* out = static_cast<float*>(coarse->GetScalarPointer());
  for (int K = 0; K < N[2]; ++K)
    for (int J = 0; J < N[1]; ++J)
      for (int I = 0; I < N[0]; ++I)
      {
        double sum = 0.0;
        int count = 0;
        for (int z = f * K; z < std::min(n[2], f * K + f); ++z)
          for (int y = f * J; y < std::min(n[1], f * J + f); ++y)
            for (int x = f * I; x < std::min(n[0], f * I + f); ++x)
            {
              const double v = in->GetComponent((z * n[1] + y) * n[0] + x, 0);
              sum += opacity ? static_cast<float>(opacity->GetValue(v)) : v;
              ++count;
            }
        out[(K * N[1] + J) * N[0] + I] = static_cast<float>(sum / count);
      }
  return coarse;
}

void RequireSameBits(vtkImageData* a, vtkImageData* b, const char* name)
{
  REQUIRE(a->GetNumberOfPoints() == b->GetNumberOfPoints());
  for (int c = 0; c < 3; ++c)
  {
    REQUIRE(a->GetDimensions()[c] == b->GetDimensions()[c]);
    REQUIRE(a->GetSpacing()[c] == Approx(b->GetSpacing()[c]).epsilon(1e-12));
    REQUIRE(a->GetOrigin()[c] == Approx(b->GetOrigin()[c]).epsilon(1e-12));
  }
  auto* x = vtkFloatArray::SafeDownCast(a->GetPointData()->GetArray(name));
  auto* y = vtkFloatArray::SafeDownCast(b->GetPointData()->GetArray(name));
  REQUIRE(x);
  REQUIRE(y);
  REQUIRE(
    std::memcmp(x->GetPointer(0), y->GetPointer(0), sizeof(float) * x->GetNumberOfValues()) == 0);
}
} // namespace

TEST_CASE("Preview: opacity density of 16-bit input, bit for bit its definition", "[preview]")
{
  // Odd dimensions (thin last blocks), an extent not at 0, anisotropic spacing.
  const int extent[6] = { 3, 15, 0, 9, 1, 9 };
  const double spacing[3] = { 1.0, 0.7, 1.6 };
  const double origin[3] = { -2.0, 5.0, 0.5 };
  vtkSmartPointer<vtkImageData> fine = ObscuranceTest::MakeImage(
    extent, VTK_UNSIGNED_SHORT, ObscuranceTest::RandomLevels(11, 4000), 1, spacing, origin);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.0);
  opacity->AddPoint(1500, 0.0);
  opacity->AddPoint(2500, 0.6);
  opacity->AddPoint(4000, 1.0);

  for (int f : { 2, 3 })
  {
    for (int directions : { 12, 42 })
    {
      vtkNew<vtkImageObscurancePreview> preview;
      preview->SetInputData(fine);
      preview->SetShrinkFactor(f);
      preview->SetNumberOfDirections(directions);
      preview->SetMaxDistance(6.0);
      preview->SetDensityModeToOpacity();
      preview->SetOpacityTransferFunction(opacity);
      preview->Update();

      vtkSmartPointer<vtkImageData> density = ReferenceCoarseDensity(fine, f, opacity);
      density->GetPointData()->GetScalars()->SetName("CoarseDensity");
      RequireSameBits(preview->GetCoarseDensity(), density, "CoarseDensity");

      vtkNew<vtkImageObscurance> exact;
      exact->SetInputData(density);
      exact->SetNumberOfDirections(directions);
      exact->SetMaxDistance(6.0);
      exact->SetDensityModeToIntensity();
      exact->Update();
      RequireSameBits(preview->GetOutput(), exact->GetOutput(), "Obscurance");
    }
  }
}

TEST_CASE("Preview: intensity density, automatic dmax from the fine spacing", "[preview]")
{
  const int extent[6] = { 0, 11, 0, 8, 0, 7 };
  const double spacing[3] = { 0.5, 0.5, 1.0 };
  vtkSmartPointer<vtkImageData> fine =
    ObscuranceTest::MakeImage(extent, VTK_FLOAT, ObscuranceTest::RandomLevels(5, 7), 1, spacing);
  vtkNew<vtkImageObscurancePreview> preview;
  preview->SetInputData(fine);
  preview->Update();
  REQUIRE(preview->GetMaxDistance() == 32.0); // 64 x the fine spacing, not the coarse one

  vtkSmartPointer<vtkImageData> density = ReferenceCoarseDensity(fine, 2, nullptr);
  vtkNew<vtkImageObscurance> exact;
  exact->SetInputData(density);
  exact->SetNumberOfDirections(12);
  exact->SetMaxDistance(32.0);
  exact->Update();
  RequireSameBits(preview->GetOutput(), exact->GetOutput(), "Obscurance");
}

TEST_CASE("Preview: bad parameters fail with an error", "[preview]")
{
  const int extent[6] = { 0, 5, 0, 5, 0, 5 };
  vtkSmartPointer<vtkImageData> fine =
    ObscuranceTest::MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(1, 9));
  {
    vtkNew<vtkImageObscurancePreview> preview;
    ObscuranceTest::EventCounter events(preview);
    preview->SetInputData(fine);
    preview->SetDensityModeToOpacity(); // no function
    preview->Update();
    REQUIRE(events.Errors == 1);
    REQUIRE(events.LastError.find("OpacityTransferFunction") != std::string::npos);
    REQUIRE(preview->GetOutput()->GetNumberOfPoints() == 0);
  }
  {
    vtkNew<vtkImageObscurancePreview> preview;
    ObscuranceTest::EventCounter events(preview);
    preview->SetInputData(fine);
    preview->SetNumberOfDirections(13);
    preview->Update();
    REQUIRE(events.Errors == 1);
    REQUIRE(events.LastError.find("NumberOfDirections") != std::string::npos);
  }
}
