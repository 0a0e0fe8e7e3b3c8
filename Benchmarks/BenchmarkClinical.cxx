// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// BenchmarkClinical: vtkImageObscurance at hospital CT sizes, the way a user edits a transfer
// function: the shared CTs as they are (256 x 256 x N) and resampled to 512 x 512 x 2N, with
// linear interpolation (smooth) and nearest neighbour (the noise kept), density from the
// ct-bone and ct-soft-tissue presets' opacity and from the intensity, every voxel computed
// or only those the preset shows (VisibleVoxelsOnly; intensity rows take ct-bone's).
//
//   BenchmarkClinical [--data DIR] [--volumes a,b] [--grids LIST] [--densities LIST]
//                     [--directions LIST] [--repeat N] [--dmax D] [--quick] [--json FILE]
//                     [--no-preview] [--shrink LIST] [--image-error] [--streaming]
//
// Timings are medians of --repeat runs of Update() (wall and CPU time; on a shared machine
// the CPU time is the steadier of the two).  Peak memory is measured in a child process per
// configuration (this program with --single) as VmHWM above the resident size just before
// Update(), that is above input + transfer functions; the output's size is reported beside
// it.  The resampled volumes are made by this program, so nothing large is stored.
//
// Preview rows (opacity densities): vtkImageObscurancePreview, the APPROXIMATE obscurance the
// viewer shows while a slider moves (2x-downsampled density, 12 directions; --shrink adds
// coarser ones, which the viewer falls back to when a preview exceeds its time budget), timed
// from the edit (the opacity function modified) to the new obscurance.  With --image-error (needs
// an X display: xvfb-run) and 162 among the directions, the volume is rendered with the exact
// 162-direction obscurance and with the preview (same view, GPU ray casting, the preview
// sampled on its coarse grid), and the per-pixel difference over the visible pixels is
// reported (mean and 99th percentile, 8-bit levels), with, for comparison, that of the exact
// 12-direction obscurance at full resolution when 12 is among the directions.
#include "BenchmarkCommon.h"
#include "BenchmarkImageError.h"

#include "ObscuranceArgumentParser.h"
#include "vtkImageObscurance.h"
#include "vtkImageObscurancePreview.h"
#include "vtkObscuranceTransferFunctionPresets.h"

#include "vtkImageResample.h"
#include "vtkPiecewiseFunction.h"
#include "vtkXMLImageDataWriter.h"

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <map>

#ifndef OBSCURANCE_DATA_DIR
#define OBSCURANCE_DATA_DIR "../shared/data"
#endif

