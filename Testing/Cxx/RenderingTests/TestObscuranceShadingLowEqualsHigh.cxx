// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Low = High (section 5.1's hard split) in the real shader: obscurance above the split becomes
// 1, below it 0, at it (0 or 1) keeps its value, with no division anywhere (the remap is two
// comparisons); a constant field renders exactly like the field it is mapped to.  NaN
// thresholds are ignored by the setters, so no NaN reaches the uniforms.
#include "ObscuranceShadingTestUtilities.h"

#include <cmath>
#include <limits>
#include <string>

int TestObscuranceShadingLowEqualsHigh(int, char*[])
{
  using namespace ObscuranceShadingTest;
  vtkNew<vtkRenderWindow> window;
  SetupWindow(window, 128, 128);
  auto vessels = VesselPhantom(48);
  VolumeView view;
  VesselTransferFunctions(view.Colour, view.Opacity);
  view.Setup(vessels, window);
  view.ObliqueCamera();
  view.Shading->SetVolume(view.Volume);
  bool ok = true;

  auto render = [&](float o, double low, double high)
  {
    view.Shading->SetObscuranceImage(ConstantObscurance(vessels, o));
    view.Shading->SetLowHigh(low, high);
    window->Render();
    return Capture(window);
  };
  const auto half = render(0.5f, 0.0, 1.0);
  const auto one = render(1.0f, 0.0, 1.0);
  const auto zero = render(0.0f, 0.0, 1.0);
  ok &= Check(CountDifferences(half, one) > 0 && CountDifferences(half, zero) > 0,
    "0, 0.5 and 1 give different images");
  // The obscurance texture is not exact float (0.5 samples as 0.5 + ~1e-5), so the split is
  // tested away from 0.5, and at 0 and 1, which every texture format holds exactly.
  ok &= Check(render(0.5f, 0.45, 0.45) == one, "O above Low = High becomes 1");
  ok &= Check(render(0.5f, 0.55, 0.55) == zero, "O below Low = High becomes 0");
  ok &= Check(render(0.0f, 0.0, 0.0) == zero, "O = Low = High = 0 keeps its value");
  ok &= Check(render(1.0f, 1.0, 1.0) == one, "O = Low = High = 1 keeps its value");
  ok &= Check(render(0.5f, 0.0, 0.0) == one, "Low = High = 0: O = 0.5 becomes 1");
  ok &= Check(render(0.5f, 1.0, 1.0) == zero, "Low = High = 1: O = 0.5 becomes 0");

  const double nan = std::numeric_limits<double>::quiet_NaN();
  view.Shading->SetLowHigh(0.3, 0.3);
  view.Shading->SetLow(nan);
  view.Shading->SetHigh(nan);
  ok &= Check(
    view.Shading->GetLow() == 0.3 && view.Shading->GetHigh() == 0.3, "NaN Low or High is ignored");
  view.Shading->SetLowHigh(nan, 0.6);
  ok &= Check(view.Shading->GetLow() == 0.3 && view.Shading->GetHigh() == 0.3,
    "SetLowHigh with a NaN is ignored");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
