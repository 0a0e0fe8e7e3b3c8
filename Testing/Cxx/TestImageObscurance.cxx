// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkImageObscurance against the brute-force reference written from the definition, plus
// known values, streaming and bad input.
#include "ObscuranceReference.h"
#include "ObscuranceTestSkip.h"
#include "ObscuranceTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageConcentricSpheresSource.h"
#include "vtkImageCubePhantomSource.h"
#include "vtkImageData.h"
#include "vtkImageDataStreamer.h"
#include "vtkImageObscurance.h"
#include "vtkImageVesselTreeSource.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkXMLImageDataReader.h"
#include "vtksys/SystemTools.hxx"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using ObscuranceTest::MakeImage;
using ObscuranceTest::MaxAbsDifference;

namespace
{
const char* FunctionName(int f)
{
  static const char* names[] = { "AllOrNothing", "Linear", "Exponential", "SquareRoot" };
  return names[f];
}

struct Case
{
  int Directions = 42;
  double MaxDistance = 64.0;
  int Function = vtkImageObscurance::SquareRoot;
  vtkPiecewiseFunction* Opacity = nullptr;
  vtkColorTransferFunction* Colour = nullptr;
};

/// Runs filter and reference on `image`; returns the filter output for further checks.
vtkSmartPointer<vtkImageData> CheckAgainstReference(
  vtkImageData* image, const Case& c, double tolerance = 1e-5)
{
  vtkNew<vtkImageObscurance> filter;
  filter->SetInputData(image);
  filter->SetNumberOfDirections(c.Directions);
  filter->SetMaxDistance(c.MaxDistance);
  filter->SetDistanceFunction(c.Function);
  if (c.Opacity)
  {
    filter->SetDensityModeToOpacity();
    filter->SetOpacityTransferFunction(c.Opacity);
  }
  filter->SetColorTransferFunction(c.Colour);
  filter->Update();
  vtkImageData* out = filter->GetOutput();
  vtkDataArray* o = out->GetPointData()->GetArray("Obscurance");
  REQUIRE(o);
  REQUIRE(o->GetNumberOfTuples() == image->GetNumberOfPoints());

  ObscuranceReference::Parameters p;
  p.NumberOfDirections = c.Directions;
  p.MaxDistance = c.MaxDistance;
  p.DistanceFunction = c.Function;
  p.OpacityMode = c.Opacity != nullptr;
  p.Opacity = c.Opacity;
  p.Colour = c.Colour;
  const auto reference = ObscuranceReference::Compute(image, p);
  INFO("directions " << c.Directions << ", dmax " << c.MaxDistance << ", rho "
                     << FunctionName(c.Function) << ", opacity " << (c.Opacity != nullptr)
                     << ", colour " << (c.Colour != nullptr));
  CHECK(MaxAbsDifference(o, reference.Obscurance) <= tolerance);
  vtkDataArray* w = out->GetPointData()->GetArray("SpectralObscurance");
  if (c.Colour)
  {
    REQUIRE(w);
    REQUIRE(w->GetNumberOfComponents() == 3);
    CHECK(MaxAbsDifference(w, reference.SpectralObscurance, 3) <= tolerance);
  }
  else
  {
    CHECK(w == nullptr);
  }
  auto result = vtkSmartPointer<vtkImageData>::New();
  result->DeepCopy(out);
  return result;
}

vtkSmartPointer<vtkPiecewiseFunction> Ramp(double lo, double hi)
{
  auto f = vtkSmartPointer<vtkPiecewiseFunction>::New();
  f->AddPoint(lo, 0.0);
  f->AddPoint(0.5 * (lo + hi), 0.3);
  f->AddPoint(hi, 1.0);
  return f;
}

vtkSmartPointer<vtkColorTransferFunction> Rainbow(double lo, double hi)
{
  auto f = vtkSmartPointer<vtkColorTransferFunction>::New();
  f->AddRGBPoint(lo, 0.1, 0.9, 0.2);
  f->AddRGBPoint(0.5 * (lo + hi), 0.2, 0.3, 1.0);
  f->AddRGBPoint(hi, 1.0, 1.0, 0.9);
  return f;
}
}

TEST_CASE("obscurance equals the definition: random volumes with ties, every rho")
{
  const int extent[6] = { 0, 8, 0, 7, 0, 6 };
  auto image = MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(7, 4));
  for (int f = 0; f <= 3; ++f)
  {
    for (double dmax : { 2.5, 5.0, 64.0 })
    {
      Case c;
      c.Function = f;
      c.MaxDistance = dmax;
      c.Directions = 42;
      CheckAgainstReference(image, c);
    }
  }
}

