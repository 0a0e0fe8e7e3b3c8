// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Frame time of obscurance shading (vtkObscuranceVolumeShading) against the same GPU ray
// cast without it, measured in the same run: two windows with identical scenes, rendered in
// turn (so that load on the machine hits both alike), the camera turning between frames.
// Prints a table and optionally writes JSON.  Not a test: see --help.
#include "ObscuranceArgumentParser.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageConcentricSpheresSource.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkImageVesselTreeSource.h"
#include "vtkNew.h"
#include "vtkObscuranceVolumeShading.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
struct Options
{
  std::vector<int> Sizes = { 128, 256 };
  std::vector<std::string> Phantoms = { "vessels", "spheres" };
  int Width = 512;
  int Height = 512;
  int Frames = 7;
  int Directions = 12;
  std::string Json;
};

void Usage(std::ostream& os, const char* program)
{
  os << "Usage: " << program << " [options]\n\n"
     << "Median frame time of a vtkGPUVolumeRayCastMapper rendering with obscurance shading\n"
     << "(vtkObscuranceVolumeShading, Modulate) and without, in the same run, and their ratio.\n"
     << "Needs an X display (under Xvfb: xvfb-run -a -s \"-screen 0 1280x1024x24\").\n\n"
     << "  --sizes N[,N...]     volume sizes N^3 (default 128,256)\n"
     << "  --phantoms P[,P...]  vessels (sparse, aneurism-like) and/or spheres (dense nested\n"
     << "                       shells, most samples non-transparent; default both)\n"
     << "  --window WxH         window size (default 512x512)\n"
     << "  --frames N           timed frames per case and variant (default 7)\n"
     << "  --directions N       obscurance directions, "
     << vtkImageObscurance::GetValidDirectionCountsAsString() << " (default 12; the values do not\n"
     << "                       change the rendering cost)\n"
     << "  --json FILE          also write the results as JSON\n"
     << "  --help               this text\n";
}

std::vector<std::string> Split(const std::string& text)
{
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ','))
  {
    if (!part.empty())
    {
      parts.push_back(part);
    }
  }
  return parts;
}

bool Parse(int argc, char* argv[], Options& options, int& status)
{
  // The project's one parser (ObscuranceArgumentParser): --flag value or --flag=value,
  // strict numbers.
  ObscuranceArgumentParser p;
  p.AddOption("--sizes",
    [&](const std::string& f, const std::string& v)
    {
      options.Sizes.clear();
      for (const auto& size : Split(v))
      {
        int n = 0;
        if (!p.Int(f, size, 1, 1 << 20, n))
        {
          return false;
        }
        options.Sizes.push_back(n);
      }
      return true;
    });
  p.AddOption("--phantoms",
    [&](const std::string&, const std::string& v)
    {
      options.Phantoms = Split(v);
      return true;
    });
  p.AddOption("--window",
    [&](const std::string& f, const std::string& v)
    {
      const auto parts = ObscuranceArgumentParser::Split(v, 'x');
      return (parts.size() == 2 && p.Int(f, parts[0], 16, 8192, options.Width) &&
               p.Int(f, parts[1], 16, 8192, options.Height)) ||
        p.Fail(f + ": expected WxH with sizes in 16..8192, got '" + v + "'");
    });
  p.AddOption("--frames",
    [&](const std::string& f, const std::string& v)
    { return p.Int(f, v, 1, 1000000, options.Frames); });
  p.AddOption("--directions",
    [&](const std::string& f, const std::string& v)
    { return p.Int(f, v, 1, 1 << 20, options.Directions); });
  p.AddOption("--json",
    [&](const std::string&, const std::string& v)
    {
      options.Json = v;
      return true;
    });
  p.AddHelp("-h,--help");
  if (!p.ParseProgramArguments(
        argc, argv, [&](std::ostream& os) { Usage(os, argv[0]); }, status))
  {
    return false;
  }
  for (int size : options.Sizes)
  {
    if (size < 16 || size > 1024)
    {
      status = ObscuranceArgumentParser::UsageError(argv[0], "Sizes must be in [16, 1024]");
      return false;
    }
  }
  for (const auto& phantom : options.Phantoms)
  {
    if (phantom != "vessels" && phantom != "spheres")
    {
      status =
        ObscuranceArgumentParser::UsageError(argv[0], std::string("Unknown phantom: ") + phantom);
      return false;
    }
  }
  return true; // --frames and --window are range-checked by the parser
}

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// One window with one volume, shaded with obscurance or not.
struct Scene
{
  vtkNew<vtkGPUVolumeRayCastMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkObscuranceVolumeShading> Shading;

