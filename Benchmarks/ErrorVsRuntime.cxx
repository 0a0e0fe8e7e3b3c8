// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// ErrorVsRuntime: how the obscurance O converges with the number of directions, and what
// each direction count costs.  For every volume, O at 12, 42, 162 and 642 directions is
// compared with a 2562-direction result (RMSE, 99th percentile and maximum of |O - O_2562|
// over all voxels) and each run is timed (median of --repeat runs).  Writes CSV and/or JSON;
// scripts/error_vs_runtime.py turns them into docs/error-vs-runtime.md and a plot.
//
//   ErrorVsRuntime [--data DIR] [--volumes a,b] [--directions 12,42,162,642]
//                  [--reference 2562] [--repeat 3] [--csv FILE] [--json FILE] [--quick]
//
// Settings: Intensity density, SquareRoot rho, dmax 64 (world units), all threads.
#include "BenchmarkCommon.h"

#include "ObscuranceArgumentParser.h"

#include "vtkImageObscurance.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"

#include <iostream>
#include <stdexcept>

#ifndef OBSCURANCE_DATA_DIR
#define OBSCURANCE_DATA_DIR "../shared/data"
#endif

namespace
{
struct Options
{
  std::string DataDir = OBSCURANCE_DATA_DIR;
  std::vector<std::string> Volumes = { "aneurism", "stanford_cthead", "cube128" };
  std::vector<int> Directions = { 12, 42, 162, 642 };
  int Reference = 2562;
  int Repeat = 3;
  std::string Csv;
  std::string Json;
};

void Usage(std::ostream& os)
{
  os << "Usage: ErrorVsRuntime [options]\n"
        "Error of the obscurance against a many-direction result, and run time, per number\n"
        "of directions (Intensity, SquareRoot, dmax 64).\n\n"
        "  --data DIR          folder with the .vti volumes (default " OBSCURANCE_DATA_DIR ")\n"
        "  --volumes LIST      comma-separated: names of .vti files without the extension,\n"
        "                      or cubeN / vesselsN for the phantoms\n"
        "                      (default aneurism,stanford_cthead,cube128)\n"
        "  --directions LIST   direction counts to measure (default 12,42,162,642)\n"
        "  --reference N       direction count of the reference result (default 2562)\n"
        "  --repeat N          timed runs per count, the median is reported (default 3)\n"
        "  --quick             one run per count, 642 directions as the reference\n"
        "  --csv FILE          write one row per volume and direction count\n"
        "  --json FILE         write everything, with the machine description\n"
        "  --help              this text\n\n"
        "Without the data folder the aneurism is replaced by a synthetic 256^3 vessel tree and\n"
        "other real volumes are skipped; the output says which volumes are synthetic.\n";
}

std::vector<std::string> Split(const std::string& text)
{
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ','))
  {
    if (!part.empty())
    {
      parts.push_back(part);
    }
  }
  return parts;
}

bool ParseOptions(int argc, char* argv[], Options& o, int& status)
{
  // The project's one parser (ObscuranceArgumentParser): --flag value or --flag=value,
  // strict numbers, the same help and error output as every program of the project.
  bool quick = false;
  ObscuranceArgumentParser p;
  p.AddText("--data", o.DataDir);
  p.AddText("--csv", o.Csv);
  p.AddText("--json", o.Json);
  p.AddOption("--volumes",
    [&](const std::string&, const std::string& v)
    {
      o.Volumes = Split(v);
      return true;
    });
  p.AddOption("--directions",
    [&](const std::string& f, const std::string& v)
    {
      o.Directions.clear();
      for (const std::string& d : Split(v))
      {
        int count = 0;
        if (!p.Int(f, d, 1, 1 << 20, count))
        {
          return false;
        }
        o.Directions.push_back(count);
      }
      return true;
    });
  p.AddOption("--reference",
    [&](const std::string& f, const std::string& v)
    { return p.Int(f, v, 1, 1 << 20, o.Reference); });
  p.AddOption("--repeat",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 1, 1000000, o.Repeat); });
  p.AddSwitch("--quick", [&] { quick = true; });
  p.AddHelp("-h,--help");
  if (!p.ParseProgramArguments(argc, argv, Usage, status))
  {
    return false;
  }
  if (quick)
  {
    o.Repeat = 1;
    o.Reference = std::min(o.Reference, 642);
    o.Directions.erase(std::remove_if(o.Directions.begin(), o.Directions.end(),
                         [&](int d) { return d >= o.Reference; }),
      o.Directions.end());
  }
  std::vector<int> counts = o.Directions;
  counts.push_back(o.Reference);
  vtkNew<vtkDoubleArray> probe;
  for (int d : counts)
  {
    if (!vtkImageObscurance::GetDirections(d, probe))
    {
      status = ObscuranceArgumentParser::UsageError(
        argv[0], "not a direction count: " + std::to_string(d));
      return false;
    }
  }
  return true;
}

