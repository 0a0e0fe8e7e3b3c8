// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSparseImageObscurance against the dense filter and the brute-force reference on the
// active voxels, plus streaming, storage, CopyToImage and bad input.
#include "ObscuranceReference.h"
#include "ObscuranceTestSkip.h"
#include "ObscuranceTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkImageVesselTreeSource.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSparseImageObscurance.h"
#include "vtkXMLImageDataReader.h"
#include "vtksys/SystemTools.hxx"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <random>

using ObscuranceTest::MakeImage;

namespace
{
struct Settings
{
  int Directions = 42;
  double MaxDistance = 64.0;
  int Function = vtkImageObscurance::SquareRoot;
  double Threshold = 0.0;
  vtkPiecewiseFunction* Opacity = nullptr;
};

vtkSmartPointer<vtkSparseImageObscurance> MakeSparse(const Settings& s)
{
  auto filter = vtkSmartPointer<vtkSparseImageObscurance>::New();
  filter->SetNumberOfDirections(s.Directions);
  filter->SetMaxDistance(s.MaxDistance);
  filter->SetDistanceFunction(s.Function);
  filter->SetThreshold(s.Threshold);
  if (s.Opacity)
  {
    filter->SetDensityModeToOpacity();
    filter->SetOpacityTransferFunction(s.Opacity);
  }
  return filter;
}

vtkSmartPointer<vtkImageData> Dense(vtkImageData* image, const Settings& s)
{
  vtkNew<vtkImageObscurance> filter;
  filter->SetInputData(image);
  filter->SetNumberOfDirections(s.Directions);
  filter->SetMaxDistance(s.MaxDistance);
  filter->SetDistanceFunction(s.Function);
  if (s.Opacity)
  {
    filter->SetDensityModeToOpacity();
    filter->SetOpacityTransferFunction(s.Opacity);
  }
  filter->Update();
  auto result = vtkSmartPointer<vtkImageData>::New();
  result->ShallowCopy(filter->GetOutput());
  return result;
}

/// The density the filter thresholds: the scalar or its opacity.
double DensityOf(vtkImageData* image, vtkIdType voxel, const Settings& s)
{
  const double value = image->GetPointData()->GetScalars()->GetComponent(voxel, 0);
  return s.Opacity ? static_cast<float>(s.Opacity->GetValue(value)) : value;
}

/**
 * Runs the sparse filter and checks: exactly the voxels above the threshold are listed, in
 * voxel order, at their world positions, with the dense filter's values (and the
 * reference's, when `reference` is set).  Returns the sparse filter.
 */
vtkSmartPointer<vtkSparseImageObscurance> CheckAgainstDense(
  vtkImageData* image, const Settings& s, bool reference = true)
{
  auto sparse = MakeSparse(s);
  sparse->SetInputData(image);
  sparse->Update();
  vtkPolyData* out = sparse->GetOutput();
  vtkDataArray* values = out->GetPointData()->GetArray("Obscurance");
  auto* index = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("VoxelIndex"));
  REQUIRE(values);
  REQUIRE(index);
  REQUIRE(index->GetNumberOfComponents() == 3);
  REQUIRE(out->GetPointData()->GetScalars() == values);

  auto dense = Dense(image, s);
  vtkDataArray* denseValues = dense->GetPointData()->GetArray("Obscurance");
  std::vector<double> expected;
  if (reference)
  {
    ObscuranceReference::Parameters p;
    p.NumberOfDirections = s.Directions;
    p.MaxDistance = s.MaxDistance;
    p.DistanceFunction = s.Function;
    p.OpacityMode = s.Opacity != nullptr;
    p.Opacity = s.Opacity;
    expected = ObscuranceReference::Compute(image, p).Obscurance;
  }

