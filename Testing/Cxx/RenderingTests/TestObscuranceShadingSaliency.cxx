// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Fig. 7: saliency-driven opacity on the GPU, on the vessel-tree phantom: (a) obscurance
// shading without saliency, (b) ThresholdGain with threshold 0.2 and gain 1 (voxels of low
// saliency transparent, the others unchanged), (c) threshold 0.2 and gain 2 (the others twice
// as opaque).  The saliency is the paper's: vtkImageSaliency of the obscurance (the 5^3
// regression of its gradient, scaled to [0, 1]).
// Baseline: Testing/Data/Baseline/TestObscuranceShadingSaliency.png
#include "ObscuranceShadingTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkImageSaliency.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindowInteractor.h"

#include <memory>
#include <vector>

int TestObscuranceShadingSaliency(int argc, char* argv[])
{
  using namespace ObscuranceShadingTest;
  vtkNew<vtkRenderWindow> window;
  SetupWindow(window, 3 * 160, 160);
  auto vessels = VesselPhantom(96);
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkNew<vtkColorTransferFunction> colour;
  VesselTransferFunctions(colour, opacity);
  auto obscurance = ComputeObscurance(vessels, vtkImageObscurance::SquareRoot, opacity);

  vtkNew<vtkImageSaliency> saliencyFilter;
  saliencyFilter->SetInputData(obscurance);
  saliencyFilter->Update();
  vtkImageData* saliency = saliencyFilter->GetOutput();
  if (!Check(saliency->GetPointData()->GetArray("Saliency") != nullptr, "saliency computed"))
  {
    return EXIT_FAILURE;
  }

  const double gains[3] = { 0.0, 1.0, 2.0 };
  std::vector<std::unique_ptr<VolumeView>> panels;
  bool ok = true;
  for (int i = 0; i < 3; ++i)
  {
    panels.emplace_back(new VolumeView);
    VolumeView& view = *panels.back();
    VesselTransferFunctions(view.Colour, view.Opacity);
    view.Opacity->RemoveAllPoints();
    view.Opacity->AddPoint(0.0, 0.0);
    view.Opacity->AddPoint(40.0, 0.0);
    view.Opacity->AddPoint(100.0, 0.12);
    view.Opacity->AddPoint(255.0, 0.2);
    view.Property->SetInterpolationTypeToLinear();
    view.Setup(vessels, window, i / 3.0, (i + 1) / 3.0);
    view.ObliqueCamera(40.0, -60.0, 1.6);
    view.Shading->SetVolume(view.Volume);
    view.Shading->SetObscuranceImage(obscurance);
    view.Shading->SetSaliencyImage(saliency);
    if (i > 0)
    {
      view.Shading->SetSaliencyOpacityModeToThresholdGain();
      view.Shading->SetSaliencyThreshold(0.2);
      view.Shading->SetSaliencyGain(gains[i]);
    }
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
