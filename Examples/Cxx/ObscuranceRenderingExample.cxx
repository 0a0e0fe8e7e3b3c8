// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Obscurance-based volume rendering next to VTK's plain shading: computes the obscurance of
// a volume (a phantom, or a .vti file such as the aneurism or a CT head), renders it with
// vtkGPUVolumeRayCastMapper twice, without and with vtkObscuranceVolumeShading, and writes
// PNGs (plain, obscurance, side by side).  Offscreen, but VTK 9.1 still needs an X display:
// run under xvfb-run -a -s "-screen 0 1280x1024x24" on a machine without one.  See --help.
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkExtractVOI.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageConcentricSpheresSource.h"
#include "vtkImageCubePhantomSource.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkImageVesselTreeSource.h"
#include "vtkNew.h"
#include "vtkObscuranceVolumeShading.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include "ObscuranceInputOptions.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

namespace
{
struct Options
{
  ObscuranceInputOptions Source;   // the obscurance program's input flags; no input: a phantom
  std::string Phantom = "vessels"; // vessels, cube, spheres
  int Size = 128;
  std::string Preset;            // angio, ct, cube, spheres; default from the input
  std::string Mode = "modulate"; // modulate, spectral, obscurance
  bool AmbientOnly = false;
  double Low = 0.0;
  double High = 1.0;
  int Directions = 42;
  int Width = 512;
  std::string Output = "obscurance-rendering";
};

void Usage(std::ostream& os, const char* program)
{
  os << "Usage: " << program << " [options]\n\n"
     << "Renders a volume with VTK's shading (left) and with obscurance shading (right) and\n"
     << "writes PREFIX-plain.png, PREFIX-obscurance.png and PREFIX-side-by-side.png.\n"
     << "Needs an X display (none: xvfb-run -a -s \"-screen 0 1280x1024x24\" " << program
     << ").\n\n"
     << ObscuranceInputOptions::Help()
     << "                       (e.g. ../shared/data/aneurism.vti; default: a phantom)\n"
     << "  --phantom NAME       vessels (aneurism-like, default), cube (Fig. 4), spheres\n"
     << "  --size N             phantom size N^3 (default 128)\n"
     << "  --preset NAME        transfer functions: angio, ct, cube, spheres (default: from the\n"
     << "                       phantom; angio for 8-bit files, ct otherwise)\n"
     << "  --mode NAME          modulate (eq. 5, default), spectral (colour bleeding),\n"
     << "                       obscurance (the obscurance volume itself)\n"
     << "  --ambient-only       multiply only the ambient term by the obscurance\n"
     << "  --low L --high H     low/high thresholds of section 5.1 (default 0 and 1)\n"
     << "  --directions N       obscurance directions 12, 42 (default), 162\n"
     << "  --width W            width of each image in pixels (default 512)\n"
     << "  --output PREFIX      output file prefix (default obscurance-rendering)\n"
     << "  --help               this text\n";
}

bool Parse(int argc, char* argv[], Options& o, int& status)
{
  // The project's one parser (and the obscurance program's input flags).
  ObscuranceArgumentParser p;
  o.Source.AddTo(p);
  p.AddText("--phantom", o.Phantom);
  p.AddText("--preset", o.Preset);
  p.AddText("--mode", o.Mode);
  p.AddText("--output", o.Output);
  p.AddOption("--size",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 16, 512, o.Size); });
  p.AddOption("--width",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 64, 8192, o.Width); });
  p.AddOption("--directions",
    [&](const std::string& f, const std::string& v)
    { return p.Int(f, v, 1, 1 << 20, o.Directions); });
  p.AddOption("--low",
    [&](const std::string& f, const std::string& v) { return p.Number(f, v, 0.0, 1.0, o.Low); });
  p.AddOption("--high",
    [&](const std::string& f, const std::string& v) { return p.Number(f, v, 0.0, 1.0, o.High); });
  p.AddSwitch("--ambient-only", [&] { o.AmbientOnly = true; });
  p.AddHelp("-h,--help");
  if (!p.ParseProgramArguments(
        argc, argv, [&](std::ostream& os) { Usage(os, argv[0]); }, status))
  {
    return false;
  }
  if (o.Phantom != "vessels" && o.Phantom != "cube" && o.Phantom != "spheres")
  {
    status =
      ObscuranceArgumentParser::UsageError(argv[0], std::string("Unknown phantom: ") + o.Phantom);
    return false;
  }
  if (o.Mode != "modulate" && o.Mode != "spectral" && o.Mode != "obscurance")
  {
    status = ObscuranceArgumentParser::UsageError(argv[0], std::string("Unknown mode: ") + o.Mode);
    return false;
  }
  return true; // --size and --width are range-checked by the parser
}

