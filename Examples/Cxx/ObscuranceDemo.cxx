// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// ObscuranceDemo: renders two phantoms offscreen with vtkGPUVolumeRayCastMapper, with plain
// VTK shading and with obscurance shading (vtkImageObscurance + vtkObscuranceVolumeShading),
// and writes PNG images plus a timing report.  Run `ObscuranceDemo --help` for the options;
// scripts/demo.sh runs it (under Xvfb when there is no X display).
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkExtractVOI.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageCast.h"
#include "vtkImageCubePhantomSource.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkImagePermute.h"
#include "vtkImageResize.h"
#include "vtkImageShiftScale.h"
#include "vtkImageVesselTreeSource.h"
#include "vtkNew.h"
#include "vtkObscuranceVolumeReader.h"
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
#include "vtksys/SystemTools.hxx"

#include "ObscuranceArgumentParser.h"

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace
{
struct Options
{
  std::string Output = "out/demo";
  int Size = 512;   // image width and height in pixels
  int Volume = 128; // voxels along each axis
  int Directions = vtkImageObscurance::GetDefaultNumberOfDirections();
  std::string Data = OBSCURANCE_DATA_DIR; // real volumes, optional
};

void PrintHelp(std::ostream& os, const char* program)
{
  os << "Usage: " << program << " [options]\n"
     << "Renders two phantoms offscreen (GPU ray casting, plain VTK shading and obscurance\n"
     << "shading), computes their obscurance with vtkImageObscurance and writes into the\n"
     << "output folder,\n"
     << "for SCENE = cube (vtkImageCubePhantomSource), vessels (vtkImageVesselTreeSource)\n"
     << "and, when the data folder has them, aneurism and cthead (aneurism.vti,\n"
     << "stanford_cthead.vti):\n"
     << "  SCENE-volume.png            the volume rendering with plain VTK shading\n"
     << "  SCENE-volume-obscurance.png the same view with obscurance shading (eq. 5)\n"
     << "  SCENE-density-slice.png     a y slice of the volume (x right, z up)\n"
     << "  SCENE-obscurance-slice.png  the same slice of the obscurance (black 0, white 1)\n"
     << "and report.md, the seconds each step took.\n"
     << "Options:\n"
     << "  --output DIR      output folder, created if needed (default out/demo)\n"
     << "  --size N          image width and height in pixels, 16..4096 (default 512)\n"
     << "  --volume N        voxels along each axis, 16..512 (default 128)\n"
     << "  --directions N    obscurance directions: "
     << vtkImageObscurance::GetValidDirectionCountsAsString() << " (default "
     << vtkImageObscurance::GetDefaultNumberOfDirections() << ")\n"
     << "  --data DIR        folder with the real volumes (default " OBSCURANCE_DATA_DIR ")\n"
     << "  --help            this text\n"
     << "Needs an X display (run it under xvfb-run without one, as scripts/demo.sh does).\n";
}

/// Parses the command line; returns false (after a message) when the program should stop.
bool ParseOptions(int argc, char* argv[], Options& options, int& status)
{
  // The project's one parser: --flag value or --flag=value, strict numbers.
  ObscuranceArgumentParser p;
  p.AddText("--output", options.Output);
  p.AddText("--data", options.Data);
  p.AddOption("--size",
    [&](const std::string& f, const std::string& v)
    { return p.Int(f, v, 16, 4096, options.Size); });
  p.AddOption("--volume",
    [&](const std::string& f, const std::string& v)
    { return p.Int(f, v, 16, 512, options.Volume); });
  p.AddOption("--directions",
    [&](const std::string& f, const std::string& v)
    {
      return p.Int(f, v, 12, 2562, options.Directions) &&
        (vtkImageObscurance::IsValidNumberOfDirections(options.Directions) ||
          p.Fail(f + ": expected " + vtkImageObscurance::GetValidDirectionCountsAsString() +
            ", got " + v));
    });
  p.AddHelp("-h,--help");
  return p.ParseProgramArguments(
    argc, argv, [&](std::ostream& os) { PrintHelp(os, argv[0]); }, status);
}

/// One phantom with its look: what main() renders and computes.
struct Scene
{
  std::string Name;
  std::string Description;
  vtkSmartPointer<vtkImageAlgorithm> Source;
  vtkSmartPointer<vtkVolumeProperty> Property;
  double ViewDirection[3]; // from the volume's centre towards the camera
  double Zoom;
  int SliceY;        // the y slice written as PNG
  double MaxDensity; // maps to white in the density slice
};

/// The paper's cube phantom (Fig. 4): three walls meeting at the origin, seen from the
/// opposite corner, coloured as in the paper.  Labels: nearest-neighbour interpolation, or
/// the floor (3) would get fringes of the walls' labels (1, 2) on its surface.
Scene CubeScene(int n)
{
  vtkNew<vtkImageCubePhantomSource> cube;
  cube->SetSize(n);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.5, 1.0);
  opacity->AddPoint(3.0, 1.0);
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(1.0, 0.2, 0.8, 0.2); // left wall: green
  colour->AddRGBPoint(2.0, 0.2, 0.3, 0.9); // right wall: blue
  colour->AddRGBPoint(3.0, 1.0, 1.0, 1.0); // floor: white
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(colour);
  property->SetInterpolationTypeToNearest();
  return { "cube", "vtkImageCubePhantomSource (labels 0..3)", cube, property, { 1.0, 1.0, 0.8 },
    1.2, n / 2, 3.0 };
}

