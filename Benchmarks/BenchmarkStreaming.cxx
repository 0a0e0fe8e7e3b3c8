// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Streaming benchmark: vtkImageObscurance (and obscurance -> vtkImageSaliency) of a dense
// N^3 volume processed piece by piece, so that the whole float output never exists in memory.
// The source (vtkImageVesselTreeSource with background noise: every voxel non-zero) generates
// only the extent each piece asks for; each piece's output is reduced (sum, minimum, maximum)
// and, with --write DIR, written into a raw float file at its place.  Every configuration
// (pieces x filter) runs in a child process of its own so that peak memories (VmHWM) do not
// mix.  Prints a Markdown table; --json FILE and --markdown FILE keep the results.
//
//   BenchmarkStreaming --size 512 --pieces 1,8,16,32,64 --json streaming.json
//   BenchmarkStreaming --size 1024 --pieces 8,64 --filters obscurance
#include "BenchmarkCommon.h"

#include "ObscuranceArgumentParser.h"

#include "vtkImageObscurance.h"
#include "vtkImageSaliency.h"
#include "vtkImageVesselTreeSource.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <map>

namespace
{
struct Options
{
  int Size = 512;
  std::vector<int> Pieces = { 1, 8, 16, 32, 64 };
  std::vector<std::string> Filters = { "obscurance", "saliency" };
  int Directions = 12;
  double MaxDistance = 16.0;
  int Noise = 10;
  std::string WriteDir; // empty: reduce only
  std::string Json;
  std::string Markdown;
  // Child mode: one configuration.
  bool Child = false;
  int ChildPieces = 1;
  std::string ChildFilter;
};

void Usage(std::ostream& os, const char* program)
{
  os << "Usage: " << program << " [options]\n\n"
     << "Obscurance (and obscurance -> saliency) of a dense N^3 phantom, streamed in pieces;\n"
     << "wall time, CPU time and peak resident memory per number of pieces, each configuration\n"
     << "in its own child process.\n\n"
     << "  --size N            volume N^3 (default 512)\n"
     << "  --pieces LIST       numbers of pieces, e.g. 1,8,16,32,64 (default); 1 = whole volume\n"
     << "  --filters LIST      obscurance, saliency (obscurance -> unscaled saliency; default "
        "both)\n"
     << "  --directions N      obscurance directions (default 12)\n"
     << "  --max-distance D    dmax in voxels, which is also the halo (default 16)\n"
     << "  --noise A           background noise of the phantom, 1..20 (default 10: dense)\n"
     << "  --write DIR         also write each output as DIR/<filter>-<pieces>.raw (float32)\n"
     << "  --json FILE         write the results as JSON\n"
     << "  --markdown FILE     write the table as Markdown\n"
     << "  --help              this text\n";
}

std::vector<std::string> Split(const std::string& text)
{
  std::vector<std::string> items;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    if (!item.empty())
    {
      items.push_back(item);
    }
  }
  return items;
}