TEST_CASE("obscurance equals the definition: 12, 162 and 642 directions")
{
  const int extent[6] = { 0, 6, 0, 7, 0, 5 };
  auto image = MakeImage(extent, VTK_SHORT, ObscuranceTest::RandomLevels(11, 5));
  for (int nd : { 12, 162, 642 })
  {
    Case c;
    c.Directions = nd;
    c.MaxDistance = 4.0;
    CheckAgainstReference(image, c);
  }
}

TEST_CASE("obscurance equals the definition: anisotropic spacing, offset extent, origin")
{
  const int extent[6] = { 3, 12, -4, 5, 7, 13 };
  const double spacing[3] = { 1.0, 1.5, 3.2 };
  const double origin[3] = { -12.5, 4.0, 100.0 };
  auto image = MakeImage(extent, VTK_FLOAT, ObscuranceTest::RandomLevels(3, 6), 1, spacing, origin);
  for (int f = 0; f <= 3; ++f)
  {
    Case c;
    c.Function = f;
    c.MaxDistance = 7.0;
    c.Directions = 162;
    auto out = CheckAgainstReference(image, c);
    CHECK(out->GetSpacing()[2] == 3.2);
    CHECK(out->GetOrigin()[0] == -12.5);
    CHECK(out->GetExtent()[2] == -4);
  }
}

TEST_CASE("obscurance equals the definition: every scalar type")
{
  const int extent[6] = { 0, 6, 0, 5, 0, 4 };
  for (int type : { VTK_CHAR, VTK_SIGNED_CHAR, VTK_UNSIGNED_CHAR, VTK_SHORT, VTK_UNSIGNED_SHORT,
         VTK_INT, VTK_UNSIGNED_INT, VTK_LONG, VTK_UNSIGNED_LONG, VTK_LONG_LONG,
         VTK_UNSIGNED_LONG_LONG, VTK_FLOAT, VTK_DOUBLE })
  {
    INFO("type " << type);
    auto image = MakeImage(extent, type, ObscuranceTest::RandomLevels(type, 7));
    Case c;
    c.MaxDistance = 3.5;
    c.Function = vtkImageObscurance::Linear;
    CheckAgainstReference(image, c);
  }
}

TEST_CASE("obscurance equals the definition: Opacity density mode")
{
  const int extent[6] = { 0, 7, 0, 7, 0, 7 };
  auto ramp = Ramp(0, 200);
  for (int type : { VTK_UNSIGNED_CHAR, VTK_SHORT, VTK_FLOAT, VTK_INT })
  {
    INFO("type " << type);
    auto image = MakeImage(extent, type,
      [](int x, int y, int z, int)
      { return static_cast<double>((x * 37 + y * 11 + z * 53) % 240); });
    Case c;
    c.Opacity = ramp;
    c.MaxDistance = 5.0;
    CheckAgainstReference(image, c);
  }
}

TEST_CASE("spectral obscurance equals the definition")
{
  const int extent[6] = { 0, 7, 0, 6, 0, 5 };
  auto colour = Rainbow(0, 4);
  for (int type : { VTK_UNSIGNED_CHAR, VTK_DOUBLE })
  {
    auto image = MakeImage(extent, type, ObscuranceTest::RandomLevels(5, 5));
    for (int f = 0; f <= 3; ++f)
    {
      Case c;
      c.Colour = colour;
      c.Function = f;
      c.MaxDistance = 4.0;
      CheckAgainstReference(image, c);
    }
  }
}