/**
 * A real volume from the shared data folder (the aneurism, the CT head), when present.  The
 * transfer function is derived from the scalar range: transparent below 35% of it, then a
 * ramp to 80% opacity at 60%, red to bone white.
 */
bool DataScene(const std::string& folder, const std::string& file, const std::string& name,
  const double view[3], Scene& scene)
{
  const std::string path = folder + "/" + file;
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    return false;
  }
  vtkNew<vtkObscuranceVolumeReader> reader; // the reader of every program
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  if (*reader->GetErrorMessage() || !image->GetPointData()->GetScalars())
  {
    return false;
  }
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  const double span = range[1] - range[0];
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(range[0] + 0.35 * span, 0.0);
  opacity->AddPoint(range[0] + 0.60 * span, 0.8);
  opacity->AddPoint(range[1], 0.9);
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(range[0] + 0.35 * span, 0.7, 0.2, 0.15);
  colour->AddRGBPoint(range[0] + 0.70 * span, 1.0, 0.95, 0.85);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(colour);
  property->SetInterpolationTypeToLinear();
  // A pass-through image filter makes the reader's output a vtkImageAlgorithm's.
  vtkNew<vtkImageCast> source;
  source->SetInputConnection(reader->GetOutputPort());
  source->SetOutputScalarType(image->GetPointData()->GetScalars()->GetDataType());
  const int* dims = image->GetDimensions();
  scene = { name,
    file + " (" + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
      std::to_string(dims[2]) + ", " + image->GetPointData()->GetScalars()->GetDataTypeAsString() +
      ")",
    source, property, { view[0], view[1], view[2] }, 1.3, dims[1] / 2, range[1] };
  return true;
}

/// The synthetic angiography: a vessel tree with an aneurysm, sliced through the aneurysm.
Scene VesselScene(int n)
{
  vtkNew<vtkImageVesselTreeSource> vessels;
  vessels->SetSize(n);
  double aneurysm[3];
  vessels->GetAneurysmCenter(aneurysm);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(40.0, 0.0);
  opacity->AddPoint(120.0, 0.6);
  opacity->AddPoint(255.0, 1.0);
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(40.0, 0.6, 0.1, 0.1);
  colour->AddRGBPoint(220.0, 1.0, 0.85, 0.75);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(colour);
  property->SetInterpolationTypeToLinear();
  return { "vessels", "vtkImageVesselTreeSource (uint8, vessels 220)", vessels, property,
    { 0.3, -1.0, 0.25 }, 1.6, static_cast<int>(aneurysm[1] + 0.5), 255.0 };
}