namespace
{
constexpr double MiB = 1024.0 * 1024.0;

struct Options
{
  std::string DataDir = OBSCURANCE_DATA_DIR;
  std::vector<std::string> Volumes = { "stanford_cthead", "lidc2_ct_chest" };
  std::vector<std::string> Grids = { "native", "linear", "nearest" };
  std::vector<std::string> Densities = { "ct-bone", "ct-soft-tissue", "intensity" };
  std::vector<std::string> Visibility = { "all" }; // "all", "visible" (VisibleVoxelsOnly)
  std::vector<int> Directions = { 12, 162 };
  int Repeat = 3;
  double MaxDistance = 64.0;
  bool Memory = true;
  bool Preview = true;
  std::vector<int> Shrink = { 2 }; // the previews' block sizes
  bool Streaming = false;
  int Threads = 0; // 0: vtkSMPTools' default
  bool ImageError = false;
  int ImageSize = 512;
  std::string Json;
  std::string WriteVolume; // --write-volume: the first volume on the first grid, then exit
  // --single (child) mode: one configuration, its peak memory
  bool Single = false;
};

void Usage(std::ostream& os)
{
  os << "Usage: BenchmarkClinical [options]\n"
        "Times vtkImageObscurance (SquareRoot rho) on the shared CTs at their size and\n"
        "resampled to 512 x 512 x 2N, with preset-opacity and intensity density.\n\n"
        "  --data DIR          folder with the .vti volumes (default " OBSCURANCE_DATA_DIR ")\n"
        "  --volumes LIST      default stanford_cthead,lidc2_ct_chest\n"
        "  --grids LIST        native, linear, nearest (default all three; linear and nearest\n"
        "                      are 512 x 512 x 2N)\n"
        "  --densities LIST    ct-bone, ct-soft-tissue, intensity (default all three)\n"
        "  --voxels LIST       all (every voxel exact), visible (VisibleVoxelsOnly: the\n"
        "                      voxels the preset shows; intensity rows use ct-bone's)\n"
        "                      (default all)\n"
        "  --directions LIST   each "
     << vtkImageObscurance::GetValidDirectionCountsAsString()
     << " (default 12,162)\n"
        "  --repeat N          runs per timing, the median is reported (default 3)\n"
        "  --dmax D            world units (default 64)\n"
        "  --no-memory         skip the peak-memory child processes\n"
        "  --no-preview        skip the preview rows (vtkImageObscurancePreview)\n"
        "  --shrink LIST       the previews' block sizes, 2 to 8 (default 2)\n"
        "  --streaming         also time the memory traffic alone: per direction pair,\n"
        "                      every input scalar read and one 32-bit sum per voxel updated,\n"
        "                      in memory order (no sweep)\n"
        "  --image-error       render exact (162 directions) and preview obscurance and\n"
        "                      report their pixel difference (needs an X display)\n"
        "  --image-size N      rendered image size for --image-error (default 512)\n"
        "  --quick             12 directions, native and linear grids, one run, no memory\n"
        "  --threads N         vtkSMPTools threads (default: its own choice, every core)\n"
        "  --json FILE         also write the results as JSON\n"
        "  --write-volume FILE write the first volume on the first grid as .vti and exit\n"
        "                      (the clinical-size input for ObscuranceViewer --test)\n"
        "  --help              this text\n";
}

bool Parse(int argc, char* argv[], Options& o, int& status)
{
  ObscuranceArgumentParser p;
  auto list = [&p](std::vector<std::string>& target, const std::vector<std::string>& allowed)
  {
    return [&p, &target, allowed](const std::string& f, const std::string& v)
    {
      target = ObscuranceArgumentParser::Split(v, ',');
      for (const std::string& item : target)
      {
        int index = 0;
        if (!allowed.empty() && !p.Choice(f, item, allowed, index))
        {
          return false;
        }
      }
      return !target.empty() || p.Fail(f + ": empty list");
    };
  };
  // A comma-separated list of integers in [low, high].
  auto integers = [&p](std::vector<int>& target, int low, int high)
  {
    return [&p, &target, low, high](const std::string& f, const std::string& v)
    {
      target.clear();
      for (const std::string& item : ObscuranceArgumentParser::Split(v, ','))
      {
        int value = 0;
        if (!p.Int(f, item, low, high, value))
        {
          return false;
        }
        target.push_back(value);
      }
      return !target.empty() || p.Fail(f + ": empty list");
    };
  };
  bool quick = false;
  p.AddText("--data", o.DataDir);
  p.AddOption("--volumes", list(o.Volumes, {}));
  p.AddOption("--grids", list(o.Grids, { "native", "linear", "nearest" }));
  p.AddOption("--densities", list(o.Densities, { "ct-bone", "ct-soft-tissue", "intensity" }));
  p.AddOption("--voxels", list(o.Visibility, { "all", "visible" }));
  p.AddOption("--directions",
    [&, parse = integers(o.Directions, 12, 2562)](const std::string& f, const std::string& v)
    {
      if (!parse(f, v))
      {
        return false;
      }
      for (int count : o.Directions)
      {
        if (!vtkImageObscurance::IsValidNumberOfDirections(count))
        {
          return p.Fail(f + ": " + vtkImageObscurance::GetValidDirectionCountsAsString() +
            ", got " + std::to_string(count));
        }
      }
      return true;
    });
  p.AddOption("--repeat",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 1, 1000, o.Repeat); });
  p.AddOption("--dmax",
    [&](const std::string& f, const std::string& v)
    { return p.Number(f, v, 0.0, 1e30, o.MaxDistance, true); });
  p.AddSwitch("--no-memory", [&] { o.Memory = false; });
  p.AddSwitch("--no-preview", [&] { o.Preview = false; });
  p.AddOption("--shrink", integers(o.Shrink, 2, 8));
  p.AddSwitch("--streaming", [&] { o.Streaming = true; });
  p.AddOption("--threads",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 1, 1024, o.Threads); });
  p.AddSwitch("--image-error", [&] { o.ImageError = true; });
  p.AddOption("--image-size",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 16, 4096, o.ImageSize); });
  p.AddSwitch("--quick", [&] { quick = true; });
  p.AddSwitch("--single", [&] { o.Single = true; });
  p.AddText("--json", o.Json);
  p.AddText("--write-volume", o.WriteVolume);
  p.AddHelp("-h,--help");
  if (!p.ParseProgramArguments(argc, argv, Usage, status))
  {
    return false;
  }
  if (quick)
  {
    o.Directions = { 12 };
    o.Grids = { "native", "linear" };
    o.Repeat = 1;
    o.Memory = false;
  }
  return true;
}

