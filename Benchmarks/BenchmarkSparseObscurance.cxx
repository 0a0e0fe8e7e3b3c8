// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// BenchmarkSparseObscurance: vtkSparseImageObscurance on a large sparse vessel phantom
// against the targets (1024^3, 42 directions, dmax 64 voxels: at most 60 s and
// 2.5 GiB of peak memory), and on a 256^3 phantom against the dense vtkImageObscurance
// (same values on the active voxels, time ratio).
//
//   BenchmarkSparseObscurance [--size N] [--check-size N] [--threshold T] [--directions N]
//                             [--dmax D] [--slab N] [--repeat N] [--skip-large]
//                             [--json FILE]
//
// The large run streams the phantom through the filter in slabs (the source fills only the
// slab asked for), so the dense volume never exists; the source's own time is measured
// alone over the same slabs and reported apart.  Peak memory is VmHWM of this process
// (reset before the run where the kernel allows, and the large run comes first).  CPU time
// is getrusage's user + system of all threads: on a shared machine it says how much work
// was done when the wall time says more about the neighbours.
#include "BenchmarkCommon.h"

#include "ObscuranceArgumentParser.h"

#include "vtkImageObscurance.h"
#include "vtkIntArray.h"
#include "vtkPolyData.h"
#include "vtkSparseImageObscurance.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cstdlib>
#include <iostream>
#include <stdexcept>

#ifndef OBSCURANCE_DATA_DIR
#define OBSCURANCE_DATA_DIR "../shared/data"
#endif