/// Writes the y slice `y` (an x-z image, z up) of `image`'s active scalars as an 8-bit grey
/// PNG of size x size pixels, mapping [low, high] to [0, 255].
void WriteSlice(
  vtkImageData* image, int y, double low, double high, int size, const std::string& file)
{
  int extent[6];
  image->GetExtent(extent);
  vtkNew<vtkExtractVOI> slice;
  slice->SetInputData(image);
  slice->SetVOI(extent[0], extent[1], y, y, extent[4], extent[5]);
  vtkNew<vtkImagePermute> xz; // PNG writes x-y images
  xz->SetInputConnection(slice->GetOutputPort());
  xz->SetFilteredAxes(0, 2, 1);
  vtkNew<vtkImageShiftScale> grey;
  grey->SetInputConnection(xz->GetOutputPort());
  grey->SetShift(-low);
  grey->SetScale(255.0 / (high - low));
  grey->SetOutputScalarTypeToUnsignedChar();
  grey->ClampOverflowOn();
  vtkNew<vtkImageResize> resize;
  resize->SetInputConnection(grey->GetOutputPort());
  resize->SetOutputDimensions(size, size, 1);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(resize->GetOutputPort());
  writer->SetFileName(file.c_str());
  writer->Write();
}

/// The "OpenGL renderer string" line of the window's capabilities (e.g. llvmpipe).
std::string RendererName(vtkRenderWindow* window)
{
  std::istringstream capabilities(window->ReportCapabilities());
  for (std::string line; std::getline(capabilities, line);)
  {
    if (line.find("renderer string") != std::string::npos)
    {
      const auto start = line.find_first_not_of(' ', line.find(':') + 1);
      return start == std::string::npos ? "unknown" : line.substr(start);
    }
  }
  return "unknown";
}

using Timings = std::vector<std::pair<std::string, double>>;

/// Runs `work` and appends its wall-clock seconds to `timings` under `step`.
void Timed(Timings& timings, const std::string& step, const std::function<void()>& work)
{
  const auto start = std::chrono::steady_clock::now();
  work();
  const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
  timings.emplace_back(step, seconds.count());
}

/// Computes, renders and writes one scene; appends its lines to `report`.  False on failure.
bool RunScene(Scene& scene, const Options& options, const std::string& out, Timings& timings,
  std::ostream& report)
{
  const std::string& name = scene.Name;
  Timed(timings, name + ": generate the phantom", [&] { scene.Source->Update(); });
  vtkImageData* image = scene.Source->GetOutput();

  vtkNew<vtkImageObscurance> obscurance;
  obscurance->SetInputData(image);
  obscurance->SetNumberOfDirections(options.Directions);
  Timed(timings, name + ": vtkImageObscurance", [&] { obscurance->Update(); });
  vtkDataArray* values =
    obscurance->GetOutput()->GetPointData()->GetArray(vtkImageObscurance::GetObscuranceArrayName());
  if (obscurance->GetErrorCode() != 0 || !values)
  {
    std::cerr << name << ": vtkImageObscurance failed\n";
    return false;
  }

  // Plain VTK shading: the reference look that obscurance shading is compared with.
  scene.Property->ShadeOn();
  scene.Property->SetAmbient(0.2);
  scene.Property->SetDiffuse(0.8);
  scene.Property->SetSpecular(0.2);
  vtkNew<vtkGPUVolumeRayCastMapper> mapper;
  mapper->SetInputData(image);
  // Half-voxel steps: longer ones give wood-grain bands on flat walls and rings on thin
  // vessels.
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(0.5);
  mapper->SetUseJittering(1); // fine noise instead of wood-grain bands (docs/banding.md)
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(scene.Property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(0.1, 0.1, 0.12);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(options.Size, options.Size);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  double centre[3];
  image->GetCenter(centre);
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] + scene.ViewDirection[0], centre[1] + scene.ViewDirection[1],
    centre[2] + scene.ViewDirection[2]);
  camera->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCamera();
  camera->Zoom(scene.Zoom);

  Timed(timings, name + ": first frame (context, textures, shaders)", [&] { window->Render(); });
  if (!mapper->IsRenderSupported(window, scene.Property))
  {
    std::cerr << "vtkGPUVolumeRayCastMapper is not supported by this OpenGL context\n";
    return false;
  }
  Timed(timings, name + ": second frame (ray casting only)", [&] { window->Render(); });

  Timed(timings, name + ": write the PNG images",
    [&]
    {
      vtkNew<vtkWindowToImageFilter> grab;
      grab->SetInput(window);
      grab->ReadFrontBufferOff();
      grab->ShouldRerenderOff(); // the second frame is still in the back buffer
      vtkNew<vtkPNGWriter> writer;
      writer->SetInputConnection(grab->GetOutputPort());
      writer->SetFileName((out + "/" + name + "-volume.png").c_str());
      writer->Write();
    });

  // The same view with obscurance shading (eq. 5: the shaded colour times O).
  vtkNew<vtkObscuranceVolumeShading> shading;
  shading->SetVolume(volume);
  shading->SetObscuranceImage(obscurance->GetOutput());
  Timed(timings, name + ": first frame with obscurance (uploads, shader rebuild)",
    [&] { window->Render(); });
  Timed(timings, name + ": second frame with obscurance", [&] { window->Render(); });
  Timed(timings, name + ": write the PNG images",
    [&]
    {
      vtkNew<vtkWindowToImageFilter> grab;
      grab->SetInput(window);
      grab->ReadFrontBufferOff();
      grab->ShouldRerenderOff();
      vtkNew<vtkPNGWriter> writer;
      writer->SetInputConnection(grab->GetOutputPort());
      writer->SetFileName((out + "/" + name + "-volume-obscurance.png").c_str());
      writer->Write();
      WriteSlice(image, scene.SliceY, 0.0, scene.MaxDensity, options.Size,
        out + "/" + name + "-density-slice.png");
      WriteSlice(obscurance->GetOutput(), scene.SliceY, 0.0, 1.0, options.Size,
        out + "/" + name + "-obscurance-slice.png");
    });

  double range[2];
  values->GetRange(range);
  report << "- " << name << ": " << scene.Description << ", " << options.Volume
         << "^3; obscurance range " << range[0] << " .. " << range[1]
         << "; slices at y = " << scene.SliceY << "\n";
  if (name == "cube") // the same for every scene
  {
    report << "- OpenGL renderer: " << RendererName(window) << "\n";
  }
  return true;
}
} // namespace