  vtkIdType active = 0;
  for (vtkIdType v = 0; v < image->GetNumberOfPoints(); ++v)
  {
    active += DensityOf(image, v, s) > s.Threshold ? 1 : 0;
  }
  INFO("directions " << s.Directions << ", dmax " << s.MaxDistance << ", rho " << s.Function
                     << ", threshold " << s.Threshold << ", opacity " << (s.Opacity != nullptr));
  REQUIRE(out->GetNumberOfPoints() == active);
  CHECK(sparse->GetNumberOfActiveVoxels() == active);
  CHECK(sparse->GetNumberOfInputVoxels() == image->GetNumberOfPoints());

  double worstDense = 0.0, worstReference = 0.0, worstPosition = 0.0;
  vtkIdType previous = -1;
  bool ordered = true, allActive = true;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    int ijk[3];
    for (int c = 0; c < 3; ++c)
    {
      ijk[c] = index->GetTypedComponent(i, c);
    }
    const vtkIdType voxel = image->ComputePointId(ijk);
    REQUIRE(voxel >= 0);
    ordered = ordered && voxel > previous;
    previous = voxel;
    allActive = allActive && DensityOf(image, voxel, s) > s.Threshold;
    const double value = values->GetTuple1(i);
    worstDense = std::max(worstDense, std::abs(value - denseValues->GetTuple1(voxel)));
    if (reference)
    {
      worstReference = std::max(worstReference, std::abs(value - expected[voxel]));
    }
    double world[3];
    image->TransformIndexToPhysicalPoint(ijk, world);
    const double* p = out->GetPoint(i);
    for (int c = 0; c < 3; ++c)
    {
      const double relative = std::abs(p[c] - world[c]) / (1.0 + std::abs(world[c]));
      worstPosition = std::max(worstPosition, relative);
    }
  }
  CHECK(ordered);
  CHECK(allActive);
  CHECK(worstDense <= 1e-6);
  CHECK(worstReference <= 1e-5);
  CHECK(worstPosition <= 1e-6);
  return sparse;
}

/// Mostly empty: `fill` of the voxels get a random level in [1, levels], the rest 0.
std::function<double(int, int, int, int)> SparseLevels(unsigned seed, double fill, int levels)
{
  auto engine = std::make_shared<std::mt19937>(seed);
  return [engine, fill, levels](int, int, int, int)
  {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    if (u(*engine) >= fill)
    {
      return 0.0;
    }
    return static_cast<double>(std::uniform_int_distribution<int>(1, levels)(*engine));
  };
}
}

TEST_CASE("sparse obscurance equals dense and the definition: random sparse volumes, every rho",
  "[valgrind]")
{
  const int extent[6] = { 0, 10, 0, 9, 0, 8 };
  auto image = MakeImage(extent, VTK_UNSIGNED_CHAR, SparseLevels(3, 0.25, 3));
  for (int f = 0; f <= 3; ++f)
  {
    for (double dmax : { 2.5, 5.0, 64.0 })
    {
      for (double threshold : { 0.0, 1.5 })
      {
        Settings s;
        s.Function = f;
        s.MaxDistance = dmax;
        s.Threshold = threshold;
        CheckAgainstDense(image, s);
      }
    }
  }
}

TEST_CASE("sparse obscurance: 12 and 162 directions, anisotropic spacing, offset extent")
{
  const int extent[6] = { -3, 6, 5, 13, 100, 107 };
  const double spacing[3] = { 1.0, 1.5, 3.2 };
  const double origin[3] = { -2.0, 7.0, 0.5 };
  auto image = MakeImage(extent, VTK_SHORT, SparseLevels(5, 0.3, 4), 1, spacing, origin);
  // A rotated frame changes the points, not the obscurance (directions are in image axes).
  image->SetDirectionMatrix(0, -1, 0, 1, 0, 0, 0, 0, 1);
  for (int nd : { 12, 162 })
  {
    Settings s;
    s.Directions = nd;
    s.MaxDistance = 9.0;
    CheckAgainstDense(image, s);
  }
}

