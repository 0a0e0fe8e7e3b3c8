// Low = High (section 5.1's hard split) in the real shader: obscurance at the split keeps its
// value, just above it becomes 1, just below it 0, with no division anywhere (the remap is
// two comparisons); a constant field renders exactly like the field it is mapped to.  NaN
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

  auto render = [&](float o, double low, double high) {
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
  const float below = std::nextafter(0.5f, 0.0f), above = std::nextafter(0.5f, 1.0f);
  ok &= Check(render(0.5f, 0.5, 0.5) == half, "O = Low = High keeps its value");
  ok &= Check(render(0.5f, below, below) == one, "O just above Low = High becomes 1");
  ok &= Check(render(0.5f, above, above) == zero, "O just below Low = High becomes 0");
  ok &= Check(render(0.0f, 0.0, 0.0) == zero, "Low = High = 0, O = 0");
  ok &= Check(render(1.0f, 1.0, 1.0) == one, "Low = High = 1, O = 1");

  const double nan = std::numeric_limits<double>::quiet_NaN();
  view.Shading->SetLowHigh(0.3, 0.3);
  view.Shading->SetLow(nan);
  view.Shading->SetHigh(nan);
  ok &= Check(view.Shading->GetLow() == 0.3 && view.Shading->GetHigh() == 0.3,
    "NaN Low or High is ignored");
  view.Shading->SetLowHigh(nan, 0.6);
  ok &= Check(view.Shading->GetLow() == 0.3 && view.Shading->GetHigh() == 0.3,
    "SetLowHigh with a NaN is ignored");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
