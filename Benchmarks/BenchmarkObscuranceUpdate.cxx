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
#include <cstring>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 3 || std::strcmp(argv[1], "--help") == 0)
  {
    std::printf("Usage: BenchmarkObscuranceUpdate VOLUME.vti DIRECTIONS [--spectral] "
                "[--dmax D] [--threads N]\nPrints the CPU seconds of one Update().\n");
    return argc < 3 ? 1 : 0;
  }
  bool spectral = false;
  double dmax = 64.0;
  int threads = 1;
  for (int i = 3; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--spectral")
    {
      spectral = true;
    }
    else if (a == "--dmax" && i + 1 < argc)
    {
      dmax = std::atof(argv[++i]);
    }
    else if (a == "--threads" && i + 1 < argc)
    {
      threads = std::atoi(argv[++i]);
    }
    else
    {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 1;
    }
  }
  vtkSMPTools::Initialize(threads);
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(argv[1]);
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  if (!image || !image->GetPointData()->GetScalars())
  {
    std::fprintf(stderr, "cannot read %s\n", argv[1]);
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
  filter->SetNumberOfDirections(std::atoi(argv[2]));
  filter->SetMaxDistance(dmax);
  if (spectral)
  {
    filter->SetColorTransferFunction(colour);
  }
  const double start = Bench::CpuSeconds();
  filter->Update();
  const double seconds = Bench::CpuSeconds() - start;
  if (!filter->GetOutput()->GetPointData()->GetArray("Obscurance"))
  {
    std::fprintf(stderr, "the filter failed\n");
    return 1;
  }
  std::printf("%.6f\n", seconds);
  return 0;
}
