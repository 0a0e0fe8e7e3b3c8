// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkViewpointSaliency's table carries PlaceCamera's camera for every view and the rows of
// the best views, so that a client holding only the table (ParaView) can place its camera.
#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkTable.h>
#include <vtkViewpointSaliency.h>

#include <catch2/catch.hpp>

#include <random>

TEST_CASE("Viewpoint saliency tables hold each view's camera", "[unit][viewpoint]")
{
  vtkNew<vtkImageData> volume;
  volume->SetDimensions(12, 10, 8);
  volume->SetSpacing(0.5, 1.0, 2.0);
  volume->SetOrigin(-3.0, 1.0, 7.0);
  vtkNew<vtkFloatArray> scalars, saliency;
  scalars->SetName("Scalars");
  saliency->SetName("Saliency");
  const vtkIdType n = volume->GetNumberOfPoints();
  scalars->SetNumberOfTuples(n);
  saliency->SetNumberOfTuples(n);
  std::mt19937 random(3);
  std::uniform_real_distribution<float> uniform(0.f, 1.f);
  for (vtkIdType i = 0; i < n; ++i)
  {
    scalars->SetValue(i, uniform(random));
    saliency->SetValue(i, uniform(random));
  }
  volume->GetPointData()->SetScalars(scalars);
  volume->GetPointData()->AddArray(saliency);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(1.0, 0.6);

  vtkNew<vtkViewpointSaliency> views;
  views->SetInputData(volume);
  views->SetOpacityTransferFunction(opacity);
  views->SetNumberOfViewpoints(42);
  views->Update();
  vtkTable* table = views->GetOutput();
  REQUIRE(table->GetNumberOfRows() == 42);

  vtkDataArray* position = vtkDataArray::SafeDownCast(table->GetColumnByName("CameraPosition"));
  vtkDataArray* focal = vtkDataArray::SafeDownCast(table->GetColumnByName("CameraFocalPoint"));
  vtkDataArray* up = vtkDataArray::SafeDownCast(table->GetColumnByName("CameraViewUp"));
  vtkDataArray* scale = vtkDataArray::SafeDownCast(table->GetColumnByName("CameraParallelScale"));
  REQUIRE(position);
  REQUIRE(focal);
  REQUIRE(up);
  REQUIRE(scale);
  for (int v = 0; v < 42; ++v)
  {
    vtkNew<vtkCamera> camera;
    REQUIRE(views->PlaceCamera(camera, v));
    for (int c = 0; c < 3; ++c)
    {
      CHECK(position->GetComponent(v, c) == camera->GetPosition()[c]);
      CHECK(focal->GetComponent(v, c) == camera->GetFocalPoint()[c]);
      CHECK(up->GetComponent(v, c) == camera->GetViewUp()[c]);
    }
    CHECK(scale->GetComponent(v, 0) == camera->GetParallelScale());
  }

  auto row = [&](const char* name)
  {
    vtkDataArray* index = table->GetFieldData()->GetArray(name);
    REQUIRE(index);
    return static_cast<int>(index->GetComponent(0, 0));
  };
  CHECK(row("MostSalientView") == views->GetMostSalientView());
  CHECK(row("LeastSalientView") == views->GetLeastSalientView());
  CHECK(row("MostSalientPerUnitAreaView") == views->GetMostSalientPerUnitAreaView());
  CHECK(views->GetMostSalientView() != views->GetLeastSalientView());
}