bool Parse(int argc, char* argv[], Options& o, int& status)
{
  // The project's one parser (ObscuranceArgumentParser): --flag value or --flag=value,
  // strict numbers (main handles --help before).
  ObscuranceArgumentParser parser;
  auto integers = [&](std::vector<int>& target)
  {
    return [&parser, &target](const std::string& f, const std::string& v)
    {
      target.clear();
      for (const std::string& item : Split(v))
      {
        int n = 0;
        if (!parser.Int(f, item, -(1 << 30), 1 << 30, n))
        {
          return false;
        }
        target.push_back(n);
      }
      return true;
    };
  };
  parser.AddOption("--size",
    [&](const std::string& f, const std::string& v)
    { return parser.Int(f, v, 1, 1 << 20, o.Size); });
  parser.AddOption("--pieces", integers(o.Pieces));
  parser.AddOption("--filters",
    [&](const std::string&, const std::string& v)
    {
      o.Filters = Split(v);
      return true;
    });
  parser.AddOption("--directions",
    [&](const std::string& f, const std::string& v)
    { return parser.Int(f, v, 1, 1 << 20, o.Directions); });
  parser.AddOption("--max-distance",
    [&](const std::string& f, const std::string& v)
    { return parser.Number(f, v, 0.0, 1e30, o.MaxDistance, true); });
  parser.AddOption("--noise",
    [&](const std::string& f, const std::string& v) { return parser.Int(f, v, 0, 255, o.Noise); });
  parser.AddText("--write", o.WriteDir);
  parser.AddText("--json", o.Json);
  parser.AddText("--markdown", o.Markdown);
  parser.AddOption("--child-pieces",
    [&](const std::string& f, const std::string& v)
    {
      o.Child = true;
      return parser.Int(f, v, 1, 1 << 20, o.ChildPieces);
    });
  parser.AddText("--child-filter", o.ChildFilter);
  parser.AddHelp("-h,--help");
  if (!parser.ParseProgramArguments(
        argc, argv, [&](std::ostream& os) { Usage(os, argv[0]); }, status))
  {
    return false;
  }
  for (int p : o.Pieces)
  {
    if (p < 1)
    {
      status = ObscuranceArgumentParser::UsageError(argv[0], "--pieces must be positive");
      return false;
    }
  }
  for (const std::string& f : o.Filters)
  {
    if (f != "obscurance" && f != "saliency")
    {
      status = ObscuranceArgumentParser::UsageError(argv[0], std::string("unknown filter ") + f);
      return false;
    }
  }
  if (o.Size < 8 || !(o.MaxDistance > 0))
  {
    status =
      ObscuranceArgumentParser::UsageError(argv[0], "--size must be >= 8 and --max-distance > 0");
    return false;
  }
  return true;
}

/// Splits [0, size - 1]^3 into `pieces` blocks that do not share voxels: the count is factored
/// into per-axis divisions as evenly as possible (z first), which keeps the halo surface small.
std::vector<std::array<int, 6>> Blocks(int size, int pieces)
{
  int divisions[3] = { 1, 1, 1 };
  int rest = pieces;
  for (int f = 2; rest > 1;)
  {
    if (rest % f != 0)
    {
      ++f;
      continue;
    }
    // The axis with the fewest divisions (z, then y, then x on ties) gets the factor.
    int axis = 2;
    for (int j : { 1, 0 })
      if (divisions[j] < divisions[axis])
        axis = j;
    divisions[axis] *= f;
    rest /= f;
  }
  std::vector<std::array<int, 6>> blocks;
  for (int k = 0; k < divisions[2]; ++k)
    for (int j = 0; j < divisions[1]; ++j)
      for (int i = 0; i < divisions[0]; ++i)
      {
        const int index[3] = { i, j, k };
        std::array<int, 6> e;
        for (int a = 0; a < 3; ++a)
        {
          e[2 * a] = static_cast<int>(static_cast<long long>(size) * index[a] / divisions[a]);
          e[2 * a + 1] =
            static_cast<int>(static_cast<long long>(size) * (index[a] + 1) / divisions[a]) - 1;
        }
        blocks.push_back(e);
      }
  return blocks;
}