TEST_CASE("obscurance: known values")
{
  SECTION("a constant volume is open everywhere")
  {
    const int extent[6] = { 0, 9, 0, 9, 0, 9 };
    auto image = MakeImage(extent, VTK_UNSIGNED_CHAR, [](int, int, int, int) { return 7.0; });
    vtkNew<vtkImageObscurance> filter;
    filter->SetInputData(image);
    filter->Update();
    vtkDataArray* o = filter->GetOutput()->GetPointData()->GetScalars();
    REQUIRE(o->GetRange()[0] == 1.0);
    REQUIRE(o->GetRange()[1] == 1.0);
  }
  SECTION("voxels inside a homogeneous block are fully open")
  {
    const int extent[6] = { 0, 19, 0, 19, 0, 19 };
    auto image = MakeImage(extent, VTK_UNSIGNED_CHAR,
      [](int x, int y, int z, int)
      { return (x >= 5 && x < 15 && y >= 5 && y < 15 && z >= 5 && z < 15) ? 200.0 : 0.0; });
    vtkNew<vtkImageObscurance> filter;
    filter->SetInputData(image);
    filter->SetNumberOfDirections(162);
    filter->Update();
    vtkDataArray* o = filter->GetOutput()->GetPointData()->GetScalars();
    for (int z = 5; z < 15; ++z)
      for (int y = 5; y < 15; ++y)
        for (int x = 5; x < 15; ++x)
          REQUIRE(o->GetTuple1(x + 20 * (y + 20 * z)) == 1.0);
    // An empty voxel beside the block is partly occluded.
    CHECK(o->GetTuple1(4 + 20 * (10 + 20 * 10)) < 1.0);
  }
  SECTION("an empty voxel in a concave corner is darker than one by a wall's middle")
  {
    // Three walls meeting at the origin corner (left, right, floor).
    const int n = 24;
    const int extent[6] = { 0, n - 1, 0, n - 1, 0, n - 1 };
    auto image = MakeImage(extent, VTK_UNSIGNED_CHAR,
      [](int x, int y, int z, int) { return (x < 2 || y < 2 || z < 2) ? 255.0 : 0.0; });
    vtkNew<vtkImageObscurance> filter;
    filter->SetInputData(image);
    filter->SetNumberOfDirections(162);
    filter->SetMaxDistance(16);
    filter->Update();
    vtkDataArray* o = filter->GetOutput()->GetPointData()->GetScalars();
    auto at = [&](int x, int y, int z) { return o->GetTuple1(x + n * (y + n * z)); };
    CHECK(at(2, 2, 2) < at(12, 2, 12));
    CHECK(at(12, 2, 12) < at(12, 12, 12));
    CHECK(at(2, 2, 2) < 0.7);
  }
}

TEST_CASE("obscurance: streamed pieces equal the whole volume")
{
  const int extent[6] = { 0, 23, 0, 19, 0, 17 };
  const double spacing[3] = { 1.0, 1.5, 0.8 };
  auto image =
    MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(21, 9), 1, spacing);
  auto colour = Rainbow(0, 8);
  vtkNew<vtkImageObscurance> whole;
  whole->SetInputData(image);
  whole->SetMaxDistance(4.0);
  whole->SetColorTransferFunction(colour);
  whole->Update();
  vtkPointData* reference = whole->GetOutput()->GetPointData();
  auto at = [&](const char* name, const int ijk[3], int c)
  {
    return reference->GetArray(name)->GetComponent(
      whole->GetOutput()->ComputePointId(const_cast<int*>(ijk)), c);
  };

  SECTION("vtkImageDataStreamer, 8 pieces")
  {
    vtkNew<vtkImageObscurance> piecewise;
    piecewise->SetInputData(image);
    piecewise->SetMaxDistance(4.0);
    vtkNew<vtkImageDataStreamer> streamer;
    streamer->SetInputConnection(piecewise->GetOutputPort());
    streamer->SetNumberOfStreamDivisions(8);
    streamer->Update();
    vtkDataArray* b = streamer->GetOutput()->GetPointData()->GetScalars();
    REQUIRE(b);
    REQUIRE(b->GetNumberOfTuples() == image->GetNumberOfPoints());
    double worst = 0;
    for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
      worst = std::max(worst, std::abs(reference->GetScalars()->GetTuple1(i) - b->GetTuple1(i)));
    CHECK(worst <= 1e-6);
  }
  SECTION("update extents, both arrays")
  {
    vtkNew<vtkImageObscurance> piecewise;
    piecewise->SetInputData(image);
    piecewise->SetMaxDistance(4.0);
    piecewise->SetColorTransferFunction(colour);
    double worst = 0;
    vtkIdType covered = 0;
    for (int zPiece = 0; zPiece < 2; ++zPiece)
      for (int yPiece = 0; yPiece < 2; ++yPiece)
        for (int xPiece = 0; xPiece < 2; ++xPiece)
        {
          const int pieceExtent[6] = { xPiece * 12, xPiece * 12 + 11, yPiece * 10, yPiece * 10 + 9,
            zPiece * 9, zPiece * 9 + 8 };
          piecewise->UpdateExtent(pieceExtent);
          vtkImageData* out = piecewise->GetOutput();
          const int* e = out->GetExtent();
          REQUIRE(std::equal(e, e + 6, pieceExtent));
          for (int z = e[4]; z <= e[5]; ++z)
            for (int y = e[2]; y <= e[3]; ++y)
              for (int x = e[0]; x <= e[1]; ++x, ++covered)
              {
                int ijk[3] = { x, y, z };
                const vtkIdType id = out->ComputePointId(ijk);
                for (const char* name : { "Obscurance", "SpectralObscurance" })
                {
                  vtkDataArray* a = out->GetPointData()->GetArray(name);
                  REQUIRE(a);
                  for (int c = 0; c < a->GetNumberOfComponents(); ++c)
                    worst = std::max(worst, std::abs(a->GetComponent(id, c) - at(name, ijk, c)));
                }
              }
        }
    CHECK(covered == image->GetNumberOfPoints());
    CHECK(worst <= 1e-6);
  }
}

