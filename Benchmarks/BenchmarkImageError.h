// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Image-space error of an approximate obscurance: the same volume rendered (GPU ray casting,
// vtkObscuranceVolumeShading, Modulate) with an exact obscurance and with an approximate one
// (the approximation may be on a coarser grid: the shading samples it through its texture
// transform), same view, and the per-pixel difference over the visible pixels.  Needs an X
// display (xvfb-run); offscreen window.
#ifndef BenchmarkImageError_h
#define BenchmarkImageError_h

#include "vtkObscuranceVolumeShading.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace Bench
{
struct ImageError
{
  bool Valid = false;
  std::string Why;                   // when not valid
  double Mean = 0, P99 = 0, Max = 0; // 8-bit levels, per pixel: mean |difference| of R, G, B
  long VisiblePixels = 0;            // pixels not background in either image
  long Pixels = 0;
};

/// Renders `volume` with `exact` then `approximate` as its obscurance and compares.
inline ImageError RenderedObscuranceError(vtkImageData* volume, vtkPiecewiseFunction* opacity,
  vtkColorTransferFunction* colour, vtkImageData* exact, vtkImageData* approximate, int size)
{
  ImageError result;
  if (!std::getenv("DISPLAY"))
  {
    result.Why = "no X display (run under xvfb-run)";
    return result;
  }
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(size, size);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  window->AddRenderer(renderer);
  vtkNew<vtkGPUVolumeRayCastMapper> mapper;
  mapper->SetInputData(volume);
  mapper->AutoAdjustSampleDistancesOff();
  const double* s = volume->GetSpacing();
  mapper->SetSampleDistance(0.5 * std::min({ s[0], s[1], s[2] }));
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(colour);
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();
  vtkNew<vtkVolume> prop;
  prop->SetMapper(mapper);
  prop->SetProperty(property);
  renderer->AddVolume(prop);
  // A CT head seen from the front and a little from the side (VTK's LPS volumes: -y front).
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, -1, 0);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCamera();
  camera->Azimuth(30);
  camera->Elevation(10);
  camera->OrthogonalizeViewUp();
  renderer->ResetCamera();

  vtkNew<vtkObscuranceVolumeShading> shading;
  shading->SetVolume(prop);
  auto capture = [&](vtkImageData* obscurance, std::vector<unsigned char>& rgb)
  {
    shading->SetObscuranceImage(obscurance);
    window->Render();
    if (!shading->IsActive())
    {
      result.Why = std::string("the shading was refused: ") + shading->GetRefusalReason();
      return false;
    }
    vtkNew<vtkUnsignedCharArray> pixels;
    window->GetPixelData(0, 0, size - 1, size - 1, 0, pixels, 0);
    rgb.assign(pixels->GetPointer(0), pixels->GetPointer(0) + pixels->GetNumberOfValues());
    return true;
  };
  std::vector<unsigned char> a, b;
  if (!capture(exact, a) || !capture(approximate, b) || a.size() != b.size())
  {
    return result;
  }
  std::vector<double> differences;
  for (std::size_t p = 0; p + 2 < a.size(); p += 3)
  {
    const bool visible = a[p] || a[p + 1] || a[p + 2] || b[p] || b[p + 1] || b[p + 2];
    if (visible)
    {
      double d = 0;
      for (int c = 0; c < 3; ++c)
      {
        d += std::abs(int(a[p + c]) - int(b[p + c]));
      }
      differences.push_back(d / 3.0);
    }
  }
  result.Pixels = static_cast<long>(a.size() / 3);
  result.VisiblePixels = static_cast<long>(differences.size());
  if (differences.empty())
  {
    result.Why = "nothing visible";
    return result;
  }
  double sum = 0;
  for (double d : differences)
  {
    sum += d;
  }
  std::sort(differences.begin(), differences.end());
  result.Mean = sum / differences.size();
  result.P99 = differences[static_cast<std::size_t>(0.99 * (differences.size() - 1))];
  result.Max = differences.back();
  result.Valid = true;
  return result;
}
} // namespace Bench

#endif