/// A real volume, a phantom (cubeN, vesselsN), or the aneurism's stand-in without data.
Bench::Volume LoadVolume(const std::string& name, const Options& o, std::string& message)
{
  auto sizeAfter = [&](const std::string& prefix)
  {
    return name.compare(0, prefix.size(), prefix) == 0 && name.size() > prefix.size()
      ? std::atoi(name.c_str() + prefix.size())
      : 0;
  };
  if (const int n = sizeAfter("cube"))
  {
    return Bench::CubePhantom(n);
  }
  if (const int n = sizeAfter("vessels"))
  {
    return Bench::VesselPhantom(n, 1);
  }
  if (!vtksys::SystemTools::FileIsDirectory(o.DataDir))
  {
    if (name == "aneurism")
    {
      message = "data folder " + o.DataDir +
        " not found: aneurism replaced by a synthetic "
        "256^3 vessel tree";
      return Bench::VesselPhantom(256, 1);
    }
    message = "data folder " + o.DataDir + " not found: " + name + " skipped";
    return Bench::Volume();
  }
  Bench::Volume volume = Bench::ReadVolume(o.DataDir + "/" + name + ".vti", name, message);
  if (!volume.Image)
  {
    message += " (" + name + " skipped)";
  }
  return volume;
}

/// One execution; returns the seconds and leaves O in `result`.
double Run(vtkImageData* image, int directions, std::vector<float>& result)
{
  vtkNew<vtkImageObscurance> filter;
  bool failed = false;
  vtkNew<vtkCallbackCommand> errors;
  errors->SetCallback(
    [](vtkObject*, unsigned long, void* flag, void*) { *static_cast<bool*>(flag) = true; });
  errors->SetClientData(&failed);
  filter->AddObserver(vtkCommand::ErrorEvent, errors);
  filter->SetInputData(image);
  filter->SetDensityModeToIntensity();
  filter->SetDistanceFunctionToSquareRoot();
  filter->SetMaxDistance(64.0);
  filter->SetNumberOfDirections(directions);
  const double seconds = Bench::Time([&] { filter->Update(); });
  auto* o = vtkFloatArray::SafeDownCast(
    filter->GetOutput()->GetPointData()->GetArray(vtkImageObscurance::GetObscuranceArrayName()));
  if (failed || !o)
  {
    throw std::runtime_error(
      "vtkImageObscurance failed at " + std::to_string(directions) + " directions");
  }
  result.assign(o->GetPointer(0), o->GetPointer(0) + o->GetNumberOfValues());
  return seconds;
}

struct Errors
{
  double Rmse = 0, P99 = 0, Max = 0, MeanAbs = 0;
};

Errors Compare(const std::vector<float>& o, const std::vector<float>& reference)
{
  std::vector<double> abs(o.size());
  double sum2 = 0, sum = 0;
  for (std::size_t i = 0; i < o.size(); ++i)
  {
    abs[i] = std::abs(static_cast<double>(o[i]) - reference[i]);
    sum2 += abs[i] * abs[i];
    sum += abs[i];
  }
  Errors e;
  const double n = static_cast<double>(std::max<std::size_t>(1, o.size()));
  e.Rmse = std::sqrt(sum2 / n);
  e.MeanAbs = sum / n;
  e.Max = abs.empty() ? 0 : *std::max_element(abs.begin(), abs.end());
  e.P99 = Bench::Quantile(abs, 0.99);
  return e;
}
} // namespace

