// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// An obscurance on a coarser grid (vtkImageObscurancePreview's) is sampled through the affine
// map between the two grids' texture coordinates: the image equals, within 8-bit tolerance,
// the one rendered with the same obscurance upsampled on the CPU (trilinear, clamped at the
// edges as GL_CLAMP_TO_EDGE) and given at full resolution.  A grid that does not cover the
// volume is refused.
#include "ObscuranceShadingTestUtilities.h"

#include "vtkImageObscurancePreview.h"

#include <cmath>
#include <string>

namespace
{
/// `coarse` trilinearly interpolated at the points of `fine`, clamped to its point bounds.
vtkSmartPointer<vtkImageData> Upsample(vtkImageData* coarse, vtkImageData* fine)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->CopyStructure(fine);
  vtkNew<vtkFloatArray> values;
  values->SetName("Obscurance");
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  int n[3], N[3];
  image->GetDimensions(n);
  coarse->GetDimensions(N);
  vtkDataArray* in = coarse->GetPointData()->GetArray("Obscurance");
  auto at = [&](int i, int j, int k) { return in->GetComponent((k * N[1] + j) * N[0] + i, 0); };
  vtkIdType id = 0;
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x, ++id)
      {
        const int p[3] = { x, y, z };
        int i0[3], i1[3];
        double w[3];
        for (int c = 0; c < 3; ++c)
        {
          const double world = fine->GetOrigin()[c] + p[c] * fine->GetSpacing()[c];
          double u = (world - coarse->GetOrigin()[c]) / coarse->GetSpacing()[c];
          u = std::min(std::max(u, 0.0), N[c] - 1.0);
          i0[c] = std::min(static_cast<int>(std::floor(u)), N[c] - 1);
          i1[c] = std::min(i0[c] + 1, N[c] - 1);
          w[c] = u - i0[c];
        }
        double v = 0.0;
        for (int corner = 0; corner < 8; ++corner)
        {
          const int a = corner & 1, b = (corner >> 1) & 1, c = (corner >> 2) & 1;
          v += (a ? w[0] : 1 - w[0]) * (b ? w[1] : 1 - w[1]) * (c ? w[2] : 1 - w[2]) *
            at(a ? i1[0] : i0[0], b ? i1[1] : i0[1], c ? i1[2] : i0[2]);
        }
        values->SetValue(id, static_cast<float>(v));
      }
  image->GetPointData()->AddArray(values);
  return image;
}
} // namespace

