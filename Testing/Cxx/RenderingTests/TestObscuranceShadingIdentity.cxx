// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// With O = 1 everywhere the image equals the plain rendering exactly (pixel buffers compared
// byte for byte), whatever the options: shading on or off, AmbientOnly, Spectral with SO = 1,
// Low = High, saliency that keeps the opacity, cropping and clipping planes, and a
// vtkSmartVolumeMapper in GPU mode.  Cropping and clipping are also checked to be in effect.
#include "ObscuranceShadingTestUtilities.h"

#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkSmartVolumeMapper.h"

#include <functional>
#include <string>
#include <vector>

int TestObscuranceShadingIdentity(int, char*[])
{
  using namespace ObscuranceShadingTest;
  vtkNew<vtkRenderWindow> window;
  SetupWindow(window, 128, 128);
  auto vessels = VesselPhantom(64);
  VolumeView view;
  VesselTransferFunctions(view.Colour, view.Opacity);
  view.Property->SetInterpolationTypeToLinear();
  view.Setup(vessels, window);
  view.ObliqueCamera();
  auto ones = ConstantObscurance(vessels, 1.0f, /*spectral=*/true, /*saliency=*/1.0f);
  view.Shading->SetVolume(view.Volume);
  view.Shading->SetObscuranceImage(ones);
  bool ok = true;

  // Renders plain then with obscurance and compares.
  auto same = [&](const std::string& what)
  {
    view.Shading->EnabledOff();
    window->Render();
    const auto plain = Capture(window);
    view.Shading->EnabledOn();
    window->Render();
    ok &= Check(view.Shading->IsActive(), what + ": active");
    const auto shaded = Capture(window);
    ok &= Check(shaded == plain,
      what + ": O = 1 equals the plain image (" + std::to_string(CountDifferences(shaded, plain)) +
        " values differ)");
    return plain;
  };

  const auto reference = same("Modulate");
  ok &= Check(MeanLuminance(reference, 128, 64, 64, 64) > 1.0, "the phantom is visible");
  view.Shading->AmbientOnlyOn();
  same("Modulate, AmbientOnly");
  view.Shading->AmbientOnlyOff();
  view.Shading->SetModeToSpectral();
  same("Spectral, SO = 1");
  view.Shading->SetModeToModulate();
  view.Shading->SetLowHigh(0.5, 0.5);
  same("Low = High = 0.5");
  view.Shading->SetLowHigh(0.0, 1.0);
  view.Shading->SetSaliencyOpacityModeToMultiply();
  same("saliency Multiply, S = 1");
  view.Shading->SetSaliencyOpacityModeToThresholdGain();
  same("saliency ThresholdGain 0.2 x 1, S = 1");
  view.Shading->SetSaliencyOpacityModeToNone();
  view.Property->ShadeOff();
  same("unlit");
  view.Shading->AmbientOnlyOn();
  same("unlit, AmbientOnly");
  view.Shading->AmbientOnlyOff();
  view.Property->ShadeOn();

  // Cropping (keep a corner region) and a clipping plane.
  const double* b = vessels->GetBounds();
  view.Mapper->CroppingOn();
  view.Mapper->SetCroppingRegionPlanes(b[0], 0.5 * (b[0] + b[1]), b[2], b[3], b[4], b[5]);
  view.Mapper->SetCroppingRegionFlagsToSubVolume();
  const auto cropped = same("cropping");
  ok &= Check(CountDifferences(cropped, reference) > 0, "cropping is in effect");
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.6 * (b[4] + b[5]));
  plane->SetNormal(0.0, -0.3, -1.0);
  view.Mapper->AddClippingPlane(plane);
  const auto clipped = same("cropping and clipping");
  ok &= Check(CountDifferences(clipped, cropped) > 0, "clipping is in effect");
  view.Mapper->RemoveAllClippingPlanes();
  view.Mapper->CroppingOff();

  // vtkSmartVolumeMapper in GPU mode: its GPU mapper is observed.
  vtkNew<vtkSmartVolumeMapper> smart;
  smart->SetInputData(vessels);
  smart->SetRequestedRenderModeToGPU();
  smart->AutoAdjustSampleDistancesOff();
  smart->SetSampleDistance(0.5);
  view.Volume->SetMapper(smart);
  same("vtkSmartVolumeMapper");
  ok &= Check(smart->GetLastUsedRenderMode() == vtkSmartVolumeMapper::GPURenderMode,
    "the smart mapper rendered on the GPU");

  // ... and real obscurance does change its image.
  auto obscurance =
    ComputeObscurance(vessels, vtkImageObscurance::SquareRoot, view.Opacity, nullptr, 12);
  view.Shading->SetObscuranceImage(obscurance);
  view.Shading->EnabledOff();
  window->Render();
  const auto plain = Capture(window);
  view.Shading->EnabledOn();
  window->Render();
  const auto shaded = Capture(window);
  ok &= Check(CountDifferences(shaded, plain) > 0, "smart mapper: obscurance shows");
  ok &= Check(MeanLuminance(shaded, 128, 64, 64, 64) < MeanLuminance(plain, 128, 64, 64, 64),
    "smart mapper: obscurance darkens");

  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