TEST_CASE("obscurance: single threaded equals multithreaded")
{
  const int extent[6] = { 0, 30, 0, 25, 0, 20 };
  auto image = MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(99, 12));
  auto run = [&](int threads)
  {
    vtkSMPTools::Initialize(threads);
    vtkNew<vtkImageObscurance> filter;
    filter->SetInputData(image);
    filter->SetMaxDistance(10);
    filter->Update();
    auto copy = vtkSmartPointer<vtkImageData>::New();
    copy->DeepCopy(filter->GetOutput());
    return copy;
  };
  auto one = run(1);
  auto many = run(0);
  vtkSMPTools::Initialize(0);
  vtkDataArray* a = one->GetPointData()->GetScalars();
  vtkDataArray* b = many->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    REQUIRE(a->GetTuple1(i) == b->GetTuple1(i));
  }
}

TEST_CASE("obscurance: thin and tiny volumes")
{
  for (auto extent :
    { std::array<int, 6>{ 0, 0, 0, 0, 0, 0 }, std::array<int, 6>{ 0, 0, 0, 0, 0, 15 },
      std::array<int, 6>{ 0, 15, 0, 0, 0, 0 }, std::array<int, 6>{ 0, 9, 0, 8, 4, 4 } })
  {
    auto image = MakeImage(extent.data(), VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(4, 3));
    Case c;
    c.MaxDistance = 6;
    c.Directions = 162;
    CheckAgainstReference(image, c);
  }
}

TEST_CASE("obscurance: NaN voxels never occlude, get 1, and are counted in one warning")
{
  const int extent[6] = { 0, 7, 0, 7, 0, 7 };
  auto image = MakeImage(extent, VTK_FLOAT,
    [](int x, int y, int z, int)
    {
      if ((x + 2 * y + 3 * z) % 7 == 0)
        return std::numeric_limits<double>::quiet_NaN();
      return static_cast<double>((x * y + z) % 5);
    });
  vtkNew<vtkImageObscurance> filter;
  ObscuranceTest::EventCounter events(filter);
  filter->SetInputData(image);
  filter->SetMaxDistance(5);
  filter->Update();
  CHECK(events.Warnings == 1);
  CHECK(events.LastWarning.find("NaN") != std::string::npos);
  CHECK(filter->GetNumberOfNaNVoxels() > 0);
  ObscuranceReference::Parameters p;
  p.MaxDistance = 5;
  const auto reference = ObscuranceReference::Compute(image, p);
  vtkDataArray* o = filter->GetOutput()->GetPointData()->GetScalars();
  CHECK(MaxAbsDifference(o, reference.Obscurance) <= 1e-5);
  vtkDataArray* s = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
    if (std::isnan(s->GetTuple1(i)))
      REQUIRE(o->GetTuple1(i) == 1.0);
}

TEST_CASE("obscurance: a chosen component of a multi-component array")
{
  const int extent[6] = { 0, 6, 0, 6, 0, 6 };
  auto image = MakeImage(
    extent, VTK_UNSIGNED_SHORT,
    [](int x, int y, int z, int c)
    { return c == 1 ? static_cast<double>((x * 3 + y * 5 + z * 7) % 6) : 1000.0 * x; },
    2);
  auto single = MakeImage(extent, VTK_UNSIGNED_SHORT,
    [](int x, int y, int z, int) { return static_cast<double>((x * 3 + y * 5 + z * 7) % 6); });
  auto run = [](vtkImageData* input, int component)
  {
    vtkNew<vtkImageObscurance> filter;
    filter->SetInputData(input);
    filter->SetInputComponent(component);
    filter->SetMaxDistance(4);
    filter->Update();
    auto copy = vtkSmartPointer<vtkImageData>::New();
    copy->DeepCopy(filter->GetOutput());
    return copy;
  };
  auto a = run(image, 1);
  auto b = run(single, 0);
  vtkDataArray* oa = a->GetPointData()->GetScalars();
  vtkDataArray* ob = b->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < oa->GetNumberOfTuples(); ++i)
    REQUIRE(oa->GetTuple1(i) == ob->GetTuple1(i));
}