/// The volume on its grid: "native", or 512 x 512 x 2N by linear or nearest resampling.
vtkSmartPointer<vtkImageData> MakeGrid(vtkImageData* native, const std::string& grid)
{
  if (grid == "native")
  {
    return native;
  }
  int dims[3];
  native->GetDimensions(dims);
  vtkNew<vtkImageResample> resample;
  resample->SetInputData(native);
  // Spacings that give exactly 512 x 512 x 2N points over the same bounds (magnification
  // factors of 2 give 2n - 1).
  double spacing[3];
  native->GetSpacing(spacing);
  const int target[3] = { 512, 512, 2 * dims[2] };
  for (int j = 0; j < 3; ++j)
  {
    resample->SetAxisOutputSpacing(j, spacing[j] * (dims[j] - 1) / (target[j] - 1));
  }
  if (grid == "linear")
  {
    resample->SetInterpolationModeToLinear();
  }
  else
  {
    resample->SetInterpolationModeToNearestNeighbor();
  }
  resample->Update();
  return resample->GetOutput();
}

/// A configured filter; `opacity` gets the preset's function (ct-bone's for intensity, used
/// only for the visible voxels).
void Configure(vtkImageObscurance* filter, vtkImageData* image, const std::string& density,
  const std::string& voxels, int directions, double dmax, vtkPiecewiseFunction* opacity)
{
  filter->SetInputData(image);
  filter->SetNumberOfDirections(directions);
  filter->SetMaxDistance(dmax);
  filter->SetDistanceFunctionToSquareRoot();
  vtkNew<vtkObscuranceTransferFunctionPresets> presets;
  presets->SetPresetFromName(density == "intensity" ? "ct-bone" : density.c_str());
  presets->SetScalarRange(image->GetScalarRange());
  presets->Build(opacity, nullptr);
  filter->SetOpacityTransferFunction(opacity);
  if (density != "intensity")
  {
    filter->SetDensityModeToOpacity();
  }
  filter->SetVisibleVoxelsOnly(voxels == "visible");
}

/// The fraction of voxels the opacity function makes visible (opacity > 0).
double VisibleFraction(vtkImageData* image, vtkPiecewiseFunction* opacity)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const vtkIdType n = scalars->GetNumberOfTuples();
  vtkIdType visible = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    visible += opacity->GetValue(scalars->GetComponent(i, 0)) > 0.0 ? 1 : 0;
  }
  return n > 0 ? static_cast<double>(visible) / n : 0.0;
}

std::string GridText(vtkImageData* image)
{
  int d[3];
  image->GetDimensions(d);
  return std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]);
}

/// The first volume on the first grid (--write-volume, --single); null, with the error
/// printed after `what`, when the volume cannot be read.
vtkSmartPointer<vtkImageData> ReadFirstGrid(const Options& o, const char* what)
{
  std::string error;
  Bench::Volume volume =
    Bench::ReadVolume(o.DataDir + "/" + o.Volumes.at(0) + ".vti", o.Volumes.at(0), error);
  if (!volume.Image)
  {
    std::cerr << "BenchmarkClinical " << what << ": " << error << "\n";
    return nullptr;
  }
  return MakeGrid(volume.Image, o.Grids.at(0)); // only the grid stays resident
}