TEST_CASE("sparse obscurance: scalar types, large values and NaN")
{
  const int extent[6] = { 0, 7, 0, 6, 0, 5 };
  for (int type : { VTK_CHAR, VTK_UNSIGNED_SHORT, VTK_INT, VTK_LONG_LONG, VTK_FLOAT, VTK_DOUBLE })
  {
    INFO("type " << type);
    auto levels = SparseLevels(11 + type, 0.3, 5);
    auto image = MakeImage(extent, type,
      [&](int x, int y, int z, int c)
      {
        const double v = levels(x, y, z, c);
        // Values differing only beyond double precision must still compare in their type.
        return type == VTK_LONG_LONG && v > 0 ? 9.0e15 + v : v;
      });
    Settings s;
    s.Threshold = type == VTK_LONG_LONG ? 9.0e15 : 0.0;
    s.MaxDistance = 6.0;
    CheckAgainstDense(image, s, type != VTK_LONG_LONG);
  }
  // NaN voxels are never active and never occlude.
  auto image = MakeImage(extent, VTK_FLOAT, SparseLevels(2, 0.4, 4));
  float* data = static_cast<float*>(image->GetScalarPointer());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); i += 7)
  {
    data[i] = std::numeric_limits<float>::quiet_NaN();
  }
  Settings s;
  s.MaxDistance = 8.0;
  CheckAgainstDense(image, s, false);
}

TEST_CASE("sparse obscurance: Opacity density mode thresholds the opacity")
{
  const int extent[6] = { 0, 8, 0, 7, 0, 6 };
  auto image = MakeImage(extent, VTK_UNSIGNED_CHAR, SparseLevels(9, 0.5, 200));
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.0);
  opacity->AddPoint(100, 0.4);
  opacity->AddPoint(200, 1.0);
  for (double threshold : { 0.0, 0.3 })
  {
    Settings s;
    s.Opacity = opacity;
    s.Threshold = threshold;
    s.MaxDistance = 7.0;
    CheckAgainstDense(image, s);
  }
  auto wide = MakeImage(extent, VTK_DOUBLE, SparseLevels(10, 0.5, 200));
  Settings s;
  s.Opacity = opacity;
  s.Threshold = 0.1;
  s.MaxDistance = 7.0;
  CheckAgainstDense(wide, s);
}

TEST_CASE("sparse obscurance: extreme thresholds")
{
  const int extent[6] = { 0, 6, 0, 5, 0, 7 };
  auto image = MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(4, 4));
  SECTION("-inf: every voxel is active and equals the dense filter everywhere")
  {
    Settings s;
    s.Threshold = -std::numeric_limits<double>::infinity();
    s.MaxDistance = 5.0;
    auto sparse = CheckAgainstDense(image, s);
    CHECK(sparse->GetNumberOfActiveVoxels() == image->GetNumberOfPoints());
  }
  SECTION("+inf and above the largest value: nothing is active, no error")
  {
    for (double threshold : { std::numeric_limits<double>::infinity(), 3.0 })
    {
      Settings s;
      s.Threshold = threshold;
      auto sparse = MakeSparse(s);
      ObscuranceTest::EventCounter events(sparse);
      sparse->SetInputData(image);
      sparse->Update();
      CHECK(events.Errors == 0);
      CHECK(sparse->GetOutput()->GetNumberOfPoints() == 0);
      CHECK(sparse->GetOutput()->GetPointData()->GetArray("Obscurance") != nullptr);
    }
  }
  SECTION("thresholds between and around the integer values select exactly")
  {
    for (double threshold : { -0.5, 0.0, 2.999, -1e300 })
    {
      Settings s;
      s.Threshold = threshold;
      s.MaxDistance = 4.0;
      auto sparse = CheckAgainstDense(image, s, false);
      if (threshold < 0)
      {
        CHECK(sparse->GetNumberOfActiveVoxels() == image->GetNumberOfPoints());
      }
    }
  }
  SECTION("a single active voxel is unoccluded")
  {
    auto one = MakeImage(extent, VTK_UNSIGNED_CHAR,
      [](int x, int y, int z, int) { return x == 3 && y == 2 && z == 4 ? 9.0 : 0.0; });
    Settings s;
    auto sparse = CheckAgainstDense(one, s);
    REQUIRE(sparse->GetOutput()->GetNumberOfPoints() == 1);
    CHECK(sparse->GetOutput()->GetPointData()->GetArray("Obscurance")->GetTuple1(0) == 1.0);
  }
}

