// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Index and allocation limits (docs/robustness.md): volumes whose voxel count or global
// indices overflow 32 bits, handled without allocating them (streamed pieces of a source that
// only generates what is asked, and inputs mapped without backing memory); outputs that
// cannot be allocated give a clear error, never a crash.
#include "ObscuranceReference.h"
#include "ObscuranceTestSkip.h"
#include "ObscuranceTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkImageSaliency.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRTAnalyticSource.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedIntArray.h"

#include <catch2/catch.hpp>

#include <sys/mman.h>

#include <climits>
#include <cstdint>
#include <iostream>
#include <string>

#include "ObscuranceAddressSanitizer.h"

namespace
{
/// Anonymous memory that is never committed: reads give zeros, nothing is allocated.
class ReservedMemory
{
public:
  explicit ReservedMemory(std::size_t bytes)
    : Size(bytes)
  {
    void* p = mmap(nullptr, bytes, PROT_READ, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    this->Data = p == MAP_FAILED ? nullptr : p;
  }
  ~ReservedMemory()
  {
    if (this->Data)
    {
      munmap(this->Data, this->Size);
    }
  }
  ReservedMemory(const ReservedMemory&) = delete;
  ReservedMemory& operator=(const ReservedMemory&) = delete;
  void* Data = nullptr;
  std::size_t Size;
};

/// An image of the given extent whose array `array` views `memory` (not owned, not copied).
vtkSmartPointer<vtkImageData> ImageOver(const int extent[6], vtkDataArray* array)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(const_cast<int*>(extent));
  array->SetName("scalars");
  image->GetPointData()->SetScalars(array);
  return image;
}

/// The input UPDATE_EXTENT the filter asks of its source for the given output piece.
void RequestedInput(vtkImageObscurance* filter, const int piece[6], int requested[6])
{
  filter->UpdateInformation();
  vtkInformation* outInfo = filter->GetOutputInformation(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), piece, 6);
  filter->PropagateUpdateExtent();
  filter->GetInputInformation(0, 0)->Get(
    vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), requested);
}
}

TEST_CASE(
  "limits: a piece of a 2^36-voxel volume at global indices near 4095", "[limits][valgrind]")
{
  // The whole extent has 2^36 voxels (its count overflows 32 bits); only the piece and its
  // dmax halo are generated.  The piece equals the definition on the generated input.
  vtkNew<vtkRTAnalyticSource> source;
  source->SetWholeExtent(0, 4095, 0, 4095, 0, 4095);
  vtkNew<vtkImageObscurance> filter;
  filter->SetInputConnection(source->GetOutputPort());
  filter->SetMaxDistance(2.5);
  filter->SetNumberOfDirections(42);
  const int piece[6] = { 4088, 4095, 0, 5, 2000, 2006 };
  int requested[6];
  RequestedInput(filter, piece, requested);
  const int expected[6] = { 4085, 4095, 0, 8, 1997, 2009 }; // grown by ceil(2.5) = 3, clamped
  for (int j = 0; j < 6; ++j)
  {
    CHECK(requested[j] == expected[j]);
  }
  filter->UpdateExtent(piece);
  vtkImageData* out = filter->GetOutput();
  REQUIRE(out->GetPointData()->GetScalars());
  int outExtent[6];
  out->GetExtent(outExtent);
  for (int j = 0; j < 6; ++j)
  {
    REQUIRE(outExtent[j] == piece[j]);
  }
  vtkImageData* in = vtkImageData::SafeDownCast(source->GetOutputDataObject(0));
  ObscuranceReference::Parameters p;
  p.MaxDistance = 2.5;
  p.UseOutputExtent = true;
  std::copy(piece, piece + 6, p.OutputExtent);
  const auto reference = ObscuranceReference::Compute(in, p);
  CHECK(ObscuranceTest::MaxAbsDifference(out->GetPointData()->GetScalars(), reference.Obscurance) <=
    1e-5);
}

TEST_CASE("limits: halos of 2^31-voxel axes, indices near INT_MAX and at +-2^29", "[limits]")
{
  // An axis of 2^31 + 1 voxels and a MaxDistance longer than the volume: the halo
  // (ceil(dmax / spacing) voxels) is clamped to the whole extent without int overflow.
  vtkNew<vtkRTAnalyticSource> source;
  source->SetWholeExtent(-1073741824, 1073741824, 0, 3, INT_MAX - 100, INT_MAX - 1);
  vtkNew<vtkImageObscurance> filter;
  filter->SetInputConnection(source->GetOutputPort());
  filter->SetMaxDistance(1e15);
  const int piece[6] = { 1073741820, 1073741824, 0, 3, INT_MAX - 4, INT_MAX - 1 };
  int requested[6];
  RequestedInput(filter, piece, requested);
  const int whole[6] = { -1073741824, 1073741824, 0, 3, INT_MAX - 100, INT_MAX - 1 };
  for (int j = 0; j < 6; ++j)
  {
    CHECK(requested[j] == whole[j]);
  }
  // Indices beyond +-2^29 are refused with an error (line keys are sums of indices).
  vtkNew<vtkImageObscurance> small;
  small->SetInputConnection(source->GetOutputPort());
  small->SetMaxDistance(3);
  RequestedInput(small, piece, requested);
  for (int j = 0; j < 3; ++j)
  {
    CHECK(requested[2 * j] <= piece[2 * j]);
    CHECK(requested[2 * j] >= whole[2 * j]);
    CHECK(requested[2 * j + 1] >= piece[2 * j + 1]);
    CHECK(requested[2 * j + 1] <= whole[2 * j + 1]);
  }
  {
    ObscuranceTest::EventCounter events(small);
    small->UpdateExtent(piece);
    INFO("error: " << events.LastError);
    CHECK(events.Errors == 1);
    CHECK(events.LastError.find("supported indices") != std::string::npos);
    CHECK(small->GetOutput()->GetPointData()->GetScalars() == nullptr);
  }
  // At the limit itself, on every axis: computed, and equal to the definition.
  const int lo = -(1 << 29), hi = 1 << 29;
  vtkNew<vtkRTAnalyticSource> edge;
  edge->SetWholeExtent(hi - 20, hi, lo, lo + 20, hi - 20, hi);
  vtkNew<vtkImageObscurance> atLimit;
  atLimit->SetInputConnection(edge->GetOutputPort());
  atLimit->SetMaxDistance(3);
  const int corner[6] = { hi - 5, hi, lo, lo + 4, hi - 3, hi };
  atLimit->UpdateExtent(corner);
  vtkImageData* out = atLimit->GetOutput();
  REQUIRE(out->GetPointData()->GetScalars());
  ObscuranceReference::Parameters p;
  p.MaxDistance = 3;
  p.UseOutputExtent = true;
  std::copy(corner, corner + 6, p.OutputExtent);
  const auto reference =
    ObscuranceReference::Compute(vtkImageData::SafeDownCast(edge->GetOutputDataObject(0)), p);
  CHECK(ObscuranceTest::MaxAbsDifference(out->GetPointData()->GetScalars(), reference.Obscurance) <=
    1e-5);
}