TEST_CASE("obscurance: bad parameters and input give an error, not a crash")
{
  const int extent[6] = { 0, 4, 0, 4, 0, 4 };
  auto image = MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(1, 3));
  auto expectError = [&](const std::function<void(vtkImageObscurance*)>& configure,
                       const std::string& words, vtkImageData* input)
  {
    vtkNew<vtkImageObscurance> filter;
    ObscuranceTest::EventCounter events(filter);
    filter->SetInputData(input);
    configure(filter);
    filter->Update();
    INFO("expected an error mentioning '" << words << "', got '" << events.LastError << "'");
    CHECK(events.Errors >= 1);
    CHECK(events.LastError.find(words) != std::string::npos);
    CHECK(filter->GetOutput()->GetPointData()->GetArray("Obscurance") == nullptr);
  };
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expectError([](vtkImageObscurance* f) { f->SetMaxDistance(0); }, "MaxDistance", image);
  expectError([](vtkImageObscurance* f) { f->SetMaxDistance(-3); }, "MaxDistance", image);
  expectError([=](vtkImageObscurance* f) { f->SetMaxDistance(nan); }, "MaxDistance", image);
  expectError([=](vtkImageObscurance* f) { f->SetMaxDistance(inf); }, "MaxDistance", image);
  for (int nd : { 0, 13, 100, 10242, -12 })
    expectError(
      [=](vtkImageObscurance* f) { f->SetNumberOfDirections(nd); }, "NumberOfDirections", image);
  expectError(
    [](vtkImageObscurance* f) { f->SetDensityModeToOpacity(); }, "OpacityTransferFunction", image);
  expectError([=](vtkImageObscurance* f) { f->SetAmbientColor(nan, 1, 1); }, "AmbientColor", image);
  expectError([](vtkImageObscurance* f) { f->SetInputComponent(3); }, "InputComponent", image);

  auto noScalars = vtkSmartPointer<vtkImageData>::New();
  noScalars->SetExtent(0, 3, 0, 3, 0, 3);
  expectError([](vtkImageObscurance*) {}, "input array", noScalars);

  auto empty = vtkSmartPointer<vtkImageData>::New();
  empty->SetExtent(0, -1, 0, 3, 0, 3);
  empty->AllocateScalars(VTK_FLOAT, 1);
  expectError([](vtkImageObscurance*) {}, "no voxels", empty);

  auto badSpacing = MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(1, 3));
  badSpacing->SetSpacing(1, 0, 1);
  expectError([](vtkImageObscurance*) {}, "spacing", badSpacing);
}

TEST_CASE("obscurance: a crop of a real volume equals the definition")
{
  const std::string path = ObscuranceTest::DataFile("headsq_quarter_ct.vti");
  if (!vtksys::SystemTools::FileExists(path))
  {
    OBSCURANCE_SKIP(path << " not found (the real volumes are optional; set OBSCURANCE_DATA_DIR)");
  }
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* full = reader->GetOutput();
  // A 14^3 crop around the head's centre (int16, anisotropic 3.2 x 3.2 x 1.5 spacing).
  const int* e = full->GetExtent();
  const int cx = (e[0] + e[1]) / 2, cy = (e[2] + e[3]) / 2, cz = (e[4] + e[5]) / 2;
  const int crop[6] = { cx - 7, cx + 6, cy - 7, cy + 6, cz - 7, cz + 6 };
  vtkDataArray* source = full->GetPointData()->GetScalars();
  auto image = MakeImage(
    crop, source->GetDataType(),
    [&](int x, int y, int z, int)
    {
      int ijk[3] = { x, y, z };
      return source->GetTuple1(full->ComputePointId(ijk));
    },
    1, full->GetSpacing());
  Case c;
  c.MaxDistance = 20;
  c.Directions = 42;
  CheckAgainstReference(image, c);
  auto ramp = Ramp(500, 1500);
  c.Opacity = ramp;
  CheckAgainstReference(image, c);
}

