// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The shading multiplies by the obscurance for real, pixel by pixel, on a 64^3 vessel phantom
// in 128x128 windows:
// - Modulate with a constant O = c: the image is c times the plain one, for several c;
// - AmbientOnly: with ambient-only lighting the image is c times the plain one, with
//   diffuse and specular lighting only it is the plain one (the factor reaches the ambient
//   term and nothing else); unlit, the colour is c times the plain one;
// - a spatially split O (1 for x < the middle, c beyond): the -x half of the image equals
//   the plain one, the +x half is c times it;
// - Spectral with per-channel factors (fr, fg, fb): each channel is its factor times the plain
//   channel.
// What the shader multiplies by is the 8-bit texel of O (vtkObscuranceShadingTextures), so
// the expected factor is round(255 c) / 255.  The framebuffer rounds too: with p the plain
// value before rounding, |round(f p) - f round(p)| <= 1/2 + f/2 <= 1 level, hence the
// tolerance of one level (a factor off by 1% already moves the bright pixels, which reach
// more than 128, by more than that).  The compositing is linear in the colours and the
// opacities do not change, so nothing else separates the images.
// TestObscuranceShadingSaliencyOpacity compares the saliency-opacity modes with the CPU filter.
#include "ObscuranceShadingTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

namespace
{
using Pixels = std::vector<unsigned char>;

/// The factor the shader applies for an obscurance c: its 8-bit texel over 255.
double TexelFactor(double c)
{
  return std::floor(c * 255.0 + 0.5) / 255.0;
}

/// |shaded - factor[channel] x plain| over the pixels of columns [x0, x1).
struct ScaledComparison
{
  double MaxError = 0.0;
  int PlainMaximum = 0;      ///< the brightest plain value compared
  std::size_t LitPixels = 0; ///< pixels whose plain value is not black
};

ScaledComparison CompareScaled(
  const Pixels& shaded, const Pixels& plain, int width, const double factor[3], int x0, int x1)
{
  ScaledComparison r;
  const std::size_t pixels = plain.size() / 3;
  for (std::size_t p = 0; p < pixels; ++p)
  {
    const int x = static_cast<int>(p % width);
    if (x < x0 || x >= x1)
    {
      continue;
    }
    bool lit = false;
    for (int c = 0; c < 3; ++c)
    {
      const double expected = factor[c] * plain[3 * p + c];
      r.MaxError = std::max(r.MaxError, std::abs(shaded[3 * p + c] - expected));
      r.PlainMaximum = std::max<int>(r.PlainMaximum, plain[3 * p + c]);
      lit = lit || plain[3 * p + c] > 0;
    }
    r.LitPixels += lit;
  }
  return r;
}

/// Checks one comparison: within `tolerance`, over enough bright pixels to see a wrong factor.
bool CheckScaled(const ScaledComparison& r, double tolerance, const std::string& what)
{
  std::printf("%s: largest error %.3f levels, brightest plain value %d, %zu lit pixels\n",
    what.c_str(), r.MaxError, r.PlainMaximum, r.LitPixels);
  return ObscuranceShadingTest::Check(
           r.PlainMaximum >= 128 && r.LitPixels >= 100, what + ": bright enough to test a factor") &
    ObscuranceShadingTest::Check(r.MaxError <= tolerance, what + ": within the tolerance");
}

/// An obscurance image of `like`'s geometry: O = value(x index) and SO = spectral (constant).
vtkSmartPointer<vtkImageData> Obscurance(
  vtkImageData* like, const std::function<float(int)>& value, const float spectral[3])
{
  auto image = ObscuranceShadingTest::ConstantObscurance(like, 1.0f, /*spectral=*/true);
  const int* dims = image->GetDimensions();
  auto* o = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("Obscurance"));
  auto* so = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("SpectralObscurance"));
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    o->SetValue(i, value(static_cast<int>(i % dims[0])));
    for (int c = 0; c < 3; ++c)
    {
      so->SetComponent(i, c, spectral[c]);
    }
  }
  return image;
}
} // namespace

