// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// BenchmarkSaliency: run time of vtkImageSaliency and vtkViewpointSaliency on a 256^3
// volume, checked against the project's targets (saliency of a 256^3 obscurance volume in
// at most 0.4 s; ranking 162 viewpoints of a 256^3 volume in at most 4 s, on two cores).
//
//   BenchmarkSaliency [--data DIR] [--volume NAME] [--repeat N] [--threads N] [--json FILE]
//
// The volume is DIR/NAME.vti (default aneurism, 256^3 uint8), or a 256^3
// vtkImageVesselTreeSource when that file is absent.  Its obscurance (12 directions,
// dmax 32: the saliency's cost does not depend on the values) is computed once, untimed.
// Each configuration is run --repeat times after one warm-up run; the table gives the
// median and the minimum wall time and the median process CPU time (all threads).  The
// machine's load average is printed with the results: on a shared machine the wall times
// grow with it while the CPU times do not.
#include "ObscuranceArgumentParser.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkImageSaliency.h"
#include "vtkImageVesselTreeSource.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkViewpointSaliency.h"
#include "vtkXMLImageDataReader.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#ifndef OBSCURANCE_DATA_DIR
#define OBSCURANCE_DATA_DIR "../shared/data"
#endif

namespace
{
struct Options
{
  std::string DataDir = OBSCURANCE_DATA_DIR;
  std::string Volume = "aneurism";
  int Repeat = 5;
  int Threads = 0; // vtkSMPTools default
  std::string Json;
};

void Usage(std::ostream& os)
{
  os << "Usage: BenchmarkSaliency [options]\n"
        "Times vtkImageSaliency (radius 2 and 1) and vtkViewpointSaliency (162 views, a\n"
        "sparse and a dense opacity) on a 256^3 volume against the project's targets.\n\n"
        "  --data DIR      folder with the .vti volumes (default " OBSCURANCE_DATA_DIR ")\n"
        "  --volume NAME   volume file name without .vti (default aneurism); a synthetic\n"
        "                  256^3 vessel tree is used when the file is absent\n"
        "  --repeat N      timed runs per configuration (default 5)\n"
        "  --threads N     vtkSMPTools threads (default: all cores)\n"
        "  --json FILE     also write the results as JSON\n"
        "  --help          this text\n";
}

bool Parse(int argc, char* argv[], Options& options, int& status)
{
  // The project's one parser (ObscuranceArgumentParser): --flag value or --flag=value,
  // strict numbers.
  ObscuranceArgumentParser p;
  p.AddText("--data", options.DataDir);
  p.AddText("--volume", options.Volume);
  p.AddText("--json", options.Json);
  p.AddOption("--repeat",
    [&](const std::string& f, const std::string& v)
    { return p.Int(f, v, 1, 1000000, options.Repeat); });
  p.AddOption("--threads",
    [&](const std::string& f, const std::string& v)
    { return p.Int(f, v, 0, 4096, options.Threads); });
  p.AddHelp("-h,--help");
  return p.ParseProgramArguments(argc, argv, Usage, status);
}

struct Result
{
  std::string Name;
  double Target = 0.0; // seconds; 0: no target
  std::vector<double> Wall, Cpu;
  std::string Note;