TEST_CASE("obscurance equals the definition on the phantoms")
{
  SECTION("cube phantom, with colour bleeding")
  {
    vtkNew<vtkImageCubePhantomSource> cube;
    cube->SetSize(14);
    cube->Update();
    vtkNew<vtkColorTransferFunction> colours;
    colours->AddRGBPoint(0, 1, 1, 1);
    colours->AddRGBPoint(vtkImageCubePhantomSource::LeftWallLabel, 0, 1, 0);
    colours->AddRGBPoint(vtkImageCubePhantomSource::RightWallLabel, 0, 0, 1);
    colours->AddRGBPoint(vtkImageCubePhantomSource::FloorLabel, 1, 1, 1);
    for (int f = 0; f <= 3; ++f)
    {
      Case c;
      c.Function = f;
      c.MaxDistance = 8;
      c.Colour = colours;
      CheckAgainstReference(cube->GetOutput(), c);
    }
  }
  SECTION("cube phantom of 40^3: bundles of lines that leave the volume through its side")
  {
    // Bundles of lines that enter the volume through its sides, many of them constant up to
    // the walls: the skipping of constant lines must still see every wall voxel.
    vtkNew<vtkImageCubePhantomSource> cube;
    cube->SetSize(40);
    cube->Update();
    Case c;
    c.MaxDistance = 40;
    CheckAgainstReference(cube->GetOutput(), c);
  }
  SECTION("concentric spheres")
  {
    vtkNew<vtkImageConcentricSpheresSource> spheres;
    spheres->SetSize(15);
    spheres->Update();
    Case c;
    c.MaxDistance = 6;
    c.Directions = 162;
    CheckAgainstReference(spheres->GetOutput(), c);
  }
  SECTION("vessel tree")
  {
    vtkNew<vtkImageVesselTreeSource> vessels;
    vessels->SetSize(20);
    vessels->SetBackgroundNoise(3);
    vessels->Update();
    Case c;
    c.MaxDistance = 10;
    CheckAgainstReference(vessels->GetOutput(), c);
  }
}

TEST_CASE("obscurance: the cube phantom's corner is darker than a wall's middle")
{
  vtkNew<vtkImageCubePhantomSource> cube;
  cube->SetSize(32);
  vtkNew<vtkImageObscurance> filter;
  filter->SetInputConnection(cube->GetOutputPort());
  filter->SetNumberOfDirections(162);
  filter->SetMaxDistance(16);
  filter->Update();
  vtkImageData* out = filter->GetOutput();
  const int t = cube->GetEffectiveWallThickness();
  auto at = [&](int x, int y, int z)
  {
    int ijk[3] = { x, y, z };
    return out->GetPointData()->GetScalars()->GetTuple1(out->ComputePointId(ijk));
  };
  CHECK(at(t, t, t) < at(16, t, 16));    // corner vs middle of the right wall
  CHECK(at(t, t, t) < at(t, 16, 16));    // corner vs middle of the left wall
  CHECK(at(16, t, 16) < at(20, 20, 20)); // beside a wall vs in the open
}

TEST_CASE("obscurance: progress events and AbortExecute")
{
  const int extent[6] = { 0, 15, 0, 15, 0, 15 };
  auto image = MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(8, 4));
  SECTION("progress rises to 1")
  {
    vtkNew<vtkImageObscurance> filter;
    filter->SetInputData(image);
    filter->SetNumberOfDirections(42);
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
  SECTION("aborting from a progress observer stops the run and leaves no result")
  {
    vtkNew<vtkImageObscurance> filter;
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
    CHECK(calls < 10); // 321 direction pairs, stopped after the third
    CHECK(filter->GetOutput()->GetPointData()->GetArray("Obscurance") == nullptr);
  }
}

TEST_CASE("obscurance: a non-image input is refused without a crash")
{
  vtkNew<vtkImageObscurance> filter;
  vtkNew<vtkPolyData> poly;
  filter->SetInputData(poly);
  const int previous = vtkObject::GetGlobalWarningDisplay();
  vtkObject::GlobalWarningDisplayOff(); // the pipeline reports the type mismatch itself
  filter->Update();
  vtkObject::SetGlobalWarningDisplay(previous);
  CHECK(filter->GetOutput()->GetPointData()->GetArray("Obscurance") == nullptr);
}

TEST_CASE("obscurance: 2562 directions stay within 1e-6 of the double-precision definition")
{
  const int extent[6] = { 0, 7, 0, 6, 0, 5 };
  auto image = MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(17, 3));
  auto colour = Rainbow(0, 2);
  for (int f : { vtkImageObscurance::AllOrNothing, vtkImageObscurance::SquareRoot })
  {
    Case c;
    c.Directions = 2562;
    c.MaxDistance = 5;
    c.Function = f;
    c.Colour = colour;
    CheckAgainstReference(image, c, 1e-6);
  }
}

