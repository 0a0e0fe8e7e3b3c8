// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The core's parallel loop (obscurance::ParallelFor) and its obscurance called directly:
// every index once, nested and concurrent loops, exceptions, and results that do not depend
// on the thread count and equal vtkImageObscurance's (which calls the core) bit for bit.
#include "obscurance/Obscurance.h"
#include "obscurance/Parallel.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <cstdint>
#include <cstring>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

namespace
{
/// Restores the core's thread count at the end of a test.
struct ThreadCount
{
  int Before = obscurance::GetNumberOfThreads();
  ~ThreadCount() { obscurance::SetNumberOfThreads(this->Before); }
};

bool CoversOnce(obscurance::Index first, obscurance::Index last)
{
  std::vector<std::atomic<int>> hits(static_cast<std::size_t>(last - first));
  obscurance::ParallelFor(first, last,
    [&](obscurance::Index b, obscurance::Index e)
    {
      for (obscurance::Index i = b; i < e; ++i)
      {
        ++hits[static_cast<std::size_t>(i - first)];
      }
    });
  for (auto& h : hits)
  {
    if (h != 1)
    {
      return false;
    }
  }
  return true;
}

std::vector<std::int16_t> RandomVolume(int n, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> value(-20, 60);
  std::vector<std::int16_t> v(static_cast<std::size_t>(n) * n * n);
  for (auto& x : v)
  {
    x = static_cast<std::int16_t>(value(random));
  }
  return v;
}
} // namespace

TEST_CASE("core parallel loop: every index once, for any range and thread count")
{
  ThreadCount restore;
  for (int threads : { 1, 2, 3, 8 })
  {
    obscurance::SetNumberOfThreads(threads);
    CHECK(obscurance::GetNumberOfThreads() == threads);
    for (obscurance::Index n : { 0, 1, 2, 7, 199, 200, 201, 1000, 123457 })
    {
      INFO(threads << " threads, " << n << " indices");
      CHECK(CoversOnce(-5, -5 + n));
    }
  }
  obscurance::SetNumberOfThreads(0);
  CHECK(obscurance::GetNumberOfThreads() >= 1);
  obscurance::SetNumberOfThreads(-3); // treated as "one per core"
  CHECK(obscurance::GetNumberOfThreads() >= 1);
}

TEST_CASE("core parallel loop: nested and concurrent loops finish, exceptions reach the caller")
{
  ThreadCount restore;
  obscurance::SetNumberOfThreads(4);
  std::atomic<long> total(0);
  obscurance::ParallelFor(0, 50,
    [&](obscurance::Index b, obscurance::Index e)
    {
      for (obscurance::Index i = b; i < e; ++i)
      {
        obscurance::ParallelFor(0, 100,
          [&](obscurance::Index b2, obscurance::Index e2) { total += static_cast<long>(e2 - b2); });
      }
    });
  CHECK(total == 5000);

  // Two threads of the caller's at once: one gets the pool, the other runs alone.
  bool covered[2] = { false, false };
  std::thread a([&] { covered[0] = CoversOnce(0, 300000); });
  std::thread b([&] { covered[1] = CoversOnce(0, 300000); });
  a.join();
  b.join();
  CHECK(covered[0]);
  CHECK(covered[1]);

  CHECK_THROWS_AS(obscurance::ParallelFor(0, 1000,
                    [](obscurance::Index b2, obscurance::Index)
                    {
                      if (b2 >= 500)
                      {
                        throw std::runtime_error("chunk failed");
                      }
                    }),
    std::runtime_error);
  CHECK(CoversOnce(0, 10000)); // the pool still works

  obscurance::ThreadLocal<std::vector<int>> local;
  obscurance::ParallelFor(0, 1000,
    [&](obscurance::Index b2, obscurance::Index e2)
    { local.Local().push_back(static_cast<int>(e2 - b2)); });
  long sum = 0;
  local.ForEach(
    [&](std::vector<int>& v)
    {
      for (int x : v)
      {
        sum += x;
      }
    });
  CHECK(sum == 1000);
}

