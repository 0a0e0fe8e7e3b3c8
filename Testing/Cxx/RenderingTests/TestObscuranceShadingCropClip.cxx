// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Cropping and clipping planes keep working with obscurance shading: the vessel-tree phantom
// cropped to half its x range and cut by an oblique clipping plane, obscurance-modulated.
// (TestObscuranceShadingIdentity checks that with O = 1 the same set-up gives the plain
// image byte for byte.)  Baseline: Testing/Data/Baseline/TestObscuranceShadingCropClip.png
#include "ObscuranceShadingTestUtilities.h"

#include "vtkPlane.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindowInteractor.h"

int TestObscuranceShadingCropClip(int argc, char* argv[])
{
  using namespace ObscuranceShadingTest;
  vtkNew<vtkRenderWindow> window;
  SetupWindow(window, 192, 192);
  auto vessels = VesselPhantom(96);
  VolumeView view;
  VesselTransferFunctions(view.Colour, view.Opacity);
  view.Property->SetInterpolationTypeToLinear();
  view.Setup(vessels, window);
  view.ObliqueCamera(40.0, -60.0, 1.6);
  const double* b = vessels->GetBounds();
  view.Mapper->CroppingOn();
  view.Mapper->SetCroppingRegionPlanes(b[0], 0.5 * (b[0] + b[1]), b[2], b[3], b[4], b[5]);
  view.Mapper->SetCroppingRegionFlagsToSubVolume();
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.6 * (b[4] + b[5]));
  plane->SetNormal(0.0, -0.3, -1.0);
  view.Mapper->AddClippingPlane(plane);
  view.Shading->SetVolume(view.Volume);
  view.Shading->SetObscuranceImage(
    ComputeObscurance(vessels, vtkImageObscurance::SquareRoot, view.Opacity));
  window->Render();
  bool ok = Check(view.Shading->IsActive(), "shaded");
  ok &= ChangesImage(window, { view.Shading }, 0.01);

  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  const int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return ok && result != vtkRegressionTester::FAILED ? EXIT_SUCCESS : EXIT_FAILURE;
}