TEST_CASE("obscurance equals the definition on piecewise-constant blocks (empty-space skipping)")
{
  // Constant 8^3 blocks (lines of one value are skipped): aligned with the extent's start
  // and shifted against it, with sparse single-voxel spikes.
  for (int shift : { 0, 3 })
  {
    const int extent[6] = { shift, shift + 23, -shift, 20 - shift, 2, 26 };
    auto image = MakeImage(extent, VTK_SHORT,
      [shift](int x, int y, int z, int)
      {
        if ((x * 7 + y * 13 + z * 3) % 97 == 0)
          return 50.0; // a spike
        const int bx = (x - shift) / 8, by = (y + shift) / 8, bz = (z - 2) / 8;
        return static_cast<double>((bx * 5 + by * 3 + bz * 7) % 3) * 10.0;
      });
    INFO("shift " << shift);
    Case c;
    c.MaxDistance = 9;
    CheckAgainstReference(image, c);
  }
}

TEST_CASE("obscurance equals the definition on sparse volumes (lines skipped as constant)")
{
  // Lines made only of the most common value are skipped without being read; the voxel bits
  // that find them are packed 64 to a word along x and y.  Sides of 70 and 75 voxels put
  // bundles across word ends and past the rows' ends, the extents start below and above 0,
  // the background is not 0, and the rare voxels are denser, lighter and NaN.
  const int extent[6] = { -5, 69, 3, 72, -2, 9 };
  const double spacing[3] = { 1.0, 1.3, 0.9 };
  for (double background : { 3.0, 0.0 })
  {
    auto image = MakeImage(
      extent, VTK_FLOAT,
      [background](int x, int y, int z, int)
      {
        const int phase = (x * 7 + y * 13 + z * 29 + 1000) % 173;
        if (phase == 0)
          return 9.0;
        if (phase == 1)
          return background - 2.0;
        if (phase == 2 && background > 0)
          return std::numeric_limits<double>::quiet_NaN();
        return x == 60 && y < 20 ? 5.0 : background; // and one short wall
      },
      1, spacing);
    INFO("background " << background);
    Case c;
    c.MaxDistance = 7.0;
    auto whole = CheckAgainstReference(image, c);
    auto colour = Rainbow(0, 9);
    c.Colour = colour;
    c.Directions = 12;
    CheckAgainstReference(image, c);

    // In pieces, windows end inside the volume, often between a line's rare voxels.
    vtkNew<vtkImageObscurance> piecewise;
    piecewise->SetInputData(image);
    piecewise->SetMaxDistance(7.0);
    vtkNew<vtkImageDataStreamer> streamer;
    streamer->SetInputConnection(piecewise->GetOutputPort());
    streamer->SetNumberOfStreamDivisions(8);
    streamer->Update();
    vtkDataArray* pieces = streamer->GetOutput()->GetPointData()->GetScalars();
    vtkDataArray* reference = whole->GetPointData()->GetArray("Obscurance");
    REQUIRE(pieces);
    REQUIRE(pieces->GetNumberOfTuples() == reference->GetNumberOfTuples());
    double worst = 0;
    for (vtkIdType i = 0; i < reference->GetNumberOfTuples(); ++i)
      worst = std::max(worst, std::abs(reference->GetTuple1(i) - pieces->GetTuple1(i)));
    CHECK(worst <= 1e-6);
  }
}