int TestObscuranceShadingCoarse(int, char*[])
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
  MessageCatcher messages(view.Shading);
  bool ok = true;

  vtkNew<vtkImageObscurancePreview> preview;
  preview->SetInputData(vessels);
  preview->SetDensityModeToOpacity();
  preview->SetOpacityTransferFunction(view.Opacity);
  preview->SetNumberOfDirections(12);
  // Factor 3: the 22^3 texels span 66 voxels, so the map is not the identity (with factor 2
  // and even dimensions it would be).
  preview->SetShrinkFactor(3);
  preview->SetMaxDistance(12.0);
  preview->Update();
  vtkImageData* coarse = preview->GetOutput();
  ok &= Check(coarse->GetDimensions()[0] == 22, "the preview is on the 22^3 grid");

  window->Render();
  const auto plain = Capture(window);
  view.Shading->SetVolume(view.Volume);
  view.Shading->SetObscuranceImage(coarse);
  window->Render();
  ok &= Check(view.Shading->IsActive() && messages.Errors.empty(), "a covering grid is accepted");
  const auto throughTransform = Capture(window);
  const double changed = double(CountDifferences(plain, throughTransform)) / plain.size();
  std::printf("the coarse obscurance changes %.1f%% of the image values\n", 100.0 * changed);
  ok &= Check(changed > 0.02, "the coarse obscurance shows");

  auto upsampled = Upsample(coarse, vessels);
  view.Shading->SetObscuranceImage(upsampled);
  window->Render();
  ok &= Check(view.Shading->IsActive(), "the upsampled obscurance is accepted");
  const auto onCpu = Capture(window);
  int worst = 0;
  double sum = 0.0;
  std::size_t beyond2 = 0;
  for (std::size_t i = 0; i < onCpu.size(); ++i)
  {
    const int d = std::abs(int(onCpu[i]) - int(throughTransform[i]));
    worst = std::max(worst, d);
    sum += d;
    beyond2 += d > 2;
  }
  const double mean = sum / onCpu.size(), fractionBeyond2 = double(beyond2) / onCpu.size();
  std::printf("GPU-upsampled vs CPU-upsampled: mean %.4f, max %d, %.3f%% of the values differ "
              "by more than 2 (8-bit values)\n",
    mean, worst, 100.0 * fractionBeyond2);
  // The two differ by the 8-bit quantisation of the upsampled values, the GPU's fixed-point
  // filter weights and, between fine voxels, by interpolating the CPU's fine samples instead
  // of the coarse texels (on llvmpipe: mean 0.002, max 1).  The identity map in place of
  // the right one (scale 1 instead of 64/66) gave mean 0.065, max 19.
  ok &= Check(mean < 0.02 && fractionBeyond2 < 0.001 && worst <= 4,
    "through the transform = CPU upsampling, within 8-bit tolerance");

  // The same coarse obscurance with a copy of its first x layer in front (origin one coarse
  // spacing lower): a non-zero shift in the map, and the same function where the volume is
  // (clamping repeated the first layer before), so the same image.
  vtkNew<vtkImageData> padded;
  int N[3];
  coarse->GetDimensions(N);
  padded->SetDimensions(N[0] + 1, N[1], N[2]);
  padded->SetSpacing(coarse->GetSpacing());
  padded->SetOrigin(coarse->GetOrigin()[0] - coarse->GetSpacing()[0], coarse->GetOrigin()[1],
    coarse->GetOrigin()[2]);
  vtkNew<vtkFloatArray> paddedValues;
  paddedValues->SetName("Obscurance");
  paddedValues->SetNumberOfTuples(padded->GetNumberOfPoints());
  vtkDataArray* values = coarse->GetPointData()->GetArray("Obscurance");
  for (vtkIdType row = 0; row < static_cast<vtkIdType>(N[1]) * N[2]; ++row)
  {
    for (int x = 0; x <= N[0]; ++x)
    {
      paddedValues->SetValue(row * (N[0] + 1) + x,
        static_cast<float>(values->GetComponent(row * N[0] + std::max(x - 1, 0), 0)));
    }
  }
  padded->GetPointData()->AddArray(paddedValues);
  view.Shading->SetObscuranceImage(padded);
  window->Render();
  ok &= Check(view.Shading->IsActive(), "the padded grid is accepted");
  const auto paddedImage = Capture(window);
  int worstPadded = 0;
  for (std::size_t i = 0; i < paddedImage.size(); ++i)
  {
    worstPadded = std::max(worstPadded, std::abs(int(paddedImage[i]) - int(throughTransform[i])));
  }
  std::printf("padded grid vs the preview's own: max %d\n", worstPadded);
  ok &= Check(worstPadded <= 1, "a shifted covering grid gives the same image");

  // A coarse grid shifted by two fine voxels no longer covers the volume: refused.
  vtkNew<vtkImageData> shifted;
  shifted->ShallowCopy(coarse);
  shifted->SetOrigin(coarse->GetOrigin()[0] + 2.0, coarse->GetOrigin()[1], coarse->GetOrigin()[2]);
  view.Shading->SetObscuranceImage(shifted);
  window->Render();
  ok &= Check(messages.ErrorContains("does not cover"), "a grid that does not cover is refused");
  ok &= Check(Capture(window) == plain, "refused: the plain image");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
