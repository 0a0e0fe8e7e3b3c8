// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkViewpointSaliency against the brute-force per-view reference written from the
// definition, phantoms whose salient detail faces +x, the camera helper and bad input.
#include "ObscuranceTestSkip.h"
#include "ObscuranceTestUtilities.h"
#include "SaliencyReference.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkImageSaliency.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkTable.h"
#include "vtkViewpointSaliency.h"
#include "vtkXMLImageDataReader.h"
#include "vtksys/SystemTools.hxx"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>

using ObscuranceTest::MakeImage;

namespace
{
vtkSmartPointer<vtkPiecewiseFunction> Ramp(double lo, double hi)
{
  auto f = vtkSmartPointer<vtkPiecewiseFunction>::New();
  f->AddPoint(lo, 0.0);
  f->AddPoint(0.5 * (lo + hi), 0.15);
  f->AddPoint(hi, 0.9);
  return f;
}

vtkSmartPointer<vtkPiecewiseFunction> Step(double at)
{
  auto f = vtkSmartPointer<vtkPiecewiseFunction>::New();
  f->AddPoint(0.0, 0.0);
  f->AddPoint(at - 1.0, 0.0);
  f->AddPoint(at, 1.0);
  f->AddPoint(255.0, 1.0);
  return f;
}

/// Adds a float point array "Saliency" = value(x, y, z) to the image.
void AddSaliency(vtkImageData* image, const std::function<double(int, int, int)>& value)
{
  vtkNew<vtkFloatArray> s;
  s->SetName("Saliency");
  s->SetNumberOfTuples(image->GetNumberOfPoints());
  const int* e = image->GetExtent();
  vtkIdType id = 0;
  for (int z = e[4]; z <= e[5]; ++z)
    for (int y = e[2]; y <= e[3]; ++y)
      for (int x = e[0]; x <= e[1]; ++x, ++id)
        s->SetValue(id, static_cast<float>(value(x, y, z)));
  image->GetPointData()->AddArray(s);
}

std::array<double, 3> Direction(vtkTable* table, vtkIdType view)
{
  double u[3];
  vtkArrayDownCast<vtkDoubleArray>(table->GetColumnByName("ViewpointDirection"))
    ->GetTypedTuple(view, u);
  return { { u[0], u[1], u[2] } };
}

double Column(vtkTable* table, const char* name, vtkIdType view)
{
  return table->GetColumnByName(name)->GetVariantValue(view).ToDouble();
}

/// Filter and reference agree for every view of `count` on a volume carrying Saliency.
void CheckAgainstReference(
  vtkImageData* volume, vtkPiecewiseFunction* opacity, int count, double threshold = 0.0)
{
  vtkNew<vtkViewpointSaliency> views;
  views->SetInputData(volume);
  views->SetOpacityTransferFunction(opacity);
  views->SetNumberOfViewpoints(count);
  views->SetAreaOpacityThreshold(threshold);
  views->Update();
  vtkTable* table = views->GetOutput();
  REQUIRE(table->GetNumberOfRows() == count);

  // The viewpoints are vtkImageObscurance's directions, in order.
  vtkNew<vtkDoubleArray> expected;
  REQUIRE(vtkImageObscurance::GetDirections(count, expected));
  for (vtkIdType i = 0; i < count; ++i)
    for (int j = 0; j < 3; ++j)
      REQUIRE(Direction(table, i)[j] == expected->GetComponent(i, j));

  const vtkIdType n = volume->GetNumberOfPoints();
  vtkDataArray* scalars = volume->GetPointData()->GetScalars();
  vtkDataArray* saliency = volume->GetPointData()->GetArray("Saliency");
  std::vector<double> alpha(n), s(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    alpha[i] = std::min(1.0, std::max(0.0, opacity->GetValue(scalars->GetTuple1(i))));
    s[i] = saliency->GetTuple1(i);
  }
  const double* sp = volume->GetSpacing();
  double worst = 0.0, worstArea = 0.0;
  for (vtkIdType i = 0; i < count; ++i)
  {
    const auto u = Direction(table, i);
    const auto reference = SaliencyReference::Viewpoint(
      alpha, s, volume->GetExtent(), { { sp[0], sp[1], sp[2] } }, u, threshold);
    INFO("view " << i << " (" << u[0] << ", " << u[1] << ", " << u[2] << ")");
    REQUIRE(reference.VoxelSaliency > 0.0);
    const double voxel = Column(table, "VoxelSaliency", i);
    const double image = Column(table, "Saliency", i);
    const double area = Column(table, "ProjectedArea", i);
    worst = std::max(worst, std::abs(voxel - reference.VoxelSaliency) / reference.VoxelSaliency);
    worst = std::max(worst, std::abs(image - reference.Saliency) / reference.Saliency);
    worstArea = std::max(worstArea, std::abs(area - reference.ProjectedArea));
    CHECK(Column(table, "SaliencyPerUnitArea", i) ==
      Approx(reference.Saliency / reference.ProjectedArea).epsilon(1e-5));
  }
  CHECK(worst <= 1e-5);
  CHECK(worstArea <= 1e-9);
}
}