TEST_CASE("obscurance equals the definition at the type limits and with infinities")
{
  // Densities at the ends of each type's range (and infinities): the fixed-point tables, the
  // equal-density hand-over of the single stack pass and the colour table's first and last
  // entries must treat them like any other value.
  const int extent[6] = { 0, 8, 0, 7, 0, 6 };
  for (int type : { VTK_UNSIGNED_CHAR, VTK_SIGNED_CHAR, VTK_UNSIGNED_SHORT, VTK_SHORT, VTK_INT,
         VTK_UNSIGNED_INT, VTK_FLOAT, VTK_DOUBLE })
  {
    auto probe = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(type));
    const double lowest = probe->GetDataTypeMin();
    const double largest = probe->GetDataTypeMax();
    const bool floating = type == VTK_FLOAT || type == VTK_DOUBLE;
    std::vector<double> levels = { lowest, lowest + 1, 0, largest - 1, largest };
    if (floating)
    {
      levels = { -std::numeric_limits<double>::infinity(), -1e30, 0, 1e30,
        std::numeric_limits<double>::infinity() };
    }
    auto pick = ObscuranceTest::RandomLevels(static_cast<unsigned>(type) + 11, 5);
    auto image = MakeImage(extent, type,
      [&](int x, int y, int z, int c) { return levels[static_cast<int>(pick(x, y, z, c))]; });
    INFO("type " << type);
    Case c;
    c.Directions = 12;
    c.MaxDistance = 4.5;
    auto colour = Rainbow(lowest, largest);
    if (type == VTK_UNSIGNED_CHAR || type == VTK_UNSIGNED_SHORT)
    {
      c.Colour = colour; // the colour table indexed by the value itself
    }
    CheckAgainstReference(image, c);
  }
}

TEST_CASE("obscurance equals the definition on sawtooth lines (long runs of pops)")
{
  // Falling ramps ended by a jump: each jump is the nearest occluder of a whole ramp, in one
  // direction, across periods shorter and longer than dmax, on anisotropic spacing.
  const int extent[6] = { -3, 30, 0, 9, 1, 8 };
  const double spacing[3] = { 0.7, 1.0, 1.3 };
  for (int period : { 3, 7, 19 })
  {
    auto image = MakeImage(
      extent, VTK_UNSIGNED_SHORT,
      [period](int x, int y, int z, int)
      { return static_cast<double>(1000 - 10 * (((x + 40) + 2 * y + z) % period) + (y % 3)); },
      1, spacing);
    INFO("period " << period);
    Case c;
    c.Directions = 42;
    c.MaxDistance = 9.0;
    auto colour = Rainbow(800, 1010);
    c.Colour = colour;
    CheckAgainstReference(image, c);
  }
}

TEST_CASE("obscurance equals the definition on plateaus broken by spikes, dmax short")
{
  // Long runs of equal densities wait on the stack for the next spike, which pops them all:
  // those further than dmax must get nothing from it (the rho table's open entry), the
  // others their distance's rho.
  const int extent[6] = { 0, 47, -2, 7, 0, 5 };
  const double spacing[3] = { 1.0, 0.8, 1.7 };
  for (int period : { 5, 23, 41 })
  {
    auto image = MakeImage(
      extent, VTK_SHORT,
      [period](int x, int y, int z, int)
      {
        const int phase = (x + 3 * y + 5 * z + 100) % period;
        return phase == 0 ? 700.0 : (phase == period / 2 ? 300.0 : -20.0);
      },
      1, spacing);
    INFO("period " << period);
    for (double dmax : { 2.5, 11.0 })
    {
      INFO("dmax " << dmax);
      Case c;
      c.Directions = 42;
      c.MaxDistance = dmax;
      auto colour = Rainbow(-20, 700);
      c.Colour = colour;
      CheckAgainstReference(image, c);
    }
  }
}

TEST_CASE("obscurance equals the definition on long sparse lines, with NaN inside runs")
{
  // Mostly empty lines (swept run by run, a NaN ending a run) with short noisy stretches.
  // Lines of 1300 voxels still get a table of every pair of positions without colour (not
  // with it), lines of 2100 voxels never: both ways must equal the definition.
  for (int length : { 1300, 2100 })
  {
    const int extent[6] = { 0, length - 1, -1, 0, 0, 2 };
    auto image = MakeImage(extent, VTK_FLOAT,
      [](int x, int y, int z, int)
      {
        const int phase = (x + 5 * y + 11 * z) % 211;
        if (phase == 17)
          return std::numeric_limits<double>::quiet_NaN();
        if (phase < 9)
          return static_cast<double>((phase * 7 + x) % 4); // a noisy stretch
        return phase % 53 == 0 ? 3.5 : 0.0;                // spikes in empty space
      });
    INFO("length " << length);
    auto colour = Rainbow(0, 4);
    for (vtkColorTransferFunction* withColour :
      { static_cast<vtkColorTransferFunction*>(nullptr), colour.GetPointer() })
    {
      // 642 directions: some are close enough to an axis that an occluder dmax / spacing
      // steps away is still within dmax (the last step the sweep must reach).
      for (int directions : { 12, 642 })
      {
        Case c;
        c.Directions = directions;
        c.MaxDistance = 40;
        c.Colour = withColour;
        CheckAgainstReference(image, c);
      }
    }
  }
}