TEST_CASE("sparse obscurance equals dense on a 96^3 vessel phantom, streamed or not")
{
  vtkNew<vtkImageVesselTreeSource> vessels;
  vessels->SetSize(96);
  vessels->SetSeed(3);
  vessels->Update();
  vtkImageData* image = vessels->GetOutput();
  Settings s;
  s.Threshold = 20.0;
  s.MaxDistance = 64.0;
  auto whole = CheckAgainstDense(image, s, false);
  vtkIdType active = whole->GetNumberOfActiveVoxels();
  CHECK(active > 0);
  CHECK(active < image->GetNumberOfPoints() / 20); // the phantom is sparse

  // Slabs of 10 slices through the pipeline give the same points and values.
  for (int thickness : { 10, 1, 200 })
  {
    INFO("slab thickness " << thickness);
    vtkNew<vtkImageVesselTreeSource> source;
    source->SetSize(96);
    source->SetSeed(3);
    auto streamed = MakeSparse(s);
    streamed->SetSlabThickness(thickness);
    streamed->SetInputConnection(source->GetOutputPort());
    streamed->Update();
    // Only slabs came through: the source's last output is one slab.
    const int* last = source->GetOutput()->GetExtent();
    CHECK(last[5] - last[4] + 1 <= thickness);
    vtkPolyData* a = whole->GetOutput();
    vtkPolyData* b = streamed->GetOutput();
    REQUIRE(b->GetNumberOfPoints() == a->GetNumberOfPoints());
    vtkDataArray* va = a->GetPointData()->GetArray("Obscurance");
    vtkDataArray* vb = b->GetPointData()->GetArray("Obscurance");
    vtkDataArray* ia = a->GetPointData()->GetArray("VoxelIndex");
    vtkDataArray* ib = b->GetPointData()->GetArray("VoxelIndex");
    bool same = true;
    for (vtkIdType i = 0; i < a->GetNumberOfPoints() && same; ++i)
    {
      same = va->GetTuple1(i) == vb->GetTuple1(i);
      for (int c = 0; c < 3; ++c)
      {
        same = same && ia->GetComponent(i, c) == ib->GetComponent(i, c);
      }
    }
    CHECK(same);
    CHECK(streamed->GetNumberOfInputVoxels() == image->GetNumberOfPoints());
    // A second update does not re-execute, a modified filter does, and still streams.
    streamed->Update();
    CHECK(streamed->GetOutput()->GetNumberOfPoints() == active);
    streamed->SetMaxDistance(32.0);
    streamed->Update();
    CHECK(streamed->GetOutput()->GetNumberOfPoints() == active);
  }
}

TEST_CASE("sparse obscurance equals dense on a crop of the real aneurism")
{
  const std::string path = ObscuranceTest::DataFile("aneurism.vti");
  if (!vtksys::SystemTools::FileExists(path))
  {
    OBSCURANCE_SKIP(path << " not found (the real volumes are optional; set OBSCURANCE_DATA_DIR)");
  }
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* full = reader->GetOutput();
  // A 64^3 crop around the aneurysm's vessels (uint8 rotational angiography).
  const int crop[6] = { 96, 159, 96, 159, 96, 159 };
  vtkDataArray* source = full->GetPointData()->GetScalars();
  auto image = MakeImage(crop, source->GetDataType(),
    [&](int x, int y, int z, int)
    {
      int ijk[3] = { x, y, z };
      return source->GetTuple1(full->ComputePointId(ijk));
    });
  for (double threshold : { 40.0, 120.0 })
  {
    Settings s;
    s.Threshold = threshold;
    s.MaxDistance = 32.0;
    auto sparse = CheckAgainstDense(image, s, false);
    CHECK(sparse->GetNumberOfActiveVoxels() > 0);
  }
}

