// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Interactive obscurance viewer: the paper's interactive editing (Ruiz et al. 2008, section
// 5.1).  A render window with sliders for low, high and the opacity transfer function's
// threshold and window, and keys for the shading mode, the rho function, the number of
// directions, dmax and a help overlay.
//
// Low and high are shader uniforms and show on the next frame.  Everything else that
// changes the obscurance (the opacity function, rho, dmax, the directions) recomputes it in
// a background thread, so the window never blocks: while a slider moves the obscurance is
// recomputed as a PREVIEW, an approximation (vtkImageObscurancePreview: the exact
// obscurance, with the coarse number of directions (12), of the density averaged over 2x2x2
// blocks, on the coarse grid, which the shading upsamples on the GPU; 3x3x3 or 4x4x4 when
// previews take longer than --preview-budget), and when it stops it
// is computed exactly at full resolution with the fine number (162).  --no-preview makes
// the coarse stage full-resolution too (exact, 12 directions).  A newer request cancels a
// running computation (AbortExecute), and the main thread swaps each result in from a
// repeating timer.
//
// The files: ObscuranceViewerOptions (--help and the parse), ObscuranceViewerScene (the
// volume and its transfer-function defaults), ObscuranceViewerWindow (the window and its
// controls), ObscuranceWorker (the background computation), ObscuranceViewerTest (--test,
// the scripted interaction the test suite runs).
#include "ObscuranceViewerOptions.h"
#include "ObscuranceViewerScene.h"
#include "ObscuranceViewerWindow.h"

#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkSmartPointer.h"

#include <cstdlib>
#include <iostream>

namespace
{
/// --print-geometry: what the viewer renders, in numbers, without a window.
int PrintGeometry(const ObscuranceViewerOptions& o)
{
  vtkSmartPointer<vtkImageData> volume;
  ObscuranceViewerScene scene;
  if (!scene.Load(o, volume))
  {
    return 2;
  }
  const int* d = volume->GetDimensions();
  const double* origin = volume->GetOrigin();
  const double* spacing = volume->GetSpacing();
  const double* m = volume->GetDirectionMatrix()->GetData();
  std::cout.precision(10);
  std::cout << "{\"dimensions\": [" << d[0] << ", " << d[1] << ", " << d[2] << "], \"origin\": ["
            << origin[0] << ", " << origin[1] << ", " << origin[2] << "], \"spacing\": ["
            << spacing[0] << ", " << spacing[1] << ", " << spacing[2] << "], \"direction\": [";
  for (int i = 0; i < 9; ++i)
  {
    std::cout << (i ? ", " : "") << m[i];
  }
  std::cout << "], \"range\": [" << scene.Range[0] << ", " << scene.Range[1] << "]}\n";
  return EXIT_SUCCESS;
}
} // namespace

int main(int argc, char* argv[])
{
  ObscuranceViewerOptions options;
  int status = EXIT_SUCCESS;
  if (!ParseObscuranceViewerOptions(argc, argv, options, status))
  {
    return status;
  }
  if (options.PrintGeometry)
  {
    return PrintGeometry(options);
  }
  if (!std::getenv("DISPLAY") || !*std::getenv("DISPLAY"))
  {
    std::cerr << "No X display: the viewer needs one (for a test without one: xvfb-run -a "
                 "-s \"-screen 0 1280x1024x24\" "
              << argv[0] << " --test)\n";
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkImageData> volume;
  ObscuranceViewerScene scene;
  if (!scene.Load(options, volume))
  {
    return 2; // bad input, as the obscurance program
  }
  ObscuranceViewerWindow viewer(options, volume, scene);
  return viewer.Run();
}
