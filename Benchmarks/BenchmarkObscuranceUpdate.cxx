// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// BenchmarkObscuranceUpdate: the CPU time of one vtkImageObscurance::Update(), for
// compare_libraries.py, which runs it against two builds of the library in turn
// (LD_LIBRARY_PATH), so that they are measured interleaved in one run.
//
//   BenchmarkObscuranceUpdate VOLUME.vti DIRECTIONS [--spectral] [--dmax D] [--threads N]
//
// Prints the CPU seconds of Update() (getrusage: on a shared machine wall time measures the
// other users too).  Intensity density, SquareRoot rho; dmax 64 and one thread by default;
// --spectral adds a three-point colour function over the scalar range.
#include "BenchmarkCommon.h"
#include "ObscuranceArgumentParser.h"

#include "vtkImageObscurance.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkXMLImageDataReader.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  // The project's one parser: strict numbers, the same help and error output as every program.
  std::string volume;
  int directions = 0;
  bool spectral = false;
  double dmax = 64.0;
  int threads = 1;
  ObscuranceArgumentParser p;
  p.SetPositional("input",
    [&](const std::string&, const std::string& v)
    {
      if (volume.empty())
      {
        volume = v;
        return true;
      }
      return directions == 0 ? p.Int("DIRECTIONS", v, 1, 1 << 20, directions)
                             : p.Fail("unexpected argument '" + v + "' (see --help)");
    });
  p.AddSwitch("--spectral", [&] { spectral = true; });
  p.AddOption("--dmax",
    [&](const std::string& f, const std::string& v)
    { return p.Number(f, v, 0.0, 1e30, dmax, true); });
  p.AddOption("--threads",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 0, 4096, threads); });
  p.AddHelp("-h,--help");
  int status = EXIT_SUCCESS;
  if (!p.ParseProgramArguments(
        argc, argv,
        [](std::ostream& os)
        {
          os << "Usage: BenchmarkObscuranceUpdate VOLUME.vti DIRECTIONS [--spectral] "
                "[--dmax D] [--threads N]\nPrints the CPU seconds of one Update().\n";
        },
        status))
  {
    return status;
  }
  if (directions == 0)
  {
    return ObscuranceArgumentParser::UsageError(argv[0], "expected VOLUME.vti DIRECTIONS");
  }
  vtkSMPTools::Initialize(threads);
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(volume.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  if (!image || !image->GetPointData()->GetScalars())
  {
    std::fprintf(stderr, "cannot read %s\n", volume.c_str());
    return 1;
  }
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(range[0], 0.1, 0.9, 0.2);
  colour->AddRGBPoint(0.5 * (range[0] + range[1]), 0.2, 0.3, 1.0);
  colour->AddRGBPoint(range[1], 1.0, 1.0, 0.9);

  vtkNew<vtkImageObscurance> filter;
  filter->SetInputData(image);
  filter->SetNumberOfDirections(directions);
  filter->SetMaxDistance(dmax);
  if (spectral)
  {
    filter->SetColorTransferFunction(colour);
  }
  const double start = Bench::CpuSeconds();
  filter->Update();
  const double seconds = Bench::CpuSeconds() - start;
  if (!filter->GetOutput()->GetPointData()->GetArray(vtkImageObscurance::GetObscuranceArrayName()))
  {
    std::fprintf(stderr, "the filter failed\n");
    return 1;
  }
  std::printf("%.6f\n", seconds);
  return 0;
}
