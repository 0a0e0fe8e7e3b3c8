// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Set-ups the shading cannot honour are refused with a clear error and the volume then
// renders exactly as without obscurance: block splitting (SetPartitions), an obscurance of
// other dimensions, a missing array, a CPU mapper.  Missing optional data gives a warning
// and a graceful fallback.  Fixing the set-up brings the shading back.
#include "ObscuranceShadingTestUtilities.h"

#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"

#include <string>

int TestObscuranceShadingRefusal(int, char*[])
{
  using namespace ObscuranceShadingTest;
  vtkNew<vtkRenderWindow> window;
  SetupWindow(window, 128, 128);
  auto cube = CubePhantom(48);
  VolumeView view;
  CubeTransferFunctions(view.Colour, view.Opacity);
  view.Property->SetInterpolationTypeToNearest();
  view.Setup(cube, window);
  view.CubeCamera();
  auto obscurance =
    ComputeObscurance(cube, vtkImageObscurance::AllOrNothing, view.Opacity, nullptr, 12);
  MessageCatcher messages(view.Shading);
  bool ok = true;

  window->Render();
  const auto plain = Capture(window);
  view.Shading->SetVolume(view.Volume);
  view.Shading->SetObscuranceImage(obscurance);
  window->Render();
  const auto shaded = Capture(window);
  ok &= Check(view.Shading->IsActive() && messages.Errors.empty(), "a valid set-up is accepted");
  ok &= Check(CountDifferences(shaded, plain) > 0, "obscurance shows");

  // Block splitting: the obscurance would be sampled at block-relative coordinates.
  auto* glMapper = vtkOpenGLGPUVolumeRayCastMapper::SafeDownCast(view.Mapper);
  ok &= Check(glMapper != nullptr, "the GPU mapper is the OpenGL one");
  glMapper->SetPartitions(2, 1, 1);
  cube->Modified(); // partitions apply when the volume is (re)loaded
  window->Render();
  ok &= Check(messages.ErrorContains("2 x 1 x 1 blocks"), "block splitting is refused");
  ok &= Check(!view.Shading->IsActive(), "refused: not active");
  ok &=
    Check(std::string(view.Shading->GetRefusalReason()).find("SetPartitions") != std::string::npos,
      "the reason names SetPartitions");
  const auto partitioned = Capture(window);
  view.Shading->EnabledOff();
  window->Render();
  ok &= Check(Capture(window) == partitioned, "refused: exactly the plain (partitioned) image");
  view.Shading->EnabledOn();
  const std::size_t errors = messages.Errors.size();
  window->Render();
  ok &= Check(messages.Errors.size() == errors, "the same refusal is reported once");
  glMapper->SetPartitions(1, 1, 1);
  cube->Modified();
  window->Render();
  ok &= Check(view.Shading->IsActive(), "one block again: active again");
  ok &= Check(Capture(window) == shaded, "one block again: the shaded image");

  // Dimensions that differ from the volume's.
  auto small = CubePhantom(32);
  auto smallObscurance = ComputeObscurance(small, 0, view.Opacity, nullptr, 12);
  view.Shading->SetObscuranceImage(smallObscurance);
  window->Render();
  ok &= Check(messages.ErrorContains("dimensions 32 x 32 x 32"), "other dimensions refused");
  ok &= Check(Capture(window) == plain, "other dimensions: the plain image");

  // No obscurance array.
  view.Shading->SetObscuranceImage(obscurance);
  view.Shading->SetObscuranceArrayName("NoSuchArray");
  window->Render();
  ok &= Check(messages.ErrorContains("'NoSuchArray'"), "missing array refused");
  ok &= Check(Capture(window) == plain, "missing array: the plain image");
  view.Shading->SetObscuranceArrayName("Obscurance");
  window->Render();
  ok &= Check(Capture(window) == shaded, "array back: the shaded image");

  // Optional data missing: warnings and fallbacks, no error.
  const std::size_t errorsBefore = messages.Errors.size();
  view.Shading->SetModeToSpectral(); // no SpectralObscurance array here
  window->Render();
  ok &= Check(!messages.Warnings.empty(), "Spectral without SO warns");
  ok &= Check(Capture(window) == shaded, "Spectral without SO renders as Modulate");
  view.Shading->SetModeToModulate();
  view.Shading->SetSaliencyOpacityModeToMultiply(); // no saliency array
  window->Render();
  ok &= Check(messages.Warnings.size() >= 2, "saliency without an array warns");
  ok &= Check(Capture(window) == shaded, "saliency without an array: opacity unchanged");
  ok &= Check(messages.Errors.size() == errorsBefore, "fallbacks are not errors");
  view.Shading->SetSaliencyOpacityModeToNone();

  // A CPU mapper cannot take shader replacements.
  vtkNew<vtkFixedPointVolumeRayCastMapper> cpu;
  cpu->SetInputData(cube);
  view.Volume->SetMapper(cpu);
  ok &= Check(messages.ErrorContains("vtkFixedPointVolumeRayCastMapper"), "CPU mapper refused");
  view.Volume->SetMapper(view.Mapper);
  window->Render();
  ok &= Check(view.Shading->IsActive(), "GPU mapper again: active");
  ok &= Check(Capture(window) == shaded, "GPU mapper again: the shaded image");

  for (const auto& e : messages.Errors)
  {
    std::printf("(expected) %s", e.c_str());
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