// Child: one configuration; prints "RESULT key=value ..." for the parent.
int RunChild(const Options& o)
{
  const bool saliency = o.ChildFilter == "saliency";
  vtkNew<vtkImageVesselTreeSource> source;
  source->SetSize(o.Size);
  source->SetBackgroundNoise(o.Noise);
  vtkNew<vtkImageObscurance> obscurance;
  obscurance->SetInputConnection(source->GetOutputPort());
  obscurance->SetNumberOfDirections(o.Directions);
  obscurance->SetMaxDistance(o.MaxDistance);
  vtkNew<vtkImageSaliency> salient;
  salient->SetInputConnection(obscurance->GetOutputPort());
  // Pass 1 of the two-pass [0, 1] scale: unscaled pieces, their maximum is the global one.
  salient->ScaleToUnitRangeOff();
  vtkAlgorithm* last = saliency ? static_cast<vtkAlgorithm*>(salient.GetPointer())
                                : static_cast<vtkAlgorithm*>(obscurance.GetPointer());

  int file = -1;
  if (!o.WriteDir.empty())
  {
    const std::string path =
      o.WriteDir + "/" + o.ChildFilter + "-" + std::to_string(o.ChildPieces) + ".raw";
    file = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (file < 0)
    {
      std::cerr << "ERROR: cannot write " << path << "\n";
      return EXIT_FAILURE;
    }
  }

  const double wall0 = Bench::Now();
  const double cpu0 = Bench::CpuSeconds();
  double sum = 0.0, minimum = HUGE_VAL, maximum = -HUGE_VAL;
  long long inputVoxels = 0, outputVoxels = 0;
  const vtkIdType n = o.Size;
  for (const auto& block : Blocks(o.Size, o.ChildPieces))
  {
    if (!last->UpdateExtent(block.data()))
    {
      std::cerr << "ERROR: the pipeline failed on a piece\n";
      return EXIT_FAILURE;
    }
    vtkImageData* out = vtkImageData::SafeDownCast(last->GetOutputDataObject(0));
    vtkDataArray* values =
      out->GetPointData()->GetArray(saliency ? vtkImageSaliency::GetSaliencyArrayName()
                                             : vtkImageObscurance::GetObscuranceArrayName());
    const int* e = out->GetExtent();
    if (!values || !std::equal(block.begin(), block.end(), e))
    {
      std::cerr << "ERROR: a piece has the wrong extent or no output array\n";
      return EXIT_FAILURE;
    }
    const int* in = source->GetOutput()->GetExtent();
    inputVoxels +=
      static_cast<long long>(in[1] - in[0] + 1) * (in[3] - in[2] + 1) * (in[5] - in[4] + 1);
    const float* v = static_cast<const float*>(values->GetVoidPointer(0));
    const vtkIdType count = values->GetNumberOfTuples();
    outputVoxels += count;
    for (vtkIdType i = 0; i < count; ++i)
    {
      sum += v[i];
      minimum = std::min<double>(minimum, v[i]);
      maximum = std::max<double>(maximum, v[i]);
    }
    if (file >= 0)
    {
      const vtkIdType width = e[1] - e[0] + 1;
      const float* row = v;
      for (int z = e[4]; z <= e[5]; ++z)
        for (int y = e[2]; y <= e[3]; ++y, row += width)
        {
          const off_t offset = static_cast<off_t>(sizeof(float)) * (e[0] + n * (y + n * z));
          if (pwrite(file, row, sizeof(float) * width, offset) !=
            static_cast<ssize_t>(sizeof(float) * width))
          {
            std::cerr << "ERROR: short write\n";
            return EXIT_FAILURE;
          }
        }
    }
  }
  if (file >= 0)
  {
    close(file);
  }
  const double wall = Bench::Now() - wall0;
  const double cpu = Bench::CpuSeconds() - cpu0;
  std::cout << std::setprecision(12) << "RESULT wall=" << wall << " cpu=" << cpu
            << " peak_kib=" << Bench::ProcStatusKiB("VmHWM") << " sum=" << sum << " min=" << minimum
            << " max=" << maximum << " input_voxels=" << inputVoxels
            << " output_voxels=" << outputVoxels << "\n";
  return EXIT_SUCCESS;
}

struct Row
{
  std::string Filter;
  int Pieces = 0;
  bool Ok = false;
  std::map<std::string, double> Values;
};
}

