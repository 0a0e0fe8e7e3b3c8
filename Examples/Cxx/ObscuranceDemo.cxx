// ObscuranceDemo: renders a small scene offscreen with vtkGPUVolumeRayCastMapper (plain VTK
// shading), computes its obscurance with vtkImageObscurance and writes PNG images plus a
// timing report.  Run `ObscuranceDemo --help` for the options; scripts/demo.sh runs it
// (under Xvfb when there is no X display).
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkExtractVOI.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkImagePermute.h"
#include "vtkImageResize.h"
#include "vtkImageShiftScale.h"
#include "vtkNew.h"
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

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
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
  int Size = 512;       // image width and height in pixels
  int Volume = 128;     // voxels along each axis
  int Directions = 42;  // obscurance directions
};

void PrintHelp(const char* program)
{
  std::cout << "Usage: " << program << " [options]\n"
            << "Renders a small scene offscreen (GPU ray casting, plain VTK shading), computes\n"
            << "its obscurance with vtkImageObscurance and writes into the output folder:\n"
            << "  volume.png           the shaded volume rendering\n"
            << "  density-slice.png    the middle y slice of the volume (x right, z up)\n"
            << "  obscurance-slice.png the same slice of the obscurance (black 0, white 1)\n"
            << "  report.md            the seconds each step took\n"
            << "Options:\n"
            << "  --output DIR      output folder, created if needed (default out/demo)\n"
            << "  --size N          image width and height in pixels, 16..4096 (default 512)\n"
            << "  --volume N        voxels along each axis, 16..512 (default 128)\n"
            << "  --directions N    obscurance directions: 12, 42, 162, 642 or 2562 (default 42)\n"
            << "  --help            this text\n"
            << "Needs an X display (run it under xvfb-run without one, as scripts/demo.sh does).\n";
}

/// Parses the command line; returns false (after a message) when the program should stop.
bool ParseOptions(int argc, char* argv[], Options& options, int& status)
{
  status = EXIT_SUCCESS;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto integer = [&](int low, int high, int& value) {
      char* end = nullptr;
      const long parsed = i + 1 < argc ? std::strtol(argv[i + 1], &end, 10) : 0;
      if (i + 1 >= argc || *end != '\0' || parsed < low || parsed > high)
      {
        std::cerr << arg << " needs an integer in " << low << ".." << high << "\n";
        return false;
      }
      value = static_cast<int>(parsed);
      ++i;
      return true;
    };
    bool ok = true;
    if (arg == "--help" || arg == "-h")
    {
      PrintHelp(argv[0]);
      return false;
    }
    else if (arg == "--output" && i + 1 < argc)
    {
      options.Output = argv[++i];
    }
    else if (arg == "--size")
    {
      ok = integer(16, 4096, options.Size);
    }
    else if (arg == "--volume")
    {
      ok = integer(16, 512, options.Volume);
    }
    else if (arg == "--directions")
    {
      ok = integer(12, 2562, options.Directions);
    }
    else
    {
      std::cerr << "Unknown or incomplete option " << arg << " (see --help)\n";
      ok = false;
    }
    if (!ok)
    {
      status = EXIT_FAILURE;
      return false;
    }
  }
  return true;
}

/**
 * The demo scene, n^3 unsigned char voxels, z up: a floor slab and a back wall (density 80)
 * with three solid spheres in the y = 0.5 plane: one resting on the floor (200), one sunk
 * into it (255) and one hovering just above that one (160), so that there are contact regions
 * where obscurance is low.  Edges are one voxel wide ramps, which keeps VTK's gradient shading
 * free of staircase bands.  Stands in for the phantom sources until they are merged.
 */
vtkSmartPointer<vtkImageData> MakeScene(int n)
{
  struct Sphere
  {
    double Centre[3], Radius; // in units of the volume's edge
    double Density;
  };
  const Sphere spheres[] = { { { 0.30, 0.50, 0.32 }, 0.20, 200 },
    { { 0.70, 0.50, 0.18 }, 0.15, 255 }, { { 0.66, 0.50, 0.47 }, 0.11, 160 } };
  // 0 outside, 1 inside, linear across the voxel that a boundary at signed distance s crosses.
  auto coverage = [n](double s) { return std::min(1.0, std::max(0.0, 0.5 + s * n)); };
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* voxel = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x, ++voxel)
      {
        const double p[3] = { (x + 0.5) / n, (y + 0.5) / n, (z + 0.5) / n };
        double value = 80.0 * std::max(coverage(0.10 - p[2]), coverage(p[1] - 0.90));
        for (const Sphere& s : spheres)
        {
          const double d = std::sqrt((p[0] - s.Centre[0]) * (p[0] - s.Centre[0]) +
            (p[1] - s.Centre[1]) * (p[1] - s.Centre[1]) + (p[2] - s.Centre[2]) * (p[2] - s.Centre[2]));
          value = std::max(value, s.Density * coverage(s.Radius - d));
        }
        *voxel = static_cast<unsigned char>(value + 0.5);
      }
  image->GetPointData()->GetScalars()->SetName("density");
  return image;
}

