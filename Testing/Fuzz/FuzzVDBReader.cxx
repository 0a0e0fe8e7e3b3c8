// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkObscuranceVDBReader on arbitrary file contents (checksummed or not, OpenVDB or not):
// the bytes are written to an in-memory file, then read with and without checksum
// verification.  The reader must fail with an error or give an image whose arrays match
// its extent; it must never crash, hang or allocate without bound.
#include "ObscuranceFuzzTarget.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkObscuranceVDBReader.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
void Require(bool condition, const char* what)
{
  if (!condition)
  {
    std::fprintf(stderr, "fuzz: %s\n", what);
    std::abort();
  }
}

void Read(const std::string& path, bool verify)
{
  vtkNew<vtkObscuranceVDBReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetVerifyChecksum(verify);
  // A valid file may describe any extent, and the output is dense: a few active voxels far
  // apart ask for gigabytes, legitimately (regressions/VDBReader/large-extent-output).  The
  // layout walks and the grid metadata are still read; the dense copy only for sane sizes.
  reader->UpdateInformation();
  int extent[6];
  reader->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  double voxels = 1.0;
  for (int k = 0; k < 3; ++k)
    voxels *= extent[2 * k + 1] >= extent[2 * k] ? extent[2 * k + 1] - extent[2 * k] + 1.0 : 0.0;
  if (voxels > 16.0 * 1024 * 1024)
    return;
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  const vtkIdType points = image->GetNumberOfPoints();
  vtkPointData* pd = image->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* array = pd->GetArray(i);
    Require(array && array->GetNumberOfTuples() == points, "one tuple per point");
  }
}
}

OBSCURANCE_FUZZ_TARGET(VDBReader)(const std::uint8_t* data, std::size_t size)
{
  vtkObject::GlobalWarningDisplayOff();
  // Never more than this: a file that claims huge grids must be refused, not allocated.
  static const int fd = memfd_create("obscurance-fuzz.vdb", 0);
  Require(fd >= 0, "memfd_create");
  Require(ftruncate(fd, 0) == 0 && pwrite(fd, data, size, 0) == static_cast<ssize_t>(size),
    "write the input");
  const std::string path = "/proc/self/fd/" + std::to_string(fd);
  Read(path, true);
  Read(path, false);
  return 0;
}
