// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Regression image of the plain (VTK-shaded) GPU ray cast of a small synthetic volume: the
// look that obscurance shading is compared with, and a check that the test driver, the
// OpenGL overrides and Xvfb work.  Baseline: Testing/Data/Baseline/TestPlainVolumeRendering.png
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

int TestPlainVolumeRendering(int argc, char* argv[])
{
  // VTK's wavelet, 64^3: smooth nested shells with a known, stable look.
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(-32, 31, -32, 31, -32, 31);

  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(37.0, 0.0);
  opacity->AddPoint(150.0, 0.0);
  opacity->AddPoint(180.0, 0.6);
  opacity->AddPoint(276.0, 1.0);
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(150.0, 0.2, 0.4, 0.9);
  colour->AddRGBPoint(200.0, 0.9, 0.8, 0.3);
  colour->AddRGBPoint(276.0, 0.9, 0.2, 0.1);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(colour);
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();

  vtkNew<vtkGPUVolumeRayCastMapper> mapper;
  mapper->SetInputConnection(wavelet->GetOutputPort());
  // Fixed sampling: the automatic one depends on how long frames take.
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(0.5);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(0.1, 0.1, 0.1);
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetSize(256, 256);
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(30.0);
  renderer->GetActiveCamera()->Elevation(20.0);
  renderer->ResetCameraClippingRange();
  window->Render();

  const int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
