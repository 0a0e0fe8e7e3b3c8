// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The concave corner of the cube phantom is darker with obscurance than without, and darker
// relative to the plain image than the middle of the floor is: pixels are read back at the
// screen positions of two points of the floor's surface.
#include "ObscuranceShadingTestUtilities.h"

#include "vtkRenderer.h"

#include <string>

namespace
{
void WorldToDisplay(vtkRenderer* renderer, double x, double y, double z, int display[2])
{
  renderer->SetWorldPoint(x, y, z, 1.0);
  renderer->WorldToDisplay();
  const double* d = renderer->GetDisplayPoint();
  display[0] = static_cast<int>(d[0] + 0.5);
  display[1] = static_cast<int>(d[1] + 0.5);
}
} // namespace

int TestObscuranceShadingCorner(int, char*[])
{
  using namespace ObscuranceShadingTest;
  const int size = 64;
  const int width = 256;
  vtkNew<vtkRenderWindow> window;
  SetupWindow(window, width, width);
  auto cube = CubePhantom(size);
  VolumeView view;
  CubeTransferFunctions(view.Colour, view.Opacity);
  view.Property->SetInterpolationTypeToNearest();
  view.Setup(cube, window, 0.0, 1.0, 0.25);
  view.CubeCamera();
  auto obscurance =
    ComputeObscurance(cube, vtkImageObscurance::SquareRoot, view.Opacity, nullptr, 42);

  window->Render();
  const auto plain = Capture(window);
  view.Shading->SetVolume(view.Volume);
  view.Shading->SetObscuranceImage(obscurance);
  window->Render();
  const auto shaded = Capture(window);
  bool ok = Check(view.Shading->IsActive(), "active");

  // The floor's top surface is z = t - 0.5 (voxel cells); the walls meet at x = y = t - 0.5.
  vtkNew<vtkImageCubePhantomSource> source;
  source->SetSize(size);
  const double t = source->GetEffectiveWallThickness();
  int corner[2];
  int middle[2];
  WorldToDisplay(view.Renderer, t + 2.0, t + 2.0, t - 0.5, corner);
  WorldToDisplay(view.Renderer, 0.7 * size, 0.7 * size, t - 0.5, middle);
  const double plainCorner = MeanLuminance(plain, width, corner[0], corner[1]);
  const double shadedCorner = MeanLuminance(shaded, width, corner[0], corner[1]);
  const double plainMiddle = MeanLuminance(plain, width, middle[0], middle[1]);
  const double shadedMiddle = MeanLuminance(shaded, width, middle[0], middle[1]);
  std::printf("corner (%d, %d): plain %.1f, obscurance %.1f; middle (%d, %d): plain %.1f, "
              "obscurance %.1f\n",
    corner[0], corner[1], plainCorner, shadedCorner, middle[0], middle[1], plainMiddle,
    shadedMiddle);

  ok &= Check(plainCorner > 20.0 && plainMiddle > 20.0, "the floor is lit at both points");
  ok &= Check(shadedCorner < plainCorner - 5.0, "the corner is darker with obscurance");
  ok &= Check(shadedCorner / plainCorner < shadedMiddle / plainMiddle - 0.05,
    "the corner is darkened more than the middle of the floor");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