TEST_CASE("viewpoint saliency equals the definition: random volumes", "[valgrind]")
{
  SECTION("unit spacing, 12, 42 and 162 views")
  {
    const int extent[6] = { 0, 8, 0, 7, 0, 6 };
    auto volume = MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(3, 8));
    AddSaliency(volume, [](int x, int y, int z) { return ((x * 5 + y * 3 + z * 7) % 10) / 9.0; });
    auto ramp = Ramp(0, 7);
    for (int count : { 12, 42, 162 })
      CheckAgainstReference(volume, ramp, count);
  }
  SECTION("anisotropic spacing, offset extent, float scalars")
  {
    const int extent[6] = { -3, 4, 2, 10, 5, 10 };
    const double spacing[3] = { 1.0, 1.6, 0.7 };
    auto volume = MakeImage(extent, VTK_FLOAT, ObscuranceTest::RandomLevels(9, 6), 1, spacing);
    AddSaliency(volume, [](int x, int y, int z) { return 0.1 + ((x + 2 * y * z) % 7) / 7.0; });
    auto ramp = Ramp(0, 5);
    for (int count : { 12, 162 })
      CheckAgainstReference(volume, ramp, count);
  }
  SECTION("642 views of a tiny volume, a thresholded area")
  {
    const int extent[6] = { 0, 4, 0, 5, 0, 3 };
    auto volume = MakeImage(extent, VTK_SHORT, ObscuranceTest::RandomLevels(5, 6));
    AddSaliency(volume, [](int x, int y, int z) { return (x * y + z) % 3; });
    auto ramp = Ramp(0, 5);
    CheckAgainstReference(volume, ramp, 642);
    CheckAgainstReference(volume, ramp, 42, 0.5);
  }
  SECTION("thin volumes")
  {
    for (auto extent :
      { std::array<int, 6>{ { 0, 9, 0, 7, 3, 3 } }, std::array<int, 6>{ { 0, 0, 0, 0, 0, 11 } } })
    {
      auto volume = MakeImage(extent.data(), VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(8, 6));
      AddSaliency(volume, [](int x, int y, int z) { return 1 + (x + y + z) % 2; });
      CheckAgainstReference(volume, Ramp(0, 5), 42);
    }
  }
}