int main(int argc, char* argv[])
{
  Options options;
  int status = EXIT_SUCCESS;
  if (!ParseOptions(argc, argv, options, status))
  {
    return status;
  }
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    std::cerr << "No X display (DISPLAY is unset): run this under xvfb-run, or use "
                 "scripts/demo.sh, which does.\n";
    return EXIT_FAILURE;
  }
  if (!vtksys::SystemTools::MakeDirectory(options.Output))
  {
    std::cerr << "Cannot create the output folder " << options.Output << "\n";
    return EXIT_FAILURE;
  }
  const std::string out = vtksys::SystemTools::CollapseFullPath(options.Output);

  std::ostringstream report;
  report << std::fixed << std::setprecision(3) << "# ObscuranceDemo\n\n"
         << "- images: " << options.Size << "x" << options.Size
         << ", vtkGPUVolumeRayCastMapper, plain shading, sample distance 0.5 voxel\n"
         << "- obscurance: vtkImageObscurance defaults except " << options.Directions
         << " directions (MaxDistance 64 voxels, SquareRoot, Intensity)\n";
  Timings timings;
  std::vector<Scene> scenes = { CubeScene(options.Volume), VesselScene(options.Volume) };
  // The real volumes, when the shared data folder is there (the phantoms stand in otherwise).
  const double side[3] = { 0.3, -1.0, 0.25 }, front[3] = { 0.0, -1.0, 0.3 };
  Scene scene;
  if (DataScene(options.Data, "aneurism.vti", "aneurism", side, scene))
  {
    scenes.push_back(scene);
  }
  if (DataScene(options.Data, "stanford_cthead.vti", "cthead", front, scene))
  {
    scenes.push_back(scene);
  }
  for (Scene& scene : scenes)
  {
    if (!RunScene(scene, options, out, timings, report))
    {
      return EXIT_FAILURE;
    }
  }
  report << "\n| step | seconds |\n|---|---|\n";
  for (const auto& timing : timings)
  {
    report << "| " << timing.first << " | " << timing.second << " |\n";
  }
  std::ofstream(out + "/report.md") << report.str();
  std::cout << report.str() << "\nImages and report written to:\n" << out << "\n";
  return EXIT_SUCCESS;
}
