// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Textures and uniforms hold on every frame: the first one (install + shader build), frames
// that reuse the shader, frames after a rebuild forced by us (AmbientOnly) or by VTK (the
// volume property's Shade), and parameter changes that must not rebuild.  VTK 9.1 raises
// UpdateShaderEvent only on frames that reuse the shader, which tells the two apart.
// Also checks what enters the shader for each feature.
#include "ObscuranceShadingTestUtilities.h"

#include "vtkShader.h"
#include "vtkShaderProgram.h"

#include <functional>
#include <string>
#include <vector>

namespace
{
bool SourceHas(vtkShaderProgram* program, const char* text)
{
  return program && program->GetFragmentShader() &&
    program->GetFragmentShader()->GetSource().find(text) != std::string::npos;
}
} // namespace

int TestObscuranceShadingFrames(int, char*[])
{
  using namespace ObscuranceShadingTest;
  vtkNew<vtkRenderWindow> window;
  SetupWindow(window, 128, 128);
  auto cube = CubePhantom(48);
  VolumeView view;
  CubeTransferFunctions(view.Colour, view.Opacity);
  view.Property->SetInterpolationTypeToNearest();
  view.Setup(cube, window, 0.0, 1.0, 0.5);
  view.CubeCamera();
  // Square root, not AllOrNothing: with rho = 0 the spectral obscurance is the ambient colour
  // times O, and Spectral frames would equal Modulate frames.
  auto obscurance =
    ComputeObscurance(cube, vtkImageObscurance::SquareRoot, view.Opacity, view.Colour, 12);
  ShaderEventCounter events(view.Mapper);
  bool ok = true;

  window->Render();
  const auto plain = Capture(window);

  view.Shading->SetVolume(view.Volume);
  view.Shading->SetObscuranceImage(obscurance);
  view.Shading->SetModeToSpectral(); // the first settings (the default mode is Modulate)
  int count = events.Count;
  window->Render(); // installs: the shader is rebuilt, no UpdateShaderEvent
  const auto first = Capture(window);
  ok &= Check(events.Count == count, "the install frame rebuilds the shader");
  ok &= Check(view.Shading->IsActive(), "active after the first frame");
  ok &= Check(CountDifferences(first, plain) > 0, "obscurance shows on the first frame");

  window->Render();
  ok &= Check(events.Count == count + 1, "the second frame reuses the shader");
  ok &= Check(Capture(window) == first, "second frame == first frame");
  ok &= Check(SourceHas(events.Program, "obsc_vtkComputeLighting"), "wrapper installed");
  ok &= Check(SourceHas(events.Program, "obsc_spectralTexture"), "spectral code with SO");
  ok &= Check(!SourceHas(events.Program, "obsc_saliency"), "no saliency code without saliency");
  ok &= Check(!SourceHas(events.Program, "g_obscAmbient"), "no AmbientOnly code when off");

  // Uniform parameters: next frame, no rebuild.
  struct Step
  {
    const char* What;
    std::function<void()> Apply;
  };
  const std::vector<Step> uniformSteps = {
    { "Low/High 0.5, 0.8", [&] { view.Shading->SetLowHigh(0.5, 0.8); } },
    { "Low = High = 0.7", [&] { view.Shading->SetLowHigh(0.7, 0.7); } },
    { "ObscuranceOnly",
      [&]
      {
        view.Shading->SetLowHigh(0.0, 1.0);
        view.Shading->SetModeToObscuranceOnly();
      } },
    { "Modulate", [&] { view.Shading->SetModeToModulate(); } },
  };
  auto previous = first;
  for (const auto& step : uniformSteps)
  {
    count = events.Count;
    step.Apply();
    window->Render();
    const auto image = Capture(window);
    ok &= Check(events.Count == count + 1, std::string(step.What) + ": no shader rebuild");
    ok &= Check(CountDifferences(image, previous) > 0, std::string(step.What) + ": shows");
    previous = image;
  }
  ok &= Check(CountDifferences(previous, first) > 0, "Modulate differs from Spectral");
  view.Shading->SetModeToSpectral();
  count = events.Count;
  window->Render();
  ok &= Check(events.Count == count + 1, "back to Spectral: no rebuild");
  ok &= Check(Capture(window) == first, "back to the first settings: the first image");

  // A rebuild we force: AmbientOnly changes the emitted code.
  view.Shading->AmbientOnlyOn();
  count = events.Count;
  window->Render();
  const auto ambient = Capture(window);
  ok &= Check(events.Count == count, "AmbientOnly rebuilds the shader");
  ok &= Check(CountDifferences(ambient, first) > 0 && CountDifferences(ambient, plain) > 0,
    "AmbientOnly: between plain and full modulation");
  window->Render();
  ok &= Check(events.Count == count + 1, "AmbientOnly: next frame reuses the shader");
  ok &= Check(SourceHas(events.Program, "g_obscAmbient * in_ambient"), "ambient term patched");
  ok &= Check(Capture(window) == ambient, "frame after the rebuild == the rebuild frame");
  view.Shading->AmbientOnlyOff();
  window->Render();
  ok &= Check(Capture(window) == first, "AmbientOnly off: the first image again");

  // A rebuild VTK decides (the volume property changed): textures still bound.
  view.Property->ShadeOff();
  count = events.Count;
  window->Render();
  const auto unlit = Capture(window);
  ok &= Check(events.Count == count, "Shade off rebuilds the shader");
  window->Render();
  ok &= Check(Capture(window) == unlit, "unlit: frame after the rebuild == the rebuild frame");
  view.Shading->EnabledOff();
  window->Render();
  ok &= Check(CountDifferences(Capture(window), unlit) > 0, "unlit: obscurance shows");
  view.Shading->EnabledOn();
  view.Property->ShadeOn();
  window->Render();
  ok &= Check(Capture(window) == first, "Shade on again: the first image");

  // Disabled: exactly the plain rendering; enabled again: the first image.
  view.Shading->EnabledOff();
  window->Render();
  ok &= Check(Capture(window) == plain, "disabled: exactly the plain image");
  ok &= Check(!view.Shading->IsActive(), "disabled: not active");
  window->Render();
  ok &= Check(!SourceHas(events.Program, "obsc_"), "disabled: nothing of ours in the shader");
  view.Shading->EnabledOn();
  window->Render();
  ok &= Check(Capture(window) == first, "enabled again: the first image");

  // Without the spectral array, no spectral code; with saliency on, saliency code.
  auto grey = vtkSmartPointer<vtkImageData>::New();
  grey->CopyStructure(obscurance);
  grey->GetPointData()->AddArray(obscurance->GetPointData()->GetArray("Obscurance"));
  vtkNew<vtkFloatArray> saliency;
  saliency->SetName("Saliency");
  saliency->SetNumberOfTuples(grey->GetNumberOfPoints());
  saliency->FillValue(1.0f);
  grey->GetPointData()->AddArray(saliency);
  view.Shading->SetObscuranceImage(grey);
  view.Shading->SetModeToModulate();
  window->Render();
  window->Render();
  ok &= Check(!SourceHas(events.Program, "obsc_spectralTexture"), "no spectral code without SO");
  ok &= Check(!SourceHas(events.Program, "obsc_saliency"), "no saliency code while NoSaliency");
  const auto greyImage = Capture(window);
  view.Shading->SetSaliencyOpacityModeToMultiply();
  count = events.Count;
  window->Render();
  ok &= Check(events.Count == count, "saliency on rebuilds the shader");
  ok &= Check(Capture(window) == greyImage, "saliency 1 x opacity: same image");
  window->Render();
  ok &= Check(SourceHas(events.Program, "obsc_saliencyMode"), "saliency code when on");
  view.Shading->SetSaliencyOpacityModeToThresholdGain();
  view.Shading->SetSaliencyThreshold(0.5);
  count = events.Count;
  window->Render();
  ok &= Check(events.Count == count + 1, "Multiply -> ThresholdGain: no rebuild");
  ok &= Check(Capture(window) == greyImage, "saliency 1 above threshold, gain 1: same image");
  view.Shading->SetSaliencyGain(0.0);
  window->Render();
  ok &= Check(events.Count == count + 2, "gain: no rebuild");
  ok &= Check(MeanLuminance(Capture(window), 128, 64, 64, 64) < 0.5, "gain 0: all transparent");

  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