TEST_CASE("viewpoint saliency: an opaque sphere whose +x half is salient is best seen from +x")
{
  const int n = 32;
  const int extent[6] = { 0, n - 1, 0, n - 1, 0, n - 1 };
  const double c = 0.5 * (n - 1);
  const double r = 12.0;
  auto volume = MakeImage(extent, VTK_UNSIGNED_CHAR,
    [&](int x, int y, int z, int)
    { return (x - c) * (x - c) + (y - c) * (y - c) + (z - c) * (z - c) <= r * r ? 200.0 : 0.0; });
  AddSaliency(volume, [&](int x, int, int) { return std::max(0.0, (x - c) / r); });
  auto opacity = Step(100);
  for (int count : { 42, 162 })
  {
    INFO(count << " views");
    vtkNew<vtkViewpointSaliency> views;
    views->SetInputData(volume);
    views->SetOpacityTransferFunction(opacity);
    views->SetNumberOfViewpoints(count);
    views->Update();
    double best[3], least[3];
    REQUIRE(views->GetViewpointDirection(views->GetMostSalientView(), best));
    REQUIRE(views->GetViewpointDirection(views->GetLeastSalientView(), least));
    CHECK(best[0] == Approx(1.0));
    CHECK(least[0] == Approx(-1.0));
    // The projected area of a sphere hardly depends on the view.
    vtkTable* table = views->GetOutput();
    for (vtkIdType i = 0; i < count; ++i)
      CHECK(Column(table, "ProjectedArea", i) == Approx(M_PI * r * r).epsilon(0.05));
  }
}

TEST_CASE("viewpoint saliency of the pipeline: craters on a wall's +x face")
{
  // An opaque wall (x <= 15) fills the volume's y and z extent; its +x face carries
  // hemispherical craters.  Obscurance and saliency come from the filters themselves.
  const int n = 32;
  const int face = 15;
  const int extent[6] = { 0, n - 1, 0, n - 1, 0, n - 1 };
  auto volume = MakeImage(extent, VTK_UNSIGNED_CHAR,
    [&](int x, int y, int z, int)
    {
      if (x > face)
        return 0.0;
      for (int cy = 4; cy < n; cy += 8)
        for (int cz = 4; cz < n; cz += 8)
          if ((x - face - 0.5) * (x - face - 0.5) + (y - cy) * (y - cy) + (z - cz) * (z - cz) < 16)
            return 0.0;
      return 200.0;
    });
  vtkNew<vtkImageObscurance> obscurance;
  obscurance->SetInputData(volume);
  obscurance->SetNumberOfDirections(42);
  obscurance->SetMaxDistance(16);
  vtkNew<vtkImageSaliency> saliency;
  saliency->SetInputConnection(obscurance->GetOutputPort());
  auto opacity = Step(100);
  for (int count : { 42, 162 })
  {
    INFO(count << " views");
    vtkNew<vtkViewpointSaliency> views;
    views->SetInputData(volume);
    views->SetSaliencyInputConnection(saliency->GetOutputPort());
    views->SetOpacityTransferFunction(opacity);
    views->SetNumberOfViewpoints(count);
    views->Update();
    double best[3], dense[3], least[3];
    REQUIRE(views->GetViewpointDirection(views->GetMostSalientView(), best));
    REQUIRE(views->GetViewpointDirection(views->GetMostSalientPerUnitAreaView(), dense));
    REQUIRE(views->GetViewpointDirection(views->GetLeastSalientView(), least));
    CHECK(best[0] == Approx(1.0));
    CHECK(dense[0] == Approx(1.0));
    CHECK(least[0] < -0.8);
    // From behind the wall only its (non-salient) back is visible.
    CHECK(Column(views->GetOutput(), "Saliency", views->GetLeastSalientView()) <
      0.01 * Column(views->GetOutput(), "Saliency", views->GetMostSalientView()));
  }
}

