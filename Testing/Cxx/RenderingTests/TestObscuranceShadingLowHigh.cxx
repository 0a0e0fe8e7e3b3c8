// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Fig. 1: the low/high thresholds of section 5.1 on the vessel-tree phantom (a stand-in for
// the paper's CT body), left to right (low, high) = (0, 1), (0.4, 0.6), and (0.6, 0.7) with
// every structure white.  Baseline: Testing/Data/Baseline/TestObscuranceShadingLowHigh.png
#include "ObscuranceShadingTestUtilities.h"

#include "vtkRegressionTestImage.h"
#include "vtkRenderWindowInteractor.h"

#include <memory>
#include <vector>

int TestObscuranceShadingLowHigh(int argc, char* argv[])
{
  using namespace ObscuranceShadingTest;
  const double settings[3][2] = { { 0.0, 1.0 }, { 0.4, 0.6 }, { 0.6, 0.7 } };
  vtkNew<vtkRenderWindow> window;
  SetupWindow(window, 3 * 160, 160);
  auto vessels = VesselPhantom(96);
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkNew<vtkColorTransferFunction> colour;
  VesselTransferFunctions(colour, opacity);
  auto obscurance = ComputeObscurance(vessels, vtkImageObscurance::SquareRoot, opacity);
  std::vector<std::unique_ptr<VolumeView>> panels;
  bool ok = true;
  for (int i = 0; i < 3; ++i)
  {
    panels.emplace_back(new VolumeView);
    VolumeView& view = *panels.back();
    VesselTransferFunctions(view.Colour, view.Opacity);
    if (i == 2)
    {
      view.Colour->RemoveAllPoints();
      view.Colour->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
    }
    view.Property->SetInterpolationTypeToLinear();
    view.Setup(vessels, window, i / 3.0, (i + 1) / 3.0);
    view.ObliqueCamera(40.0, -60.0, 1.6);
    view.Shading->SetVolume(view.Volume);
    view.Shading->SetObscuranceImage(obscurance);
    view.Shading->SetLowHigh(settings[i][0], settings[i][1]);
  }
  window->Render();
  std::vector<vtkObscuranceVolumeShading*> shadings;
  for (const auto& view : panels)
  {
    ok &= Check(view->Shading->IsActive(), "every panel is shaded");
    shadings.push_back(view->Shading);
  }
  ok &= ChangesImage(window, shadings, 0.01);

  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  const int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return ok && result != vtkRegressionTester::FAILED ? EXIT_SUCCESS : EXIT_FAILURE;
}