TEST_CASE("sparse obscurance: storage is proportional to the active voxels")
{
  // The same 12^3 random pattern in volumes of 24^3 and 96^3 (zeros around it).
  auto pattern = [](int x, int y, int z)
  {
    std::mt19937 engine(static_cast<unsigned>(x + 31 * y + 977 * z));
    return x < 12 && y < 12 && z < 12 && (engine() % 3 == 0) ? 1.0 + engine() % 3 : 0.0;
  };
  vtkTypeInt64 peak[2], output[2];
  vtkIdType active[2];
  std::vector<double> values[2];
  int n = 0;
  for (int side : { 24, 96 })
  {
    const int extent[6] = { 0, side - 1, 0, side - 1, 0, side - 1 };
    auto image = MakeImage(
      extent, VTK_UNSIGNED_CHAR, [&](int x, int y, int z, int) { return pattern(x, y, z); });
    Settings s;
    s.MaxDistance = 10.0;
    auto sparse = MakeSparse(s);
    sparse->SetInputData(image);
    sparse->Update();
    peak[n] = sparse->GetPeakMemoryBytes();
    output[n] = sparse->GetOutputMemoryBytes();
    active[n] = sparse->GetNumberOfActiveVoxels();
    vtkDataArray* o = sparse->GetOutput()->GetPointData()->GetArray("Obscurance");
    for (vtkIdType i = 0; i < o->GetNumberOfTuples(); ++i)
    {
      values[n].push_back(o->GetTuple1(i));
    }
    ++n;
  }
  REQUIRE(active[0] == active[1]);
  REQUIRE(active[0] > 100);
  CHECK(values[0] == values[1]);
  // Output: 12 bytes of point, 4 of obscurance, 12 of index per active voxel.
  CHECK(output[0] == 28 * active[0]);
  CHECK(output[1] == output[0]);
  // Working memory: about 35 bytes a voxel, plus per-direction tables of a few entries per
  // volume side; 64 times more voxels must not show.
  INFO("peak " << peak[0] << " and " << peak[1] << " bytes for " << active[0] << " voxels");
  CHECK(peak[0] >= 28 * active[0]);
  CHECK(peak[0] <= 40 * active[0] + 16384);
  CHECK(peak[1] <= peak[0] + 16384);
  CHECK(peak[1] < 96 * 96 * 96); // less than one byte per voxel of the volume
}

