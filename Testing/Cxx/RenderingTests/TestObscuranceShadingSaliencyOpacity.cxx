// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The GPU saliency-opacity modes (Multiply; ThresholdGain with gain 1 and 2) equal
// vtkImageSaliencyOpacity followed by a plain rendering of its "ModulatedOpacity", on a 64^3
// vessel phantom whose saliency comes from vtkImageSaliency.  The plain rendering draws a
// two-component volume (scalar, modulated opacity) with dependent components: colour from the
// scalar through the same colour function, opacity from the modulated opacity through the
// identity.  For the two paths to sample the same values:
// - nearest sampling of the volume and of the saliency texture (same dimensions, same texel);
// - the saliency rounded to the 8-bit levels the shading's texture stores, so that both
//   paths use the same S, and a threshold (0.21) that is not one of those levels;
// - a sample distance equal to the opacity unit distance (1): VTK corrects the looked-up
//   opacity a into 1 - (1 - a)^(sample distance / unit distance), which the GPU path applies
//   before the saliency and the CPU path after it; with the ratio 1 both are a (a sample
//   distance of 0.5 gave differences of up to 63 levels);
// - no shading (with dependent components VTK takes the normals from the second component).
// What remains differs: the opacity comes from two lookup tables (VTK's 1D textures of the
// opacity function, linearly interpolated, and of the identity), the two volumes are stored
// in different texture formats (8-bit and float), and the framebuffer rounds to 8 bits.  The
// tolerance, 2 levels per value and a mean below 0.05 levels, covers that (measured with
// llvmpipe: largest 1-2, mean below 0.02); the modes themselves change hundreds of values by
// more than 2 levels, by up to 150 and more.
#include "ObscuranceShadingTestUtilities.h"

#include "vtkImageSaliency.h"
#include "vtkImageSaliencyOpacity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace
{
using Pixels = std::vector<unsigned char>;

struct Difference
{
  int Maximum = 0;
  double Mean = 0.0;
  std::size_t Beyond2 = 0; ///< values that differ by more than 2 levels
};

Difference Compare(const Pixels& a, const Pixels& b)
{
  Difference d;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    const int e = std::abs(int(a[i]) - int(b[i]));
    d.Maximum = std::max(d.Maximum, e);
    d.Mean += e;
    d.Beyond2 += e > 2;
  }
  d.Mean /= static_cast<double>(std::max<std::size_t>(1, a.size()));
  return d;
}

/// (scalar, modulated opacity) as a two-component float volume.
vtkSmartPointer<vtkImageData> ScalarAndOpacity(vtkImageData* volume, vtkDataArray* opacity)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->CopyStructure(volume);
  vtkNew<vtkFloatArray> values;
  values->SetName("ScalarAndOpacity");
  values->SetNumberOfComponents(2);
  values->SetNumberOfTuples(volume->GetNumberOfPoints());
  vtkDataArray* scalars = volume->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    values->SetComponent(i, 0, scalars->GetComponent(i, 0));
    values->SetComponent(i, 1, opacity->GetComponent(i, 0));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}
} // namespace