int WriteVolume(const Options& o)
{
  vtkSmartPointer<vtkImageData> image = ReadFirstGrid(o, "--write-volume");
  if (!image)
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(o.WriteVolume.c_str());
  if (writer->Write() != 1 || writer->GetErrorCode() != 0)
  {
    std::cerr << "BenchmarkClinical --write-volume: cannot write " << o.WriteVolume << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}

int RunSingle(const Options& o)
{
  vtkSmartPointer<vtkImageData> image = ReadFirstGrid(o, "--single");
  if (!image)
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkNew<vtkImageObscurance> filter;
  Configure(filter, image, o.Densities.at(0), o.Visibility.at(0), o.Directions.at(0), o.MaxDistance,
    opacity);
  const bool reset = Bench::ResetPeakMemory();
  const long before = Bench::ProcStatusKiB("VmRSS");
  filter->Update();
  const long peak = Bench::ProcStatusKiB("VmHWM");
  vtkDataArray* obscurance =
    filter->GetOutput()->GetPointData()->GetArray(vtkImageObscurance::GetObscuranceArrayName());
  if (!obscurance)
  {
    std::cerr << "BenchmarkClinical --single: the obscurance failed (its error is above)\n";
    return 3;
  }
  const double outputMiB = obscurance->GetActualMemorySize() / 1024.0;
  std::cout << "peak_above_input_mib " << (reset ? (peak - before) / 1024.0 : -1.0)
            << " output_mib " << outputMiB << "\n";
  return EXIT_SUCCESS;
}

struct Row
{
  std::string Volume, Grid, GridSize, Density;
  std::string Computed = "all"; // or "visible" (VisibleVoxelsOnly)
  std::string Kind = "exact";   // or "preview" (vtkImageObscurancePreview, approximate)
  int Directions = 0;
  double Voxels = 0, Visible = 1, Wall = 0, Cpu = 0, PeakAboveInput = -1, Output = 0;
  std::vector<double> Walls, Cpus;
  std::string PreviewGrid;
  int ShrinkFactor = 0;        // preview rows
  Bench::ImageError Error;     // preview rows with --image-error
  Bench::ImageError Reference; // the same for the exact 12-direction obscurance
};

/// The preview's row for blocks of `shrink`^3 voxels: time from an edit of the opacity
/// function to the new preview, and (when `exact` is given) its image-space error against the
/// exact obscurance (and, when `exact12` is, that of the exact 12-direction obscurance).
Row RunPreview(const Options& o, const std::string& name, const std::string& grid,
  vtkImageData* image, const std::string& density, int shrink, vtkImageData* exact,
  vtkImageData* exact12)
{
  Row row;
  row.Volume = name;
  row.Grid = grid;
  row.GridSize = GridText(image);
  row.Density = density;
  row.Kind = "preview";
  row.ShrinkFactor = shrink;
  row.Directions = 12;
  row.Voxels = static_cast<double>(image->GetNumberOfPoints());
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkNew<vtkColorTransferFunction> colour;
  vtkNew<vtkObscuranceTransferFunctionPresets> presets;
  presets->SetPresetFromName(density.c_str());
  presets->SetScalarRange(image->GetScalarRange());
  presets->Build(opacity, colour);
  vtkNew<vtkImageObscurancePreview> preview;
  preview->SetInputData(image);
  preview->SetNumberOfDirections(row.Directions);
  preview->SetMaxDistance(o.MaxDistance);
  preview->SetDistanceFunction(vtkImageObscurance::SquareRoot);
  preview->SetDensityModeToOpacity();
  preview->SetOpacityTransferFunction(opacity);
  preview->SetShrinkFactor(shrink);
  preview->Update(); // a first run outside the timings: the rows time edits after it
  for (int run = 0; run < o.Repeat; ++run)
  {
    opacity->Modified(); // the edit: the slider moved
    const double wall0 = Bench::Now(), cpu0 = Bench::CpuSeconds();
    preview->Update();
    row.Walls.push_back(Bench::Now() - wall0);
    row.Cpus.push_back(Bench::CpuSeconds() - cpu0);
  }
  row.Wall = Bench::Median(row.Walls);
  row.Cpu = Bench::Median(row.Cpus);
  row.PreviewGrid = GridText(preview->GetOutput());
  row.Output = preview->GetOutput()->GetNumberOfPoints() * sizeof(float) / MiB;
  if (exact)
  {
    row.Error = Bench::RenderedObscuranceError(
      image, opacity, colour, exact, preview->GetOutput(), o.ImageSize);
    if (exact12)
    {
      // What the viewer showed while dragging before the preview: 12 directions, full size.
      row.Reference =
        Bench::RenderedObscuranceError(image, opacity, colour, exact, exact12, o.ImageSize);
    }
  }
  return row;
}

/// Adds scalars[i] > 0 to sums[i] over [begin, end): one read of the input and one update of
/// a sum per voxel, the filter's least memory traffic per direction pair.
template <typename T>
void AddStreaming(
  const T* scalars, int components, std::uint32_t* sums, vtkIdType begin, vtkIdType end)
{
  if (components == 1) // contiguous: vectorised
  {
    for (vtkIdType i = begin; i < end; ++i)
    {
      sums[i] += scalars[i] > 0 ? 1u : 0u;
    }
    return;
  }
  for (vtkIdType i = begin; i < end; ++i)
  {
    sums[i] += scalars[i * components] > 0 ? 1u : 0u;
  }
}

/// The streaming row: what the memory traffic of `directions` / 2 direction pairs costs
/// without any sweep (every pair's pass in memory order, with the filter's threads; the sums
/// are allocated and zeroed before the clock starts).  The sweep moves the same bytes along
/// lines, not in order.
Row RunStreaming(const Options& o, const std::string& name, const std::string& grid,
  vtkImageData* image, int directions)
{
  Row row;
  row.Volume = name;
  row.Grid = grid;
  row.GridSize = GridText(image);
  row.Density = "none";
  row.Kind = "streaming";
  row.Directions = directions;
  row.Voxels = static_cast<double>(image->GetNumberOfPoints());
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const vtkIdType voxels = image->GetNumberOfPoints();
  const int components = scalars->GetNumberOfComponents();
  for (int run = 0; run < o.Repeat; ++run)
  {
    std::vector<std::uint32_t> sums(static_cast<std::size_t>(voxels), 0u);
    const double wall0 = Bench::Now(), cpu0 = Bench::CpuSeconds();
    for (int pair = 0; pair < directions / 2; ++pair)
    {
      vtkSMPTools::For(0, voxels,
        [&](vtkIdType begin, vtkIdType end)
        {
          switch (scalars->GetDataType())
          {
            vtkTemplateMacro(AddStreaming(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
              components, sums.data(), begin, end));
          }
        });
    }
    row.Walls.push_back(Bench::Now() - wall0);
    row.Cpus.push_back(Bench::CpuSeconds() - cpu0);
    volatile std::uint32_t kept = sums.empty() ? 0u : sums[sums.size() / 2]; // the sums are used
    (void)kept;
  }
  row.Wall = Bench::Median(row.Walls);
  row.Cpu = Bench::Median(row.Cpus);
  row.Output = row.Voxels * sizeof(float) / MiB;
  return row;
}

/// Peak memory of one configuration, from a child process; -1 when it fails.
void MeasureMemory(const char* argv0, const Options& o, Row& row)
{
  std::ostringstream command;
  command << Bench::ShellQuote(Bench::SelfPath(argv0)) << " --single --data "
          << Bench::ShellQuote(o.DataDir) << " --volumes " << row.Volume << " --grids " << row.Grid
          << " --densities " << row.Density << " --voxels " << row.Computed << " --directions "
          << row.Directions << " --dmax " << o.MaxDistance;
  int status = 0;
  std::istringstream out(Bench::Capture(command.str(), status));
  std::string key;
  double value = 0;
  while (status == 0 && out >> key >> value)
  {
    if (key == "peak_above_input_mib")
    {
      row.PeakAboveInput = value;
    }
  }
}
} // namespace