TEST_CASE("viewpoint saliency: accessors, camera placement, inputs")
{
  const int extent[6] = { 0, 9, 0, 11, 0, 7 };
  const double spacing[3] = { 1.0, 0.5, 2.0 };
  const double origin[3] = { 10.0, -3.0, 4.0 };
  auto volume =
    MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(12, 6), 1, spacing, origin);
  AddSaliency(volume, [](int x, int y, int z) { return ((x * y + z) % 5) / 4.0; });
  auto ramp = Ramp(0, 5);
  vtkNew<vtkViewpointSaliency> views;
  views->SetInputData(volume);
  views->SetOpacityTransferFunction(ramp);
  views->SetNumberOfViewpoints(42);
  CHECK(views->GetMostSalientView() == -1);
  CHECK(views->GetNumberOfViews() == 0);
  views->Update();
  vtkTable* table = views->GetOutput();
  REQUIRE(views->GetNumberOfViews() == 42);

  SECTION("the accessors pick the table's extremes, lowest index on ties")
  {
    int best = 0, least = 0, dense = 0;
    for (int i = 1; i < 42; ++i)
    {
      if (Column(table, "Saliency", i) > Column(table, "Saliency", best))
        best = i;
      if (Column(table, "Saliency", i) < Column(table, "Saliency", least))
        least = i;
      if (Column(table, "SaliencyPerUnitArea", i) > Column(table, "SaliencyPerUnitArea", dense))
        dense = i;
    }
    CHECK(views->GetMostSalientView() == best);
    CHECK(views->GetLeastSalientView() == least);
    CHECK(views->GetMostSalientPerUnitAreaView() == dense);
    double u[3];
    CHECK_FALSE(views->GetViewpointDirection(42, u));
    CHECK_FALSE(views->GetViewpointDirection(-1, u));
  }
  SECTION("PlaceCamera: looks at the centre from u, orthographic, the volume in view")
  {
    vtkNew<vtkCamera> camera;
    const int view = views->GetMostSalientView();
    REQUIRE(views->PlaceCamera(camera, view));
    double u[3];
    views->GetViewpointDirection(view, u);
    const double centre[3] = { 10.0 + 4.5, -3.0 + 2.75, 4.0 + 7.0 };
    const double radius = 0.5 * std::sqrt(9.0 * 9.0 + 5.5 * 5.5 + 14.0 * 14.0);
    double* f = camera->GetFocalPoint();
    double* p = camera->GetPosition();
    double* up = camera->GetViewUp();
    double* dop = camera->GetDirectionOfProjection();
    for (int j = 0; j < 3; ++j)
    {
      CHECK(f[j] == Approx(centre[j]));
      CHECK(p[j] == Approx(centre[j] + 3.0 * radius * u[j]));
      CHECK(dop[j] == Approx(-u[j]));
    }
    CHECK(std::abs(up[0] * u[0] + up[1] * u[1] + up[2] * u[2]) < 1e-9);
    CHECK(camera->GetParallelProjection() == 1);
    CHECK(camera->GetParallelScale() == Approx(radius));
    double* range = camera->GetClippingRange();
    CHECK(range[0] < 2.0 * radius);
    CHECK(range[1] > 4.0 * radius);
    CHECK_FALSE(views->PlaceCamera(camera, 42));
    CHECK_FALSE(views->PlaceCamera(nullptr, 0));
  }
  SECTION("PlaceCamera maps the view through the volume's direction matrix")
  {
    auto rotated = vtkSmartPointer<vtkImageData>::New();
    rotated->DeepCopy(volume);
    // A quarter turn about z: image x is world y, image y is world -x.
    rotated->SetDirectionMatrix(0, -1, 0, 1, 0, 0, 0, 0, 1);
    vtkNew<vtkViewpointSaliency> turned;
    turned->SetInputData(rotated);
    turned->SetOpacityTransferFunction(ramp);
    turned->SetNumberOfViewpoints(42);
    turned->Update();
    vtkNew<vtkCamera> camera;
    REQUIRE(turned->PlaceCamera(camera, 5));
    double u[3];
    turned->GetViewpointDirection(5, u);
    const double world[3] = { -u[1], u[0], u[2] };
    double* dop = camera->GetDirectionOfProjection();
    for (int j = 0; j < 3; ++j)
      CHECK(dop[j] == Approx(-world[j]).margin(1e-12));
    // The same voxels give the same table.
    for (vtkIdType i = 0; i < 42; ++i)
      CHECK(Column(turned->GetOutput(), "Saliency", i) == Column(table, "Saliency", i));
  }
  SECTION("the saliency on its own port gives the same table")
  {
    auto bare = vtkSmartPointer<vtkImageData>::New();
    bare->DeepCopy(volume);
    bare->GetPointData()->RemoveArray("Saliency");
    auto saliencyImage = vtkSmartPointer<vtkImageData>::New();
    saliencyImage->DeepCopy(volume);
    saliencyImage->GetPointData()->SetScalars(saliencyImage->GetPointData()->GetArray("Saliency"));
    vtkNew<vtkViewpointSaliency> twoPorts;
    twoPorts->SetInputData(bare);
    twoPorts->SetSaliencyInputData(saliencyImage);
    twoPorts->SetOpacityTransferFunction(ramp);
    twoPorts->SetNumberOfViewpoints(42);
    twoPorts->Update();
    for (vtkIdType i = 0; i < 42; ++i)
      CHECK(Column(twoPorts->GetOutput(), "Saliency", i) == Column(table, "Saliency", i));
  }
  SECTION("single threaded equals multithreaded")
  {
    vtkSMPTools::Initialize(1);
    vtkNew<vtkViewpointSaliency> one;
    one->SetInputData(volume);
    one->SetOpacityTransferFunction(ramp);
    one->SetNumberOfViewpoints(42);
    one->Update();
    vtkSMPTools::Initialize(0);
    for (vtkIdType i = 0; i < 42; ++i)
    {
      CHECK(Column(one->GetOutput(), "Saliency", i) == Column(table, "Saliency", i));
      CHECK(Column(one->GetOutput(), "ProjectedArea", i) == Column(table, "ProjectedArea", i));
    }
  }
}

