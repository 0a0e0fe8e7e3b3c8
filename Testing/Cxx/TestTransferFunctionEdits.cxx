// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// A transfer function edited in place (AddPoint on the function the filter holds, the way
// VTK applications and interactive editing work) must make the next Update() recompute, and
// give what a fresh filter computes with the edited function; an edit of an object the
// filter does not hold must not re-execute it.
#include "ObscuranceTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSparseImageObscurance.h"

#include <catch2/catch.hpp>

#include <vector>

using ObscuranceTest::MakeImage;

namespace
{
/// Counts the executions (RequestData) of an algorithm through its StartEvent.
class ExecutionCounter
{
public:
  explicit ExecutionCounter(vtkObject* algorithm)
  {
    this->Callback->SetClientData(&this->Count);
    this->Callback->SetCallback(
      [](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
    algorithm->AddObserver(vtkCommand::StartEvent, this->Callback);
  }
  int Count = 0;

private:
  vtkNew<vtkCallbackCommand> Callback;
};

vtkSmartPointer<vtkImageData> Volume()
{
  const int extent[6] = { 0, 9, 0, 8, 0, 7 };
  return MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(18, 5));
}

/// A ramp over [0, 4] in which levels 1 and 2 have the same opacity.
vtkSmartPointer<vtkPiecewiseFunction> Opacity()
{
  auto f = vtkSmartPointer<vtkPiecewiseFunction>::New();
  f->AddPoint(0.0, 0.0);
  f->AddPoint(1.0, 0.4);
  f->AddPoint(2.0, 0.4);
  f->AddPoint(4.0, 1.0);
  return f;
}

vtkSmartPointer<vtkColorTransferFunction> Colour()
{
  auto f = vtkSmartPointer<vtkColorTransferFunction>::New();
  f->AddRGBPoint(0.0, 0.1, 0.9, 0.2);
  f->AddRGBPoint(2.0, 0.2, 0.3, 1.0);
  f->AddRGBPoint(4.0, 1.0, 1.0, 0.9);
  return f;
}

std::vector<double> Values(vtkDataArray* array)
{
  REQUIRE(array);
  std::vector<double> values;
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < array->GetNumberOfComponents(); ++c)
    {
      values.push_back(array->GetComponent(i, c));
    }
  }
  return values;
}

void ConfigureDense(vtkImageObscurance* filter, vtkImageData* image, vtkPiecewiseFunction* opacity,
  vtkColorTransferFunction* colour)
{
  filter->SetInputData(image);
  filter->SetNumberOfDirections(12);
  filter->SetMaxDistance(4.0);
  filter->SetDensityModeToOpacity();
  filter->SetOpacityTransferFunction(opacity);
  filter->SetColorTransferFunction(colour);
}

/// Obscurance and spectral obscurance of a fresh dense filter.
std::vector<double> FreshDense(vtkImageData* image, vtkPiecewiseFunction* opacity,
  vtkColorTransferFunction* colour, const char* array)
{
  vtkNew<vtkImageObscurance> fresh;
  ConfigureDense(fresh, image, opacity, colour);
  fresh->Update();
  return Values(fresh->GetOutput()->GetPointData()->GetArray(array));
}

void ConfigureSparse(
  vtkSparseImageObscurance* filter, vtkImageData* image, vtkPiecewiseFunction* opacity)
{
  filter->SetInputData(image);
  filter->SetNumberOfDirections(12);
  filter->SetMaxDistance(4.0);
  filter->SetThreshold(0.05);
  filter->SetDensityModeToOpacity();
  filter->SetOpacityTransferFunction(opacity);
}
}