int main(int argc, char* argv[])
{
  Options o;
  int status = EXIT_SUCCESS;
  if (!Parse(argc, argv, o, status))
  {
    return status;
  }
  if (!o.WriteVolume.empty())
  {
    return WriteVolume(o);
  }
  if (o.Threads > 0)
  {
    vtkSMPTools::Initialize(o.Threads);
  }
  if (o.Single)
  {
    return RunSingle(o);
  }
  std::cout << "Machine: " << Bench::CpuModel() << ", " << vtkSMPTools::GetBackend() << " with "
            << vtkSMPTools::GetEstimatedNumberOfThreads() << " threads, load average "
            << Bench::LoadAverage() << " at start\n"
            << "vtkImageObscurance, SquareRoot rho, dmax " << o.MaxDistance << ", medians of "
            << o.Repeat << " runs\n\n";
  std::vector<Row> rows;
  std::vector<std::string> skipped;
  std::vector<std::pair<std::string, std::string>> densityChoices; // density, voxels
  for (const std::string& density : o.Densities)
  {
    for (const std::string& voxels : o.Visibility)
    {
      densityChoices.emplace_back(density, voxels);
    }
  }
  for (const std::string& name : o.Volumes)
  {
    std::string error;
    Bench::Volume volume = Bench::ReadVolume(o.DataDir + "/" + name + ".vti", name, error);
    if (!volume.Image)
    {
      skipped.push_back(name + ": " + error);
      std::cout << "skipped " << name << ": " << error << "\n";
      continue;
    }
    for (const std::string& grid : o.Grids)
    {
      vtkSmartPointer<vtkImageData> image = MakeGrid(volume.Image, grid);
      for (int directions : o.Streaming ? o.Directions : std::vector<int>())
      {
        Row row = RunStreaming(o, name, grid, image, directions);
        std::cout << std::left << std::setw(16) << name << std::setw(9) << grid << std::setw(13)
                  << row.GridSize << std::setw(23) << "streaming" << std::right << std::setw(5)
                  << directions << std::fixed << std::setprecision(3) << std::setw(9) << row.Wall
                  << " s wall" << std::setw(9) << row.Cpu
                  << " s CPU  (memory traffic alone: " << directions / 2
                  << " passes over input and sums)" << std::defaultfloat << std::setprecision(6)
                  << "\n";
        rows.push_back(row);
      }
      std::map<std::string, double> visibleOfPreset; // 0 until measured
      for (const auto& choice : densityChoices)
      {
        const std::string& density = choice.first;
        const std::string& voxels = choice.second;
        double& visible = visibleOfPreset[density];      // one pass per grid and preset
        vtkSmartPointer<vtkImageData> exact162, exact12; // for the preview's image error
        for (int directions : o.Directions)
        {
          Row row;
          row.Computed = voxels;
          row.Volume = name;
          row.Grid = grid;
          row.GridSize = GridText(image);
          row.Density = density;
          row.Directions = directions;
          row.Voxels = static_cast<double>(image->GetNumberOfPoints());
          for (int run = 0; run < o.Repeat; ++run)
          {
            vtkNew<vtkPiecewiseFunction> opacity;
            vtkNew<vtkImageObscurance> filter;
            Configure(filter, image, density, voxels, directions, o.MaxDistance, opacity);
            if (visible == 0.0)
            {
              visible = VisibleFraction(image, opacity);
            }
            const double wall0 = Bench::Now(), cpu0 = Bench::CpuSeconds();
            filter->Update();
            if (!filter->GetOutput()->GetPointData()->GetArray(
                  vtkImageObscurance::GetObscuranceArrayName()))
            {
              std::cerr << "BenchmarkClinical: the obscurance of " << name << " (" << grid << ", "
                        << density << ", " << directions
                        << " directions) failed (its error is above)\n";
              return 3;
            }
            row.Walls.push_back(Bench::Now() - wall0);
            row.Cpus.push_back(Bench::CpuSeconds() - cpu0);
            row.Output = row.Voxels * sizeof(float) / MiB;
            if ((directions == 162 || directions == 12) && o.ImageError && run + 1 == o.Repeat)
            {
              (directions == 162 ? exact162 : exact12) = filter->GetOutput();
            }
          }
          row.Visible = visible;
          row.Wall = Bench::Median(row.Walls);
          row.Cpu = Bench::Median(row.Cpus);
          if (o.Memory)
          {
            MeasureMemory(argv[0], o, row);
          }
          std::cout << std::left << std::setw(16) << name << std::setw(9) << grid << std::setw(13)
                    << row.GridSize << std::setw(15) << density << std::setw(8) << voxels
                    << std::right << std::setw(5) << directions << std::fixed
                    << std::setprecision(3) << std::setw(9) << row.Wall << " s wall" << std::setw(9)
                    << row.Cpu << " s CPU  visible " << std::setprecision(2) << 100.0 * row.Visible
                    << "%";
          if (row.PeakAboveInput >= 0)
          {
            std::cout << "  peak " << std::setprecision(0) << row.PeakAboveInput
                      << " MiB above input: output " << row.Output << " + "
                      << row.PeakAboveInput - row.Output << " MiB";
          }
          std::cout << std::defaultfloat << std::setprecision(6) << "\n";
          rows.push_back(row);
        }
        for (int shrink :
          o.Preview&& density != "intensity" && voxels == "all" ? o.Shrink : std::vector<int>())
        {
          // The exact 12-direction reference error is the same for every block size.
          Row row = RunPreview(o, name, grid, image, density, shrink, exact162,
            shrink == o.Shrink.front() ? exact12.GetPointer() : nullptr);
          std::cout << std::left << std::setw(16) << name << std::setw(9) << grid << std::setw(13)
                    << row.GridSize << std::setw(15) << density << std::right << std::setw(5)
                    << row.Directions << std::fixed << std::setprecision(3) << std::setw(9)
                    << row.Wall << " s wall" << std::setw(9) << row.Cpu
                    << " s CPU  PREVIEW (approximate: " << row.PreviewGrid << " density)";
          if (row.Error.Valid)
          {
            std::cout << "  image error vs 162 exact: mean " << std::setprecision(2)
                      << row.Error.Mean << ", p99 " << row.Error.P99 << ", max " << row.Error.Max
                      << " levels over " << row.Error.VisiblePixels << " visible pixels";
            if (row.Reference.Valid)
            {
              std::cout << " (exact 12 directions: mean " << row.Reference.Mean << ", p99 "
                        << row.Reference.P99 << ")";
            }
          }
          else if (exact162)
          {
            std::cout << "  image error not measured: " << row.Error.Why;
          }
          std::cout << std::defaultfloat << std::setprecision(6) << "\n";
          rows.push_back(row);
        }
      }
    }
  }
  if (!o.Json.empty())
  {
    std::vector<std::string> items;
    for (const Row& row : rows)
    {
      Bench::JsonObject item;
      item.String("volume", row.Volume)
        .String("grid", row.Grid)
        .String("dimensions", row.GridSize)
        .String("density", row.Density)
        .String("computed_voxels", row.Computed)
        .String("kind", row.Kind)
        .Number("directions", row.Directions)
        .Number("voxels", row.Voxels)
        .Number("visible_fraction", row.Visible)
        .Number("median_wall_seconds", row.Wall)
        .Number("median_cpu_seconds", row.Cpu)
        .Add("wall_seconds", Bench::JsonArray(row.Walls))
        .Add("cpu_seconds", Bench::JsonArray(row.Cpus))
        .Number("peak_above_input_mib", row.PeakAboveInput)
        .Number("output_mib", row.Output)
        .Number("peak_above_input_and_output_mib",
          row.PeakAboveInput >= 0 ? row.PeakAboveInput - row.Output : -1.0);
      if (row.Kind == "preview")
      {
        item.String("preview_grid", row.PreviewGrid).Number("shrink_factor", row.ShrinkFactor);
        if (row.Error.Valid)
        {
          item.Number("image_error_mean", row.Error.Mean)
            .Number("image_error_p99", row.Error.P99)
            .Number("image_error_max", row.Error.Max)
            .Number("image_visible_pixels", static_cast<double>(row.Error.VisiblePixels))
            .Number("image_size", o.ImageSize);
          if (row.Reference.Valid)
          {
            item.Number("exact12_image_error_mean", row.Reference.Mean)
              .Number("exact12_image_error_p99", row.Reference.P99)
              .Number("exact12_image_error_max", row.Reference.Max);
          }
        }
        else if (!row.Error.Why.empty())
        {
          item.String("image_error_not_measured", row.Error.Why);
        }
      }
      items.push_back(item.Text(4));
    }
    Bench::JsonObject root;
    root.Add("machine", Bench::MachineJson().Text(2))
      .String("program", "BenchmarkClinical")
      .String("distance_function", "SquareRoot")
      .Number("dmax", o.MaxDistance)
      .Number("repeat", o.Repeat)
      .Add("skipped", Bench::JsonStringArray(skipped))
      .Add("rows", Bench::JsonLines(items))
      .Number("load_average_at_end", Bench::LoadAverage());
    std::ofstream out(o.Json);
    out << root.Text() << "\n";
    std::cout << "\nwrote " << o.Json << "\n";
  }
  return EXIT_SUCCESS;
}
