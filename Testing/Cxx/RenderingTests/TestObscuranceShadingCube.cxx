// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Fig. 4, first row: the cube phantom (three opaque walls, green, blue and white) shaded with
// spectral obscurance (colour bleeding) for the four rho functions, left to right
// all-or-nothing, linear, exponential and square root.  64^3 here (the paper's is 128^3).
// The obscurance is computed from the walls' opacity; the volume is drawn as RGBA colours so
// that the walls' surfaces are smooth.  With the filter's occlusion test (strictly denser
// voxels occlude), the walls' own voxels are unoccluded and the darkening and bleeding come
// from the empty voxels in front of them, blended in at the surface.
// Baseline: Testing/Data/Baseline/TestObscuranceShadingCube.png
#include "ObscuranceShadingTestUtilities.h"

#include "vtkRegressionTestImage.h"
#include "vtkRenderWindowInteractor.h"

#include <memory>
#include <vector>

int TestObscuranceShadingCube(int argc, char* argv[])
{
  using namespace ObscuranceShadingTest;
  const int views = 4;
  vtkNew<vtkRenderWindow> window;
  SetupWindow(window, 128 * views, 128);
  auto cube = CubePhantom(64);
  auto colours = CubePhantomRGBA(cube);
  std::vector<std::unique_ptr<VolumeView>> panels;
  bool ok = true;
  for (int rho = 0; rho < views; ++rho)
  {
    panels.emplace_back(new VolumeView);
    VolumeView& view = *panels.back();
    CubeTransferFunctions(view.Colour, view.Opacity);
    auto obscurance = ComputeObscurance(cube, rho, view.Opacity, view.Colour, 42);
    // RGBA: the colour is the scalar's RGB, the opacity a function of its alpha.
    view.Property->IndependentComponentsOff();
    view.Opacity->RemoveAllPoints();
    view.Opacity->AddPoint(0.0, 0.0);
    view.Opacity->AddPoint(100.0, 0.0);
    view.Opacity->AddPoint(160.0, 1.0);
    view.Opacity->AddPoint(255.0, 1.0);
    view.Property->SetInterpolationTypeToLinear();
    view.Setup(colours, window, rho / double(views), (rho + 1) / double(views), 0.25);
    view.Property->SetAmbient(0.3);
    view.Property->SetDiffuse(0.7);
    view.Property->SetSpecular(0.1);
    view.CubeCamera();
    view.Shading->SetVolume(view.Volume);
    view.Shading->SetObscuranceImage(obscurance);
    view.Shading->SetModeToSpectral();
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