TEST_CASE("core obscurance: the same bits for 1, 2 and 5 threads, and as vtkImageObscurance")
{
  ThreadCount restore;
  const int n = 20;
  const std::vector<std::int16_t> values = RandomVolume(n, 3);
  obscurance::ImageView view;
  view.Scalars = values.data();
  view.Type = obscurance::ScalarType::Int16;
  view.Extent[1] = view.Extent[3] = view.Extent[5] = n - 1;
  view.Spacing[2] = 1.5;
  const int out[6] = { 2, 17, 0, 19, 5, 14 };
  obscurance::PiecewiseFunction opacity;
  opacity.AddPoint(0, 0);
  opacity.AddPoint(40, 1, 0.3, 0.4);
  obscurance::ObscuranceOptions options;
  options.NumberOfDirections = 42;
  options.DensityMode = obscurance::Opacity;
  options.Opacity = &opacity;
  options.VisibleVoxelsOnly = true;
  options.Colour = [](double v, double* rgb)
  {
    rgb[0] = v / 60.0;
    rgb[1] = 0.5;
    rgb[2] = 1.0 - v / 60.0;
  };
  const obscurance::Index voxels = obscurance::NumberOfVoxels(out);
  std::vector<float> first, firstSpectral;
  for (int threads : { 1, 2, 5 })
  {
    obscurance::SetNumberOfThreads(threads);
    obscurance::ObscuranceResult result = obscurance::ComputeObscurance(view, out, options);
    REQUIRE(result.Error.empty());
    REQUIRE(result.Obscurance);
    REQUIRE(result.Spectral);
    std::vector<float> o(result.Obscurance.get(), result.Obscurance.get() + voxels);
    std::vector<float> s(result.Spectral.get(), result.Spectral.get() + 3 * voxels);
    if (first.empty())
    {
      first = o;
      firstSpectral = s;
    }
    CHECK(std::memcmp(o.data(), first.data(), 4 * voxels) == 0);
    CHECK(std::memcmp(s.data(), firstSpectral.data(), 12 * voxels) == 0);
  }

  // The filter: same input, same parameters, the colour through VTK's own function.
  vtkNew<vtkImageData> image;
  image->SetDimensions(n, n, n);
  image->SetSpacing(1, 1, 1.5);
  image->AllocateScalars(VTK_SHORT, 1);
  std::memcpy(image->GetScalarPointer(), values.data(), 2 * values.size());
  vtkNew<vtkPiecewiseFunction> vtkOpacity;
  vtkOpacity->AddPoint(0, 0);
  vtkOpacity->AddPoint(40, 1, 0.3, 0.4);
  vtkNew<vtkImageObscurance> filter;
  filter->SetInputData(image);
  filter->SetNumberOfDirections(42);
  filter->SetDensityModeToOpacity();
  filter->SetOpacityTransferFunction(vtkOpacity);
  filter->SetVisibleVoxelsOnly(true);
  filter->UpdateExtent(out);
  vtkFloatArray* o = vtkFloatArray::SafeDownCast(
    filter->GetOutput()->GetPointData()->GetArray(obscurance::ObscuranceArrayName));
  REQUIRE(o);
  REQUIRE(o->GetNumberOfTuples() == voxels);
  CHECK(std::memcmp(o->GetPointer(0), first.data(), 4 * voxels) == 0);
}

TEST_CASE("core obscurance: bad requests give a message and no result")
{
  std::vector<float> values(27, 1.0f);
  obscurance::ImageView view;
  view.Scalars = values.data();
  view.Extent[1] = view.Extent[3] = view.Extent[5] = 2;
  const int out[6] = { 0, 2, 0, 2, 0, 2 };
  auto errorOf =
    [&](const obscurance::ImageView& v, const int* e, const obscurance::ObscuranceOptions& o)
  {
    const obscurance::ObscuranceResult r = obscurance::ComputeObscurance(v, e, o);
    CHECK_FALSE(r.Obscurance);
    return r.Error;
  };
  obscurance::ObscuranceOptions options;
  options.NumberOfDirections = 13;
  CHECK(
    errorOf(view, out, options) == "NumberOfDirections must be 12, 42, 162, 642 or 2562, not 13");
  options.NumberOfDirections = 12;
  options.AutomaticMaxDistance = false;
  options.MaxDistance = -1;
  CHECK(errorOf(view, out, options) == "MaxDistance must be positive and finite, got -1");
  options.AutomaticMaxDistance = true;
  options.DensityMode = obscurance::Opacity;
  CHECK(
    errorOf(view, out, options) == "DensityMode is Opacity but no OpacityTransferFunction is set");
  options.DensityMode = obscurance::Intensity;
  options.VisibleVoxelsOnly = true;
  CHECK(errorOf(view, out, options) ==
    "VisibleVoxelsOnly needs an OpacityTransferFunction (what is visible)");
  options.VisibleVoxelsOnly = false;
  const int outside[6] = { 0, 3, 0, 2, 0, 2 };
  CHECK(
    errorOf(view, outside, options) == "Input extent does not cover the requested output extent");
  obscurance::ImageView flat = view;
  flat.Spacing[1] = 0.0;
  CHECK(errorOf(flat, out, options) == "Input spacing must be positive and finite, got (1, 0, 1)");
  obscurance::ImageView none = view;
  none.Scalars = nullptr;
  CHECK(errorOf(none, out, options) == "No input scalars");
  // Aborting at the first pair: no result, no error.
  options.Progress = [](double) { return false; };
  const obscurance::ObscuranceResult aborted = obscurance::ComputeObscurance(view, out, options);
  CHECK(aborted.Aborted);
  CHECK(aborted.Error.empty());
  CHECK_FALSE(aborted.Obscurance);
}