TEST_CASE("dense obscurance: an opacity function edited in place recomputes")
{
  auto image = Volume();
  auto opacity = Opacity();
  vtkNew<vtkImageObscurance> filter;
  ConfigureDense(filter, image, opacity, nullptr);
  ExecutionCounter executions(filter);
  filter->Update();
  REQUIRE(executions.Count == 1);
  const std::vector<double> before = Values(filter->GetOutput()->GetPointData()->GetScalars());

  // Level 2 becomes denser than level 1: voxels of level 1 gain occluders.
  opacity->AddPoint(2.0, 0.7);
  filter->Update();
  CHECK(executions.Count == 2);
  const std::vector<double> after = Values(filter->GetOutput()->GetPointData()->GetScalars());
  CHECK(after != before);
  CHECK(after == FreshDense(image, opacity, nullptr, "Obscurance"));
}

TEST_CASE("dense obscurance: a colour function edited in place recomputes")
{
  auto image = Volume();
  auto opacity = Opacity();
  auto colour = Colour();
  vtkNew<vtkImageObscurance> filter;
  ConfigureDense(filter, image, opacity, colour);
  ExecutionCounter executions(filter);
  filter->Update();
  const std::vector<double> before =
    Values(filter->GetOutput()->GetPointData()->GetArray("SpectralObscurance"));

  colour->AddRGBPoint(4.0, 0.9, 0.1, 0.1);
  filter->Update();
  CHECK(executions.Count == 2);
  const std::vector<double> after =
    Values(filter->GetOutput()->GetPointData()->GetArray("SpectralObscurance"));
  CHECK(after != before);
  CHECK(after == FreshDense(image, opacity, colour, "SpectralObscurance"));
}

TEST_CASE("dense obscurance: an edit the filter does not hold does not re-execute it")
{
  auto image = Volume();
  auto opacity = Opacity();
  auto other = Opacity(); // e.g. the volume property's own scalar opacity
  vtkNew<vtkImageObscurance> filter;
  ConfigureDense(filter, image, opacity, nullptr);
  ExecutionCounter executions(filter);
  filter->Update();
  filter->Update();
  CHECK(executions.Count == 1);
  other->AddPoint(2.0, 0.9);
  filter->Update();
  CHECK(executions.Count == 1);
  // And the filter's own function still counts after the unrelated edit.
  opacity->AddPoint(3.0, 0.2);
  filter->Update();
  CHECK(executions.Count == 2);
}

TEST_CASE("sparse obscurance: an opacity function edited in place recomputes")
{
  auto image = Volume();
  auto opacity = Opacity();
  vtkNew<vtkSparseImageObscurance> filter;
  ConfigureSparse(filter, image, opacity);
  ExecutionCounter executions(filter);
  filter->Update();
  REQUIRE(executions.Count == 1);
  const std::vector<double> before = Values(filter->GetOutput()->GetPointData()->GetScalars());

  opacity->AddPoint(2.0, 0.7);
  filter->Update();
  CHECK(executions.Count == 2);
  const std::vector<double> after = Values(filter->GetOutput()->GetPointData()->GetScalars());
  CHECK(after != before);

  vtkNew<vtkSparseImageObscurance> fresh;
  ConfigureSparse(fresh, image, opacity);
  fresh->Update();
  CHECK(after == Values(fresh->GetOutput()->GetPointData()->GetScalars()));
  CHECK(Values(filter->GetOutput()->GetPointData()->GetArray("VoxelIndex")) ==
    Values(fresh->GetOutput()->GetPointData()->GetArray("VoxelIndex")));
}

TEST_CASE("sparse obscurance: an edit the filter does not hold does not re-execute it")
{
  auto image = Volume();
  auto opacity = Opacity();
  auto other = Opacity();
  vtkNew<vtkSparseImageObscurance> filter;
  ConfigureSparse(filter, image, opacity);
  ExecutionCounter executions(filter);
  filter->Update();
  filter->Update();
  CHECK(executions.Count == 1);
  other->AddPoint(2.0, 0.9);
  filter->Update();
  CHECK(executions.Count == 1);
  opacity->AddPoint(3.0, 0.2);
  filter->Update();
  CHECK(executions.Count == 2);
}
