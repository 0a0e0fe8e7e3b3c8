// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// A shading connected to the obscurance filter's output port follows the pipeline: an
// upstream change (a new input size, an edited transfer function) shows on the next frame
// with no manual Update(), where a shading given the filter's output image would refuse
// (old dimensions) or show the stale obscurance.
#include "ObscuranceShadingTestUtilities.h"

#include <vtkImageObscurance.h>
#include <vtkImageResize.h>
#include <vtkTrivialProducer.h>

int TestObscuranceShadingConnection(int, char*[])
{
  using namespace ObscuranceShadingTest;
  vtkNew<vtkRenderWindow> window;
  SetupWindow(window, 128, 128);
  auto vessels = VesselPhantom(48);
  vtkNew<vtkImageResize> resize; // the volume of the scene, resized upstream below
  resize->SetInputData(vessels);
  resize->SetOutputDimensions(48, 48, 48);
  VolumeView view;
  VesselTransferFunctions(view.Colour, view.Opacity);
  view.Setup(vessels, window);
  view.Mapper->SetInputConnection(resize->GetOutputPort());
  view.ObliqueCamera();
  vtkNew<vtkImageObscurance> obscurance;
  obscurance->SetInputConnection(resize->GetOutputPort());
  obscurance->SetNumberOfDirections(12);
  obscurance->SetMaxDistance(6.0);
  obscurance->SetDensityModeToOpacity();
  obscurance->SetOpacityTransferFunction(view.Opacity);
  view.Shading->SetVolume(view.Volume);
  view.Shading->SetObscuranceConnection(obscurance->GetOutputPort());
  MessageCatcher messages(view.Shading);
  bool ok = true;

  window->Render();
  ok &= Check(view.Shading->IsActive(), "the connected shading applies on the first frame");
  const auto first = Capture(window);

  // Upstream change of size: the mapper and the shading both follow.
  resize->SetOutputDimensions(40, 40, 40);
  window->Render();
  ok &= Check(view.Shading->IsActive(),
    std::string("a new input size is followed (refusal: ") + view.Shading->GetRefusalReason() +
      ")");
  ok &= Check(obscurance->GetOutput()->GetDimensions()[0] == 40, "the filter was updated");

  // An in-place edit of the opacity function: a new obscurance, no manual update.
  resize->SetOutputDimensions(48, 48, 48);
  window->Render();
  ok &= Check(Capture(window) == first, "back to the first size, the first image");
  const vtkMTimeType before = obscurance->GetOutput()->GetMTime();
  view.Opacity->AddPoint(100.0, 0.9);
  window->Render();
  ok &= Check(obscurance->GetOutput()->GetMTime() > before,
    "an edited transfer function re-executes the connected filter");
  ok &= Check(view.Shading->IsActive(), "still active after the edit");

  // A producer whose output is not an image is refused with a message, not a crash.
  vtkNew<vtkTrivialProducer> notAnImage;
  notAnImage->SetOutput(vtkNew<vtkPiecewiseFunction>());
  view.Shading->SetObscuranceConnection(notAnImage->GetOutputPort());
  window->Render();
  ok &= Check(!view.Shading->IsActive() && messages.ErrorContains("not a vtkImageData"),
    "a connection that gives no image is refused with a reason");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