  void Setup(vtkImageData* input, vtkColorTransferFunction* colour, vtkPiecewiseFunction* opacity,
    vtkImageData* obscurance, const Options& options)
  {
    this->Mapper->SetInputData(input);
    this->Mapper->AutoAdjustSampleDistancesOff();
    this->Mapper->SetSampleDistance(0.5);
    this->Property->SetColor(colour);
    this->Property->SetScalarOpacity(opacity);
    this->Property->SetInterpolationTypeToLinear();
    this->Property->ShadeOn();
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Window->SetMultiSamples(0);
    this->Window->SetSize(options.Width, options.Height);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->ResetCamera();
    this->Renderer->GetActiveCamera()->Elevation(-60.0);
    this->Renderer->GetActiveCamera()->OrthogonalizeViewUp();
    if (obscurance)
    {
      this->Shading->SetVolume(this->Volume);
      this->Shading->SetObscuranceImage(obscurance);
    }
  }
};

struct Result
{
  std::string Phantom;
  int Size = 0;
  double PlainMs = 0.0;
  double ObscuranceMs = 0.0;
  double PlainCpuMs = 0.0;
  double ObscuranceCpuMs = 0.0;
  double PlainMinMs = 0.0; // the least disturbed frames: robust on a shared machine
  double ObscuranceMinMs = 0.0;
  double FirstFrameMs = 0.0;
  double ObscuranceSeconds = 0.0;
  bool Active = false;
};

/// The renderer line of the OpenGL capabilities, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
std::string RendererName(vtkRenderWindow* window)
{
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  const char* report = gl ? gl->ReportCapabilities() : nullptr;
  std::istringstream in(report ? report : "");
  std::string line;
  while (std::getline(in, line))
  {
    const std::string key = "OpenGL renderer string:";
    if (line.compare(0, key.size(), key) == 0)
    {
      return line.substr(line.find_first_not_of(' ', key.size()));
    }
  }
  return "unknown";
}

