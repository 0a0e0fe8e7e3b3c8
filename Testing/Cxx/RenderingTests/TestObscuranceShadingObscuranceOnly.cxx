// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// A Fig. 5-like view: the obscurance volume itself (ObscuranceOnly: grey O with the volume's
// opacity) of the vessel-tree phantom (a stand-in for the aneurism) for three maximum
// distances, left to right dmax = 4, 16 and 64 voxels: larger dmax, darker obscurance.
// Baseline: Testing/Data/Baseline/TestObscuranceShadingObscuranceOnly.png
#include "ObscuranceShadingTestUtilities.h"

#include "vtkRegressionTestImage.h"
#include "vtkRenderWindowInteractor.h"

#include <memory>
#include <vector>

int TestObscuranceShadingObscuranceOnly(int argc, char* argv[])
{
  using namespace ObscuranceShadingTest;
  const double distances[3] = { 4.0, 16.0, 64.0 };
  vtkNew<vtkRenderWindow> window;
  SetupWindow(window, 3 * 160, 160);
  auto vessels = VesselPhantom(96);
  std::vector<std::unique_ptr<VolumeView>> panels;
  bool ok = true;
  for (int i = 0; i < 3; ++i)
  {
    panels.emplace_back(new VolumeView);
    VolumeView& view = *panels.back();
    VesselTransferFunctions(view.Colour, view.Opacity);
    view.Property->SetInterpolationTypeToLinear();
    view.Setup(vessels, window, i / 3.0, (i + 1) / 3.0);
    view.ObliqueCamera(40.0, -60.0, 1.6);
    vtkNew<vtkImageObscurance> obscurance;
    obscurance->SetInputData(vessels);
    obscurance->SetNumberOfDirections(42);
    obscurance->SetMaxDistance(distances[i]);
    obscurance->SetDensityModeToOpacity();
    obscurance->SetOpacityTransferFunction(view.Opacity);
    obscurance->Update();
    view.Shading->SetVolume(view.Volume);
    view.Shading->SetObscuranceImage(obscurance->GetOutput());
    view.Shading->SetModeToObscuranceOnly();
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