namespace
{
constexpr double GiB = 1024.0 * 1024.0 * 1024.0;
constexpr double MiB = 1024.0 * 1024.0;

struct Options
{
  int Size = 1024;
  int CheckSize = 256;
  double Threshold = 20.0;
  int Directions = vtkImageObscurance::GetDefaultNumberOfDirections();
  double MaxDistance = 64.0;
  int Slab = 64;
  int Repeat = 3;
  int Seed = 1;
  bool SkipLarge = false;
  std::string DataDir = OBSCURANCE_DATA_DIR;
  std::string Json;
};

void Usage(std::ostream& os)
{
  os << "Usage: BenchmarkSparseObscurance [options]\n"
        "Times vtkSparseImageObscurance (Intensity, SquareRoot) on a vtkImageVesselTreeSource\n"
        "phantom against the targets, and compares it with vtkImageObscurance.\n\n"
        "  --size N         side of the large phantom (default 1024)\n"
        "  --check-size N   side of the phantom compared with the dense filter (default 256)\n"
        "  --threshold T    active voxels: intensity > T (default 20)\n"
        "  --directions N   "
     << vtkImageObscurance::GetValidDirectionCountsAsString() << " (default "
     << vtkImageObscurance::GetDefaultNumberOfDirections()
     << ")\n"
        "  --dmax D         MaxDistance in voxels (default 64)\n"
        "  --slab N         z slices per streamed slab of the large run (default 64)\n"
        "  --repeat N       interleaved sparse/dense rounds at the check size (default 3)\n"
        "  --seed N         phantom seed (default 1)\n"
        "  --skip-large     only the comparisons with the dense filter\n"
        "  --data DIR       folder with aneurism.vti, compared too when present\n"
        "                   (default " OBSCURANCE_DATA_DIR ")\n"
        "  --json FILE      also write the results as JSON\n"
        "  --help           this text\n";
}

bool ParseOptions(int argc, char* argv[], Options& o, int& status)
{
  // The project's one parser (ObscuranceArgumentParser): --flag value or --flag=value,
  // strict numbers, the same help and error output as every program of the project.
  ObscuranceArgumentParser p;
  auto integer = [&](int low, int high, int& target)
  {
    return [&p, low, high, &target](const std::string& f, const std::string& v)
    { return p.Int(f, v, low, high, target); };
  };
  p.AddOption("--size", integer(2, 1 << 14, o.Size));
  p.AddOption("--check-size", integer(2, 1 << 14, o.CheckSize));
  p.AddOption("--directions", integer(1, 1 << 20, o.Directions));
  p.AddOption("--slab", integer(0, 1 << 20, o.Slab));
  p.AddOption("--repeat", integer(1, 1000000, o.Repeat));
  p.AddOption("--seed", integer(-(1 << 30), 1 << 30, o.Seed));
  p.AddOption("--threshold",
    [&](const std::string& f, const std::string& v)
    { return p.Number(f, v, -1e30, 1e30, o.Threshold); });
  p.AddOption("--dmax",
    [&](const std::string& f, const std::string& v)
    { return p.Number(f, v, 0.0, 1e30, o.MaxDistance, true); });
  p.AddText("--data", o.DataDir);
  p.AddText("--json", o.Json);
  p.AddSwitch("--skip-large", [&] { o.SkipLarge = true; });
  p.AddHelp("-h,--help");
  return p.ParseProgramArguments(argc, argv, Usage, status);
}

vtkSmartPointer<vtkSparseImageObscurance> MakeSparse(const Options& o)
{
  auto sparse = vtkSmartPointer<vtkSparseImageObscurance>::New();
  sparse->SetNumberOfDirections(o.Directions);
  sparse->SetMaxDistance(o.MaxDistance);
  sparse->SetThreshold(o.Threshold);
  return sparse;
}

/// Wall and CPU seconds of `work`.
template <typename F>
std::pair<double, double> WallAndCpu(F&& work)
{
  const double cpu = Bench::CpuSeconds();
  const double wall = Bench::Time(work);
  return { wall, Bench::CpuSeconds() - cpu };
}

Bench::JsonObject Large(const Options& o, bool& pass)
{
  std::cout << "Large phantom: " << o.Size << "^3 vessel tree, " << o.Directions
            << " directions, dmax " << o.MaxDistance << ", threshold " << o.Threshold
            << ", slabs of " << o.Slab << " slices\n";
  // The source alone over the same slabs: what the phantom costs, not the filter.
  double sourceWall = 0.0, sourceCpu = 0.0;
  {
    vtkNew<vtkImageVesselTreeSource> source;
    source->SetSize(o.Size);
    source->SetSeed(o.Seed);
    source->UpdateInformation();
    const int step = o.Slab > 0 ? o.Slab : o.Size;
    for (int z = 0; z < o.Size; z += step)
    {
      const int extent[6] = { 0, o.Size - 1, 0, o.Size - 1, z, std::min(o.Size, z + step) - 1 };
      const auto t = WallAndCpu([&] { source->UpdateExtent(extent); });
      sourceWall += t.first;
      sourceCpu += t.second;
    }
  }

  const bool reset = Bench::ResetPeakMemory();
  const long baseKiB = Bench::ProcStatusKiB("VmRSS");
  vtkNew<vtkImageVesselTreeSource> source;
  source->SetSize(o.Size);
  source->SetSeed(o.Seed);
  auto sparse = MakeSparse(o);
  sparse->SetSlabThickness(o.Slab);
  sparse->SetInputConnection(source->GetOutputPort());
  const auto t = WallAndCpu([&] { sparse->Update(); });
  const long peakKiB = Bench::ProcStatusKiB("VmHWM");

  const double voxels = static_cast<double>(sparse->GetNumberOfInputVoxels());
  const double active = static_cast<double>(sparse->GetNumberOfActiveVoxels());
  const double peakGiB = peakKiB * 1024.0 / GiB;
  const double filterWall = t.first - sourceWall;
  pass = peakGiB <= 2.5 && t.first <= 60.0 && active / voxels <= 0.03;

  std::cout << std::fixed << std::setprecision(3);
  std::cout << "  voxels " << voxels << ", active " << active << " (" << 100.0 * active / voxels
            << "%)\n"
            << "  wall " << t.first << " s (source alone " << sourceWall
            << " s, so the filter about " << filterWall << " s), CPU " << t.second << " s (source "
            << sourceCpu << " s)\n"
            << "  peak RSS (VmHWM) " << peakGiB << " GiB" << (reset ? "" : " (not reset)")
            << ", RSS before " << baseKiB / 1024.0 << " MiB; filter's own peak "
            << sparse->GetPeakMemoryBytes() / MiB << " MiB, output "
            << sparse->GetOutputMemoryBytes() / MiB << " MiB\n"
            << "  targets: <= 60 s, <= 2.5 GiB, <= 3% active: " << (pass ? "PASS" : "FAIL") << "\n";

  Bench::JsonObject json;
  json.Number("size", o.Size)
    .Number("directions", o.Directions)
    .Number("dmax_voxels", o.MaxDistance)
    .Number("threshold", o.Threshold)
    .Number("slab_slices", o.Slab)
    .Number("voxels", voxels)
    .Number("active_voxels", active)
    .Number("active_fraction", active / voxels)
    .Number("wall_s", t.first)
    .Number("cpu_s", t.second)
    .Number("source_alone_wall_s", sourceWall)
    .Number("source_alone_cpu_s", sourceCpu)
    .Number("filter_wall_estimate_s", filterWall)
    .Number("peak_rss_gib", peakGiB)
    .Bool("peak_reset", reset)
    .Number("rss_before_mib", baseKiB / 1024.0)
    .Number("filter_peak_mib", sparse->GetPeakMemoryBytes() / MiB)
    .Number("output_mib", sparse->GetOutputMemoryBytes() / MiB)
    .Bool("pass", pass);
  return json;
}

/// Sparse vs dense on `image` (threshold `threshold`): agreement and interleaved times.
Bench::JsonObject Check(
  const Options& o, vtkImageData* image, const std::string& name, double threshold, bool& pass)
{
  std::cout << "\nCheck: " << name << ", threshold " << threshold << ", sparse vs dense, "
            << o.Repeat << " interleaved rounds\n";

  std::vector<double> sparseWall, denseWall, sparseCpu, denseCpu, ratio;
  auto sparse = MakeSparse(o);
  sparse->SetThreshold(threshold);
  sparse->SetInputData(image);
  vtkNew<vtkImageObscurance> dense;
  dense->SetInputData(image);
  dense->SetNumberOfDirections(o.Directions);
  dense->SetMaxDistance(o.MaxDistance);
  for (int r = 0; r < o.Repeat; ++r)
  {
    sparse->Modified();
    dense->Modified();
    const auto s = WallAndCpu([&] { sparse->Update(); });
    const auto d = WallAndCpu([&] { dense->Update(); });
    sparseWall.push_back(s.first);
    sparseCpu.push_back(s.second);
    denseWall.push_back(d.first);
    denseCpu.push_back(d.second);
    ratio.push_back(d.first / s.first);
  }

  vtkPolyData* out = sparse->GetOutput();
  vtkDataArray* values =
    out->GetPointData()->GetArray(vtkImageObscurance::GetObscuranceArrayName());
  vtkDataArray* index = out->GetPointData()->GetArray("VoxelIndex");
  vtkDataArray* expected =
    dense->GetOutput()->GetPointData()->GetArray(vtkImageObscurance::GetObscuranceArrayName());
  double worst = 0.0;
  vtkIdType counted = 0;
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  for (vtkIdType v = 0; v < image->GetNumberOfPoints(); ++v)
  {
    counted += scalars->GetTuple1(v) > threshold ? 1 : 0;
  }
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    int ijk[3];
    for (int c = 0; c < 3; ++c)
    {
      ijk[c] = static_cast<int>(index->GetComponent(i, c));
    }
    worst = std::max(
      worst, std::abs(values->GetTuple1(i) - expected->GetTuple1(image->ComputePointId(ijk))));
  }
  const bool sameSet = counted == out->GetNumberOfPoints();
  pass = sameSet && worst <= 1e-6;
  const double active = static_cast<double>(out->GetNumberOfPoints());
  std::cout << std::setprecision(4) << "  active " << active << " of " << image->GetNumberOfPoints()
            << " (" << 100.0 * active / image->GetNumberOfPoints()
            << "%), same set as the threshold: " << (sameSet ? "yes" : "NO") << "\n"
            << "  max |sparse - dense| on the active voxels: " << std::scientific << worst
            << std::fixed << "\n"
            << "  median wall: sparse " << Bench::Median(sparseWall) << " s, dense "
            << Bench::Median(denseWall) << " s, median per-round ratio dense/sparse "
            << Bench::Median(ratio) << "\n"
            << "  median CPU: sparse " << Bench::Median(sparseCpu) << " s, dense "
            << Bench::Median(denseCpu) << " s\n"
            << "  agreement (<= 1e-6): " << (pass ? "PASS" : "FAIL") << "\n";