/// Transfer functions for a preset; `range` is the scalar range of the volume.
bool Preset(const std::string& name, const double range[2], vtkColorTransferFunction* colour,
  vtkPiecewiseFunction* opacity)
{
  if (name == "angio")
  {
    colour->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
    colour->AddRGBPoint(60.0, 0.9, 0.35, 0.25);
    colour->AddRGBPoint(220.0, 1.0, 0.9, 0.8);
    opacity->AddPoint(0.0, 0.0);
    opacity->AddPoint(40.0, 0.0);
    opacity->AddPoint(100.0, 0.8);
    opacity->AddPoint(255.0, 1.0);
  }
  else if (name == "ct")
  {
    // Skin translucent, bone opaque, placed relative to the range (0..~4000 for the CT
    // heads of ../shared/data, skin around 25%, bone above 29%).
    const double r0 = range[0];
    const double d = range[1] - range[0];
    colour->AddRGBPoint(r0 + 0.12 * d, 0.9, 0.55, 0.45);
    colour->AddRGBPoint(r0 + 0.26 * d, 0.95, 0.75, 0.6);
    colour->AddRGBPoint(r0 + 0.34 * d, 1.0, 1.0, 0.92);
    opacity->AddPoint(r0, 0.0);
    opacity->AddPoint(r0 + 0.12 * d, 0.0);
    opacity->AddPoint(r0 + 0.25 * d, 0.12);
    opacity->AddPoint(r0 + 0.29 * d, 0.12);
    opacity->AddPoint(r0 + 0.36 * d, 0.9);
    opacity->AddPoint(range[1], 1.0);
  }
  else if (name == "cube")
  {
    colour->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
    colour->AddRGBPoint(1.0, 0.1, 0.8, 0.1);
    colour->AddRGBPoint(2.0, 0.1, 0.2, 0.9);
    colour->AddRGBPoint(3.0, 1.0, 1.0, 1.0);
    opacity->AddPoint(0.0, 0.0);
    opacity->AddPoint(0.5, 0.0);
    opacity->AddPoint(1.0, 1.0);
    opacity->AddPoint(3.0, 1.0);
  }
  else if (name == "spheres")
  {
    colour->AddRGBPoint(64.0, 0.9, 0.7, 0.5);
    colour->AddRGBPoint(128.0, 0.8, 0.3, 0.3);
    colour->AddRGBPoint(255.0, 1.0, 1.0, 0.9);
    opacity->AddPoint(0.0, 0.0);
    opacity->AddPoint(32.0, 0.0);
    opacity->AddPoint(64.0, 0.05);
    opacity->AddPoint(128.0, 0.2);
    opacity->AddPoint(255.0, 1.0);
  }
  else
  {
    std::cerr << "Unknown preset: " << name << "\n";
    return false;
  }
  return true;
}

/// One half of the window: a volume drawn by its own mapper, optionally obscurance-shaded.
struct Half
{
  vtkNew<vtkGPUVolumeRayCastMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkObscuranceVolumeShading> Shading;
};

bool WritePNG(vtkImageData* image, const int voi[6], const std::string& file)
{
  vtkNew<vtkExtractVOI> crop;
  crop->SetInputData(image);
  crop->SetVOI(const_cast<int*>(voi));
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(crop->GetOutputPort());
  writer->SetFileName(file.c_str());
  writer->Write();
  std::cout << "wrote " << file << "\n";
  return writer->GetErrorCode() == 0;
}
} // namespace