std::string JsonEscape(const std::string& text)
{
  std::string out;
  for (char c : text)
  {
    if (c == '"' || c == '\\')
    {
      out += '\\';
    }
    out += c;
  }
  return out;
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

  std::vector<Result> results;
  std::string renderer;
  using Clock = std::chrono::steady_clock;
  for (const auto& phantom : options.Phantoms)
  {
    for (int size : options.Sizes)
    {
      Result result;
      result.Phantom = phantom;
      result.Size = size;

      vtkSmartPointer<vtkImageData> volume;
      vtkNew<vtkColorTransferFunction> colour;
      vtkNew<vtkPiecewiseFunction> opacity;
      if (phantom == "vessels")
      {
        vtkNew<vtkImageVesselTreeSource> source;
        source->SetSize(size);
        source->Update();
        volume = source->GetOutput();
        colour->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
        colour->AddRGBPoint(60.0, 0.9, 0.35, 0.25);
        colour->AddRGBPoint(220.0, 1.0, 0.9, 0.8);
        opacity->AddPoint(0.0, 0.0);
        opacity->AddPoint(40.0, 0.0);
        opacity->AddPoint(100.0, 0.3);
        opacity->AddPoint(255.0, 0.6);
      }
      else
      {
        vtkNew<vtkImageConcentricSpheresSource> source;
        source->SetSize(size);
        source->Update();
        volume = source->GetOutput();
        colour->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
        colour->AddRGBPoint(64.0, 0.9, 0.7, 0.5);
        colour->AddRGBPoint(128.0, 0.8, 0.3, 0.3);
        colour->AddRGBPoint(255.0, 1.0, 1.0, 0.9);
        // Semi-transparent shells: nearly every sample inside the outer sphere is shaded.
        opacity->AddPoint(0.0, 0.0);
        opacity->AddPoint(32.0, 0.0);
        opacity->AddPoint(64.0, 0.01);
        opacity->AddPoint(128.0, 0.03);
        opacity->AddPoint(255.0, 0.3);
      }

      vtkNew<vtkImageObscurance> obscurance;
      obscurance->SetInputData(volume);
      obscurance->SetNumberOfDirections(options.Directions);
      obscurance->SetDensityModeToOpacity();
      obscurance->SetOpacityTransferFunction(opacity);
      const auto t0 = Clock::now();
      obscurance->Update();
      result.ObscuranceSeconds = std::chrono::duration<double>(Clock::now() - t0).count();

      Scene plain;
      Scene shaded;
      plain.Setup(volume, colour, opacity, nullptr, options);
      shaded.Setup(volume, colour, opacity, obscurance->GetOutput(), options);
      plain.Window->Render(); // first frames: texture uploads and shader builds
      const auto t1 = Clock::now();
      shaded.Window->Render();
      result.FirstFrameMs = 1e3 * std::chrono::duration<double>(Clock::now() - t1).count();
      result.Active = shaded.Shading->IsActive();
      if (renderer.empty())
      {
        renderer = RendererName(plain.Window);
      }

      std::vector<double> wall[2];
      std::vector<double> cpu[2];
      for (int frame = 0; frame < options.Frames; ++frame)
      {
        int variant = 0;
        for (Scene* scene : { &plain, &shaded })
        {
          scene->Renderer->GetActiveCamera()->Azimuth(3.0);
          const std::clock_t c0 = std::clock();
          const auto w0 = Clock::now();
          scene->Window->Render(); // the mapper ends with glFinish
          wall[variant].push_back(1e3 * std::chrono::duration<double>(Clock::now() - w0).count());
          cpu[variant].push_back(1e3 * double(std::clock() - c0) / CLOCKS_PER_SEC);
          ++variant;
        }
      }
      result.PlainMs = Median(wall[0]);
      result.ObscuranceMs = Median(wall[1]);
      result.PlainMinMs = *std::min_element(wall[0].begin(), wall[0].end());
      result.ObscuranceMinMs = *std::min_element(wall[1].begin(), wall[1].end());
      result.PlainCpuMs = Median(cpu[0]);
      result.ObscuranceCpuMs = Median(cpu[1]);
      results.push_back(result);
      std::fprintf(stderr, "%s %d^3 done\n", phantom.c_str(), size);
    }
  }

  std::printf("Obscurance shading frame time (median of %d frames, %dx%d, renderer: %s)\n",
    options.Frames, options.Width, options.Height, renderer.c_str());
  std::printf("%-8s %6s | %10s %12s %7s | %9s | %12s %14s %9s | %s\n", "phantom", "volume",
    "plain ms", "obscurance", "ratio", "min ratio", "plain cpu ms", "obscurance cpu", "cpu ratio",
    "active");
  for (const auto& r : results)
  {
    std::printf("%-8s %4d^3 | %10.1f %12.1f %7.3f | %9.3f | %12.1f %14.1f %9.3f | %s\n",
      r.Phantom.c_str(), r.Size, r.PlainMs, r.ObscuranceMs, r.ObscuranceMs / r.PlainMs,
      r.ObscuranceMinMs / r.PlainMinMs, r.PlainCpuMs, r.ObscuranceCpuMs,
      r.ObscuranceCpuMs / r.PlainCpuMs, r.Active ? "yes" : "NO");
  }
  std::printf("ratio: of the median frame times; min ratio: of the fastest frames; cpu: process "
              "CPU time, all threads\n");

  if (!options.Json.empty())
  {
    std::ofstream out(options.Json);
    out << "{\n  \"benchmark\": \"BenchmarkObscuranceRendering\",\n";
    out << "  \"renderer\": \"" << JsonEscape(renderer) << "\",\n";
    out << "  \"window\": [" << options.Width << ", " << options.Height << "],\n";
    out << "  \"frames\": " << options.Frames << ",\n  \"results\": [\n";
    for (std::size_t i = 0; i < results.size(); ++i)
    {
      const auto& r = results[i];
      out << "    {\"phantom\": \"" << r.Phantom << "\", \"size\": " << r.Size
          << ", \"plain_ms\": " << r.PlainMs << ", \"obscurance_ms\": " << r.ObscuranceMs
          << ", \"ratio\": " << r.ObscuranceMs / r.PlainMs << ", \"plain_min_ms\": " << r.PlainMinMs
          << ", \"obscurance_min_ms\": " << r.ObscuranceMinMs
          << ", \"min_ratio\": " << r.ObscuranceMinMs / r.PlainMinMs
          << ", \"plain_cpu_ms\": " << r.PlainCpuMs
          << ", \"obscurance_cpu_ms\": " << r.ObscuranceCpuMs
          << ", \"cpu_ratio\": " << r.ObscuranceCpuMs / r.PlainCpuMs
          << ", \"first_frame_ms\": " << r.FirstFrameMs
          << ", \"obscurance_seconds\": " << r.ObscuranceSeconds
          << ", \"active\": " << (r.Active ? "true" : "false") << "}"
          << (i + 1 < results.size() ? "," : "") << "\n";
    }
    out << "  ]\n}\n";
  }
  for (const auto& r : results)
  {
    if (!r.Active)
    {
      std::cerr << "The obscurance shading was not active for " << r.Phantom << " " << r.Size
                << "^3\n";
      return EXIT_FAILURE;
    }
  }
  return EXIT_SUCCESS;
}
