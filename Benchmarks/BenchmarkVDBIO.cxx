// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// BenchmarkVDBIO: write and read times and file sizes of vtkObscuranceVDBWriter/Reader
// against VTK's XML image format (.vti, zlib, appended raw: the format of the shared data).
//
//   BenchmarkVDBIO [--data DIR] [--size N] [--directions N] [--repeat N] [--dir DIR]
//                  [--json FILE]
//
// Cases: the obscurance of DIR/aneurism.vti (256^3; computed once, untimed, with
// --directions directions, dmax 32) written with background 0 (every voxel active) and
// with background 1 (unoccluded voxels inactive), and the density of an N^3
// vtkImageVesselTreeSource (default 512, mostly empty) with background 0.  Each write and
// read runs --repeat times (default 3), and the read once more without the reader's layout walk
// (VerifyLayout off); the table gives medians.  Every read is checked
// against the written image (active voxels exact, the others the background).  Not a
// test: the numbers depend on the machine and its load (printed with them).
#include "BenchmarkCommon.h"

#include "ObscuranceArgumentParser.h"

#include "vtkFloatArray.h"
#include "vtkImageObscurance.h"
#include "vtkObscuranceVDBReader.h"
#include "vtkObscuranceVDBWriter.h"
#include "vtkXMLImageDataWriter.h"

#include <cstdlib>
#include <iostream>

#ifndef OBSCURANCE_DATA_DIR
#define OBSCURANCE_DATA_DIR "../shared/data"
#endif

namespace
{
struct Options
{
  std::string DataDir = OBSCURANCE_DATA_DIR;
  int Size = 512;
  int Directions = 12;
  int Repeat = 3;
  std::string Dir;
  std::string Json;
};

void Usage(std::ostream& os)
{
  os << "Usage: BenchmarkVDBIO [--data DIR] [--size N] [--directions N] [--repeat N]\n"
        "                      [--dir DIR] [--json FILE]\n"
        "  --data DIR        folder with aneurism.vti (default " OBSCURANCE_DATA_DIR ")\n"
        "  --size N          voxels per axis of the vessel phantom (default 512)\n"
        "  --directions N    directions of the aneurism's obscurance (default 12)\n"
        "  --repeat N        timed runs of each write and read (default 3)\n"
        "  --dir DIR         where the files are written (default: a temporary folder)\n"
        "  --json FILE       also write the results as JSON\n";
}

struct Case
{
  std::string Name;
  std::string Array;
  double Background;
  vtkSmartPointer<vtkImageData> Image;
};

struct Result
{
  std::string Name;
  double Voxels = 0, ActiveFraction = 0;
  double VdbBytes = 0, VtiBytes = 0, RawBytes = 0;
  double VdbWrite = 0, VdbRead = 0, VdbReadNoWalk = 0, VtiWrite = 0, VtiRead = 0;
  bool Exact = false;
};

double FileBytes(const std::string& path)
{
  return static_cast<double>(vtksys::SystemTools::FileLength(path));
}

bool CheckExact(vtkDataArray* written, vtkDataArray* read, double background, double& active)
{
  if (!read || read->GetNumberOfValues() != written->GetNumberOfValues())
  {
    return false;
  }
  vtkIdType count = 0, bad = 0;
  const float bg = static_cast<float>(background);
  for (vtkIdType i = 0; i < written->GetNumberOfValues(); ++i)
  {
    const float v = static_cast<float>(written->GetVariantValue(i).ToDouble());
    const float r = static_cast<float>(read->GetVariantValue(i).ToDouble());
    count += v != bg;
    bad += v != r;
  }
  active = static_cast<double>(count) / written->GetNumberOfValues();
  return bad == 0;
}

Result Run(const Case& c, const Options& options)
{
  Result result;
  result.Name = c.Name;
  vtkDataArray* array = c.Image->GetPointData()->GetArray(c.Array.c_str());
  result.Voxels = static_cast<double>(array->GetNumberOfTuples());
  result.RawBytes = result.Voxels * array->GetDataTypeSize();
  const std::string vdb = options.Dir + "/" + c.Name + ".vdb";
  const std::string vti = options.Dir + "/" + c.Name + ".vti";

  // Only the timed array, as the active scalars.
  vtkNew<vtkImageData> image;
  image->CopyStructure(c.Image);
  image->GetPointData()->SetScalars(array);

  std::vector<double> vdbWrite, vdbRead, vdbReadNoWalk, vtiWrite, vtiRead;
  vtkSmartPointer<vtkImageData> back;
  for (int r = 0; r < options.Repeat; ++r)
  {
    vtkNew<vtkObscuranceVDBWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName(vdb.c_str());
    writer->SetBackgroundValue(c.Background);
    vdbWrite.push_back(Bench::Time(
      [&]
      {
        if (!writer->Write())
          std::exit(EXIT_FAILURE);
      }));
    vtkNew<vtkObscuranceVDBReader> reader;
    reader->SetFileName(vdb.c_str());
    vdbRead.push_back(Bench::Time([&] { reader->Update(); }));
    back = reader->GetOutput();
    // The same read without the layout walk of the grids: what the walk costs.
    vtkNew<vtkObscuranceVDBReader> unwalked;
    unwalked->SetFileName(vdb.c_str());
    unwalked->VerifyLayoutOff();
    vdbReadNoWalk.push_back(Bench::Time([&] { unwalked->Update(); }));

    vtkNew<vtkXMLImageDataWriter> xmlWriter;
    xmlWriter->SetInputData(image);
    xmlWriter->SetFileName(vti.c_str());
    xmlWriter->SetDataModeToAppended();
    xmlWriter->EncodeAppendedDataOff();
    xmlWriter->SetCompressorTypeToZLib();
    vtiWrite.push_back(Bench::Time([&] { xmlWriter->Write(); }));
    vtkNew<vtkXMLImageDataReader> xmlReader;
    xmlReader->SetFileName(vti.c_str());
    vtiRead.push_back(Bench::Time([&] { xmlReader->Update(); }));
  }
  result.VdbWrite = Bench::Median(vdbWrite);
  result.VdbRead = Bench::Median(vdbRead);
  result.VdbReadNoWalk = Bench::Median(vdbReadNoWalk);
  result.VtiWrite = Bench::Median(vtiWrite);
  result.VtiRead = Bench::Median(vtiRead);
  result.VdbBytes = FileBytes(vdb);
  result.VtiBytes = FileBytes(vti);
  result.Exact =
    CheckExact(array, back->GetPointData()->GetScalars(), c.Background, result.ActiveFraction);
  vtksys::SystemTools::RemoveFile(vdb);
  vtksys::SystemTools::RemoveFile(vti);
  return result;
}
}