int main(int argc, char* argv[])
{
  Options options;
  int status = EXIT_SUCCESS;
  if (!Parse(argc, argv, options, status))
  {
    return status;
  }
  if (!std::getenv("DISPLAY"))
  {
    std::cerr << "No X display: run under xvfb-run -a -s \"-screen 0 1280x1024x24\"\n";
    return EXIT_FAILURE;
  }

  // The volume.
  vtkSmartPointer<vtkImageData> volume;
  std::string preset = options.Preset;
  if (!options.Source.Input.empty())
  {
    std::string error;
    volume = options.Source.Read(error);
    if (!volume)
    {
      std::cerr << "error: " << error << "\n";
      return 2; // bad input, as the obscurance program
    }
    if (!volume->GetPointData()->GetScalars())
    {
      std::cerr << options.Source.Input << " has no point scalars\n";
      return 2;
    }
    if (preset.empty())
    {
      preset = volume->GetPointData()->GetScalars()->GetDataTypeSize() == 1 ? "angio" : "ct";
    }
  }
  else if (options.Phantom == "cube")
  {
    vtkNew<vtkImageCubePhantomSource> source;
    source->SetSize(options.Size);
    source->Update();
    volume = source->GetOutput();
  }
  else if (options.Phantom == "spheres")
  {
    vtkNew<vtkImageConcentricSpheresSource> source;
    source->SetSize(options.Size);
    source->Update();
    volume = source->GetOutput();
  }
  else
  {
    vtkNew<vtkImageVesselTreeSource> source;
    source->SetSize(options.Size);
    source->Update();
    volume = source->GetOutput();
  }
  if (preset.empty())
  {
    preset = options.Phantom == "vessels" ? "angio" : options.Phantom;
  }
  double range[2];
  volume->GetPointData()->GetScalars()->GetRange(range);
  vtkNew<vtkColorTransferFunction> colour;
  vtkNew<vtkPiecewiseFunction> opacity;
  if (!Preset(preset, range, colour, opacity))
  {
    return EXIT_FAILURE;
  }

  // Its obscurance (from the opacity, as the paper does for the CT body).
  vtkNew<vtkImageObscurance> obscurance;
  obscurance->SetInputData(volume);
  obscurance->SetNumberOfDirections(options.Directions);
  obscurance->SetDensityModeToOpacity();
  obscurance->SetOpacityTransferFunction(opacity);
  if (options.Mode == "spectral")
  {
    obscurance->SetColorTransferFunction(colour);
  }
  std::cout << "computing the obscurance (" << options.Directions << " directions)...\n";
  obscurance->Update();

  // Two halves, same camera: plain on the left, obscurance on the right.
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(2 * options.Width, options.Width);
  Half halves[2];
  for (int i = 0; i < 2; ++i)
  {
    Half& h = halves[i];
    h.Mapper->SetInputData(volume);
    // Half the smallest spacing and jittered rays: no wood-grain bands (docs/banding.md).
    h.Mapper->AutoAdjustSampleDistancesOff();
    const double* spacing = volume->GetSpacing();
    h.Mapper->SetSampleDistance(0.5 * std::min(spacing[0], std::min(spacing[1], spacing[2])));
    h.Mapper->SetUseJittering(1);
    h.Property->SetColor(colour);
    h.Property->SetScalarOpacity(opacity);
    h.Property->SetInterpolationType(
      preset == "cube" ? VTK_NEAREST_INTERPOLATION : VTK_LINEAR_INTERPOLATION);
    h.Property->ShadeOn();
    h.Volume->SetMapper(h.Mapper);
    h.Volume->SetProperty(h.Property);
    h.Renderer->AddVolume(h.Volume);
    h.Renderer->SetViewport(0.5 * i, 0.0, 0.5 * (i + 1), 1.0);
    h.Renderer->SetBackground(0.08, 0.08, 0.1);
    window->AddRenderer(h.Renderer);
  }
  halves[0].Renderer->ResetCamera();
  vtkCamera* camera = halves[0].Renderer->GetActiveCamera();
  if (preset == "cube")
  {
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetPosition(3.0, 2.4, 2.0);
    camera->SetViewUp(0.0, 0.0, 1.0);
  }
  else if (preset == "ct")
  {
    // Facing the head, as VTK's Medical examples do.
    double c[3];
    volume->GetCenter(c);
    camera->SetFocalPoint(c);
    camera->SetPosition(c[0], c[1] - 1.0, c[2]);
    camera->SetViewUp(0.0, 0.0, -1.0);
    camera->Azimuth(30.0);
    camera->Elevation(30.0);
    camera->OrthogonalizeViewUp();
  }
  else
  {
    camera->Elevation(-70.0);
    camera->OrthogonalizeViewUp();
    camera->Azimuth(30.0);
  }
  halves[0].Renderer->ResetCamera();
  camera->Zoom(preset == "angio" ? 1.4 : 1.1);
  halves[1].Renderer->SetActiveCamera(camera);

  vtkObscuranceVolumeShading* shading = halves[1].Shading;
  shading->SetVolume(halves[1].Volume);
  shading->SetObscuranceImage(obscurance->GetOutput());
  if (options.Mode == "spectral")
  {
    shading->SetModeToSpectral();
  }
  else if (options.Mode == "obscurance")
  {
    shading->SetModeToObscuranceOnly();
  }
  shading->SetAmbientOnly(options.AmbientOnly);
  shading->SetLowHigh(options.Low, options.High);
  window->Render();
  if (!shading->IsActive())
  {
    std::cerr << "The obscurance shading was not applied: " << shading->GetRefusalReason() << "\n";
    return EXIT_FAILURE;
  }

  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ReadFrontBufferOff();
  capture->Update();
  vtkImageData* image = capture->GetOutput();
  const int w = options.Width;
  const int both[6] = { 0, 2 * w - 1, 0, w - 1, 0, 0 };
  const int left[6] = { 0, w - 1, 0, w - 1, 0, 0 };
  const int right[6] = { w, 2 * w - 1, 0, w - 1, 0, 0 };
  bool ok = WritePNG(image, left, options.Output + "-plain.png");
  ok &= WritePNG(image, right, options.Output + "-obscurance.png");
  ok &= WritePNG(image, both, options.Output + "-side-by-side.png");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
