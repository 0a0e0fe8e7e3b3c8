// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The C++ API in use: every snippet of docs/api-cxx.md is a part of this program, between
// "doc:begin" and "doc:end" comments, and a test checks that the document shows them word
// for word.  The program runs each part on a phantom, checks what it gets and returns 0
// when every check holds.  The rendering part needs an X display (xvfb-run -a).
#include "ObscuranceArgumentParser.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageCubePhantomSource.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkImageSaliency.h"
#include "vtkImageSaliencyOpacity.h"
#include "vtkImageVesselTreeSource.h"
#include "vtkNew.h"
#include "vtkObscuranceVolumeShading.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTable.h"
#include "vtkViewpointSaliency.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdlib>
#include <cstring>
#include <iostream>

namespace
{
int Failures = 0;

void Check(bool condition, const char* what)
{
  std::cout << (condition ? "ok: " : "FAILED: ") << what << "\n";
  Failures += condition ? 0 : 1;
}

/// Counts the error events of an object (the bad-input part expects one).
class ErrorCounter : public vtkCommand
{
public:
  static ErrorCounter* New() { return new ErrorCounter; }
  int Count = 0;
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
};
} // namespace

int main(int argc, char* argv[])
{
  // The project's one parser, the same help and error output as every program.
  bool render = true;
  ObscuranceArgumentParser parser;
  parser.AddSwitch("--no-render", [&] { render = false; });
  parser.AddHelp("-h,--help");
  int status = EXIT_SUCCESS;
  if (!parser.ParseProgramArguments(
        argc, argv,
        [&](std::ostream& os)
        {
          os << "Usage: " << argv[0] << " [--no-render]\n"
             << "Runs the snippets of docs/api-cxx.md on phantoms and checks their results.\n";
        },
        status))
  {
    return status;
  }
  if (!render)
  {
    std::cout << "skipping the rendering part\n";
  }

  vtkNew<vtkImageCubePhantomSource> cube;
  cube->SetSize(48);

  // doc:begin obscurance
  vtkNew<vtkImageObscurance> obscurance;
  obscurance->SetInputConnection(cube->GetOutputPort());
  obscurance->SetNumberOfDirections(42);         // 12, 42 (default), 162, 642, 2562
  obscurance->SetMaxDistance(32.0);              // world units; default 64 x smallest spacing
  obscurance->SetDistanceFunctionToSquareRoot(); // the default rho
  obscurance->Update();
  vtkDataArray* o = obscurance->GetOutput()->GetPointData()->GetArray("Obscurance");
  double range[2];
  o->GetRange(range); // within [0, 1]; 1 where nothing denser is near
  // doc:end
  Check(range[0] >= 0.0 && range[1] <= 1.0 && range[0] < range[1], "obscurance in [0, 1]");

  // doc:begin opacity-spectral
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.5, 0.0);
  opacity->AddPoint(1.0, 1.0);
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(1.0, 0.1, 0.8, 0.1); // left wall green
  colour->AddRGBPoint(2.0, 0.1, 0.2, 0.9); // right wall blue
  colour->AddRGBPoint(3.0, 1.0, 1.0, 1.0); // floor white

  vtkNew<vtkImageObscurance> spectral;
  spectral->SetInputConnection(cube->GetOutputPort());
  spectral->SetDensityModeToOpacity(); // occluders: denser under the transfer function
  spectral->SetOpacityTransferFunction(opacity);
  spectral->SetColorTransferFunction(colour); // adds "SpectralObscurance" (RGB)
  spectral->Update();
  vtkDataArray* w = spectral->GetOutput()->GetPointData()->GetArray("SpectralObscurance");
  // doc:end
  Check(w && w->GetNumberOfComponents() == 3, "spectral obscurance has three components");

  // doc:begin saliency
  vtkNew<vtkImageSaliency> saliency; // 2 |grad O|, scaled to [0, 1]
  saliency->SetInputConnection(spectral->GetOutputPort());
  saliency->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Obscurance");

  vtkNew<vtkViewpointSaliency> views; // eq. 6 for 42 viewpoints on a sphere
  views->SetInputConnection(cube->GetOutputPort());
  views->SetSaliencyInputConnection(saliency->GetOutputPort());
  views->SetOpacityTransferFunction(opacity);
  views->SetNumberOfViewpoints(42);
  views->Update();
  const int best = views->GetMostSalientView();
  const double bestSaliency = views->GetOutput()->GetValueByName(best, "Saliency").ToDouble();
  vtkNew<vtkCamera> camera;
  views->PlaceCamera(camera, best); // looks at the volume's centre along -direction
  // doc:end
  Check(best >= 0 && bestSaliency > 0.0, "a most salient view");
  Check(views->GetOutput()->GetValueByName(views->GetLeastSalientView(), "Saliency").ToDouble() <=
      bestSaliency,
    "the least salient view is not more salient");

  // doc:begin saliency-opacity
  vtkNew<vtkImageSaliencyOpacity> modulated; // Fig. 7: S < 0.2 transparent, gain 2
  modulated->SetInputConnection(cube->GetOutputPort());
  modulated->SetSaliencyInputConnection(saliency->GetOutputPort());
  modulated->SetOpacityTransferFunction(opacity);
  modulated->SetModeToThresholdGain();
  modulated->SetThreshold(0.2);
  modulated->SetGain(2.0);
  modulated->Update(); // point array "ModulatedOpacity", in [0, 1]
  // doc:end
  vtkDataArray* m = modulated->GetOutput()->GetPointData()->GetArray("ModulatedOpacity");
  m->GetRange(range);
  Check(range[0] >= 0.0 && range[1] <= 1.0, "modulated opacity in [0, 1]");

  // doc:begin errors
  vtkNew<ErrorCounter> errors; // any vtkCommand observing ErrorEvent
  vtkNew<vtkImageObscurance> bad;
  bad->SetInputConnection(cube->GetOutputPort());
  bad->SetNumberOfDirections(13); // not an icosphere count
  bad->AddObserver(vtkCommand::ErrorEvent, errors);
  bad->Update(); // reports the error, RequestData fails
  const bool failed = bad->GetOutput()->GetPointData()->GetArray("Obscurance") == nullptr;
  // doc:end
  Check(failed && errors->Count >= 1, "a bad parameter is reported and gives no output");

  if (render)
  {
    if (!std::getenv("DISPLAY"))
    {
      std::cout << "no X display: run under xvfb-run -a, or pass --no-render\n";
      return EXIT_FAILURE;
    }
    vtkNew<vtkImageVesselTreeSource> vessels;
    vessels->SetSize(64);
    vessels->Update();
    vtkNew<vtkPiecewiseFunction> ramp;
    ramp->AddPoint(40.0, 0.0);
    ramp->AddPoint(100.0, 0.8);
    vtkNew<vtkImageObscurance> vesselObscurance;
    vesselObscurance->SetInputConnection(vessels->GetOutputPort());
    vesselObscurance->SetNumberOfDirections(12);
    vesselObscurance->Update();

    // doc:begin shading
    vtkNew<vtkGPUVolumeRayCastMapper> mapper;
    mapper->SetInputConnection(vessels->GetOutputPort());
    vtkNew<vtkVolumeProperty> property;
    property->SetScalarOpacity(ramp);
    property->ShadeOn();
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(property);

    vtkNew<vtkObscuranceVolumeShading> shading;
    shading->SetVolume(volume);
    shading->SetObscuranceImage(vesselObscurance->GetOutput());
    shading->SetModeToModulate();  // or Spectral, ObscuranceOnly
    shading->SetLowHigh(0.2, 0.9); // section 5.1; uniforms: no shader rebuild

    vtkNew<vtkRenderer> renderer;
    renderer->AddVolume(volume);
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->AddRenderer(renderer);
    window->SetSize(200, 200);
    window->Render(); // installs the shader replacements on the first frame
    if (!shading->IsActive())
    {
      std::cerr << "no obscurance: " << shading->GetRefusalReason() << "\n";
    }
    // doc:end
    Check(shading->IsActive(), "obscurance shading installed");
  }

  std::cout << (Failures ? "FAILED\n" : "all checks passed\n");
  return Failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