TEST_CASE(
  "limits: an output of 2^40 voxels that cannot be allocated gives an error", "[limits][valgrind]")
{
  // A 2^40-voxel (1 TiB) 8-bit input mapped without memory; the 4 TiB output cannot be
  // allocated: the filter must say so (with the 64-bit voxel count), not crash.
  const std::size_t voxels = std::size_t(1) << 40;
  ReservedMemory memory(voxels);
  if (!memory.Data)
  {
    OBSCURANCE_SKIP("cannot reserve 1 TiB of address space here (valgrind, or a ulimit -v)");
  }
  vtkNew<vtkUnsignedCharArray> array;
  array->SetArray(static_cast<unsigned char*>(memory.Data), static_cast<vtkIdType>(voxels), 1);
  const int extent[6] = { 0, 1023, 0, 1023, 0, (1 << 20) - 1 };
  auto image = ImageOver(extent, array);
  REQUIRE(image->GetNumberOfPoints() == static_cast<vtkIdType>(voxels));

  vtkNew<vtkImageObscurance> filter;
  ObscuranceTest::EventCounter events(filter);
  filter->SetInputData(image);
  filter->SetMaxDistance(2);
  filter->Update();
  INFO("error: " << events.LastError);
  CHECK(events.Errors == 1);
  CHECK(events.LastError.find("Cannot allocate") != std::string::npos);
  CHECK(events.LastError.find("1099511627776") != std::string::npos);
  CHECK(filter->GetOutput()->GetPointData()->GetScalars() == nullptr);

  vtkNew<vtkImageSaliency> saliency;
  ObscuranceTest::EventCounter saliencyEvents(saliency);
  saliency->SetInputData(image);
  saliency->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "scalars");
  saliency->Update(); // the array's own allocation error is printed too
  INFO("saliency error: " << saliencyEvents.LastError);
  CHECK(saliencyEvents.Errors >= 1);
  CHECK(saliencyEvents.LastError.find("allocate") != std::string::npos);
  CHECK(saliency->GetOutput()->GetPointData()->GetArray("Saliency") == nullptr);
}

TEST_CASE("limits: per-voxel working memory that cannot be allocated gives an error", "[limits]")
{
#ifdef OBSCURANCE_ASAN
  // AddressSanitizer aborts on a failed operator new instead of throwing std::bad_alloc.
  OBSCURANCE_SKIP("under AddressSanitizer, which aborts on a failed operator new");
#else
  // Opacity mode with a 32-bit input keeps one float per input voxel: 2^38 voxels (1 TiB)
  // cannot be held.  Only one slice is output, so the output itself is small.
  const std::size_t voxels = std::size_t(1) << 38;
  ReservedMemory memory(voxels * sizeof(unsigned int));
  if (!memory.Data)
  {
    OBSCURANCE_SKIP("cannot reserve 1 TiB of address space here (valgrind, or a ulimit -v)");
  }
  vtkNew<vtkUnsignedIntArray> array;
  array->SetArray(static_cast<unsigned int*>(memory.Data), static_cast<vtkIdType>(voxels), 1);
  const int extent[6] = { 0, 1023, 0, 1023, 0, (1 << 18) - 1 };
  auto image = ImageOver(extent, array);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0);
  opacity->AddPoint(100, 1);
  vtkNew<vtkImageObscurance> filter;
  ObscuranceTest::EventCounter events(filter);
  filter->SetInputData(image);
  filter->SetMaxDistance(1);
  filter->SetDensityModeToOpacity();
  filter->SetOpacityTransferFunction(opacity);
  const int slice[6] = { 0, 1023, 0, 1023, 7, 7 };
  filter->UpdateExtent(slice);
  INFO("error: " << events.LastError);
  CHECK(events.Errors == 1);
  CHECK(events.LastError.find("allocate") != std::string::npos);
  CHECK(filter->GetOutput()->GetPointData()->GetScalars() == nullptr);
#endif
}
