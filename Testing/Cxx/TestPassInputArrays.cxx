// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// PassInputArrays: the obscurance and saliency filters keep their input's point arrays
// beside what they add (whole volume and a streamed piece), and their results do not change.
#include <vtkDataArray.h>
#include <vtkExtractVOI.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkImageObscurance.h>
#include <vtkImageSaliency.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <string>

namespace
{
vtkSmartPointer<vtkImageData> RandomVolume()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(14, 12, 10);
  image->SetSpacing(1.0, 0.8, 1.3);
  vtkNew<vtkFloatArray> density;
  density->SetName("Density");
  vtkNew<vtkFloatArray> label;
  label->SetName("Label");
  label->SetNumberOfComponents(2);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> uniform(0.f, 1.f);
  const vtkIdType n = image->GetNumberOfPoints();
  density->SetNumberOfTuples(n);
  label->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    density->SetValue(i, uniform(random));
    label->SetTypedComponent(i, 0, static_cast<float>(i));
    label->SetTypedComponent(i, 1, -static_cast<float>(i));
  }
  image->GetPointData()->SetScalars(density);
  image->GetPointData()->AddArray(label);
  return image;
}

/// Every array of `input` is in `output` with the values of the output's points.
void CheckPassed(vtkImageData* input, vtkImageData* output)
{
  for (const char* name : { "Density", "Label" })
  {
    vtkDataArray* in = input->GetPointData()->GetArray(name);
    vtkDataArray* out = output->GetPointData()->GetArray(name);
    REQUIRE(out != nullptr);
    REQUIRE(out->GetNumberOfComponents() == in->GetNumberOfComponents());
    REQUIRE(out->GetNumberOfTuples() == output->GetNumberOfPoints());
    const int* ext = output->GetExtent();
    for (int k = ext[4]; k <= ext[5]; ++k)
      for (int j = ext[2]; j <= ext[3]; ++j)
        for (int i = ext[0]; i <= ext[1]; ++i)
        {
          int ijk[3] = { i, j, k };
          for (int c = 0; c < in->GetNumberOfComponents(); ++c)
          {
            REQUIRE(out->GetComponent(output->ComputePointId(ijk), c) ==
              in->GetComponent(input->ComputePointId(ijk), c));
          }
        }
  }
}

/// `name` of `a` and `b` agree value for value.
void CheckSame(vtkImageData* a, vtkImageData* b, const char* name)
{
  vtkDataArray* x = a->GetPointData()->GetArray(name);
  vtkDataArray* y = b->GetPointData()->GetArray(name);
  REQUIRE(x != nullptr);
  REQUIRE(y != nullptr);
  REQUIRE(x->GetNumberOfTuples() == y->GetNumberOfTuples());
  for (vtkIdType i = 0; i < x->GetNumberOfTuples(); ++i)
  {
    REQUIRE(x->GetComponent(i, 0) == y->GetComponent(i, 0));
  }
}
} // namespace

TEST_CASE("Obscurance passes its input's arrays only when asked", "[unit][pass]")
{
  auto volume = RandomVolume();
  vtkNew<vtkImageObscurance> plain;
  plain->SetInputData(volume);
  plain->SetNumberOfDirections(12);
  plain->SetMaxDistance(4.0);
  plain->Update();
  CHECK(plain->GetOutput()->GetPointData()->GetArray("Density") == nullptr);

  vtkNew<vtkImageObscurance> passing;
  passing->SetInputData(volume);
  passing->SetNumberOfDirections(12);
  passing->SetMaxDistance(4.0);
  passing->PassInputArraysOn();
  passing->Update();
  vtkImageData* out = passing->GetOutput();
  CheckPassed(volume, out);
  CheckSame(plain->GetOutput(), out, "Obscurance");
  REQUIRE(out->GetPointData()->GetScalars() != nullptr);
  CHECK(std::string(out->GetPointData()->GetScalars()->GetName()) == "Obscurance");

  SECTION("a streamed piece carries its own points' values")
  {
    // A filter of its own: the whole output already covers the piece, so the first one
    // would not execute again.
    vtkNew<vtkImageObscurance> streamed;
    streamed->SetInputData(volume);
    streamed->SetNumberOfDirections(12);
    streamed->SetMaxDistance(4.0);
    streamed->PassInputArraysOn();
    streamed->UpdateExtent(std::array<int, 6>{ 3, 9, 2, 7, 1, 8 }.data());
    vtkImageData* piece = streamed->GetOutput();
    REQUIRE(piece->GetExtent()[0] == 3);
    CheckPassed(volume, piece);
    vtkNew<vtkExtractVOI> crop;
    crop->SetInputData(plain->GetOutput());
    crop->SetVOI(3, 9, 2, 7, 1, 8);
    crop->Update();
    CheckSame(crop->GetOutput(), piece, "Obscurance");
  }
}

TEST_CASE("Saliency passes its input's arrays only when asked", "[unit][pass]")
{
  auto volume = RandomVolume();
  vtkNew<vtkImageSaliency> plain;
  plain->SetInputData(volume);
  plain->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Density");
  plain->Update();
  CHECK(plain->GetOutput()->GetPointData()->GetArray("Label") == nullptr);

  vtkNew<vtkImageSaliency> passing;
  passing->SetInputData(volume);
  passing->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Density");
  passing->PassInputArraysOn();
  passing->Update();
  CheckPassed(volume, passing->GetOutput());
  CheckSame(plain->GetOutput(), passing->GetOutput(), "Saliency");
  CHECK(std::string(passing->GetOutput()->GetPointData()->GetScalars()->GetName()) == "Saliency");
}