int main(int argc, char* argv[])
{
  Options options;
  {
    // The project's one parser (ObscuranceArgumentParser): --flag value or --flag=value,
    // strict numbers.
    ObscuranceArgumentParser p;
    p.AddText("--data", options.DataDir);
    p.AddText("--dir", options.Dir);
    p.AddText("--json", options.Json);
    p.AddOption("--size",
      [&](const std::string& f, const std::string& v)
      { return p.Int(f, v, 1, 1 << 14, options.Size); });
    p.AddOption("--directions",
      [&](const std::string& f, const std::string& v)
      { return p.Int(f, v, 1, 1 << 20, options.Directions); });
    p.AddOption("--repeat",
      [&](const std::string& f, const std::string& v)
      { return p.Int(f, v, 1, 1000000, options.Repeat); });
    p.AddHelp("-h,--help");
    int status = EXIT_SUCCESS;
    if (!p.ParseProgramArguments(argc, argv, Usage, status))
    {
      return status;
    }
  }
  if (options.Size < 2)
  {
    std::cerr << "--size must be at least 2\n";
    return EXIT_FAILURE;
  }
  if (options.Dir.empty())
  {
    options.Dir =
      vtksys::SystemTools::GetEnv("TMPDIR") ? vtksys::SystemTools::GetEnv("TMPDIR") : "/tmp";
  }

  std::vector<Case> cases;
  std::string error;
  Bench::Volume aneurism = Bench::ReadVolume(options.DataDir + "/aneurism.vti", "aneurism", error);
  if (aneurism.Image)
  {
    std::cout << "obscurance of the aneurism (" << aneurism.Describe() << "), "
              << options.Directions << " directions (untimed)...\n";
    vtkNew<vtkImageObscurance> obscurance;
    obscurance->SetInputData(aneurism.Image);
    obscurance->SetNumberOfDirections(options.Directions);
    obscurance->SetMaxDistance(32.0);
    obscurance->Update();
    vtkSmartPointer<vtkImageData> o = obscurance->GetOutput();
    cases.push_back({ "aneurism-obscurance-bg0", "Obscurance", 0.0, o });
    cases.push_back({ "aneurism-obscurance-bg1", "Obscurance", 1.0, o });
    cases.push_back({ "aneurism-density", "scalars", 0.0, aneurism.Image });
  }
  else
  {
    std::cout << "aneurism skipped: " << error << "\n";
  }
  std::cout << "vessel phantom " << options.Size << "^3 (untimed)...\n";
  Bench::Volume vessels = Bench::VesselPhantom(options.Size, 1);
  cases.push_back({ vessels.Name + "-density",
    vessels.Scalars()->GetName() ? vessels.Scalars()->GetName() : "", 0.0, vessels.Image });
  if (cases.back().Array.empty())
  {
    vessels.Scalars()->SetName("density");
    cases.back().Array = "density";
  }

  const double load = Bench::LoadAverage();
  std::vector<Result> results;
  for (const Case& c : cases)
  {
    results.push_back(Run(c, options));
  }

  std::cout << "\nmedians of " << options.Repeat << " runs; load average " << load
            << " at start (shared machine: wall times grow with the load)\n\n";
  std::cout << std::left << std::setw(26) << "case" << std::right << std::setw(9) << "active"
            << std::setw(11) << "raw MB" << std::setw(10) << "vdb MB" << std::setw(10) << "vti MB"
            << std::setw(11) << "vdb wr s" << std::setw(11) << "vdb rd s" << std::setw(13)
            << "rd no walk s" << std::setw(11) << "vti wr s" << std::setw(11) << "vti rd s"
            << std::setw(7) << "exact"
            << "\n";
  Bench::JsonObject json;
  json.Add("machine", Bench::MachineJson().Text(2));
  std::string rows = "[";
  bool allExact = true;
  for (const Result& r : results)
  {
    std::cout << std::left << std::setw(26) << r.Name << std::right << std::fixed
              << std::setprecision(3) << std::setw(9) << r.ActiveFraction << std::setprecision(1)
              << std::setw(11) << r.RawBytes / 1e6 << std::setw(10) << r.VdbBytes / 1e6
              << std::setw(10) << r.VtiBytes / 1e6 << std::setprecision(3) << std::setw(11)
              << r.VdbWrite << std::setw(11) << r.VdbRead << std::setw(13) << r.VdbReadNoWalk
              << std::setw(11) << r.VtiWrite << std::setw(11) << r.VtiRead << std::setw(7)
              << (r.Exact ? "yes" : "NO") << "\n";
    allExact = allExact && r.Exact;
    Bench::JsonObject row;
    row.String("case", r.Name)
      .Number("voxels", r.Voxels)
      .Number("active_fraction", r.ActiveFraction)
      .Number("raw_bytes", r.RawBytes)
      .Number("vdb_bytes", r.VdbBytes)
      .Number("vti_bytes", r.VtiBytes)
      .Number("vdb_write_s", r.VdbWrite)
      .Number("vdb_read_s", r.VdbRead)
      .Number("vdb_read_no_layout_walk_s", r.VdbReadNoWalk)
      .Number("vti_write_s", r.VtiWrite)
      .Number("vti_read_s", r.VtiRead)
      .Bool("exact", r.Exact);
    rows += (rows.size() > 1 ? ",\n    " : "\n    ") + row.Text(4);
  }
  rows += "\n  ]";
  json.Add("repeat", Bench::JsonNumber(options.Repeat));
  json.Add("load_average", Bench::JsonNumber(load));
  json.Add("results", rows);
  if (!options.Json.empty())
  {
    std::ofstream(options.Json) << json.Text() << "\n";
    std::cout << "\nwrote " << options.Json << "\n";
  }
  return allExact ? EXIT_SUCCESS : EXIT_FAILURE;
}
