// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Obscurance (and saliency) of one volume on N MPI ranks with VTK's distributed pipeline, the
// engine ParaView's pvbatch runs on: every rank asks the pipeline for piece `rank` of `N`
// (UPDATE_PIECE_NUMBER / UPDATE_NUMBER_OF_PIECES), the filters grow that piece's extent by
// their halo (the ghost region), the source or reader produces only that grown extent, and
// vtkXMLPImageDataWriter writes one .vti per rank plus the .pvti summary on rank 0.
//
//   mpirun -np 4 ObscuranceMPI --input ct.vti --saliency --output out/ct.pvti
//
// The saliency's [0, 1] scale needs the whole volume's maximum: each rank computes its piece
// unscaled, one AllReduce(MAX) gives the global maximum, and the saliency alone re-runs with
// it as ScaleMaximum (the obscurance piece is not recomputed).  --check gathers the pieces on
// rank 0 and compares them (and the written .pvti) with a serial run.  See --help and
// docs/large-volumes.md.
#include "ObscuranceArgumentParser.h"
#include "ObscuranceInputOptions.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkExtentTranslator.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkImageSaliency.h"
#include "vtkImageVesselTreeSource.h"
#include "vtkInformation.h"
#include "vtkMPIController.h"
#include "vtkNew.h"
#include "vtkObscuranceVolumeReader.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTrivialProducer.h"
#include "vtkXMLPImageDataReader.h"
#include "vtkXMLPImageDataWriter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
struct Options
{
  ObscuranceInputOptions Input; // every format of the obscurance program; none: the phantom
  int Size = 96;                // phantom size
  int Noise = 0;                // phantom background noise
  int Directions = 42;
  double MaxDistance = 0.0; // 0: the filter's automatic default
  bool Saliency = false;
  std::string Output; // prefix of PREFIX-obscurance.pvti (and PREFIX-saliency.pvti)
  bool Check = false;
  double Tolerance = 1e-6;
  int Threads = 0;
};

void Usage(std::ostream& os, const char* program)
{
  os << "Usage: mpirun -np N " << program << " [options]\n\n"
     << "Computes the obscurance (and, with --saliency, the saliency) of a volume on N MPI\n"
     << "ranks, one piece per rank, with VTK's distributed pipeline.  Without mpirun it runs\n"
     << "as one rank.\n\n"
     << ObscuranceInputOptions::Help()
     << "                       (.vti: each rank reads only its extent and halo; .pvti: only\n"
     << "                       the pieces it needs; other formats: each rank reads the file);\n"
     << "                       default: the vessel phantom (vtkImageVesselTreeSource)\n"
     << "  --size N             phantom size N^3 (default 96)\n"
     << "  --noise A            phantom background noise amplitude 0..20 (default 0)\n"
     << "  --directions N       obscurance directions: 12, 42 (default), 162\n"
     << "  --max-distance D     dmax in world units (default: 64 x the smallest spacing)\n"
     << "  --saliency           also compute the saliency, scaled to [0, 1] over the whole volume\n"
     << "  --output FILE.pvti   write the point arrays Obscurance (and Saliency): FILE.pvti\n"
     << "                       from rank 0, one FILE_<rank>.vti per rank next to it\n"
     << "  --check              compare with a serial run on rank 0 (gathered pieces, and the\n"
     << "                       written .pvti read back); exit status 1 when they differ\n"
     << "  --tolerance T        largest accepted |parallel - serial| (default 1e-6)\n"
     << "  --threads T          threads per rank (default: VTK's SMP default)\n"
     << "  --help               this text\n";
}