TEST_CASE("sparse obscurance: CopyToImage fills any sub-extent", "[valgrind]")
{
  const int extent[6] = { 2, 13, 0, 10, -4, 5 };
  const double spacing[3] = { 0.5, 0.5, 1.0 };
  auto image = MakeImage(extent, VTK_UNSIGNED_CHAR, SparseLevels(21, 0.3, 3), 1, spacing);
  Settings s;
  s.MaxDistance = 3.0;
  auto sparse = MakeSparse(s);
  sparse->SetInputData(image);
  sparse->SetInactiveValue(-1.0f);
  ObscuranceTest::EventCounter events(sparse);
  {
    vtkNew<vtkImageData> target;
    target->SetExtent(0, 3, 0, 3, 0, 3);
    CHECK_FALSE(sparse->CopyToImage(target)); // no result yet
    CHECK(events.Errors == 1);
  }
  sparse->Update();
  auto dense = Dense(image, s);
  vtkDataArray* expected = dense->GetPointData()->GetArray("Obscurance");
  for (const auto& sub : std::vector<std::array<int, 6>>{
         { 2, 13, 0, 10, -4, 5 }, { 5, 9, 3, 3, -2, 4 }, { 0, 20, -3, 4, 2, 9 } })
  {
    vtkNew<vtkImageData> target;
    target->SetExtent(const_cast<int*>(sub.data()));
    REQUIRE(sparse->CopyToImage(target));
    vtkDataArray* got = target->GetPointData()->GetScalars();
    REQUIRE(got);
    CHECK(std::string(got->GetName()) == "Obscurance");
    CHECK(target->GetSpacing()[0] == 0.5);
    bool right = true;
    for (int z = sub[4]; z <= sub[5]; ++z)
      for (int y = sub[2]; y <= sub[3]; ++y)
        for (int x = sub[0]; x <= sub[1]; ++x)
        {
          int ijk[3] = { x, y, z };
          const double value = got->GetTuple1(target->ComputePointId(ijk));
          const vtkIdType voxel = image->ComputePointId(ijk);
          const bool inside = x >= extent[0] && x <= extent[1] && y >= extent[2] &&
            y <= extent[3] && z >= extent[4] && z <= extent[5];
          const bool active = inside && image->GetPointData()->GetScalars()->GetTuple1(voxel) > 0;
          const double want = active ? expected->GetTuple1(voxel) : -1.0;
          right = right && std::abs(value - want) <= 1e-6;
        }
    CHECK(right);
  }
  vtkNew<vtkImageData> empty;
  empty->SetExtent(0, -1, 0, 0, 0, 0);
  CHECK_FALSE(sparse->CopyToImage(empty));
  CHECK(events.Errors == 2);
}

TEST_CASE("sparse obscurance: WriteVDB reports what it cannot do")
{
  const int extent[6] = { 0, 5, 0, 5, 0, 5 };
  auto image = MakeImage(extent, VTK_UNSIGNED_CHAR, SparseLevels(1, 0.3, 3));
  Settings s;
  auto sparse = MakeSparse(s);
  ObscuranceTest::EventCounter events(sparse);
  CHECK_FALSE(sparse->WriteVDB("never-written.vdb")); // no result yet
  sparse->SetInputData(image);
  sparse->Update();
  CHECK_FALSE(sparse->WriteVDB(""));
  CHECK_FALSE(sparse->WriteVDB("/nonexistent-folder/x/y.vdb"));
  CHECK(events.Errors == 3);
}