  static double Median(std::vector<double> v)
  {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  }
  double MedianWall() const { return Median(this->Wall); }
  double MinimumWall() const { return *std::min_element(this->Wall.begin(), this->Wall.end()); }
  double MedianCpu() const { return Median(this->Cpu); }
  bool Pass() const { return this->Target <= 0.0 || this->MedianWall() <= this->Target; }
};

/// Times `run` (after one warm-up call) `repeat` times.
Result Time(const std::string& name, double target, int repeat, const std::function<void()>& run)
{
  Result result;
  result.Name = name;
  result.Target = target;
  run();
  for (int i = 0; i < repeat; ++i)
  {
    const std::clock_t cpu = std::clock();
    const auto start = std::chrono::steady_clock::now();
    run();
    const auto stop = std::chrono::steady_clock::now();
    result.Wall.push_back(std::chrono::duration<double>(stop - start).count());
    result.Cpu.push_back(static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC);
  }
  return result;
}

double LoadAverage()
{
  std::ifstream load("/proc/loadavg");
  double value = -1;
  load >> value;
  return value;
}

std::string Json(const std::string& text)
{
  std::string quoted = "\"";
  for (char c : text)
  {
    if (c == '"' || c == '\\')
      quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

std::string JsonList(const std::vector<double>& values)
{
  std::ostringstream os;
  os << std::setprecision(6) << "[";
  for (std::size_t i = 0; i < values.size(); ++i)
    os << (i ? ", " : "") << values[i];
  os << "]";
  return os.str();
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
  vtkSMPTools::Initialize(options.Threads);

  // The volume.
  vtkSmartPointer<vtkImageData> volume;
  std::string source;
  const std::string path = options.DataDir + "/" + options.Volume + ".vti";
  if (vtksys::SystemTools::FileExists(path, true))
  {
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    volume = reader->GetOutput();
    if (volume->GetPointData()->GetArray("scalars"))
      volume->GetPointData()->SetActiveScalars("scalars");
    source = path;
  }
  if (!volume || !volume->GetPointData()->GetScalars())
  {
    vtkNew<vtkImageVesselTreeSource> vessels;
    vessels->SetSize(256);
    vessels->Update();
    volume = vessels->GetOutput();
    source = "vtkImageVesselTreeSource 256^3 (" + path + " not found)";
  }
  const int* e = volume->GetExtent();
  std::ostringstream dims;
  dims << (e[1] - e[0] + 1) << "x" << (e[3] - e[2] + 1) << "x" << (e[5] - e[4] + 1);
  double range[2];
  volume->GetPointData()->GetScalars()->GetRange(range);

  std::cout << "Volume: " << source << ", " << dims.str() << ", "
            << volume->GetPointData()->GetScalars()->GetDataTypeAsString() << "\n"
            << "Threads: " << vtkSMPTools::GetEstimatedNumberOfThreads() << " ("
            << vtkSMPTools::GetBackend() << "), hardware " << std::thread::hardware_concurrency()
            << ", load average before: " << LoadAverage() << "\n";

  vtkNew<vtkImageObscurance> obscurance;
  obscurance->SetInputData(volume);
  obscurance->SetNumberOfDirections(12);
  obscurance->SetMaxDistance(32);
  const auto setup = std::chrono::steady_clock::now();
  obscurance->Update();
  std::cout << "Obscurance (setup, untimed target): "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - setup).count()
            << " s\n\n";

  std::vector<Result> results;
  vtkNew<vtkImageSaliency> saliency;
  saliency->SetInputConnection(obscurance->GetOutputPort());
  for (int radius : { 2, 1 })
  {
    saliency->SetNeighborhoodRadius(radius);
    results.push_back(Time(
      "saliency, radius " + std::to_string(radius) + (radius == 2 ? " (5^3, default)" : " (3^3)"),
      radius == 2 ? 0.4 : 0.0, options.Repeat,
      [&]()
      {
        saliency->Modified();
        saliency->Update();
      }));
  }
  saliency->SetNeighborhoodRadius(2);
  saliency->Update();

  // Opacity: sparse (the structures only, as one would render them) and dense (every voxel
  // has some opacity, so that no row can be skipped: the worst case).
  vtkNew<vtkPiecewiseFunction> sparse;
  sparse->AddPoint(range[0], 0.0);
  sparse->AddPoint(range[0] + 0.25 * (range[1] - range[0]), 0.0);
  sparse->AddPoint(range[1], 0.8);
  vtkNew<vtkPiecewiseFunction> dense;
  dense->AddPoint(range[0], 0.01);
  dense->AddPoint(range[1], 0.3);
  for (int count : { 162, 42 })
  {
    for (vtkPiecewiseFunction* opacity : { sparse.Get(), dense.Get() })
    {
      if (count == 42 && opacity == dense.Get())
        continue;
      vtkNew<vtkViewpointSaliency> views;
      views->SetInputData(volume);
      views->SetSaliencyInputConnection(saliency->GetOutputPort());
      views->SetOpacityTransferFunction(opacity);
      views->SetNumberOfViewpoints(count);
      Result r = Time(std::to_string(count) + " viewpoints, " +
          (opacity == sparse.Get() ? "sparse opacity" : "dense opacity"),
        count == 162 ? 4.0 : 0.0, options.Repeat,
        [&]()
        {
          views->Modified();
          views->Update();
        });
      double u[3];
      views->GetViewpointDirection(views->GetMostSalientView(), u);
      std::ostringstream note;
      note << std::setprecision(3) << "best view (" << u[0] << ", " << u[1] << ", " << u[2] << ")";
      r.Note = note.str();
      results.push_back(r);
    }
  }
  const double loadAfter = LoadAverage();

  std::cout << std::left << std::setw(40) << "configuration" << std::right << std::setw(10)
            << "median s" << std::setw(10) << "min s" << std::setw(10) << "CPU s" << std::setw(10)
            << "target"
            << "  result\n";
  bool all = true;
  for (const Result& r : results)
  {
    std::cout << std::left << std::setw(40) << r.Name << std::right << std::fixed
              << std::setprecision(3) << std::setw(10) << r.MedianWall() << std::setw(10)
              << r.MinimumWall() << std::setw(10) << r.MedianCpu() << std::setw(10);
    if (r.Target > 0)
      std::cout << r.Target << "  " << (r.Pass() ? "pass" : "FAIL");
    else
      std::cout << "-"
                << "  -";
    std::cout << (r.Note.empty() ? "" : "  " + r.Note) << "\n" << std::defaultfloat;
    all = all && r.Pass();
  }
  std::cout << "Load average after: " << loadAfter << "\n";

  if (!options.Json.empty())
  {
    std::ofstream json(options.Json);
    json << "{\n  \"volume\": " << Json(source) << ",\n  \"dimensions\": " << Json(dims.str())
         << ",\n  \"threads\": " << vtkSMPTools::GetEstimatedNumberOfThreads()
         << ",\n  \"load_average_after\": " << loadAfter << ",\n  \"results\": [\n";
    for (std::size_t i = 0; i < results.size(); ++i)
    {
      const Result& r = results[i];
      json << "    {\"name\": " << Json(r.Name) << ", \"median_s\": " << r.MedianWall()
           << ", \"min_s\": " << r.MinimumWall() << ", \"median_cpu_s\": " << r.MedianCpu()
           << ", \"target_s\": " << (r.Target > 0 ? std::to_string(r.Target) : "null")
           << ", \"pass\": " << (r.Pass() ? "true" : "false")
           << ", \"wall_s\": " << JsonList(r.Wall) << ", \"note\": " << Json(r.Note) << "}"
           << (i + 1 < results.size() ? ",\n" : "\n");
    }
    json << "  ]\n}\n";
    std::cout << "Wrote " << options.Json << "\n";
  }
  return all ? 0 : 1;
}