/// Every rank parses the same arguments, so every rank reaches the same verdict; only
/// rank 0 prints.
bool Parse(int argc, char* argv[], Options& o, bool print, int& status)
{
  // The project's one parser (ObscuranceArgumentParser): --flag value or --flag=value,
  // strict numbers, the same help and error output as every program of the project.
  ObscuranceArgumentParser p;
  o.Input.AddTo(p);
  p.AddText("--output", o.Output);
  p.AddOption("--size",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 2, 1 << 14, o.Size); });
  p.AddOption("--noise",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 0, 255, o.Noise); });
  p.AddOption("--directions",
    [&](const std::string& f, const std::string& v)
    { return p.Int(f, v, 1, 1 << 20, o.Directions); });
  p.AddOption("--max-distance",
    [&](const std::string& f, const std::string& v)
    { return p.Number(f, v, 0.0, 1e30, o.MaxDistance); });
  p.AddOption("--tolerance",
    [&](const std::string& f, const std::string& v)
    { return p.Number(f, v, 0.0, 1e30, o.Tolerance); });
  p.AddOption("--threads",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 0, 4096, o.Threads); });
  p.AddSwitch("--saliency", [&] { o.Saliency = true; });
  p.AddSwitch("--check", [&] { o.Check = true; });
  p.AddHelp("-h,--help");
  // --size and --max-distance are range-checked by the parser.
  return p.ParseProgramArguments(
    argc, argv, [&](std::ostream& os) { Usage(os, argv[0]); }, status, print);
}

double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// VmHWM (peak resident memory) of this process in MiB, -1 when unknown.
double PeakMiB()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.compare(0, 6, "VmHWM:") == 0)
    {
      return std::stod(line.substr(6)) / 1024.0;
    }
  }
  return -1;
}

/// The source, the obscurance and (optionally) the saliency, configured from the options.
struct Pipeline
{
  vtkSmartPointer<vtkAlgorithm> Source;
  vtkSmartPointer<vtkObscuranceVolumeReader> Reader; // with --input
  vtkNew<vtkImageObscurance> Obscurance;
  vtkNew<vtkImageSaliency> Saliency;
  int ObscuranceRuns = 0;

  explicit Pipeline(const Options& o)
  {
    if (o.Input.Input.empty())
    {
      auto vessels = vtkSmartPointer<vtkImageVesselTreeSource>::New();
      vessels->SetSize(o.Size);
      vessels->SetBackgroundNoise(o.Noise);
      this->Source = vessels;
    }
    else
    {
      this->Reader = o.Input.MakeReader();
      this->Source = this->Reader;
    }
    this->Obscurance->SetInputConnection(this->Source->GetOutputPort());
    this->Obscurance->SetNumberOfDirections(o.Directions);
    if (o.MaxDistance > 0)
    {
      this->Obscurance->SetMaxDistance(o.MaxDistance);
    }
    this->Saliency->SetInputConnection(this->Obscurance->GetOutputPort());
    // Counts executions: the second saliency pass must not recompute the obscurance.
    vtkNew<vtkCallbackCommand> counter;
    counter->SetClientData(&this->ObscuranceRuns);
    counter->SetCallback(
      [](vtkObject*, unsigned long, void* runs, void*) { ++*static_cast<int*>(runs); });
    this->Obscurance->AddObserver(vtkCommand::StartEvent, counter);
  }

  vtkAlgorithm* Last(const Options& o)
  {
    return o.Saliency ? static_cast<vtkAlgorithm*>(this->Saliency)
                      : static_cast<vtkAlgorithm*>(this->Obscurance);
  }
};

/// Largest |a - b| of array `name` over the extent of `piece` (b is the whole serial result);
/// marks the voxels it covers in `covered`.
double CompareOver(vtkImageData* piece, vtkImageData* whole, const char* name,
  std::vector<unsigned char>& covered, std::string& problem)
{
  vtkDataArray* a = piece->GetPointData()->GetArray(name);
  vtkDataArray* b = whole->GetPointData()->GetArray(name);
  if (!a || !b)
  {
    problem = std::string("array ") + name + " is missing";
    return HUGE_VAL;
  }
  const int* e = piece->GetExtent();
  const int* w = whole->GetExtent();
  for (int j = 0; j < 3; ++j)
  {
    if (e[2 * j] < w[2 * j] || e[2 * j + 1] > w[2 * j + 1])
    {
      problem = "a piece lies outside the whole extent";
      return HUGE_VAL;
    }
  }
  double worst = 0.0;
  for (int z = e[4]; z <= e[5]; ++z)
    for (int y = e[2]; y <= e[3]; ++y)
      for (int x = e[0]; x <= e[1]; ++x)
      {
        int ijk[3] = { x, y, z };
        const vtkIdType id = whole->ComputePointId(ijk);
        covered[id] = 1;
        for (int c = 0; c < a->GetNumberOfComponents(); ++c)
        {
          const double d =
            std::abs(a->GetComponent(piece->ComputePointId(ijk), c) - b->GetComponent(id, c));
          worst = std::max(worst, std::isfinite(d) ? d : HUGE_VAL);
        }
      }
  return worst;
}