TEST_CASE("sparse obscurance: bad parameters and input give an error, not a crash", "[valgrind]")
{
  const int extent[6] = { 0, 4, 0, 4, 0, 4 };
  auto image = MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(1, 3));
  auto expectError = [&](const std::function<void(vtkSparseImageObscurance*)>& configure,
                       const std::string& words, vtkImageData* input)
  {
    vtkNew<vtkSparseImageObscurance> filter;
    ObscuranceTest::EventCounter events(filter);
    filter->SetInputData(input);
    configure(filter);
    filter->Update();
    INFO("expected an error mentioning '" << words << "', got '" << events.LastError << "'");
    CHECK(events.Errors >= 1);
    CHECK(events.LastError.find(words) != std::string::npos);
    CHECK(filter->GetOutput()->GetNumberOfPoints() == 0);
    CHECK(filter->GetOutput()->GetPointData()->GetArray("Obscurance") == nullptr);
  };
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expectError([=](vtkSparseImageObscurance* f) { f->SetThreshold(nan); }, "Threshold", image);
  expectError([](vtkSparseImageObscurance* f) { f->SetMaxDistance(0); }, "MaxDistance", image);
  expectError([=](vtkSparseImageObscurance* f) { f->SetMaxDistance(inf); }, "MaxDistance", image);
  expectError([=](vtkSparseImageObscurance* f) { f->SetMaxDistance(nan); }, "MaxDistance", image);
  for (int nd : { 0, 13, 10242, -12 })
    expectError([=](vtkSparseImageObscurance* f) { f->SetNumberOfDirections(nd); },
      "NumberOfDirections", image);
  expectError([](vtkSparseImageObscurance* f) { f->SetDensityModeToOpacity(); },
    "OpacityTransferFunction", image);
  expectError(
    [](vtkSparseImageObscurance* f) { f->SetInputComponent(3); }, "InputComponent", image);
  // A streamed run that fails leaves the filter ready for the next one.
  expectError(
    [=](vtkSparseImageObscurance* f)
    {
      f->SetSlabThickness(2);
      f->SetThreshold(nan);
    },
    "Threshold", image);

  auto noScalars = vtkSmartPointer<vtkImageData>::New();
  noScalars->SetExtent(0, 3, 0, 3, 0, 3);
  expectError([](vtkSparseImageObscurance*) {}, "input array", noScalars);

  auto empty = vtkSmartPointer<vtkImageData>::New();
  empty->SetExtent(0, -1, 0, 3, 0, 3);
  empty->AllocateScalars(VTK_FLOAT, 1);
  expectError([](vtkSparseImageObscurance*) {}, "no voxels", empty);

  auto badSpacing = MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(1, 3));
  badSpacing->SetSpacing(1, -1, 1);
  expectError([](vtkSparseImageObscurance*) {}, "spacing", badSpacing);

  // After errors, a good run works.
  vtkNew<vtkSparseImageObscurance> filter;
  filter->SetInputData(image);
  filter->SetThreshold(nan);
  filter->SetSlabThickness(2);
  ObscuranceTest::EventCounter events(filter);
  filter->Update();
  CHECK(events.Errors == 1);
  filter->SetThreshold(0.0);
  filter->Update();
  CHECK(events.Errors == 1);
  CHECK(filter->GetOutput()->GetNumberOfPoints() > 0);
}

TEST_CASE("sparse obscurance: progress and AbortExecute")
{
  const int extent[6] = { 0, 11, 0, 11, 0, 11 };
  auto image = MakeImage(extent, VTK_UNSIGNED_CHAR, SparseLevels(8, 0.3, 4));
  SECTION("progress rises to 1")
  {
    vtkNew<vtkSparseImageObscurance> filter;
    filter->SetInputData(image);
    std::vector<double> seen;
    vtkNew<vtkCallbackCommand> progress;
    progress->SetClientData(&seen);
    progress->SetCallback(
      [](vtkObject* caller, unsigned long, void* data, void*)
      {
        static_cast<std::vector<double>*>(data)->push_back(
          static_cast<vtkAlgorithm*>(caller)->GetProgress());
      });
    filter->AddObserver(vtkCommand::ProgressEvent, progress);
    filter->Update();
    REQUIRE(seen.size() >= 21);
    CHECK(std::is_sorted(seen.begin(), seen.end()));
    CHECK(seen.back() == 1.0);
  }
  SECTION("aborting stops the run and leaves no result")
  {
    vtkNew<vtkSparseImageObscurance> filter;
    filter->SetInputData(image);
    filter->SetNumberOfDirections(642);
    int calls = 0;
    vtkNew<vtkCallbackCommand> abort;
    abort->SetClientData(&calls);
    abort->SetCallback(
      [](vtkObject* caller, unsigned long, void* data, void*)
      {
        auto* algorithm = static_cast<vtkAlgorithm*>(caller);
        if (++*static_cast<int*>(data) == 3 && algorithm->GetProgress() < 1.0)
        {
          algorithm->SetAbortExecute(1);
        }
      });
    filter->AddObserver(vtkCommand::ProgressEvent, abort);
    filter->Update();
    CHECK(calls < 10);
    CHECK(filter->GetOutput()->GetNumberOfPoints() == 0);
  }
}