  const int* e = image->GetExtent();
  Bench::JsonObject json;
  json.String("volume", name)
    .Add(
      "dimensions", Bench::JsonArray({ e[1] - e[0] + 1.0, e[3] - e[2] + 1.0, e[5] - e[4] + 1.0 }))
    .Number("threshold", threshold)
    .Number("active_voxels", active)
    .Number("active_fraction", active / image->GetNumberOfPoints())
    .Bool("same_active_set", sameSet)
    .Number("max_abs_difference", worst)
    .Add("sparse_wall_s", Bench::JsonArray(sparseWall))
    .Add("dense_wall_s", Bench::JsonArray(denseWall))
    .Add("sparse_cpu_s", Bench::JsonArray(sparseCpu))
    .Add("dense_cpu_s", Bench::JsonArray(denseCpu))
    .Number("median_sparse_wall_s", Bench::Median(sparseWall))
    .Number("median_dense_wall_s", Bench::Median(denseWall))
    .Number("median_ratio_dense_over_sparse", Bench::Median(ratio))
    .Bool("pass", pass);
  return json;
}
}

int main(int argc, char* argv[])
{
  Options o;
  int status = EXIT_SUCCESS;
  if (!ParseOptions(argc, argv, o, status))
  {
    return status;
  }
  Bench::JsonObject machine = Bench::MachineJson();
  std::cout << "Machine: " << Bench::CpuModel() << ", " << vtkSMPTools::GetBackend() << " with "
            << vtkSMPTools::GetEstimatedNumberOfThreads() << " threads, load average "
            << Bench::LoadAverage() << " at start\n\n";
  bool largePass = true, checkPass = true;
  Bench::JsonObject root;
  root.Add("machine", machine.Text(2));
  if (!o.SkipLarge)
  {
    root.Add("large", Large(o, largePass).Text(2));
  }
  {
    vtkNew<vtkImageVesselTreeSource> source;
    source->SetSize(o.CheckSize);
    source->SetSeed(o.Seed);
    source->Update();
    const std::string name = "vessel tree " + std::to_string(o.CheckSize) + "^3";
    root.Add("check", Check(o, source->GetOutput(), name, o.Threshold, checkPass).Text(2));
  }
  // Real angiography, when the shared data is there (optional).
  const std::string path = o.DataDir + "/aneurism.vti";
  if (vtksys::SystemTools::FileExists(path))
  {
    std::string error;
    Bench::Volume volume = Bench::ReadVolume(path, "aneurism", error);
    if (volume.Image)
    {
      std::vector<std::string> checks;
      for (double threshold : { 40.0, 120.0 })
      {
        bool pass = true;
        checks.push_back(Check(o, volume.Image, "aneurism (real, 256^3)", threshold, pass).Text(4));
        checkPass = checkPass && pass;
      }
      root.Add("real", "[\n    " + checks[0] + ",\n    " + checks[1] + "\n  ]");
    }
    else
    {
      std::cout << "\nreal volume skipped: " << error << "\n";
    }
  }
  else
  {
    std::cout << "\nreal volume skipped: " << path << " not found (optional)\n";
  }
  root.Number("load_average_at_end", Bench::LoadAverage());
  if (!o.Json.empty())
  {
    std::ofstream out(o.Json);
    out << root.Text() << "\n";
    if (!out)
    {
      std::cerr << "BenchmarkSparseObscurance: cannot write " << o.Json << "\n";
      return EXIT_FAILURE;
    }
    std::cout << "\nwrote " << o.Json << "\n";
  }
  return largePass && checkPass ? EXIT_SUCCESS : EXIT_FAILURE;
}