int main(int argc, char* argv[])
{
  Options o;
  int status = EXIT_SUCCESS;
  if (!Parse(argc, argv, o, status))
  {
    return status;
  }
  if (o.Child)
  {
    return RunChild(o);
  }

  const std::string self = Bench::SelfPath(argv[0]);
  const double voxels = std::pow(static_cast<double>(o.Size), 3);
  const double outputMiB = voxels * sizeof(float) / (1024.0 * 1024.0);
  const double inputMiB = voxels / (1024.0 * 1024.0);
  std::vector<Row> rows;
  for (const std::string& filter : o.Filters)
    for (int pieces : o.Pieces)
    {
      std::ostringstream command;
      command << Bench::ShellQuote(self) << " --child-filter " << filter << " --child-pieces "
              << pieces << " --size " << o.Size << " --directions " << o.Directions
              << " --max-distance " << o.MaxDistance << " --noise " << o.Noise;
      if (!o.WriteDir.empty())
      {
        command << " --write " << Bench::ShellQuote(o.WriteDir);
      }
      std::cerr << "running " << filter << ", " << pieces << " pieces ..." << std::flush;
      int status = 0;
      const std::string output = Bench::Capture(command.str(), status);
      Row row;
      row.Filter = filter;
      row.Pieces = pieces;
      const auto at = output.find("RESULT ");
      if (status == 0 && at != std::string::npos)
      {
        std::istringstream fields(output.substr(at + 7));
        std::string field;
        while (fields >> field)
        {
          const auto eq = field.find('=');
          if (eq != std::string::npos)
          {
            row.Values[field.substr(0, eq)] = std::stod(field.substr(eq + 1));
          }
        }
        row.Ok = true;
      }
      std::cerr << (row.Ok ? " done\n" : " FAILED\n") << output;
      rows.push_back(row);
    }

  // Pieces must agree with each other (and with the whole run): same sum, min and max.
  std::ostringstream md;
  md << "| filter | pieces | wall s | CPU s | CPU/wall | peak RSS MiB | peak / full float output "
        "| input voxels read / N^3 | sum of output | max of output |\n"
     << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::string json = "[";
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    const Row& r = rows[i];
    if (!r.Ok)
    {
      md << "| " << r.Filter << " | " << r.Pieces << " | failed | | | | | | | |\n";
      json += std::string(i ? ", " : "") + "{\"filter\": " + Bench::JsonString(r.Filter) +
        ", \"pieces\": " + std::to_string(r.Pieces) + ", \"ok\": false}";
      continue;
    }
    auto v = r.Values;
    const double peakMiB = v["peak_kib"] / 1024.0;
    md << std::fixed << "| " << r.Filter << " | " << r.Pieces << " | " << std::setprecision(1)
       << v["wall"] << " | " << v["cpu"] << " | " << std::setprecision(2) << v["cpu"] / v["wall"]
       << " | " << std::setprecision(0) << peakMiB << " | " << std::setprecision(2)
       << peakMiB / outputMiB << " | " << v["input_voxels"] / voxels << " | "
       << std::setprecision(6) << std::defaultfloat << v["sum"] << " | " << v["max"] << " |\n";
    Bench::JsonObject object;
    object.String("filter", r.Filter)
      .Number("pieces", r.Pieces)
      .Bool("ok", true)
      .Number("wall_s", v["wall"])
      .Number("cpu_s", v["cpu"])
      .Number("peak_rss_mib", peakMiB)
      .Number("input_voxels", v["input_voxels"])
      .Number("output_voxels", v["output_voxels"])
      .Number("output_sum", v["sum"])
      .Number("output_min", v["min"])
      .Number("output_max", v["max"]);
    json += std::string(i ? ",\n    " : "\n    ") + object.Text(4);
  }
  json += "\n  ]";
  std::cout << md.str();

  Bench::JsonObject settings;
  settings.Number("size", o.Size)
    .Number("directions", o.Directions)
    .Number("max_distance", o.MaxDistance)
    .Number("background_noise", o.Noise)
    .Number("input_mib", inputMiB)
    .Number("full_float_output_mib", outputMiB)
    .Bool("written_to_disk", !o.WriteDir.empty());
  Bench::JsonObject top;
  top.Add("machine", Bench::MachineJson().Text(2))
    .Add("settings", settings.Text(2))
    .Add("results", json);
  if (!o.Json.empty())
  {
    std::ofstream(o.Json) << top.Text() << "\n";
  }
  if (!o.Markdown.empty())
  {
    std::ofstream(o.Markdown) << "Size " << o.Size << "^3 (input " << inputMiB
                              << " MiB uint8, full float output " << outputMiB << " MiB), "
                              << o.Directions << " directions, dmax " << o.MaxDistance << ".\n\n"
                              << md.str();
  }
  bool ok = true;
  for (const Row& r : rows)
    ok = ok && r.Ok;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