int TestObscuranceShadingFactors(int, char*[])
{
  using namespace ObscuranceShadingTest;
  const int width = 128;
  vtkNew<vtkRenderWindow> window;
  SetupWindow(window, width, width);
  auto vessels = VesselPhantom(64);
  VolumeView view;
  VesselTransferFunctions(view.Colour, view.Opacity);
  view.Property->SetInterpolationTypeToLinear();
  view.Setup(vessels, window);
  view.ObliqueCamera();
  view.Shading->SetVolume(view.Volume);
  bool ok = true;
  const float white[3] = { 1.f, 1.f, 1.f };

  auto render = [&](bool enabled)
  {
    view.Shading->SetEnabled(enabled);
    window->Render();
    return Capture(window);
  };
  auto compare = [&](double f0, double f1, double f2, double tolerance, const std::string& what,
                   int x0 = 0, int x1 = 1 << 30)
  {
    const Pixels plain = render(false);
    const Pixels shaded = render(true);
    ok &= Check(view.Shading->IsActive(), what + ": active");
    const double factor[3] = { f0, f1, f2 };
    ok &= CheckScaled(CompareScaled(shaded, plain, width, factor, x0, x1), tolerance, what);
  };

  // Modulate: the whole shaded colour times O.
  for (const double c : { 0.25, 0.5, 0.8 })
  {
    view.Shading->SetObscuranceImage(Obscurance(
      vessels, [c](int) { return static_cast<float>(c); }, white));
    const double f = TexelFactor(c);
    compare(f, f, f, 1.0, "Modulate, O = " + std::to_string(c));
  }

  // AmbientOnly: ambient lighting only gives c x plain; diffuse and specular only, plain.
  const double c = 0.4, f = TexelFactor(c);
  view.Shading->SetObscuranceImage(Obscurance(
    vessels, [c](int) { return static_cast<float>(c); }, white));
  view.Shading->AmbientOnlyOn();
  view.Property->SetAmbient(1.0);
  view.Property->SetDiffuse(0.0);
  view.Property->SetSpecular(0.0);
  compare(f, f, f, 1.0, "AmbientOnly, ambient lighting only, O = 0.4");
  view.Property->SetAmbient(0.0);
  view.Property->SetDiffuse(0.9);
  view.Property->SetSpecular(0.3);
  compare(1.0, 1.0, 1.0, 0.0, "AmbientOnly, diffuse and specular lighting only");
  view.Property->ShadeOff();
  compare(f, f, f, 1.0, "AmbientOnly, unlit, O = 0.4");
  view.Property->ShadeOn();
  view.Property->SetAmbient(0.1);
  view.Property->SetDiffuse(0.7);
  view.Property->SetSpecular(0.2);
  view.Shading->AmbientOnlyOff();

  // A split O, seen along -z in parallel projection: image columns and x agree, and the rays
  // of a column stay on one side.  Nearest sampling of O puts the change at the volume's
  // middle plane (between voxels 31 and 32); 3 columns (about 2.5 voxels at this zoom) on
  // either side of its image are left out, for the rounding of the projection.
  vtkCamera* camera = view.Renderer->GetActiveCamera();
  camera->SetPosition(0.0, 0.0, 1.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->ParallelProjectionOn();
  view.Renderer->ResetCamera();
  const int middle = vessels->GetDimensions()[0] / 2;
  view.Shading->SetObscuranceImage(Obscurance(
    vessels, [middle](int x) { return x < middle ? 1.0f : 0.3f; }, white));
  view.Shading->SetInterpolationTypeToNearest();
  double world[4] = { vessels->GetCenter()[0], vessels->GetCenter()[1], vessels->GetCenter()[2],
    1.0 };
  view.Renderer->SetWorldPoint(world);
  view.Renderer->WorldToDisplay();
  const int split = static_cast<int>(std::lround(view.Renderer->GetDisplayPoint()[0]));
  const double g = TexelFactor(0.3);
  compare(1.0, 1.0, 1.0, 0.0, "split O: the -x half (O = 1) is plain", 0, split - 3);
  compare(g, g, g, 1.0, "split O: the +x half is 0.3 x plain", split + 3, width);
  view.Shading->SetInterpolationTypeToLinear();
  camera->ParallelProjectionOff();
  view.ObliqueCamera();

  // Spectral: a factor per channel.
  const float spectral[3] = { 1.0f, 0.6f, 0.3f };
  view.Shading->SetObscuranceImage(Obscurance(
    vessels, [](int) { return 1.0f; }, spectral));
  view.Shading->SetModeToSpectral();
  compare(TexelFactor(spectral[0]), TexelFactor(spectral[1]), TexelFactor(spectral[2]), 1.0,
    "Spectral, SO = (1, 0.6, 0.3)");
  view.Shading->SetModeToModulate();

  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