TEST_CASE("viewpoint saliency: bad input gives a clear error, no crash", "[valgrind]")
{
  const int extent[6] = { 0, 5, 0, 5, 0, 5 };
  auto volume = MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(1, 4));
  AddSaliency(volume, [](int x, int, int) { return 0.1 * x; });
  auto ramp = Ramp(0, 3);
  auto run = [&](vtkViewpointSaliency* views, const char* expected)
  {
    ObscuranceTest::EventCounter events(views);
    views->Update();
    CHECK(events.Errors >= 1);
    INFO("last error: " << events.LastError);
    CHECK(events.LastError.find(expected) != std::string::npos);
    CHECK(views->GetOutput()->GetNumberOfRows() == 0);
    CHECK(views->GetMostSalientView() == -1);
  };
  SECTION("no opacity transfer function")
  {
    vtkNew<vtkViewpointSaliency> views;
    views->SetInputData(volume);
    run(views, "OpacityTransferFunction");
  }
  SECTION("not an icosphere count")
  {
    for (int count : { 0, 13, 100, 163 })
    {
      vtkNew<vtkViewpointSaliency> views;
      views->SetInputData(volume);
      views->SetOpacityTransferFunction(ramp);
      views->SetNumberOfViewpoints(count);
      run(views, "NumberOfViewpoints");
    }
  }
  SECTION("no saliency array, or one with two components")
  {
    auto bare = MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(1, 4));
    vtkNew<vtkViewpointSaliency> views;
    views->SetInputData(bare);
    views->SetOpacityTransferFunction(ramp);
    run(views, "Saliency");
    auto two = MakeImage(
      extent, VTK_FLOAT, [](int x, int, int, int c) { return x + c; }, 2);
    two->GetPointData()->GetScalars()->SetName("Saliency");
    vtkNew<vtkViewpointSaliency> twoComponents;
    twoComponents->SetInputData(volume);
    twoComponents->SetSaliencyInputData(two);
    twoComponents->SetOpacityTransferFunction(ramp);
    run(twoComponents, "component");
  }
  SECTION("a saliency image of another extent")
  {
    const int other[6] = { 0, 6, 0, 5, 0, 5 };
    auto image = MakeImage(other, VTK_FLOAT, [](int x, int, int, int) { return x; });
    image->GetPointData()->GetScalars()->SetName("Saliency");
    vtkNew<vtkViewpointSaliency> views;
    views->SetInputData(volume);
    views->SetSaliencyInputData(image);
    views->SetOpacityTransferFunction(ramp);
    run(views, "extent");
  }
  SECTION("an input component that does not exist")
  {
    vtkNew<vtkViewpointSaliency> views;
    views->SetInputData(volume);
    views->SetOpacityTransferFunction(ramp);
    views->SetInputComponent(2);
    run(views, "InputComponent");
  }
}