/// Writes the middle y slice (an x-z image, z up) of `image`'s active scalars as an 8-bit
/// grey PNG of size x size pixels, mapping [low, high] to [0, 255].
void WriteMidSlice(vtkImageData* image, double low, double high, int size,
  const std::string& file)
{
  int extent[6];
  image->GetExtent(extent);
  const int y = (extent[2] + extent[3]) / 2;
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

  std::vector<std::pair<std::string, double>> timings;
  auto timed = [&timings](const std::string& step, const std::function<void()>& work) {
    const auto start = std::chrono::steady_clock::now();
    work();
    const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
    timings.emplace_back(step, seconds.count());
  };

  vtkSmartPointer<vtkImageData> scene;
  timed("build the scene volume", [&] { scene = MakeScene(options.Volume); });

  vtkNew<vtkImageObscurance> obscurance;
  obscurance->SetInputData(scene);
  obscurance->SetNumberOfDirections(options.Directions);
  timed("vtkImageObscurance", [&] { obscurance->Update(); });
  if (obscurance->GetErrorCode() != 0 ||
    !obscurance->GetOutput()->GetPointData()->GetArray("Obscurance"))
  {
    std::cerr << "vtkImageObscurance failed\n";
    return EXIT_FAILURE;
  }

  // Plain VTK shading: the reference look that obscurance shading is compared with.
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.0);
  opacity->AddPoint(40, 0.0);
  opacity->AddPoint(80, 0.4);
  opacity->AddPoint(255, 0.9);
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(80, 0.75, 0.72, 0.68);
  colour->AddRGBPoint(160, 0.30, 0.55, 0.90);
  colour->AddRGBPoint(200, 0.90, 0.45, 0.25);
  colour->AddRGBPoint(255, 0.95, 0.85, 0.30);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(colour);
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();
  property->SetAmbient(0.2);
  property->SetDiffuse(0.8);
  property->SetSpecular(0.2);

  vtkNew<vtkGPUVolumeRayCastMapper> mapper;
  mapper->SetInputData(scene);
  // Half-voxel steps: the automatic distance gives wood-grain bands on the flat walls.
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(0.5);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(0.1, 0.1, 0.12);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(options.Size, options.Size);
  window->AddRenderer(renderer);
  // From the front (-y), a little to the right and above, z up.
  vtkCamera* camera = renderer->GetActiveCamera();
  const double c = 0.5 * (options.Volume - 1);
  camera->SetFocalPoint(c, c, c);
  camera->SetPosition(c + 0.8 * c, c - 2.5 * c, c + 1.2 * c);
  camera->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCamera();
  camera->Zoom(1.2);

  timed("first frame (context, textures, shader compilation)", [&] { window->Render(); });
  if (!mapper->IsRenderSupported(window, property))
  {
    std::cerr << "vtkGPUVolumeRayCastMapper is not supported by this OpenGL context\n";
    return EXIT_FAILURE;
  }
  timed("second frame (ray casting only)", [&] { window->Render(); });

  timed("write the PNG images", [&] {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff(); // the second frame is still in the back buffer
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName((out + "/volume.png").c_str());
    writer->Write();
    WriteMidSlice(scene, 0.0, 255.0, options.Size, out + "/density-slice.png");
    WriteMidSlice(obscurance->GetOutput(), 0.0, 1.0, options.Size, out + "/obscurance-slice.png");
  });

  double range[2];
  obscurance->GetOutput()->GetPointData()->GetArray("Obscurance")->GetRange(range);
  std::ostringstream report;
  report << std::fixed << std::setprecision(3) << "# ObscuranceDemo\n\n"
         << "- scene: " << options.Volume << "^3 unsigned char voxels (slabs and spheres)\n"
         << "- image: " << options.Size << "x" << options.Size
         << ", vtkGPUVolumeRayCastMapper, plain shading\n"
         << "- OpenGL renderer: " << RendererName(window) << "\n"
         << "- obscurance: " << options.Directions << " directions, MaxDistance "
         << obscurance->GetMaxDistance() << ", " << obscurance->GetDistanceFunctionAsString()
         << "; range " << range[0] << " .. " << range[1] << "\n\n"
         << "| step | seconds |\n|---|---|\n";
  for (const auto& timing : timings)
  {
    report << "| " << timing.first << " | " << timing.second << " |\n";
  }
  std::ofstream(out + "/report.md") << report.str();
  std::cout << report.str() << "\nImages and report written to:\n" << out << "\n";
  return EXIT_SUCCESS;
}