int TestObscuranceShadingSaliencyOpacity(int, char*[])
{
  using namespace ObscuranceShadingTest;
  const int width = 128;
  const double sampleDistance = 1.0; // = the opacity unit distance (see above)
  auto vessels = VesselPhantom(64);

  // The saliency of the obscurance (vtkImageSaliency, in [0, 1]), rounded to 8-bit levels.
  vtkNew<vtkPiecewiseFunction> obscuranceOpacity;
  vtkNew<vtkColorTransferFunction> unused;
  VesselTransferFunctions(unused, obscuranceOpacity);
  auto obscurance =
    ComputeObscurance(vessels, vtkImageObscurance::SquareRoot, obscuranceOpacity, nullptr, 12);
  vtkNew<vtkImageSaliency> saliencyFilter;
  saliencyFilter->SetInputData(obscurance);
  saliencyFilter->Update();
  vtkDataArray* computed = saliencyFilter->GetOutput()->GetPointData()->GetArray("Saliency");
  bool ok = Check(computed != nullptr, "vtkImageSaliency gives a saliency");
  if (!ok)
  {
    return EXIT_FAILURE;
  }
  auto saliency = ConstantObscurance(vessels, 1.0f, /*spectral=*/false, /*saliency=*/0.0f);
  auto* levels = vtkFloatArray::SafeDownCast(saliency->GetPointData()->GetArray("Saliency"));
  double above = 0.0;
  for (vtkIdType i = 0; i < levels->GetNumberOfTuples(); ++i)
  {
    const double s = std::floor(computed->GetComponent(i, 0) * 255.0 + 0.5) / 255.0;
    levels->SetValue(i, static_cast<float>(s));
    above += s >= 0.21;
  }
  std::printf("saliency >= 0.21 in %.1f%% of the voxels\n",
    100.0 * above / static_cast<double>(levels->GetNumberOfTuples()));

  // The GPU path: O = 1 (no darkening), the saliency modulating the opacity.
  vtkNew<vtkRenderWindow> gpuWindow;
  SetupWindow(gpuWindow, width, width);
  VolumeView gpu;
  VesselTransferFunctions(gpu.Colour, gpu.Opacity);
  gpu.Opacity->RemoveAllPoints(); // translucent, so that opacity changes show through
  gpu.Opacity->AddPoint(0.0, 0.0);
  gpu.Opacity->AddPoint(40.0, 0.0);
  gpu.Opacity->AddPoint(100.0, 0.3);
  gpu.Opacity->AddPoint(255.0, 0.6);
  gpu.Setup(vessels, gpuWindow, 0.0, 1.0, sampleDistance);
  gpu.Property->ShadeOff();
  gpu.Property->SetInterpolationTypeToNearest();
  gpu.Property->SetScalarOpacityUnitDistance(0, sampleDistance);
  gpu.ObliqueCamera();
  gpu.Shading->SetVolume(gpu.Volume);
  gpu.Shading->SetObscuranceImage(saliency); // its "Obscurance" is 1, its "Saliency" S
  gpu.Shading->SetInterpolationTypeToNearest();

  // The CPU path: vtkImageSaliencyOpacity, then a plain rendering from the same camera.
  vtkNew<vtkImageSaliencyOpacity> cpuFilter;
  cpuFilter->SetInputData(vessels);
  cpuFilter->SetSaliencyInputData(saliency);
  cpuFilter->SetOpacityTransferFunction(gpu.Opacity);
  vtkNew<vtkRenderWindow> cpuWindow;
  SetupWindow(cpuWindow, width, width);
  VolumeView cpu;
  cpu.Colour->DeepCopy(gpu.Colour);
  cpu.Opacity->AddPoint(0.0, 0.0);
  cpu.Opacity->AddPoint(1.0, 1.0);
  cpu.Property->SetIndependentComponents(false);
  cpu.Setup(vessels, cpuWindow, 0.0, 1.0, sampleDistance);
  cpu.Property->ShadeOff();
  cpu.Property->SetInterpolationTypeToNearest();
  cpu.Property->SetScalarOpacityUnitDistance(0, sampleDistance);
  cpu.Property->SetScalarOpacityUnitDistance(1, sampleDistance);
  cpu.Renderer->SetActiveCamera(gpu.Renderer->GetActiveCamera());

  gpu.Shading->EnabledOff();
  gpuWindow->Render();
  const Pixels unmodulated = Capture(gpuWindow);
  gpu.Shading->EnabledOn();

  struct Case
  {
    const char* Name;
    int Mode;
    double Gain;
  };
  for (const Case& mode : { Case{ "Multiply", vtkImageSaliencyOpacity::Multiply, 1.0 },
         Case{ "ThresholdGain 0.21 x 1", vtkImageSaliencyOpacity::ThresholdGain, 1.0 },
         Case{ "ThresholdGain 0.21 x 2", vtkImageSaliencyOpacity::ThresholdGain, 2.0 } })
  {
    const std::string what = mode.Name;
    if (mode.Mode == vtkImageSaliencyOpacity::Multiply)
    {
      gpu.Shading->SetSaliencyOpacityModeToMultiply();
      cpuFilter->SetModeToMultiply();
    }
    else
    {
      gpu.Shading->SetSaliencyOpacityModeToThresholdGain();
      cpuFilter->SetModeToThresholdGain();
    }
    gpu.Shading->SetSaliencyThreshold(0.21);
    gpu.Shading->SetSaliencyGain(mode.Gain);
    cpuFilter->SetThreshold(0.21);
    cpuFilter->SetGain(mode.Gain);
    cpuFilter->Update();
    vtkDataArray* modulated = cpuFilter->GetOutput()->GetPointData()->GetArray("ModulatedOpacity");
    ok &= Check(modulated != nullptr, what + ": vtkImageSaliencyOpacity ran");
    if (!modulated)
    {
      continue;
    }
    cpu.Mapper->SetInputData(ScalarAndOpacity(vessels, modulated));

    gpuWindow->Render();
    ok &= Check(gpu.Shading->IsActive(), what + ": the GPU mode is active");
    const Pixels onGpu = Capture(gpuWindow);
    cpuWindow->Render();
    const Pixels onCpu = Capture(cpuWindow);
    const Difference d = Compare(onGpu, onCpu);
    const Difference effect = Compare(onGpu, unmodulated);
    std::printf("%s: GPU against CPU + plain rendering: largest %d levels, mean %.4f; "
                "against the unmodulated image: largest %d, %zu values by more than 2\n",
      what.c_str(), d.Maximum, d.Mean, effect.Maximum, effect.Beyond2);
    ok &=
      Check(effect.Maximum >= 50 && effect.Beyond2 >= 300, what + ": the mode changes the image");
    ok &= Check(d.Maximum <= 2 && d.Mean < 0.05, what + ": GPU equals CPU + plain rendering");
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