/// The "Obscurance" array of `obscurance` (piece plus halo) over the extent of `piece` only.
vtkSmartPointer<vtkDataArray> CropObscurance(vtkImageData* obscurance, vtkImageData* piece)
{
  vtkDataArray* source =
    obscurance->GetPointData()->GetArray(vtkImageObscurance::GetObscuranceArrayName());
  vtkSmartPointer<vtkDataArray> cropped;
  cropped.TakeReference(source->NewInstance());
  cropped->SetName(source->GetName());
  cropped->SetNumberOfComponents(source->GetNumberOfComponents());
  cropped->SetNumberOfTuples(piece->GetNumberOfPoints());
  const int* e = piece->GetExtent();
  const vtkIdType width = e[1] - e[0] + 1;
  vtkIdType row = 0;
  for (int z = e[4]; z <= e[5]; ++z)
    for (int y = e[2]; y <= e[3]; ++y, row += width)
    {
      int ijk[3] = { e[0], y, z };
      cropped->InsertTuples(row, width, obscurance->ComputePointId(ijk), source);
    }
  return cropped;
}

const int PieceTag = 6101;
} // namespace

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(controller);
  const int rank = controller->GetLocalProcessId();
  const int ranks = controller->GetNumberOfProcesses();

  Options o;
  int parseStatus = EXIT_SUCCESS;
  if (!Parse(argc, argv, o, rank == 0, parseStatus))
  {
    controller->Finalize();
    return parseStatus;
  }
  if (o.Threads > 0)
  {
    vtkSMPTools::Initialize(o.Threads);
  }

  const double start = Now();
  Pipeline pipeline(o);
  vtkAlgorithm* last = pipeline.Last(o);
  // The piece of this rank by number, as pvbatch asks for it; the filters translate it into
  // the block the executive gives a source (vtkExtentTranslator, block mode), grow it by
  // their halo upstream, and the source produces that grown block only.  The translator
  // here just tells what the piece must be, to check it.
  last->UpdateInformation();
  int whole[6] = { 0, -1, 0, -1, 0, -1 };
  vtkInformation* outInfo = last->GetOutputInformation(0);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    outInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  }
  bool ok = whole[0] <= whole[1] && whole[2] <= whole[3] && whole[4] <= whole[5];
  vtkNew<vtkExtentTranslator> translator;
  translator->SetWholeExtent(whole);
  translator->SetNumberOfPieces(ranks);
  translator->SetPiece(rank);
  translator->SetGhostLevel(0);
  translator->SetSplitModeToBlock();
  translator->PieceToExtent();
  int extent[6];
  translator->GetExtent(extent);
  // The filters add their halos upstream; ghost level 0 downstream.  A missing or unreadable
  // input has failed UpdateInformation already (the reader said why).
  if (ok && o.Saliency)
  {
    pipeline.Saliency->ScaleToUnitRangeOff();
    ok = pipeline.Saliency->UpdatePiece(rank, ranks, 0) == 1;
    double local = pipeline.Saliency->GetSaliencyMaximum();
    double global = 0.0;
    controller->AllReduce(&local, &global, 1, vtkCommunicator::MAX_OP);
    // A zero global maximum (constant obscurance) leaves the saliency 0 everywhere, unscaled.
    if (global > 0.0)
    {
      pipeline.Saliency->ScaleToUnitRangeOn();
      pipeline.Saliency->SetScaleMaximum(global);
      ok = ok && pipeline.Saliency->UpdatePiece(rank, ranks, 0) == 1;
    }
  }
  else if (ok)
  {
    ok = pipeline.Obscurance->UpdatePiece(rank, ranks, 0) == 1;
  }
  vtkImageData* piece = vtkImageData::SafeDownCast(last->GetOutputDataObject(0));
  ok = ok && piece && piece->GetPointData()->GetNumberOfArrays() > 0 &&
    std::equal(extent, extent + 6, piece->GetExtent());
  const double computeSeconds = Now() - start;

  // Any rank's failure fails all of them (and nobody waits forever for a failed rank).
  int localOk = ok ? 1 : 0, allOk = 0;
  controller->AllReduce(&localOk, &allOk, 1, vtkCommunicator::MIN_OP);
  if (!allOk)
  {
    if (rank == 0)
    {
      // The reader's errors are quiet (ObscuranceInputOptions): its message, once.
      const std::string readError = pipeline.Reader ? pipeline.Reader->GetErrorMessage() : "";
      if (!readError.empty())
      {
        std::cerr << "ERROR: " << readError << "\n";
      }
      std::cerr << "ERROR: the pipeline failed on at least one rank (see the messages above)\n";
    }
    controller->Finalize();
    return EXIT_FAILURE;
  }

  // The cluster path: one .vti per rank, the .pvti summary from rank 0.
  int written = 1;
  if (!o.Output.empty())
  {
    // The writer asks for piece `rank` by number; a producer of the finished piece answers
    // without any re-execution.  With the saliency the obscurance holds the halo too: both
    // arrays over the piece alone.
    vtkNew<vtkImageData> finished;
    finished->ShallowCopy(piece);
    if (o.Saliency)
    {
      finished->GetPointData()->AddArray(CropObscurance(pipeline.Obscurance->GetOutput(), piece));
    }
    vtkNew<vtkTrivialProducer> producer;
    producer->SetOutput(finished);
    producer->SetWholeExtent(whole);
    vtkNew<vtkXMLPImageDataWriter> writer;
    writer->SetInputConnection(producer->GetOutputPort());
    writer->SetFileName(o.Output.c_str());
    writer->SetController(controller);
    writer->SetNumberOfPieces(ranks);
    writer->SetStartPiece(rank);
    writer->SetEndPiece(rank);
    writer->SetGhostLevel(0);
    written = writer->Write() == 1 ? 1 : 0;
  }
  int allWritten = 0;
  controller->AllReduce(&written, &allWritten, 1, vtkCommunicator::MIN_OP);
  const double totalSeconds = Now() - start;

  // A per-rank report: extent, time, peak memory, obscurance executions.
  const int* e = piece->GetExtent();
  double mine[10] = { static_cast<double>(e[0]), static_cast<double>(e[1]),
    static_cast<double>(e[2]), static_cast<double>(e[3]), static_cast<double>(e[4]),
    static_cast<double>(e[5]), computeSeconds, totalSeconds, PeakMiB(),
    static_cast<double>(pipeline.ObscuranceRuns) };
  std::vector<double> all(10 * ranks);
  controller->Gather(mine, all.data(), 10, 0);
  if (rank == 0)
  {
    std::cout << "rank  extent                              compute s  total s  peak MiB  "
                 "obscurance runs\n";
    for (int r = 0; r < ranks; ++r)
    {
      const double* v = &all[10 * r];
      std::ostringstream extent;
      extent << "[" << v[0] << "," << v[1] << "] [" << v[2] << "," << v[3] << "] [" << v[4] << ","
             << v[5] << "]";
      std::cout << std::setw(4) << r << "  " << std::left << std::setw(36) << extent.str()
                << std::right << std::fixed << std::setprecision(2) << std::setw(9) << v[6]
                << std::setw(9) << v[7] << std::setw(10) << std::setprecision(1) << v[8]
                << std::setw(17) << static_cast<int>(v[9]) << "\n";
    }
    if (!o.Output.empty())
    {
      std::cout << (allWritten ? "wrote " : "ERROR: could not write ") << o.Output << "\n";
    }
  }
  int status = allWritten ? EXIT_SUCCESS : EXIT_FAILURE;

  if (o.Check)
  {
    // Pieces travel to rank 0, which compares them with the serial whole-volume result.
    vtkNew<vtkImageData> mineCopy;
    mineCopy->ShallowCopy(piece);
    int verdict = 1;
    if (rank != 0)
    {
      controller->Send(mineCopy.GetPointer(), 0, PieceTag);
    }
    else
    {
      Pipeline serial(o);
      vtkAlgorithm* serialLast = serial.Last(o);
      serialLast->UpdateWholeExtent(); // the saliency's default scale: the whole maximum
      vtkImageData* whole = vtkImageData::SafeDownCast(serialLast->GetOutputDataObject(0));
      const char* name = o.Saliency ? vtkImageSaliency::GetSaliencyArrayName()
                                    : vtkImageObscurance::GetObscuranceArrayName();
      std::vector<unsigned char> covered(whole->GetNumberOfPoints(), 0);
      std::string problem;
      double worst = CompareOver(mineCopy, whole, name, covered, problem);
      for (int r = 1; r < ranks; ++r)
      {
        vtkNew<vtkImageData> other;
        controller->Receive(other.GetPointer(), r, PieceTag);
        worst = std::max(worst, CompareOver(other, whole, name, covered, problem));
      }
      const bool complete =
        std::all_of(covered.begin(), covered.end(), [](unsigned char c) { return c != 0; });
      std::cout << "check: max |parallel - serial| of " << name << " over " << ranks
                << " gathered pieces = " << std::scientific << worst << std::defaultfloat
                << (complete ? "" : " (the pieces do not cover the volume)") << "\n";
      verdict = complete && worst <= o.Tolerance && problem.empty();
      if (!problem.empty())
      {
        std::cout << "check: " << problem << "\n";
      }
      if (o.Saliency && pipeline.ObscuranceRuns != 1)
      {
        std::cout << "check: the obscurance ran " << pipeline.ObscuranceRuns
                  << " times on rank 0 (expected once)\n";
        verdict = 0;
      }
      // The .pvti as a later serial session would read it.
      if (!o.Output.empty() && allWritten)
      {
        vtkNew<vtkXMLPImageDataReader> reader;
        reader->SetFileName(o.Output.c_str());
        reader->Update();
        serial.Obscurance->UpdateWholeExtent();
        for (vtkAlgorithm* reference : { static_cast<vtkAlgorithm*>(serial.Obscurance),
               static_cast<vtkAlgorithm*>(serial.Saliency) })
        {
          const char* array = reference == serial.Saliency
            ? vtkImageSaliency::GetSaliencyArrayName()
            : vtkImageObscurance::GetObscuranceArrayName();
          if (reference == serial.Saliency && !o.Saliency)
          {
            continue;
          }
          vtkImageData* expected = vtkImageData::SafeDownCast(reference->GetOutputDataObject(0));
          std::vector<unsigned char> seen(expected->GetNumberOfPoints(), 0);
          std::string readProblem;
          const double d = CompareOver(reader->GetOutput(), expected, array, seen, readProblem);
          const bool whole =
            std::all_of(seen.begin(), seen.end(), [](unsigned char c) { return c != 0; });
          std::cout << "check: max |" << array << " read back from " << o.Output
                    << " - serial| = " << std::scientific << d << std::defaultfloat
                    << (whole ? "" : " (incomplete)") << "\n";
          verdict = verdict && whole && d <= o.Tolerance && readProblem.empty();
        }
      }
      std::cout << (verdict ? "check: PASS" : "ERROR: check failed") << "\n";
    }
    controller->Broadcast(&verdict, 1, 0);
    if (!verdict)
    {
      status = EXIT_FAILURE;
    }
  }

  controller->Finalize();
  return status;
}