TEST_CASE("viewpoint saliency: editing the opacity function re-executes")
{
  const int extent[6] = { 0, 7, 0, 6, 0, 5 };
  auto volume = MakeImage(extent, VTK_UNSIGNED_CHAR, ObscuranceTest::RandomLevels(2, 6));
  AddSaliency(volume, [](int x, int, int) { return 0.1 * x; });
  auto ramp = Ramp(0, 5);
  vtkNew<vtkViewpointSaliency> views;
  views->SetInputData(volume);
  views->SetOpacityTransferFunction(ramp);
  views->SetNumberOfViewpoints(12);
  views->Update();
  const double before = Column(views->GetOutput(), "Saliency", 0);
  ramp->AddPoint(5, 0.05);
  views->Update();
  CHECK(Column(views->GetOutput(), "Saliency", 0) != before);
}

TEST_CASE("saliency and viewpoint saliency of a real volume equal the definitions")
{
  const std::string path = ObscuranceTest::DataFile("nucleon.vti");
  if (!vtksys::SystemTools::FileExists(path))
  {
    OBSCURANCE_SKIP(path << " not found (the real volumes are optional; set OBSCURANCE_DATA_DIR)");
  }
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* volume = reader->GetOutput();
  if (volume->GetPointData()->GetArray("scalars"))
    volume->GetPointData()->SetActiveScalars("scalars");
  vtkNew<vtkImageObscurance> obscurance;
  obscurance->SetInputData(volume);
  obscurance->SetNumberOfDirections(12);
  obscurance->SetMaxDistance(8);
  vtkNew<vtkImageSaliency> saliency;
  saliency->SetInputConnection(obscurance->GetOutputPort());
  saliency->Update();

  // Voxel saliency against the reference on the filter's own obscurance.
  vtkDataArray* o = obscurance->GetOutput()->GetPointData()->GetArray("Obscurance");
  std::vector<double> values(o->GetNumberOfTuples());
  for (vtkIdType i = 0; i < o->GetNumberOfTuples(); ++i)
    values[i] = o->GetTuple1(i);
  const double* sp = volume->GetSpacing();
  const auto reference = SaliencyReference::Saliency(
    values, volume->GetExtent(), { { sp[0], sp[1], sp[2] } }, SaliencyReference::Parameters());
  vtkDataArray* s = saliency->GetOutput()->GetPointData()->GetArray("Saliency");
  double worst = 0.0;
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
    worst = std::max(worst, std::abs(s->GetTuple1(i) - reference.Saliency[i]));
  CHECK(worst <= 1e-5);

  // Viewpoints against the brute-force reference.
  auto volumeWithSaliency = vtkSmartPointer<vtkImageData>::New();
  volumeWithSaliency->ShallowCopy(volume);
  volumeWithSaliency->GetPointData()->AddArray(s);
  double range[2];
  volume->GetPointData()->GetScalars()->GetRange(range);
  CheckAgainstReference(volumeWithSaliency, Ramp(range[0], range[1]), 12);
}
