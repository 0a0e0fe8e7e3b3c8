// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// BenchmarkObscurance: run time, scaling and memory of vtkImageObscurance on real volumes,
// checked against the project's performance targets, and the fast filter compared with the
// brute-force reference (speed and agreement).
//
//   BenchmarkObscurance [--data DIR] [--volumes a,b,c] [--repeat N] [--quick]
//                       [--block N] [--tests LIST] [--json FILE]
//
// Every configuration uses Intensity density, SquareRoot rho and dmax 64 unless said
// otherwise.  Timings are medians of --repeat runs; ratios are medians of per-round ratios of
// runs interleaved in the same round, so that a load change on a shared machine affects both
// sides.  Peak memory is measured in a child process per configuration (this program run
// with --single) from VmHWM in /proc/self/status, minus the value just before the input is
// loaded.
#include "BenchmarkCommon.h"

#include "ObscuranceArgumentParser.h"

#include "ObscuranceReference.h"
#include "vtkImageObscurance.h"

#include "vtkCallbackCommand.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"

#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <stdexcept>

#ifndef OBSCURANCE_DATA_DIR
#define OBSCURANCE_DATA_DIR "../shared/data"
#endif

namespace
{
constexpr double MiB = 1024.0 * 1024.0;
constexpr double ReferenceVoxels = 256.0 * 256.0 * 256.0; // the targets are for 256^3

struct Options
{
  std::string DataDir = OBSCURANCE_DATA_DIR;
  std::vector<std::string> Volumes = { "aneurism", "stanford_cthead", "lidc2_ct_chest" };
  int Repeat = 5;
  bool Quick = false;
  int Block = 48;
  std::string Json;
  std::vector<std::string> Tests = { "directions", "spectral", "dmax", "threads", "memory",
    "reference" };
  // --single (child) mode
  bool Single = false;
  std::string SingleVolume;
  int Directions = vtkImageObscurance::GetDefaultNumberOfDirections();
  double MaxDistance = 64.0;
  bool Spectral = false;
};

void Usage(std::ostream& os)
{
  os << "Usage: BenchmarkObscurance [options]\n"
        "Times vtkImageObscurance (Intensity, SquareRoot, dmax 64) against the project's\n"
        "targets and compares it with the brute-force reference.\n\n"
        "  --data DIR       folder with the .vti volumes (default " OBSCURANCE_DATA_DIR ")\n"
        "  --volumes LIST   comma-separated volume names without .vti\n"
        "                   (default aneurism,stanford_cthead,lidc2_ct_chest)\n"
        "  --repeat N       runs per timing, the median is reported (default 5)\n"
        "  --quick          fewer runs, fewer memory probes, a 24^3 reference block\n"
        "  --block N        side of the centred reference block (default 48)\n"
        "  --tests LIST     which measurements (default all: directions,spectral,dmax,\n"
        "                   threads,memory,reference)\n"
        "  --json FILE      also write the results as JSON\n"
        "  --help           this text\n\n"
        "Without the data folder the aneurism is replaced by a synthetic 256^3 vessel tree\n"
        "and the other volumes are skipped.\n";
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
  ObscuranceArgumentParser p;
  auto list = [](std::vector<std::string>& target)
  {
    return [&target](const std::string&, const std::string& value)
    {
      target = Split(value);
      return true;
    };
  };
  p.AddText("--data", o.DataDir);
  p.AddOption("--volumes", list(o.Volumes));
  p.AddOption("--tests", list(o.Tests));
  p.AddText("--json", o.Json);
  p.AddText("--volume", o.SingleVolume);
  p.AddOption("--repeat",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 1, 1000000, o.Repeat); });
  p.AddOption("--block",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 2, 4096, o.Block); });
  p.AddOption("--directions",
    [&](const std::string& f, const std::string& v)
    { return p.Int(f, v, 1, 1 << 20, o.Directions); });
  p.AddOption("--dmax",
    [&](const std::string& f, const std::string& v)
    { return p.Number(f, v, 0.0, 1e30, o.MaxDistance, true); });
  p.AddSwitch("--quick", [&] { o.Quick = true; });
  p.AddSwitch("--single", [&] { o.Single = true; });
  p.AddSwitch("--spectral", [&] { o.Spectral = true; });
  p.AddHelp("-h,--help");
  if (!p.ParseProgramArguments(argc, argv, Usage, status))
  {
    return false;
  }
  const std::vector<std::string> known = Options().Tests;
  for (const std::string& test : o.Tests)
  {
    if (std::find(known.begin(), known.end(), test) == known.end())
    {
      status = ObscuranceArgumentParser::UsageError(argv[0], "unknown test " + test);
      return false;
    }
  }
  if (o.Quick)
  {
    o.Repeat = std::min(o.Repeat, 2);
    o.Block = std::min(o.Block, 24);
  }
  return true;
}