int main(int argc, char* argv[])
{
  Options o;
  int status = EXIT_SUCCESS;
  if (!ParseOptions(argc, argv, o, status))
  {
    return status;
  }

  Bench::JsonObject machine = Bench::MachineJson();
  std::cout << "ErrorVsRuntime: Intensity, SquareRoot, dmax 64; error against " << o.Reference
            << " directions; medians of " << o.Repeat << " runs\n"
            << "machine: " << Bench::CpuModel() << ", " << std::thread::hardware_concurrency()
            << " logical cores; VTK " << vtkVersion::GetVTKVersion() << ", SMP "
            << vtkSMPTools::GetBackend() << " with " << vtkSMPTools::GetEstimatedNumberOfThreads()
            << " threads; " << Bench::Today() << "\n";

  std::ostringstream csv;
  csv << "volume,synthetic,source,dimensions,directions,time_median_s,time_runs,rmse,p99_abs,"
         "max_abs,mean_abs,reference_directions,reference_time_s\n";
  std::vector<std::string> volumesJson;
  std::vector<std::string> notes;
  for (const std::string& name : o.Volumes)
  {
    std::string message;
    Bench::Volume volume;
    try
    {
      volume = LoadVolume(name, o, message);
    }
    catch (const std::exception& e)
    {
      message = name + ": " + e.what();
    }
    if (!message.empty())
    {
      std::cout << message << "\n";
      notes.push_back(message);
    }
    if (!volume.Image)
    {
      continue;
    }
    const int* ext = volume.Image->GetExtent();
    std::ostringstream dims;
    dims << (ext[1] - ext[0] + 1) << "x" << (ext[3] - ext[2] + 1) << "x" << (ext[5] - ext[4] + 1);
    std::cout << "\n"
              << volume.Name << " (" << volume.Describe()
              << (volume.Synthetic ? ", synthetic: " + volume.Source : "") << ")\n";
    std::cout << std::flush;

    std::vector<float> reference, result;
    double referenceTime = 0;
    try
    {
      referenceTime = Run(volume.Image, o.Reference, reference);
    }
    catch (const std::exception& e)
    {
      std::cerr << "ErrorVsRuntime: " << e.what() << "\n";
      return 1;
    }
    std::cout << "  reference " << o.Reference << " directions: " << std::fixed
              << std::setprecision(2) << referenceTime << " s\n";
    std::cout << "  " << std::setw(10) << "directions" << std::setw(12) << "time (s)"
              << std::setw(12) << "RMSE" << std::setw(12) << "p99 |err|" << std::setw(12)
              << "max |err|"
              << "\n";

    std::string rows = "[\n";
    for (std::size_t j = 0; j < o.Directions.size(); ++j)
    {
      const int d = o.Directions[j];
      std::vector<double> times;
      for (int k = 0; k < o.Repeat; ++k)
      {
        times.push_back(Run(volume.Image, d, result));
      }
      const double time = Bench::Median(times);
      const Errors e = Compare(result, reference);
      std::cout << "  " << std::setw(10) << d << std::setw(12) << std::setprecision(3) << time
                << std::setw(12) << std::setprecision(5) << e.Rmse << std::setw(12) << e.P99
                << std::setw(12) << e.Max << "\n"
                << std::flush;
      csv << volume.Name << "," << (volume.Synthetic ? 1 : 0) << ",\"" << volume.Source << "\","
          << dims.str() << "," << d << "," << std::setprecision(6) << time << "," << times.size()
          << "," << std::setprecision(8) << e.Rmse << "," << e.P99 << "," << e.Max << ","
          << e.MeanAbs << "," << o.Reference << "," << std::setprecision(6) << referenceTime
          << "\n";
      Bench::JsonObject row;
      row.Number("directions", d)
        .Number("time_median_s", time)
        .Add("times_s", Bench::JsonArray(times))
        .Number("rmse", e.Rmse)
        .Number("p99_abs", e.P99)
        .Number("max_abs", e.Max)
        .Number("mean_abs", e.MeanAbs);
      rows += "        " + row.Text(8) + (j + 1 < o.Directions.size() ? ",\n" : "\n");
    }
    rows += "      ]";
    const double* sp = volume.Image->GetSpacing();
    Bench::JsonObject v;
    v.String("name", volume.Name)
      .String("source", volume.Source)
      .Bool("synthetic", volume.Synthetic)
      .String("dimensions", dims.str())
      .Add("spacing", Bench::JsonArray({ sp[0], sp[1], sp[2] }))
      .String("scalar_type", volume.Scalars()->GetDataTypeAsString())
      .Number("reference_directions", o.Reference)
      .Number("reference_time_s", referenceTime)
      .Add("results", rows);
    volumesJson.push_back(v.Text(4));
  }

  if (!o.Csv.empty())
  {
    std::ofstream out(o.Csv);
    out << csv.str();
    if (!out)
    {
      std::cerr << "ErrorVsRuntime: cannot write " << o.Csv << "\n";
      return 1;
    }
    std::cout << "\nwrote " << o.Csv << "\n";
  }
  if (!o.Json.empty())
  {
    Bench::JsonObject root;
    root.String("benchmark", "ErrorVsRuntime")
      .Add("machine", machine.Text(2))
      .Add("settings",
        Bench::JsonObject()
          .String("density", "Intensity")
          .String("distance_function", "SquareRoot")
          .Number("max_distance", 64)
          .Number("repeat", o.Repeat)
          .Number("reference_directions", o.Reference)
          .String("data_dir", o.DataDir)
          .Text(2))
      .Add("volumes", Bench::JsonLines(volumesJson))
      .Add("notes", Bench::JsonStringArray(notes));
    std::ofstream out(o.Json);
    out << root.Text() << "\n";
    if (!out)
    {
      std::cerr << "ErrorVsRuntime: cannot write " << o.Json << "\n";
      return 1;
    }
    std::cout << "wrote " << o.Json << "\n";
  }
  return volumesJson.empty() ? 1 : 0;
}