bool DataFolderPresent(const Options& o)
{
  return vtksys::SystemTools::FileIsDirectory(o.DataDir);
}

/// The named volume from the data folder; a synthetic stand-in for the aneurism when the
/// folder is absent.  An empty volume (and a message) when it cannot be had.
Bench::Volume LoadVolume(const std::string& name, const Options& o, std::string& message)
{
  if (!DataFolderPresent(o))
  {
    if (name == "aneurism")
    {
      message = "data folder " + o.DataDir + " not found: using a synthetic 256^3 vessel tree";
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

/// Colours over the scalar range, for the spectral runs.
vtkSmartPointer<vtkColorTransferFunction> MakeColours(vtkImageData* image)
{
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range, 0);
  auto colours = vtkSmartPointer<vtkColorTransferFunction>::New();
  colours->AddRGBPoint(range[0], 0.1, 0.1, 0.2);
  colours->AddRGBPoint(0.5 * (range[0] + range[1]), 0.9, 0.4, 0.3);
  colours->AddRGBPoint(range[1], 1.0, 1.0, 0.9);
  return colours;
}

/// A configured filter that fails loudly.
class Runner
{
public:
  Runner(vtkImageData* image, int directions, double dmax, vtkColorTransferFunction* colours)
  {
    this->Filter->SetInputData(image);
    this->Filter->SetDensityModeToIntensity();
    this->Filter->SetDistanceFunctionToSquareRoot();
    this->Filter->SetMaxDistance(dmax);
    this->Filter->SetNumberOfDirections(directions);
    this->Filter->SetColorTransferFunction(colours);
    this->Errors->SetCallback(
      [](vtkObject*, unsigned long, void* failed, void*) { *static_cast<bool*>(failed) = true; });
    this->Errors->SetClientData(&this->Failed);
    this->Filter->AddObserver(vtkCommand::ErrorEvent, this->Errors);
  }

  /// Seconds for one full execution.  Wall and CPU time also add up in the totals, to tell
  /// how much of the machine the runs had (2 threads on an idle 2-core machine: 2).
  double Run()
  {
    this->Filter->Modified();
    const double cpu = Bench::CpuSeconds();
    const double seconds = Bench::Time([&] { this->Filter->Update(); });
    TotalCpu += Bench::CpuSeconds() - cpu;
    TotalWall += seconds;
    if (this->Failed ||
      !this->Filter->GetOutput()->GetPointData()->GetArray(
        vtkImageObscurance::GetObscuranceArrayName()))
    {
      throw std::runtime_error("vtkImageObscurance failed");
    }
    return seconds;
  }

  vtkImageObscurance* Get() { return this->Filter; }

  static double TotalCpu;
  static double TotalWall;

private:
  vtkNew<vtkImageObscurance> Filter;
  vtkNew<vtkCallbackCommand> Errors;
  bool Failed = false;
};

double Runner::TotalCpu = 0;
double Runner::TotalWall = 0;

//------------------------------------------------------------------------------
// Child mode: one execution, memory read from /proc/self/status.

int RunSingle(const Options& o)
{
  const long baseline = Bench::ProcStatusKiB("VmHWM");
  std::string message;
  Bench::Volume volume = LoadVolume(o.SingleVolume, o, message);
  if (!volume.Image)
  {
    std::cerr << message << "\n";
    return 2;
  }
  const long afterLoadHwm = Bench::ProcStatusKiB("VmHWM");
  const long afterLoadRss = Bench::ProcStatusKiB("VmRSS");
  // Measure the filter's own high-water mark too, where the kernel lets us reset it.
  const bool reset = Bench::ResetPeakMemory();
  const long beforeFilter = Bench::ProcStatusKiB("VmHWM");
  vtkSmartPointer<vtkColorTransferFunction> colours;
  if (o.Spectral)
  {
    colours = MakeColours(volume.Image);
  }
  Runner runner(volume.Image, o.Directions, o.MaxDistance, colours);
  const double seconds = runner.Run();
  const long peak = Bench::ProcStatusKiB("VmHWM");
  const double outputBytes = static_cast<double>(volume.Voxels()) * (o.Spectral ? 16 : 4);
  std::cout << "SINGLE baseline_kib=" << baseline << " after_load_hwm_kib=" << afterLoadHwm
            << " after_load_rss_kib=" << afterLoadRss << " peak_kib=" << peak
            << " reset=" << (reset ? 1 : 0) << " before_filter_kib=" << beforeFilter
            << " input_bytes=" << std::fixed << std::setprecision(0) << volume.Bytes()
            << " output_bytes=" << outputBytes << std::setprecision(4) << " seconds=" << seconds
            << "\n";
  return 0;
}

std::map<std::string, double> ParseSingle(const std::string& output)
{
  std::map<std::string, double> values;
  const auto start = output.find("SINGLE ");
  if (start == std::string::npos)
  {
    return values;
  }
  std::stringstream ss(output.substr(start + 7));
  std::string item;
  while (ss >> item)
  {
    const auto eq = item.find('=');
    if (eq != std::string::npos)
    {
      values[item.substr(0, eq)] = std::atof(item.c_str() + eq + 1);
    }
  }
  return values;
}

//------------------------------------------------------------------------------
// The table

struct Row
{
  std::string Name;  // machine-readable key
  std::string Label; // what was measured
  double Value = std::numeric_limits<double>::quiet_NaN();
  std::string Unit;
  std::string Shown; // value as printed
  int Runs = 0;
  std::string Target; // empty: information only
  int Pass = -1;      // -1 no target, 0 miss, 1 pass
  std::vector<double> Samples;
  Bench::JsonObject Extra;
};

std::string Format(double value, int precision, const std::string& unit)
{
  std::ostringstream os;
  if (std::abs(value) > 0 && (std::abs(value) < 1e-3 || std::abs(value) >= 1e6))
  {
    os << std::scientific << std::setprecision(2) << value;
  }
  else
  {
    os << std::fixed << std::setprecision(precision) << value;
  }
  return os.str() + (unit.empty() ? "" : " " + unit);
}

void PrintTable(const std::string& title, const std::vector<Row>& rows)
{
  std::cout << "\n" << title << "\n";
  std::cout << std::left << std::setw(44) << "measurement" << std::right << std::setw(16)
            << "median" << std::setw(6) << "runs"
            << "   " << std::left << std::setw(34) << "target"
            << "result\n";
  std::cout << std::string(108, '-') << "\n";
  for (const Row& r : rows)
  {
    std::cout << std::left << std::setw(44) << r.Label << std::right << std::setw(16) << r.Shown
              << std::setw(6) << (r.Runs > 0 ? std::to_string(r.Runs) : "") << "   " << std::left
              << std::setw(34) << r.Target << (r.Pass < 0 ? "" : (r.Pass ? "PASS" : "MISS"))
              << "\n";
  }
  std::cout << std::flush;
}

std::string RowsJson(const std::vector<Row>& rows, int indent)
{
  std::string text = "[\n";
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    Bench::JsonObject o = rows[i].Extra;
    o.String("name", rows[i].Name)
      .String("label", rows[i].Label)
      .Number("value", rows[i].Value)
      .String("unit", rows[i].Unit)
      .Number("runs", rows[i].Runs)
      .Add("samples", Bench::JsonArray(rows[i].Samples))
      .String("target", rows[i].Target)
      .Add("pass", rows[i].Pass < 0 ? "null" : (rows[i].Pass ? "true" : "false"));
    text +=
      std::string(indent + 2, ' ') + o.Text(indent + 2) + (i + 1 < rows.size() ? ",\n" : "\n");
  }
  return text + std::string(indent, ' ') + "]";
}

//------------------------------------------------------------------------------
// One volume

struct VolumeBenchmark
{
  const Options& Opt;
  const std::string Self;
  Bench::Volume Volume;
  std::vector<Row> Rows;
  double Scale = 1.0; // voxels / 256^3, for the time targets

  void TimeTarget(Row& r, double target)
  {
    const double scaled = target * this->Scale;
    std::ostringstream t;
    t << "<= " << Format(scaled, 3, "s");
    if (this->Scale != 1.0)
    {
      t << " (" << target << " s x " << std::setprecision(3) << this->Scale << ")";
    }
    r.Target = t.str();
    r.Pass = r.Value <= scaled;
    r.Extra.Number("target_value", scaled);
  }

  void Directions()
  {
    const int counts[3] = { 12, 42, 162 };
    const double targets[3] = { 0.25, 0.8, 3.0 };
    std::vector<double> samples[3];
    std::vector<std::unique_ptr<Runner>> runners;
    for (int c : counts)
    {
      runners.emplace_back(new Runner(this->Volume.Image, c, 64.0, nullptr));
    }
    // Warm-up: first-touch page faults and TBB's thread start are not the filter's cost.
    runners[0]->Run();
    for (int round = 0; round < this->Opt.Repeat; ++round)
    {
      for (int j = 0; j < 3; ++j)
      {
        // The slowest configuration gets at most 3 runs.
        if (j == 2 && round >= std::max(3, (this->Opt.Repeat + 1) / 2) && !this->Opt.Quick)
        {
          continue;
        }
        samples[j].push_back(runners[j]->Run());
      }
    }
    for (int j = 0; j < 3; ++j)
    {
      Row r;
      r.Name = "time_" + std::to_string(counts[j]);
      r.Label = "time, " + std::to_string(counts[j]) + " directions";
      r.Value = Bench::Median(samples[j]);
      r.Unit = "s";
      r.Shown = Format(r.Value, 3, "s");
      r.Runs = static_cast<int>(samples[j].size());
      r.Samples = samples[j];
      this->TimeTarget(r, targets[j]);
      const double throughput = this->Volume.Voxels() * counts[j] / r.Value;
      r.Extra.Number("voxel_directions_per_second", throughput);
      this->Rows.push_back(r);
    }
    Row t;
    t.Name = "throughput_162";
    t.Label = "throughput at 162 directions";
    t.Value = this->Volume.Voxels() * 162.0 / this->Rows.back().Value / 1e9;
    t.Unit = "G voxel-directions/s";
    t.Shown = Format(t.Value, 3, "G/s");
    this->Rows.push_back(t);
  }

  /// Median over rounds of time(b) / time(a), a and b run back to back in each round.
  Row Ratio(const std::string& name, const std::string& label, Runner& a, Runner& b,
    std::function<void()> beforeA = nullptr, std::function<void()> beforeB = nullptr)
  {
    std::vector<double> ratios, ta, tb;
    for (int round = 0; round < this->Opt.Repeat; ++round)
    {
      // Alternate the order so that neither side always runs on a warmer cache.
      const bool aFirst = round % 2 == 0;
      double sa = 0, sb = 0;
      for (int k = 0; k < 2; ++k)
      {
        if ((k == 0) == aFirst)
        {
          if (beforeA)
            beforeA();
          sa = a.Run();
        }
        else
        {
          if (beforeB)
            beforeB();
          sb = b.Run();
        }
      }
      ta.push_back(sa);
      tb.push_back(sb);
      ratios.push_back(sb / sa);
    }
    Row r;
    r.Name = name;
    r.Label = label;
    r.Value = Bench::Median(ratios);
    r.Unit = "x";
    r.Runs = this->Opt.Repeat;
    r.Samples = ratios;
    r.Extra.Number("median_time_a_s", Bench::Median(ta))
      .Number("median_time_b_s", Bench::Median(tb));
    r.Extra.Add("times_a_s", Bench::JsonArray(ta)).Add("times_b_s", Bench::JsonArray(tb));
    std::ostringstream shown;
    shown << std::fixed << std::setprecision(2) << r.Value << "x";
    r.Shown = shown.str();
    return r;
  }

  void Spectral()
  {
    auto colours = MakeColours(this->Volume.Image);
    Runner scalar(this->Volume.Image, 42, 64.0, nullptr);
    Runner spectral(this->Volume.Image, 42, 64.0, colours);
    spectral.Run(); // warm-up (tables, first touch of the colour output)
    Row s =
      this->Ratio("spectral_ratio_42", "spectral / scalar time, 42 directions", scalar, spectral);
    s.Target = "<= 1.50x";
    s.Pass = s.Value <= 1.5;
    this->Rows.push_back(s);
  }

  void MaxDistance()
  {
    Runner scalar(this->Volume.Image, 42, 64.0, nullptr);
    scalar.Run();
    for (double dmax : { 8.0, 256.0 })
    {
      Runner other(this->Volume.Image, 42, dmax, nullptr);
      other.Run();
      std::ostringstream label;
      label << "dmax " << dmax << " / dmax 64 time, 42 directions";
      Row r = this->Ratio(
        "dmax_ratio_" + std::to_string(static_cast<int>(dmax)), label.str(), scalar, other);
      r.Target = "0.80x .. 1.20x";
      r.Pass = r.Value >= 0.8 && r.Value <= 1.2;
      this->Rows.push_back(r);
    }
  }

  void Threads()
  {
    const int defaultThreads = vtkSMPTools::GetEstimatedNumberOfThreads();
    Runner runner1(this->Volume.Image, 42, 64.0, nullptr);
    Runner runner2(this->Volume.Image, 42, 64.0, nullptr);
    int seen1 = 0, seen2 = 0;
    Row r = this->Ratio(
      "thread_speedup_42", "speed-up 2 threads vs 1, 42 directions", runner2, runner1,
      [&]
      {
        vtkSMPTools::Initialize(2);
        seen2 = vtkSMPTools::GetEstimatedNumberOfThreads();
      },
      [&]
      {
        vtkSMPTools::Initialize(1);
        seen1 = vtkSMPTools::GetEstimatedNumberOfThreads();
      });
    vtkSMPTools::Initialize(defaultThreads);
    r.Target = ">= 1.70x";
    r.Pass = r.Value >= 1.7;
    r.Extra.Number("threads_seen_1", seen1).Number("threads_seen_2", seen2);
    if (seen1 != 1 || seen2 != 2)
    {
      r.Label += " (!threads " + std::to_string(seen1) + "/" + std::to_string(seen2) + ")";
    }
    this->Rows.push_back(r);
  }

  void Memory()
  {
    struct Probe
    {
      int Directions;
      double MaxDistance;
      bool Spectral;
    };
    std::vector<Probe> probes = { { 12, 64, false }, { 42, 64, false }, { 162, 64, false },
      { 42, 64, true }, { 42, 8, false }, { 42, 256, false } };
    if (this->Opt.Quick)
    {
      probes = { { 42, 64, false }, { 42, 64, true } };
    }
    for (const Probe& p : probes)
    {
      std::ostringstream command;
      command << Bench::ShellQuote(this->Self) << " --single --data "
              << Bench::ShellQuote(this->Opt.DataDir) << " --volume "
              << Bench::ShellQuote(
                   this->Volume.Name == "vessels256" ? "aneurism" : this->Volume.Name)
              << " --directions " << p.Directions << " --dmax " << p.MaxDistance
              << (p.Spectral ? " --spectral" : "") << " 2>&1";
      int status = 0;
      const std::string output = Bench::Capture(command.str(), status);
      const auto v = ParseSingle(output);
      std::ostringstream label;
      label << "peak memory, " << p.Directions << " dirs"
            << (p.MaxDistance != 64 ? ", dmax " + std::to_string(static_cast<int>(p.MaxDistance))
                                    : "")
            << (p.Spectral ? ", spectral" : "");
      Row r;
      r.Name = "peak_memory_" + std::to_string(p.Directions) + "_dmax" +
        std::to_string(static_cast<int>(p.MaxDistance)) + (p.Spectral ? "_spectral" : "");
      r.Label = label.str();
      r.Unit = "MiB";
      if (status != 0 || v.count("peak_kib") == 0)
      {
        r.Shown = "failed";
        r.Pass = 0;
        r.Target = "child process failed";
        std::cerr << "memory probe failed: " << output << "\n";
        this->Rows.push_back(r);
        continue;
      }
      r.Runs = 1;
      r.Value = (v.at("peak_kib") - v.at("baseline_kib")) / 1024.0;
      r.Shown = Format(r.Value, 1, "MiB");
      const double target = (v.at("input_bytes") + v.at("output_bytes")) / MiB + 64.0;
      std::ostringstream t;
      t << "<= " << std::fixed << std::setprecision(1) << target << " MiB (in "
        << v.at("input_bytes") / MiB << " + out " << v.at("output_bytes") / MiB << " + 64)";
      r.Target = t.str();
      r.Pass = r.Value <= target;
      r.Extra.Number("target_value", target)
        .Number("baseline_kib", v.at("baseline_kib"))
        .Number("after_load_hwm_kib", v.at("after_load_hwm_kib"))
        .Number("after_load_rss_kib", v.at("after_load_rss_kib"))
        .Number("peak_kib", v.at("peak_kib"))
        .Number("input_bytes", v.at("input_bytes"))
        .Number("output_bytes", v.at("output_bytes"))
        .Number("seconds", v.at("seconds"));
      if (v.at("reset") > 0)
      {
        // High-water mark of the execution alone, above the loaded input.
        r.Extra.Number(
          "filter_peak_above_load_mib", (v.at("peak_kib") - v.at("before_filter_kib")) / 1024.0);
      }
      this->Rows.push_back(r);
    }
  }

  void Reference(Bench::JsonObject& json)
  {
    vtkImageData* image = this->Volume.Image;
    const int* whole = image->GetExtent();
    int block[6];
    for (int j = 0; j < 3; ++j)
    {
      const int size = std::min(this->Opt.Block, whole[2 * j + 1] - whole[2 * j] + 1);
      const int centre = (whole[2 * j] + whole[2 * j + 1] + 1) / 2;
      block[2 * j] = std::max(whole[2 * j], centre - size / 2);
      block[2 * j + 1] = std::min(whole[2 * j + 1], block[2 * j] + size - 1);
    }
    const double blockVoxels = static_cast<double>(block[1] - block[0] + 1) *
      (block[3] - block[2] + 1) * (block[5] - block[4] + 1);

    ObscuranceReference::Parameters p;
    p.NumberOfDirections = 12;
    p.MaxDistance = 64.0;
    p.DistanceFunction = vtkImageObscurance::SquareRoot;
    p.UseOutputExtent = true;
    std::copy(block, block + 6, p.OutputExtent);
    ObscuranceReference::Result reference;
    std::vector<double> times;
    const int runs = std::max(1, std::min(3, this->Opt.Repeat));
    for (int k = 0; k < runs; ++k)
    {
      times.push_back(Bench::Time([&] { reference = ObscuranceReference::Compute(image, p); }));
    }
    const double refTime = Bench::Median(times);

    Runner fast(image, 12, 64.0, nullptr);
    std::vector<double> fastTimes;
    for (int k = 0; k < this->Opt.Repeat; ++k)
    {
      fastTimes.push_back(fast.Run());
    }
    const double fastTime = Bench::Median(fastTimes);
    vtkDataArray* o = fast.Get()->GetOutput()->GetPointData()->GetArray(
      vtkImageObscurance::GetObscuranceArrayName());
    const int* oe = fast.Get()->GetOutput()->GetExtent();
    double worst = 0.0;
    vtkIdType index = 0;
    for (int z = block[4]; z <= block[5]; ++z)
      for (int y = block[2]; y <= block[3]; ++y)
        for (int x = block[0]; x <= block[1]; ++x, ++index)
        {
          const vtkIdType id = (x - oe[0]) +
            static_cast<vtkIdType>(oe[1] - oe[0] + 1) *
              ((y - oe[2]) + static_cast<vtkIdType>(oe[3] - oe[2] + 1) * (z - oe[4]));
          const double d = std::abs(o->GetComponent(id, 0) - reference.Obscurance[index]);
          worst = std::max(worst, std::isnan(d) ? 1e300 : d);
        }

    std::ostringstream blockText;
    blockText << "[" << block[0] << "," << block[1] << "]x[" << block[2] << "," << block[3] << "]x["
              << block[4] << "," << block[5] << "]";
    const double perVoxel = refTime / blockVoxels;
    const double extrapolated = perVoxel * this->Volume.Voxels();

    Row a;
    a.Name = "reference_block_time_12";
    a.Label = "brute force, " + std::to_string(static_cast<int>(std::cbrt(blockVoxels) + 0.5)) +
      "^3 block, 12 directions";
    a.Value = refTime;
    a.Unit = "s";
    a.Shown = Format(refTime, 3, "s");
    a.Runs = runs;
    a.Samples = times;
    a.Extra.String("block", blockText.str()).Number("block_voxels", blockVoxels);
    this->Rows.push_back(a);

    Row b;
    b.Name = "reference_per_voxel_12";
    b.Label = "brute force per voxel (12 dirs, all threads)";
    b.Value = perVoxel * 1e6;
    b.Unit = "us";
    b.Shown = Format(b.Value, 2, "us");
    this->Rows.push_back(b);

    Row c;
    c.Name = "reference_extrapolated_12";
    c.Label = "brute force extrapolated, whole volume";
    c.Value = extrapolated;
    c.Unit = "s";
    c.Shown = Format(extrapolated, 1, "s");
    this->Rows.push_back(c);

    Row d;
    d.Name = "speedup_vs_reference_12";
    d.Label = "speed-up of the filter (12 directions)";
    d.Value = extrapolated / fastTime;
    d.Unit = "x";
    d.Shown = Format(d.Value, 0, "x");
    d.Runs = static_cast<int>(fastTimes.size());
    d.Samples = fastTimes;
    d.Extra.Number("filter_time_s", fastTime);
    this->Rows.push_back(d);

    Row e;
    e.Name = "max_abs_difference_12";
    e.Label = "max |filter - brute force| on the block";
    e.Value = worst;
    e.Shown = Format(worst, 2, "");
    e.Target = "<= 1e-05";
    e.Pass = worst <= 1e-5;
    this->Rows.push_back(e);
    json.String("reference_block", blockText.str());
  }
};

std::string VolumeJson(const VolumeBenchmark& b, Bench::JsonObject& extra, int passes, int misses)
{
  const int* e = b.Volume.Image->GetExtent();
  const double* sp = b.Volume.Image->GetSpacing();
  extra.String("name", b.Volume.Name)
    .String("source", b.Volume.Source)
    .Bool("synthetic", b.Volume.Synthetic)
    .Add(
      "dimensions", Bench::JsonArray({ e[1] - e[0] + 1.0, e[3] - e[2] + 1.0, e[5] - e[4] + 1.0 }))
    .Add("spacing", Bench::JsonArray({ sp[0], sp[1], sp[2] }))
    .String("scalar_type", b.Volume.Scalars()->GetDataTypeAsString())
    .Number("input_mib", b.Volume.Bytes() / MiB)
    .Number("time_target_scale", b.Scale)
    .Number("passed", passes)
    .Number("missed", misses)
    .Add("measurements", RowsJson(b.Rows, 4));
  return extra.Text(4);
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
  if (o.Single)
  {
    try
    {
      return RunSingle(o);
    }
    catch (const std::exception& e)
    {
      std::cerr << "BenchmarkObscurance --single: " << e.what() << "\n";
      return 1;
    }
  }

  Bench::JsonObject machine = Bench::MachineJson();
  std::cout << "vtkImageObscurance benchmark: Intensity, SquareRoot, dmax 64 unless noted\n"
            << "machine: " << Bench::CpuModel() << ", " << std::thread::hardware_concurrency()
            << " logical cores, " << std::fixed << std::setprecision(1) << Bench::TotalMemoryGiB()
            << " GiB; VTK " << vtkVersion::GetVTKVersion() << ", SMP " << vtkSMPTools::GetBackend()
            << " with " << vtkSMPTools::GetEstimatedNumberOfThreads() << " threads; "
            << Bench::Today() << "\nmedians of " << o.Repeat
            << " runs (162 directions: fewer); ratios: medians of interleaved per-round ratios\n"
            << "time targets are for 256^3 voxels and scale with the voxel count\n";

  const std::string self = Bench::SelfPath(argv[0]);
  std::vector<std::string> volumesJson;
  std::vector<std::string> skipped;
  int totalMisses = 0;
  for (const std::string& name : o.Volumes)
  {
    std::string message;
    Bench::Volume volume = LoadVolume(name, o, message);
    if (!message.empty())
    {
      std::cout << "\n" << message << "\n";
    }
    if (!volume.Image)
    {
      skipped.push_back(name);
      continue;
    }
    VolumeBenchmark b{ o, self, volume, {} };
    Runner::TotalCpu = Runner::TotalWall = 0;
    b.Scale = volume.Voxels() / ReferenceVoxels;
    Bench::JsonObject extra;
    try
    {
      auto wanted = [&](const char* test)
      { return std::find(o.Tests.begin(), o.Tests.end(), test) != o.Tests.end(); };
      if (wanted("directions"))
        b.Directions();
      if (wanted("spectral"))
        b.Spectral();
      if (wanted("dmax"))
        b.MaxDistance();
      if (wanted("threads"))
        b.Threads();
      if (wanted("memory"))
        b.Memory();
      if (wanted("reference"))
        b.Reference(extra);
    }
    catch (const std::exception& e)
    {
      std::cerr << "BenchmarkObscurance: " << name << ": " << e.what() << "\n";
      return 1;
    }
    // A hint of contention from other processes; the 1-thread runs pull it below 2 anyway.
    const double utilisation = Runner::TotalCpu / std::max(1e-9, Runner::TotalWall);
    extra.Number("cpu_utilisation_cores", utilisation);
    int passes = 0, misses = 0;
    for (const Row& r : b.Rows)
    {
      passes += r.Pass == 1;
      misses += r.Pass == 0;
    }
    totalMisses += misses;
    std::ostringstream title;
    title << volume.Name << " (" << volume.Describe() << ", " << std::fixed << std::setprecision(1)
          << volume.Bytes() / MiB << " MiB"
          << (volume.Synthetic ? ", synthetic: " + volume.Source : "") << "): " << passes
          << " PASS, " << misses << " MISS";
    PrintTable(title.str(), b.Rows);
    std::cout << "CPU time / wall time of the filter runs: " << std::fixed << std::setprecision(2)
              << utilisation << " cores (the 1-thread runs included; lower means contention)\n";
    volumesJson.push_back(VolumeJson(b, extra, passes, misses));
  }

  if (!o.Json.empty())
  {
    Bench::JsonObject root;
    root.String("benchmark", "BenchmarkObscurance")
      .Add("machine", machine.Text(2))
      .Add("settings",
        Bench::JsonObject()
          .String("density", "Intensity")
          .String("distance_function", "SquareRoot")
          .Number("max_distance", 64)
          .Number("repeat", o.Repeat)
          .Bool("quick", o.Quick)
          .Number("reference_block", o.Block)
          .String("data_dir", o.DataDir)
          .Text(2))
      .Add("volumes", Bench::JsonLines(volumesJson))
      .Add("skipped", Bench::JsonStringArray(skipped));
    std::ofstream out(o.Json);
    out << root.Text() << "\n";
    if (!out)
    {
      std::cerr << "BenchmarkObscurance: cannot write " << o.Json << "\n";
      return 1;
    }
    std::cout << "\nwrote " << o.Json << "\n";
  }
  if (volumesJson.empty())
  {
    std::cerr << "BenchmarkObscurance: no volume could be measured\n";
    return 1;
  }
  // A missed target is a finding, not a failure of the program.
  std::cout << "\n"
            << (totalMisses ? std::to_string(totalMisses) + " target(s) missed" : "all targets met")
            << "\n";
  return 0;
}
