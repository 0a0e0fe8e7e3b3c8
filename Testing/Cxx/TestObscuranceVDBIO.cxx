// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkObscuranceVDBWriter / vtkObscuranceVDBReader: exact round trips (random, synthetic,
// filter outputs, real volumes), the file conventions checked with OpenVDB directly,
// foreign files, and bad input (missing, foreign, truncated and bit-flipped files).
#include "ObscuranceTestSkip.h"
#include "ObscuranceTestUtilities.h"

#include "vtkColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkImageCubePhantomSource.h"
#include "vtkImageObscurance.h"
#include "vtkImageVesselTreeSource.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"
#include "vtkObscuranceVDBReader.h"
#include "vtkObscuranceVDBWriter.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTypeInt16Array.h"
#include "vtkTypeUInt8Array.h"
#include "vtkXMLImageDataReader.h"
#include "vtksys/SystemTools.hxx"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <random>

using ObscuranceTest::EventCounter;
using ObscuranceTest::MakeImage;

namespace
{
namespace fs = std::filesystem;

// A scratch folder per test process.
std::string Scratch(const std::string& name)
{
  static const fs::path dir = []
  {
    fs::path d = fs::temp_directory_path() /
      ("vtkobscurance-vdbio-" + std::to_string(static_cast<long>(::getpid())));
    fs::create_directories(d);
    return d;
  }();
  return (dir / name).string();
}

struct WriteResult
{
  int Status = 0;
  int Errors = 0;
  std::string LastError;
};

WriteResult Write(vtkDataObject* data, const std::string& file,
  const std::function<void(vtkObscuranceVDBWriter*)>& configure = {})
{
  vtkNew<vtkObscuranceVDBWriter> writer;
  EventCounter events(writer);
  EventCounter executiveEvents(writer->GetExecutive()); // e.g. "a vtkImageData is required"
  writer->SetInputData(data);
  writer->SetFileName(file.c_str());
  if (configure)
  {
    configure(writer);
  }
  WriteResult r;
  r.Status = writer->Write();
  r.Errors = events.Errors;
  r.LastError = events.LastError;
  return r;
}

struct ReadResult
{
  vtkSmartPointer<vtkImageData> Image; // null on failure
  int Errors = 0;
  int Warnings = 0;
  std::string LastError;
};

ReadResult Read(
  const std::string& file, const std::function<void(vtkObscuranceVDBReader*)>& configure = {})
{
  vtkNew<vtkObscuranceVDBReader> reader;
  EventCounter events(reader);
  EventCounter executiveEvents(reader->GetExecutive());
  reader->SetFileName(file.c_str());
  if (configure)
  {
    configure(reader);
  }
  const int ok = reader->GetExecutive()->Update();
  ReadResult r;
  r.Errors = events.Errors;
  r.Warnings = events.Warnings;
  r.LastError = events.LastError;
  if (ok)
  {
    r.Image = reader->GetOutput();
  }
  return r;
}

// Reference semantics: inactive iff every component is within tolerance of the
// background (compared in float); active voxels keep their float value exactly.
void CheckRoundTrip(
  vtkDataArray* original, vtkDataArray* read, double background, double tolerance = 0.0)
{
  REQUIRE(read);
  REQUIRE(read->GetNumberOfTuples() == original->GetNumberOfTuples());
  REQUIRE(read->GetNumberOfComponents() == original->GetNumberOfComponents());
  REQUIRE(read->GetDataType() == VTK_FLOAT);
  const int nc = original->GetNumberOfComponents();
  const float bg = static_cast<float>(background);
  vtkIdType mismatches = 0;
  for (vtkIdType t = 0; t < original->GetNumberOfTuples(); ++t)
  {
    bool inactive = true;
    for (int c = 0; c < nc; ++c)
    {
      const float v = static_cast<float>(original->GetComponent(t, c));
      inactive = inactive && std::abs(double(v) - double(bg)) <= tolerance;
    }
    for (int c = 0; c < nc; ++c)
    {
      const float expected = inactive ? bg : static_cast<float>(original->GetComponent(t, c));
      const float got = static_cast<float>(read->GetComponent(t, c));
      const bool same = std::isnan(expected) ? std::isnan(got) : expected == got;
      mismatches += same ? 0 : 1;
    }
  }
  CHECK(mismatches == 0);
}

openvdb::GridPtrVecPtr ReadWithOpenVDB(const std::string& file)
{
  openvdb::initialize();
  openvdb::io::File f(file);
  f.open(false);
  auto grids = f.getGrids();
  f.close();
  return grids;
}

std::vector<char> Bytes(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void Save(const std::string& file, const std::vector<char>& bytes, std::size_t size)
{
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(size));
}

bool SameArrays(vtkImageData* a, vtkImageData* b)
{
  if (!a || !b || a->GetPointData()->GetNumberOfArrays() != b->GetPointData()->GetNumberOfArrays())
    return false;
  int ea[6], eb[6];
  a->GetExtent(ea);
  b->GetExtent(eb);
  if (!std::equal(ea, ea + 6, eb))
    return false;
  for (int i = 0; i < a->GetPointData()->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* x = a->GetPointData()->GetArray(i);
    vtkDataArray* y = b->GetPointData()->GetArray(x->GetName());
    if (!y || y->GetNumberOfValues() != x->GetNumberOfValues())
      return false;
    auto* fx = vtkArrayDownCast<vtkFloatArray>(x);
    auto* fy = vtkArrayDownCast<vtkFloatArray>(y);
    if (!fx || !fy ||
      std::memcmp(fx->GetPointer(0), fy->GetPointer(0), sizeof(float) * x->GetNumberOfValues()))
      return false;
  }
  return true;
}

// A sparse random volume: mostly background, some random values, with an extent offset.
vtkSmartPointer<vtkImageData> SparseRandom(
  unsigned seed, const int extent[6], int components, double background = 0.0)
{
  auto engine = std::make_shared<std::mt19937>(seed);
  return MakeImage(
    extent, VTK_FLOAT,
    [engine, background](int, int, int, int)
    {
      std::uniform_real_distribution<double> u(0.0, 1.0);
      return u(*engine) < 0.7 ? background : u(*engine) * 100.0 - 50.0;
    },
    components);
}
}

TEST_CASE("VDB round trip of random float volumes is exact for active voxels", "[vdbio][valgrind]")
{
  const int extents[][6] = { { 0, 20, 0, 17, 0, 9 }, { -5, 12, 3, 30, 100, 104 },
    { 0, 0, 0, 0, 0, 0 }, { 7, 7, -3, 40, 2, 2 } };
  const double spacing[3] = { 0.5, 1.25, 3.0 }, origin[3] = { -10.0, 2.5, 1000.0 };
  unsigned seed = 1;
  for (const auto& extent : extents)
    for (double background : { 0.0, -7.5 })
    {
      auto image = SparseRandom(seed++, extent, 1, background);
      image->SetSpacing(spacing);
      image->SetOrigin(origin);
      const std::string file = Scratch("random.vdb");
      const auto w = Write(image, file,
        [&](vtkObscuranceVDBWriter* writer) { writer->SetBackgroundValue(background); });
      REQUIRE(w.Status == 1);
      REQUIRE(w.Errors == 0);
      const auto r = Read(file);
      REQUIRE(r.Errors == 0);
      REQUIRE(r.Image);
      int e[6];
      r.Image->GetExtent(e);
      CHECK(std::equal(e, e + 6, extent));
      for (int k = 0; k < 3; ++k)
      {
        CHECK(r.Image->GetSpacing()[k] == Approx(spacing[k]).epsilon(1e-12));
        CHECK(r.Image->GetOrigin()[k] == Approx(origin[k]).epsilon(1e-12));
      }
      CHECK(std::string(r.Image->GetPointData()->GetScalars()->GetName()) == "scalars");
      CheckRoundTrip(
        image->GetPointData()->GetScalars(), r.Image->GetPointData()->GetScalars(), background);

      // The file itself, seen by OpenVDB: only the non-background voxels are active, and
      // the transform maps index to world as the image does.
      auto grids = ReadWithOpenVDB(file);
      REQUIRE(grids->size() == 1);
      auto grid = openvdb::gridPtrCast<openvdb::FloatGrid>(grids->front());
      REQUIRE(grid);
      vtkIdType active = 0;
      vtkDataArray* s = image->GetPointData()->GetScalars();
      for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
        active += static_cast<float>(s->GetTuple1(i)) != static_cast<float>(background);
      CHECK(static_cast<vtkIdType>(grid->activeVoxelCount()) == active);
      CHECK(grid->background() == static_cast<float>(background));
      const openvdb::Vec3d w0 = grid->indexToWorld(openvdb::Vec3d(extent[0], extent[2], extent[4]));
      double p[3];
      image->TransformIndexToPhysicalPoint(extent[0], extent[2], extent[4], p);
      for (int k = 0; k < 3; ++k)
        CHECK(w0[k] == Approx(p[k]).epsilon(1e-12));
      CHECK(grid->metaValue<std::string>("vtk_array_name") == "scalars");
      CHECK(grid->metaValue<std::string>("vtk_source_type") == "float");
    }
}

TEST_CASE("VDB writer converts other types to float by static_cast", "[vdbio]")
{
  const int extent[6] = { 0, 9, 0, 8, 0, 7 };
  auto engine = std::make_shared<std::mt19937>(5);
  auto image = MakeImage(extent, VTK_UNSIGNED_CHAR,
    [engine](int, int, int, int)
    { return static_cast<double>(std::uniform_int_distribution<int>(0, 3)(*engine) * 60); });
  auto addArray = [&](vtkDataArray* a, const char* name, std::function<double(vtkIdType)> v)
  {
    a->SetName(name);
    a->SetNumberOfTuples(image->GetNumberOfPoints());
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
      a->SetTuple1(i, v(i));
    image->GetPointData()->AddArray(a);
  };
  vtkNew<vtkTypeInt16Array> shorts;
  addArray(shorts, "int16", [](vtkIdType i) { return (i % 7 == 0) ? 0.0 : -30000.0 + 13 * i; });
  vtkNew<vtkDoubleArray> doubles;
  addArray(doubles, "double", [](vtkIdType i) { return (i % 3) ? 0.0 : 1.0 / (1 + i); });

  const std::string file = Scratch("types.vdb");
  REQUIRE(Write(image, file).Status == 1);
  const auto r = Read(file);
  REQUIRE(r.Image);
  for (const char* name : { "scalars", "int16", "double" })
  {
    INFO(name);
    CheckRoundTrip(
      image->GetPointData()->GetArray(name), r.Image->GetPointData()->GetArray(name), 0.0);
  }
  auto grids = ReadWithOpenVDB(file);
  std::map<std::string, std::string> types;
  for (auto& g : *grids)
    types[g->getName()] = g->metaValue<std::string>("vtk_source_type");
  CHECK(types["scalars"] == "unsigned char");
  CHECK(types["int16"] == "short");
  CHECK(types["double"] == "double");
}

TEST_CASE("VDB round trip of obscurance and spectral obscurance", "[vdbio]")
{
  vtkNew<vtkImageVesselTreeSource> vessels;
  vessels->SetSize(32);
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(0.0, 1.0, 0.2, 0.1);
  colour->AddRGBPoint(1.0, 0.1, 0.3, 1.0);
  vtkNew<vtkImageObscurance> obscurance;
  obscurance->SetInputConnection(vessels->GetOutputPort());
  obscurance->SetNumberOfDirections(12);
  obscurance->SetMaxDistance(6.0);
  obscurance->SetColorTransferFunction(colour);
  obscurance->Update();
  vtkImageData* o = obscurance->GetOutput();
  REQUIRE(o->GetPointData()->GetArray("SpectralObscurance"));

  // Background 1 (unoccluded) is the natural one for obscurance: most voxels drop out.
  for (double background : { 0.0, 1.0 })
  {
    const std::string file = Scratch("obscurance.vdb");
    const auto w = Write(o, file,
      [&](vtkObscuranceVDBWriter* writer)
      {
        writer->AddArrayName("Obscurance");
        writer->AddArrayName("SpectralObscurance");
        writer->SetBackgroundValue(background);
      });
    REQUIRE(w.Status == 1);
    const auto r = Read(file);
    REQUIRE(r.Image);
    CHECK(r.Image->GetPointData()->GetNumberOfArrays() == 2);
    CHECK(std::string(r.Image->GetPointData()->GetScalars()->GetName()) == "Obscurance");
    for (const char* name : { "Obscurance", "SpectralObscurance" })
    {
      INFO(name << " background " << background);
      CheckRoundTrip(
        o->GetPointData()->GetArray(name), r.Image->GetPointData()->GetArray(name), background);
    }
    std::map<std::string, openvdb::GridBase::Ptr> grids;
    const auto all = ReadWithOpenVDB(file); // alive through the loop
    for (auto& g : *all)
      grids[g->getName()] = g;
    REQUIRE(grids.size() == 2);
    CHECK(grids["Obscurance"]->isType<openvdb::FloatGrid>());
    CHECK(grids["SpectralObscurance"]->isType<openvdb::Vec3SGrid>());
    if (background == 1.0)
    {
      CHECK(grids["Obscurance"]->activeVoxelCount() <
        static_cast<openvdb::Index64>(o->GetNumberOfPoints()));
    }
  }
}

TEST_CASE("VDB several grids in one file with selection and the query API", "[vdbio]")
{
  const int extent[6] = { 2, 15, 0, 11, -4, 6 };
  auto image = SparseRandom(11, extent, 1);
  auto vec = SparseRandom(12, extent, 3);
  vec->GetPointData()->GetScalars()->SetName("colour");
  image->GetPointData()->AddArray(vec->GetPointData()->GetScalars());
  auto other = SparseRandom(13, extent, 1);
  other->GetPointData()->GetScalars()->SetName("saliency");
  image->GetPointData()->AddArray(other->GetPointData()->GetScalars());
  vtkNew<vtkFloatArray> pair; // 2 components: skipped with a warning by default
  pair->SetName("pair");
  pair->SetNumberOfComponents(2);
  pair->SetNumberOfTuples(image->GetNumberOfPoints());
  pair->Fill(1.0);
  image->GetPointData()->AddArray(pair);

  const std::string file = Scratch("several.vdb");
  {
    vtkNew<vtkObscuranceVDBWriter> writer;
    EventCounter events(writer);
    writer->SetInputData(image);
    writer->SetFileName(file.c_str());
    REQUIRE(writer->Write() == 1);
    CHECK(events.Errors == 0);
    CHECK(events.Warnings == 1);
    CHECK(events.LastWarning.find("pair") != std::string::npos);
  }
  vtkNew<vtkObscuranceVDBReader> reader;
  reader->SetFileName(file.c_str());
  reader->UpdateInformation();
  REQUIRE(reader->GetNumberOfFileGrids() == 3);
  CHECK(std::string(reader->GetFileGridName(0)) == "scalars");
  CHECK(std::string(reader->GetFileGridName(1)) == "colour");
  CHECK(std::string(reader->GetFileGridName(2)) == "saliency");
  CHECK(std::string(reader->GetFileGridType(0)) == "float");
  CHECK(std::string(reader->GetFileGridType(1)) == "vec3s");
  CHECK(reader->GetFileGridNumberOfComponents(0) == 1);
  CHECK(reader->GetFileGridNumberOfComponents(1) == 3);
  CHECK(reader->GetFileGridName(3) == nullptr);
  CHECK(reader->GetFileGridType(-1) == nullptr);
  CHECK(reader->HasFileGrid("saliency"));
  CHECK_FALSE(reader->HasFileGrid("pair"));
  reader->Update();
  vtkImageData* all = reader->GetOutput();
  CHECK(all->GetPointData()->GetNumberOfArrays() == 3);
  CHECK(std::string(all->GetPointData()->GetScalars()->GetName()) == "scalars");
  for (const char* name : { "scalars", "colour", "saliency" })
    CheckRoundTrip(image->GetPointData()->GetArray(name), all->GetPointData()->GetArray(name), 0);

  // A subset, in the given order, with the active scalars chosen by name.
  const auto r = Read(file,
    [](vtkObscuranceVDBReader* rd)
    {
      rd->AddGridName("colour");
      rd->SetScalarsGridName("saliency");
    });
  REQUIRE(r.Image);
  CHECK(r.Image->GetPointData()->GetNumberOfArrays() == 2);
  CHECK(std::string(r.Image->GetPointData()->GetScalars()->GetName()) == "saliency");
  CHECK(r.Image->GetPointData()->GetArray("scalars") == nullptr);
  CheckRoundTrip(
    image->GetPointData()->GetArray("colour"), r.Image->GetPointData()->GetArray("colour"), 0);

  // Writer selection: only the named arrays, in order; errors for wrong names/components.
  REQUIRE(Write(image, file,
            [](vtkObscuranceVDBWriter* w)
            {
              w->AddArrayName("saliency");
              w->AddArrayName("colour");
            })
            .Status == 1);
  vtkNew<vtkObscuranceVDBReader> order;
  order->SetFileName(file.c_str());
  order->UpdateInformation();
  REQUIRE(order->GetNumberOfFileGrids() == 2);
  CHECK(std::string(order->GetFileGridName(0)) == "saliency");
  CHECK(std::string(order->GetFileGridName(1)) == "colour");
  // Not the active scalars of the input: the reader takes the first float grid.
  const auto s = Read(file);
  REQUIRE(s.Image);
  CHECK(std::string(s.Image->GetPointData()->GetScalars()->GetName()) == "saliency");

  auto missing = Write(image, file, [](vtkObscuranceVDBWriter* w) { w->AddArrayName("nope"); });
  CHECK(missing.Status == 0);
  CHECK(missing.LastError.find("nope") != std::string::npos);
  auto two = Write(image, file, [](vtkObscuranceVDBWriter* w) { w->AddArrayName("pair"); });
  CHECK(two.Status == 0);
  CHECK(two.LastError.find("2 components") != std::string::npos);
}

TEST_CASE("VDB grids of different extents read into their union", "[vdbio]")
{
  // Two images of different extents, same lattice, written to one file by OpenVDB
  // (our writer writes one image): the reader's whole extent is the union.
  const int ea[6] = { 0, 9, 0, 9, 0, 9 }, eb[6] = { 5, 19, -3, 4, 8, 12 };
  auto a = SparseRandom(21, ea, 1);
  auto b = SparseRandom(22, eb, 1);
  const std::string fa = Scratch("a.vdb"), fb = Scratch("b.vdb"), both = Scratch("ab.vdb");
  REQUIRE(Write(a, fa).Status == 1);
  REQUIRE(Write(b, fb).Status == 1);
  auto ga = ReadWithOpenVDB(fa)->front();
  auto gb = ReadWithOpenVDB(fb)->front();
  ga->setName("a");
  gb->setName("b");
  openvdb::io::File(both).write({ ga, gb });

  const auto r = Read(both);
  REQUIRE(r.Image);
  int e[6];
  r.Image->GetExtent(e);
  const int expected[6] = { 0, 19, -3, 9, 0, 12 };
  CHECK(std::equal(e, e + 6, expected));
  vtkDataArray* ra = r.Image->GetPointData()->GetArray("a");
  vtkDataArray* rb = r.Image->GetPointData()->GetArray("b");
  REQUIRE(ra);
  REQUIRE(rb);
  vtkIdType bad = 0;
  for (int z = e[4]; z <= e[5]; ++z)
    for (int y = e[2]; y <= e[3]; ++y)
      for (int x = e[0]; x <= e[1]; ++x)
      {
        int ijk[3] = { x, y, z };
        const vtkIdType id = r.Image->ComputePointId(ijk);
        auto expect = [&](vtkImageData* src, const int* se)
        {
          const bool inside =
            x >= se[0] && x <= se[1] && y >= se[2] && y <= se[3] && z >= se[4] && z <= se[5];
          return inside ? src->GetScalarComponentAsDouble(x, y, z, 0) : 0.0;
        };
        bad += ra->GetTuple1(id) != expect(a, ea);
        bad += rb->GetTuple1(id) != expect(b, eb);
      }
  CHECK(bad == 0);
}

TEST_CASE("VDB background tolerance: voxels within it inactive and the others exact", "[vdbio]")
{
  const int extent[6] = { 0, 11, 0, 9, 0, 7 };
  auto engine = std::make_shared<std::mt19937>(31);
  // Values near the background 2 (noise) and far from it, and nearly constant blocks that
  // OpenVDB's own tolerance would merge into tiles.
  auto image = MakeImage(extent, VTK_FLOAT,
    [engine](int x, int, int, int)
    {
      std::uniform_real_distribution<double> u(-0.2, 0.2);
      return x < 4 ? 2.0 + u(*engine) : (x < 8 ? 5.0 + 0.01 * u(*engine) : 9.0 + u(*engine));
    });
  auto vec = MakeImage(
    extent, VTK_FLOAT,
    [engine](int x, int, int, int c)
    {
      // (2.05, 7, 2): first component within the tolerance, second not: active.
      std::uniform_real_distribution<double> u(-0.05, 0.05);
      return x < 6 ? 2.0 + u(*engine) : (c == 1 ? 7.0 : 2.0 + u(*engine));
    },
    3);
  vec->GetPointData()->GetScalars()->SetName("vec");
  image->GetPointData()->AddArray(vec->GetPointData()->GetScalars());

  for (double tolerance : { 0.0, 0.1, 0.25, 1e30 })
  {
    INFO("tolerance " << tolerance);
    const std::string file = Scratch("tolerance.vdb");
    REQUIRE(Write(image, file,
              [&](vtkObscuranceVDBWriter* w)
              {
                w->SetBackgroundValue(2.0);
                w->SetTolerance(tolerance);
              })
              .Status == 1);
    const auto r = Read(file);
    REQUIRE(r.Image);
    CheckRoundTrip(
      image->GetPointData()->GetScalars(), r.Image->GetPointData()->GetScalars(), 2.0, tolerance);
    CheckRoundTrip(image->GetPointData()->GetArray("vec"), r.Image->GetPointData()->GetArray("vec"),
      2.0, tolerance);
    // A huge tolerance leaves nothing active, and the extent is still the image's.
    if (tolerance == 1e30)
    {
      const auto grids = ReadWithOpenVDB(file);
      for (auto& g : *grids)
        CHECK(g->activeVoxelCount() == 0);
      int e[6];
      r.Image->GetExtent(e);
      CHECK(std::equal(e, e + 6, extent));
    }
  }
  vtkNew<vtkObscuranceVDBWriter> writer;
  writer->SetTolerance(-1.0);
  CHECK(writer->GetTolerance() == 0.0); // clamped
}

TEST_CASE("VDB round trip keeps NaN and infinities", "[vdbio]")
{
  const int extent[6] = { 0, 7, 0, 7, 0, 7 };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto image = MakeImage(extent, VTK_FLOAT,
    [&](int x, int y, int z, int)
    { return (x + y + z) % 5 == 0 ? nan : ((x * y) % 7 == 1 ? -inf : (z == 3 ? 4.0 : 0.0)); });
  auto vec = MakeImage(
    extent, VTK_FLOAT, [&](int x, int y, int, int c) { return (x == y && c == 1) ? nan : 0.0; }, 3);
  vec->GetPointData()->GetScalars()->SetName("vec");
  image->GetPointData()->AddArray(vec->GetPointData()->GetScalars());
  const std::string file = Scratch("nan.vdb");
  REQUIRE(Write(image, file).Status == 1);
  const auto r = Read(file);
  REQUIRE(r.Image);
  CheckRoundTrip(image->GetPointData()->GetScalars(), r.Image->GetPointData()->GetScalars(), 0.0);
  CheckRoundTrip(
    image->GetPointData()->GetArray("vec"), r.Image->GetPointData()->GetArray("vec"), 0.0);

  auto bad = Write(image, file, [&](vtkObscuranceVDBWriter* w) { w->SetBackgroundValue(nan); });
  CHECK(bad.Status == 0);
  CHECK(bad.LastError.find("BackgroundValue") != std::string::npos);
}

TEST_CASE("VDB round trip of a rotated image (direction matrix)", "[vdbio]")
{
  const int extent[6] = { -2, 9, 0, 6, 1, 5 };
  auto image = SparseRandom(41, extent, 1);
  image->SetSpacing(0.3, 0.7, 1.9);
  image->SetOrigin(5.0, -1.0, 2.0);
  const double c = std::cos(0.4), s = std::sin(0.4);
  const double rotation[9] = { c, -s, 0, s, c, 0, 0, 0, 1 }; // about z
  image->SetDirectionMatrix(rotation);
  const std::string file = Scratch("rotated.vdb");
  REQUIRE(Write(image, file).Status == 1);
  const auto r = Read(file);
  REQUIRE(r.Image);
  CheckRoundTrip(image->GetPointData()->GetScalars(), r.Image->GetPointData()->GetScalars(), 0.0);
  for (int k = 0; k < 3; ++k)
  {
    CHECK(r.Image->GetSpacing()[k] == Approx(image->GetSpacing()[k]).epsilon(1e-12));
    CHECK(r.Image->GetOrigin()[k] == Approx(image->GetOrigin()[k]).epsilon(1e-12));
  }
  for (int i = 0; i < 9; ++i)
    CHECK(r.Image->GetDirectionMatrix()->GetData()[i] == Approx(rotation[i]).margin(1e-12));
  // World positions agree voxel for voxel.
  auto grid = ReadWithOpenVDB(file)->front();
  const openvdb::Vec3d w = grid->indexToWorld(openvdb::Vec3d(9, 6, 5));
  double p[3];
  image->TransformIndexToPhysicalPoint(9, 6, 5, p);
  for (int k = 0; k < 3; ++k)
    CHECK(w[k] == Approx(p[k]).epsilon(1e-12));

  // A sheared direction matrix cannot be read back as an image: refused when writing.
  const double shear[9] = { 1, 0.5, 0, 0, 1, 0, 0, 0, 1 };
  image->SetDirectionMatrix(shear);
  auto sheared = Write(image, file);
  CHECK(sheared.Status == 0);
  CHECK(sheared.LastError.find("orthonormal") != std::string::npos);
}

TEST_CASE("VDB reader produces sub-extents", "[vdbio][valgrind]")
{
  const int extent[6] = { 0, 40, 0, 33, 0, 20 };
  auto image = SparseRandom(51, extent, 1);
  image->SetSpacing(1.0, 2.0, 0.5);
  const std::string file = Scratch("sub.vdb");
  REQUIRE(Write(image, file).Status == 1);
  vtkNew<vtkObscuranceVDBReader> reader;
  reader->SetFileName(file.c_str());
  reader->UpdateInformation();
  const int sub[6] = { 3, 29, 10, 10, 4, 19 };
  reader->UpdateExtent(sub);
  vtkImageData* out = reader->GetOutput();
  int e[6];
  out->GetExtent(e);
  REQUIRE(std::equal(e, e + 6, sub));
  vtkIdType bad = 0;
  for (int z = sub[4]; z <= sub[5]; ++z)
    for (int y = sub[2]; y <= sub[3]; ++y)
      for (int x = sub[0]; x <= sub[1]; ++x)
        bad += out->GetScalarComponentAsDouble(x, y, z, 0) !=
          static_cast<float>(image->GetScalarComponentAsDouble(x, y, z, 0));
  CHECK(bad == 0);
}

TEST_CASE("VDB reader on foreign OpenVDB files", "[vdbio][valgrind]")
{
  openvdb::initialize();
  const std::string file = Scratch("foreign.vdb");
  // A float grid with no VTK metadata, inactive voxels holding non-background values, a
  // tile, and an Int32Grid; extent = active bounding box.
  auto density = openvdb::FloatGrid::create(0.5f);
  density->setName("density");
  density->setTransform(openvdb::math::Transform::createLinearTransform(0.25));
  auto acc = density->getAccessor();
  acc.setValueOn(openvdb::Coord(-3, 4, 10), 7.0f);
  acc.setValueOn(openvdb::Coord(12, -6, 11), -1.0f);
  acc.setValueOff(openvdb::Coord(0, 0, 10), 99.0f); // inactive: must read as background
  density->tree().addTile(1, openvdb::Coord(0, 0, 16), 3.0f, true); // an active 8^3 tile
  auto labels = openvdb::Int32Grid::create(0);
  labels->setName("labels");
  labels->setTransform(density->transform().copy());
  labels->tree().setValueOn(openvdb::Coord(1, 1, 1), 3);
  openvdb::io::File(file).write({ density, labels });

  vtkNew<vtkObscuranceVDBReader> reader;
  EventCounter events(reader);
  reader->SetFileName(file.c_str());
  reader->Update();
  CHECK(events.Errors == 0);
  CHECK(events.Warnings == 1); // labels skipped
  CHECK(events.LastWarning.find("int32") != std::string::npos);
  CHECK(reader->GetNumberOfFileGrids() == 2);
  CHECK(std::string(reader->GetFileGridType(1)) == "int32");
  CHECK(reader->GetFileGridNumberOfComponents(1) == 0);
  vtkImageData* out = reader->GetOutput();
  int e[6];
  out->GetExtent(e);
  const int expected[6] = { -3, 12, -6, 7, 10, 23 };
  CHECK(std::equal(e, e + 6, expected));
  CHECK(out->GetSpacing()[0] == 0.25);
  CHECK(out->GetScalarComponentAsDouble(-3, 4, 10, 0) == 7.0);
  CHECK(out->GetScalarComponentAsDouble(12, -6, 11, 0) == -1.0);
  CHECK(out->GetScalarComponentAsDouble(0, 0, 10, 0) == 0.5);
  CHECK(out->GetScalarComponentAsDouble(5, 5, 20, 0) == 3.0);
  CHECK(out->GetScalarComponentAsDouble(5, 5, 12, 0) == 0.5);
  CHECK(std::string(out->GetPointData()->GetScalars()->GetName()) == "density");

  // Asked for by name, the Int32Grid is an error; so is a Vec3 grid as the scalars.
  auto asked = Read(file, [](vtkObscuranceVDBReader* r) { r->AddGridName("labels"); });
  CHECK_FALSE(asked.Image);
  CHECK(asked.LastError.find("int32") != std::string::npos);
  auto missing = Read(file, [](vtkObscuranceVDBReader* r) { r->AddGridName("velocity"); });
  CHECK_FALSE(missing.Image);
  CHECK(missing.LastError.find("velocity") != std::string::npos);
  CHECK(missing.LastError.find("density") != std::string::npos); // lists what is there

  auto velocity = openvdb::Vec3SGrid::create();
  velocity->setName("velocity");
  velocity->setTransform(density->transform().copy());
  velocity->tree().setValueOn(openvdb::Coord(0, 0, 0), openvdb::Vec3s(1, 2, 3));
  openvdb::io::File(file).write({ density, velocity });
  auto vecScalars =
    Read(file, [](vtkObscuranceVDBReader* r) { r->SetScalarsGridName("velocity"); });
  CHECK_FALSE(vecScalars.Image);
  CHECK(vecScalars.LastError.find("vec3s") != std::string::npos);

  // Transforms vtkImageData cannot hold, or that differ between grids.
  auto frustum = density->deepCopy();
  frustum->setTransform(openvdb::math::Transform::createFrustumTransform(
    openvdb::BBoxd(openvdb::Vec3d(0), openvdb::Vec3d(10)), 0.5, 1.0, 1.0));
  openvdb::io::File(file).write({ frustum });
  auto nonlinear = Read(file);
  CHECK_FALSE(nonlinear.Image);
  CHECK(nonlinear.LastError.find("not linear") != std::string::npos);

  auto sheared = density->deepCopy();
  openvdb::Mat4d m = openvdb::Mat4d::identity();
  m(1, 0) = 0.5;
  sheared->setTransform(openvdb::math::Transform::createLinearTransform(m));
  openvdb::io::File(file).write({ sheared });
  auto shear = Read(file);
  CHECK_FALSE(shear.Image);
  CHECK(shear.LastError.find("shear") != std::string::npos);

  auto coarse = density->deepCopy();
  coarse->setName("coarse");
  coarse->setTransform(openvdb::math::Transform::createLinearTransform(0.5));
  openvdb::io::File(file).write({ density, coarse });
  auto mixed = Read(file);
  CHECK_FALSE(mixed.Image);
  CHECK(mixed.LastError.find("transforms differ") != std::string::npos);
  auto one = Read(file, [](vtkObscuranceVDBReader* r) { r->AddGridName("coarse"); });
  REQUIRE(one.Image);
  CHECK(one.Image->GetSpacing()[1] == 0.5);

  // Nothing readable at all.
  openvdb::io::File(file).write({ labels });
  auto none = Read(file);
  CHECK_FALSE(none.Image);
  CHECK(none.LastError.find("no float or vec3s grid") != std::string::npos);
}

TEST_CASE("VDB bad input gives clear errors and no crash", "[vdbio][valgrind]")
{
  const int extent[6] = { 0, 4, 0, 4, 0, 4 };
  auto image = SparseRandom(61, extent, 1);

  auto missing = Read(Scratch("does-not-exist.vdb"));
  CHECK_FALSE(missing.Image);
  CHECK(missing.LastError.find("no such file") != std::string::npos);

  const std::string text = Scratch("foreign.txt");
  {
    std::ofstream(text) << "# vtk DataFile Version 3.0\nnot a vdb\n";
  }
  auto foreign = Read(text);
  CHECK_FALSE(foreign.Image);
  CHECK(foreign.LastError.find("not an OpenVDB file") != std::string::npos);
  CHECK_FALSE(vtkObscuranceVDBReader::CanReadFile(text.c_str()));
  const std::string empty = Scratch("empty.vdb");
  Save(empty, {}, 0);
  CHECK_FALSE(Read(empty).Image);

  auto noName = Read("");
  CHECK_FALSE(noName.Image);
  CHECK(noName.LastError.find("FileName") != std::string::npos);

  // The writer: no file name, an unwritable place, a non-image input, no input.
  auto noFile = Write(image, "");
  CHECK(noFile.Status == 0);
  CHECK(noFile.LastError.find("FileName") != std::string::npos);
  auto unwritable = Write(image, Scratch("no-such-dir/x.vdb"));
  CHECK(unwritable.Status == 0);
  CHECK(unwritable.Errors >= 1);
  vtkNew<vtkPolyData> poly;
  auto notImage = Write(poly, Scratch("poly.vdb"));
  CHECK(notImage.Status == 0);
  CHECK(notImage.LastError.find("not a vtkImageData") != std::string::npos);
  {
    vtkNew<vtkObscuranceVDBWriter> writer;
    EventCounter events(writer);
    writer->SetFileName(Scratch("none.vdb").c_str());
    CHECK(writer->Write() == 0);
    CHECK(events.Errors >= 1);
  }
  vtkNew<vtkImageData> noArrays;
  noArrays->SetDimensions(3, 3, 3);
  auto nothing = Write(noArrays, Scratch("nothing.vdb"));
  CHECK(nothing.Status == 0);
  CHECK(nothing.LastError.find("Nothing to write") != std::string::npos);
}

TEST_CASE("VDB truncated and bit-flipped files are refused", "[vdbio][corrupt]")
{
  // A file with a float and a vec3 grid of a small phantom (a few kB).
  vtkNew<vtkImageCubePhantomSource> cube;
  cube->SetSize(16);
  cube->Update();
  vtkNew<vtkImageData> image;
  image->DeepCopy(cube->GetOutput());
  auto vec = SparseRandom(71, image->GetExtent(), 3);
  vec->GetPointData()->GetScalars()->SetName("colour");
  image->GetPointData()->AddArray(vec->GetPointData()->GetScalars());
  const std::string good = Scratch("good.vdb"), bad = Scratch("bad.vdb");
  REQUIRE(Write(image, good).Status == 1);
  const auto original = Read(good);
  REQUIRE(original.Image);
  const std::vector<char> bytes = Bytes(good);
  INFO("file size " << bytes.size());
  REQUIRE(bytes.size() > 1000);

  // Offsets: every byte of the header and metadata, then evenly spread, then the end.
  std::vector<std::size_t> cuts;
  for (std::size_t i = 0; i < std::min<std::size_t>(bytes.size(), 400); ++i)
    cuts.push_back(i);
  for (std::size_t i = 400; i < bytes.size(); i += std::max<std::size_t>(1, bytes.size() / 300))
    cuts.push_back(i);
  cuts.push_back(bytes.size() - 1);

  for (bool verify : { true, false })
  {
    int refused = 0, crashes = 0;
    for (std::size_t cut : cuts)
    {
      Save(bad, bytes, cut);
      const auto r = Read(bad, [&](vtkObscuranceVDBReader* rd) { rd->SetVerifyChecksum(verify); });
      if (!r.Image)
      {
        ++refused;
        crashes += r.Errors == 0; // a failure must say why
      }
    }
    INFO("verify checksum " << verify);
    CHECK(crashes == 0);
    // Every truncation is caught: by the checksum, or by the header walk without it.
    CHECK(refused == static_cast<int>(cuts.size()));
  }

  // Flipped bits: with the checksum every flip is refused or (a flip in the checksum's
  // own record name, which makes the file look foreign) reads the original data.  Flips in
  // files without a checksum: "VDB damaged foreign files are refused or read as OpenVDB
  // reads them" below.
  std::mt19937 engine(2008);
  std::vector<std::pair<std::size_t, int>> flips;
  for (std::size_t i = 0; i < std::min<std::size_t>(bytes.size(), 300); ++i)
    flips.emplace_back(i, static_cast<int>(engine() % 8));
  for (int n = 0; n < 300; ++n)
    flips.emplace_back(engine() % bytes.size(), static_cast<int>(engine() % 8));
  {
    const bool verify = true;
    // Flips in the checksum record itself (before its end) may make the file look foreign.
    const std::string name = "vtk_file_checksum";
    const auto at = std::search(bytes.begin(), bytes.end(), name.begin(), name.end());
    REQUIRE(at != bytes.end());
    const std::size_t recordEnd = static_cast<std::size_t>(at - bytes.begin()) + name.size() + 4 +
      6 + 4 + 16; // type name length, "string", value size, 16 digits
    int refused = 0, silent = 0, unexplained = 0, lateAccepted = 0;
    for (const auto& flip : flips)
    {
      std::vector<char> copy = bytes;
      copy[flip.first] = static_cast<char>(copy[flip.first] ^ (1 << flip.second));
      Save(bad, copy, copy.size());
      const auto r = Read(bad, [&](vtkObscuranceVDBReader* rd) { rd->SetVerifyChecksum(verify); });
      if (!r.Image)
      {
        ++refused;
        unexplained += r.Errors == 0;
      }
      else
      {
        silent += !SameArrays(r.Image, original.Image);
        lateAccepted += flip.first >= recordEnd;
      }
    }
    INFO("verify checksum " << verify << ": " << refused << " refused, " << silent
                            << " read as other data, of " << flips.size());
    CHECK(unexplained == 0);
    CHECK(silent == 0);
    CHECK(lateAccepted == 0); // every flip past the checksum record is refused
  }
}

namespace
{
// One test case per volume, so that each absent file shows as one skipped ctest entry.
void CheckRealVolumeRoundTrip(const char* name)
{
  const std::string path = ObscuranceTest::DataFile(name);
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    OBSCURANCE_SKIP(path << " is absent (the real volumes are optional; set OBSCURANCE_DATA_DIR)");
  }
  vtkNew<vtkXMLImageDataReader> xml;
  xml->SetFileName(path.c_str());
  xml->Update();
  vtkImageData* image = xml->GetOutput();
  const std::string file = Scratch("real.vdb");
  REQUIRE(Write(image, file).Status == 1);
  const auto r = Read(file);
  REQUIRE(r.Image);
  CheckRoundTrip(image->GetPointData()->GetScalars(), r.Image->GetPointData()->GetScalars(), 0.0);
  for (int k = 0; k < 3; ++k)
    CHECK(r.Image->GetSpacing()[k] == Approx(image->GetSpacing()[k]).epsilon(1e-12));
}
}

TEST_CASE("VDB round trip of the real volume tooth.vti", "[vdbio][data]")
{
  CheckRealVolumeRoundTrip("tooth.vti");
}

TEST_CASE("VDB round trip of the real volume headsq_quarter_ct.vti", "[vdbio][data]")
{
  CheckRealVolumeRoundTrip("headsq_quarter_ct.vti");
}

TEST_CASE("VDB round trip of the real volume hydrogen_orbital.vti", "[vdbio][data]")
{
  CheckRealVolumeRoundTrip("hydrogen_orbital.vti");
}

namespace
{
// Foreign files for the tree walk (vtkObscuranceVDBTreeLayout): grids written by OpenVDB
// itself, no checksum.  Leaves of every mask-compression case of io::writeCompressedValues
// (inactive values: all background, all -background, one other value, a mix of +/-
// background, background and one other, two others, more than two), dense leaves, and
// tiles at every level (an inactive root tile, active tiles of the two internal levels).
template <typename GridT>
typename GridT::Ptr ForeignGrid(const std::string& name, unsigned seed, bool dense, bool bigTile)
{
  using ValueT = typename GridT::ValueType;
  std::mt19937 engine(seed);
  std::uniform_real_distribution<float> u(-50.0f, 50.0f);
  const ValueT bg = ValueT(0.5f);
  auto grid = GridT::create(bg);
  grid->setName(name);
  grid->setTransform(openvdb::math::Transform::createLinearTransform(0.5));
  auto acc = grid->getAccessor();
  // One leaf per inactive-value pattern, 8 voxels apart along x.
  for (int pattern = 0; pattern < 7; ++pattern)
  {
    const openvdb::Coord origin(8 * pattern, 0, 0);
    const ValueT other1 = ValueT(float(3 + pattern)), other2 = ValueT(float(-7 - pattern));
    for (int i = 0; i < 512; ++i)
    {
      const openvdb::Coord ijk = origin + openvdb::Coord(i >> 6, (i >> 3) & 7, i & 7);
      ValueT inactive = bg;
      switch (pattern)
      {
        case 1:
          inactive = -bg;
          break;
        case 2:
          inactive = other1;
          break;
        case 3:
          inactive = (i & 1) ? bg : -bg;
          break;
        case 4:
          inactive = (i & 1) ? bg : other1;
          break;
        case 5:
          inactive = (i & 1) ? other2 : other1;
          break;
        case 6:
          inactive = ValueT(float(i % 5));
          break;
        default:
          break;
      }
      if (i % 9 == 0)
        acc.setValueOn(ijk, ValueT(u(engine)));
      else
        acc.setValueOff(ijk, inactive);
    }
  }
  // Scattered voxels, negative coordinates too (other internal nodes).
  for (int n = 0; n < 40; ++n)
  {
    const openvdb::Coord ijk(
      int(engine() % 72) - 8, int(engine() % 72) - 8, int(engine() % 72) - 8);
    acc.setValueOn(ijk, ValueT(u(engine)));
  }
  if (dense)
    for (int z = 0; z < 20; ++z)
      for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20; ++x)
          acc.setValueOn(openvdb::Coord(40 + x, 30 + y, 30 + z), ValueT(u(engine)));
  // Tiles at every level: an inactive root tile (4096^3), a 128^3 tile of the top internal
  // level (active only in bigTile files, which are read in part), an active 8^3 tile.
  grid->tree().addTile(3, openvdb::Coord(4096, 0, 0), ValueT(2.0f), false);
  grid->tree().addTile(2, openvdb::Coord(-128, -128, -128), ValueT(4.0f), bigTile);
  grid->tree().addTile(1, openvdb::Coord(16, 16, 16), ValueT(-6.0f), true);
  return grid;
}

// What vtkObscuranceVDBReader must give for a grid: active values, background elsewhere.
template <typename GridT>
vtkIdType CountMismatches(const GridT& grid, vtkDataArray* array, const int extent[6])
{
  auto acc = grid.getConstAccessor();
  const int nc = array->GetNumberOfComponents();
  const auto* values = vtkArrayDownCast<vtkFloatArray>(array)->GetPointer(0);
  vtkIdType mismatches = 0, t = 0;
  for (int z = extent[4]; z <= extent[5]; ++z)
    for (int y = extent[2]; y <= extent[3]; ++y)
      for (int x = extent[0]; x <= extent[1]; ++x, ++t)
      {
        const openvdb::Coord ijk(x, y, z);
        const auto v = acc.isValueOn(ijk) ? acc.getValue(ijk) : grid.background();
        const float* p = reinterpret_cast<const float*>(&v);
        // Bit for bit: a damaged file may hold NaNs.
        mismatches += std::memcmp(values + nc * t, p, sizeof(float) * nc) != 0;
      }
  return mismatches;
}

struct ForeignCase
{
  const char* Name;
  std::uint32_t Compression;
  bool Half;
};

const ForeignCase ForeignCases[] = { { "none", openvdb::io::COMPRESS_NONE, false },
  { "zip", openvdb::io::COMPRESS_ZIP, false },
  { "active mask", openvdb::io::COMPRESS_ACTIVE_MASK, false },
  { "zip + active mask", openvdb::io::COMPRESS_ZIP | openvdb::io::COMPRESS_ACTIVE_MASK, false },
  { "blosc", openvdb::io::COMPRESS_BLOSC, false },
  { "blosc + active mask", openvdb::io::COMPRESS_BLOSC | openvdb::io::COMPRESS_ACTIVE_MASK, false },
  { "half", openvdb::io::COMPRESS_NONE, true },
  { "half + zip + active mask", openvdb::io::COMPRESS_ZIP | openvdb::io::COMPRESS_ACTIVE_MASK,
    true },
  { "half + blosc + active mask", openvdb::io::COMPRESS_BLOSC | openvdb::io::COMPRESS_ACTIVE_MASK,
    true } };

void WriteForeign(
  const std::string& file, const openvdb::GridPtrVec& grids, std::uint32_t compression)
{
  openvdb::io::File out(file);
  out.setCompression(compression);
  out.write(grids);
  out.close();
}
}

TEST_CASE("VDB tree walk accepts foreign files of every compression", "[vdbio][foreign]")
{
  openvdb::initialize();
  for (const ForeignCase& fc : ForeignCases)
  {
    for (bool dense : { false, true })
    {
      for (bool bigTile : { false, true })
      {
        INFO("compression " << fc.Name << (dense ? ", dense" : ", sparse")
                            << (bigTile ? ", active 128^3 tile, read in part" : ""));
        auto density = ForeignGrid<openvdb::FloatGrid>("density", 11, dense, bigTile);
        auto velocity = ForeignGrid<openvdb::Vec3SGrid>("velocity", 12, dense, bigTile);
        auto sparse = ForeignGrid<openvdb::FloatGrid>("sparse", 13, false, bigTile);
        for (auto* g : { static_cast<openvdb::GridBase*>(density.get()),
               static_cast<openvdb::GridBase*>(velocity.get()),
               static_cast<openvdb::GridBase*>(sparse.get()) })
          g->setSaveFloatAsHalf(fc.Half);
        // An instance: a second grid sharing density's tree.
        auto instance = density->copyGrid();
        instance->setName("instance");
        const std::string file = Scratch("foreign-walk.vdb");
        WriteForeign(file, { density, velocity, sparse, instance }, fc.Compression);

        // The whole grids, or (with the big tile) a box around everything but most of the
        // tile: OpenVDB then seeks over the leaves outside it, with the delayed-load
        // metadata the walk checked.
        vtkNew<vtkObscuranceVDBReader> reader;
        EventCounter events(reader);
        reader->SetFileName(file.c_str());
        reader->UpdateInformation();
        int extent[6] = { -8, 63, -8, 63, -8, 63 }, whole[6];
        reader->GetOutputInformation(0)->Get(
          vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
        for (int k = 0; k < 6; k += 2)
        {
          extent[k] = std::max(extent[k], whole[k]);
          extent[k + 1] = std::min(extent[k + 1], whole[k + 1]);
        }
        if (bigTile)
          reader->UpdateExtent(extent);
        else
          reader->Update();
        INFO(events.LastError);
        REQUIRE(events.Errors == 0);
        vtkImageData* image = reader->GetOutput();
        image->GetExtent(extent);
        REQUIRE(image->GetNumberOfPoints() > 0);
        // The values OpenVDB itself reads (half floats are rounded when written), and for
        // full floats the values written.
        const auto reference = ReadWithOpenVDB(file);
        std::map<std::string, openvdb::GridBase::Ptr> byName;
        for (const auto& g : *reference)
          byName[g->getName()] = g;
        REQUIRE(byName.size() == 4);
        vtkPointData* pd = image->GetPointData();
        CHECK(CountMismatches(*openvdb::gridPtrCast<openvdb::FloatGrid>(byName["density"]),
                pd->GetArray("density"), extent) == 0);
        CHECK(CountMismatches(*openvdb::gridPtrCast<openvdb::FloatGrid>(byName["instance"]),
                pd->GetArray("instance"), extent) == 0);
        CHECK(CountMismatches(*openvdb::gridPtrCast<openvdb::Vec3SGrid>(byName["velocity"]),
                pd->GetArray("velocity"), extent) == 0);
        CHECK(CountMismatches(*openvdb::gridPtrCast<openvdb::FloatGrid>(byName["sparse"]),
                pd->GetArray("sparse"), extent) == 0);
        if (!fc.Half)
        {
          CHECK(CountMismatches(*density, pd->GetArray("density"), extent) == 0);
          CHECK(CountMismatches(*velocity, pd->GetArray("velocity"), extent) == 0);
          CHECK(CountMismatches(*sparse, pd->GetArray("sparse"), extent) == 0);
        }
      }
    }
  }
}

TEST_CASE("VDB tree walk refuses a chunk larger than its node", "[vdbio][corrupt]")
{
  // The OpenVDB 10 heap overflow (Testing/Fuzz/regressions/VDBReader/
  // openvdb-heap-overflow-bloscFromStream): an uncompressed chunk, stored with a negative
  // size, that claims more bytes than its node holds.  Random values do not zip smaller,
  // so every leaf of a dense grid is such a chunk, of -2048 bytes.
  openvdb::initialize();
  auto grid = openvdb::FloatGrid::create(0.0f);
  grid->setName("density");
  std::mt19937 engine(5);
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x)
      {
        // Random sign, exponent and mantissa: incompressible finite floats.
        const std::uint32_t bits = (engine() & 0x807fffffu) | ((1 + engine() % 254) << 23);
        float value;
        std::memcpy(&value, &bits, 4);
        grid->tree().setValueOn(openvdb::Coord(x, y, z), value);
      }
  for (std::uint32_t compression : { openvdb::io::COMPRESS_ZIP | openvdb::io::COMPRESS_ACTIVE_MASK,
         openvdb::io::COMPRESS_BLOSC | openvdb::io::COMPRESS_ACTIVE_MASK })
  {
    INFO("compression " << compression);
    const std::string file = Scratch("overflow.vdb");
    WriteForeign(file, { grid }, compression);
    std::vector<char> bytes = Bytes(file);
    // The leaf's chunk: its size field, -2048 (zip, uncompressed) or the size of the blosc
    // buffer that follows.
    std::int64_t stored = 0;
    std::size_t at = 0;
    for (std::size_t i = 0; i + 8 <= bytes.size(); ++i)
    {
      std::int64_t v;
      std::memcpy(&v, &bytes[i], 8);
      std::uint32_t nbytes = 0, cbytes = 0; // a blosc header's sizes
      if (v > 16 && i + 8 + 16 <= bytes.size())
      {
        std::memcpy(&nbytes, &bytes[i + 8 + 4], 4);
        std::memcpy(&cbytes, &bytes[i + 8 + 12], 4);
      }
      if (v == -2048 || (nbytes == 2048 && std::int64_t(cbytes) == v))
      {
        stored = v;
        at = i;
      }
    }
    REQUIRE(stored != 0);
    const std::int64_t claimed = -(2048 + 5373);
    std::memcpy(&bytes[at], &claimed, 8);
    const std::string bad = Scratch("overflow-bad.vdb");
    Save(bad, bytes, bytes.size());
    const auto r = Read(bad);
    CHECK_FALSE(r.Image);
    CHECK(r.LastError.find("refusing grid 'density': chunk at byte " + std::to_string(at) +
            " claims 7421 bytes, the node holds 2048") != std::string::npos);
    // A compressed size larger than the node can need is refused before any allocation.
    const std::int64_t huge = std::int64_t(1) << 40;
    std::memcpy(&bytes[at], &huge, 8);
    Save(bad, bytes, bytes.size());
    const auto h = Read(bad);
    CHECK_FALSE(h.Image);
    CHECK(h.LastError.find("claims 1099511627776 compressed bytes") != std::string::npos);
  }
}

TEST_CASE("VDB damaged foreign files are refused or read as OpenVDB reads them", "[vdbio][corrupt]")
{
  // Small foreign files of each kind, truncated at every length, and with single bit flips
  // and byte overwrites all over.  Without a checksum a damaged voxel value cannot be told
  // from a good one, so an accepted file must read exactly as OpenVDB itself reads it (the
  // walk guarantees that OpenVDB can).  Never a crash (a flipped top bit of a node origin
  // crashed OpenVDB's parallel dense copy, now refused); each read bounded (ctest TIMEOUT of
  // the unit tests).
  openvdb::initialize();
  // Active-mask compression keeps them small (a few kB: uncompressed internal nodes alone
  // take 128 kB for floats); the other settings are read whole by the test above.
  // One grid a file, with active-mask compression, keeps them small (about 10 kB, most of
  // it the top internal node's two 4 kB masks; uncompressed internal nodes alone would take
  // 128 kB); the other settings are read whole by the tests above.
  struct Kind
  {
    ForeignCase Case;
    bool Vector;
  };
  const Kind kinds[] = { { ForeignCases[2], false }, { ForeignCases[3], true },
    { ForeignCases[5], false }, { ForeignCases[8], true } };
  for (const Kind& kind : kinds)
  {
    const ForeignCase& fc = kind.Case;
    INFO("compression " << fc.Name << (kind.Vector ? ", Vec3SGrid" : ", FloatGrid"));
    std::mt19937 engine(17);
    std::uniform_real_distribution<float> u(-5.0f, 5.0f);
    openvdb::GridBase::Ptr base;
    if (kind.Vector)
    {
      auto velocity = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
      for (int n = 0; n < 6; ++n)
      {
        const openvdb::Coord ijk(int(engine() % 20), int(engine() % 20), int(engine() % 20));
        velocity->tree().setValueOn(ijk, openvdb::Vec3s(u(engine), u(engine), u(engine)));
        velocity->tree().setValueOff(ijk.offsetBy(1, 0, 0), openvdb::Vec3s(u(engine)));
      }
      velocity->tree().addTile(1, openvdb::Coord(24, 0, 0), openvdb::Vec3s(3.0f), true);
      base = velocity;
    }
    else
    {
      auto density = openvdb::FloatGrid::create(0.5f);
      for (int n = 0; n < 6; ++n)
      {
        const openvdb::Coord ijk(int(engine() % 20), int(engine() % 20), int(engine() % 20));
        density->tree().setValueOn(ijk, u(engine));
        density->tree().setValueOff(ijk.offsetBy(1, 0, 0), u(engine));
      }
      density->tree().addTile(1, openvdb::Coord(24, 0, 0), 3.0f, true);
      base = density;
    }
    base->setName("density");
    base->setSaveFloatAsHalf(fc.Half);
    const std::string good = Scratch("damage-good.vdb"), bad = Scratch("damage-bad.vdb");
    WriteForeign(good, { base }, fc.Compression);
    const auto original = Read(good);
    REQUIRE(original.Image);
    const std::vector<char> bytes = Bytes(good);
    INFO("file size " << bytes.size());

    // Every truncation is refused, with a reason.
    int truncatedRead = 0, unexplained = 0;
    for (std::size_t cut = 0; cut < bytes.size(); ++cut)
    {
      Save(bad, bytes, cut);
      const auto r = Read(bad);
      truncatedRead += r.Image != nullptr;
      unexplained += !r.Image && r.Errors == 0;
    }
    CHECK(truncatedRead == 0);
    CHECK(unexplained == 0);

    std::vector<std::pair<std::size_t, std::function<char(char)>>> damage;
    // Every byte of the header, metadata, transform and root node (the first 600), then
    // every 5th byte: one random bit flipped; a random value every 15th byte, the top bit
    // flipped every 35th (sizes and counts are little-endian: their top bytes matter most).
    for (std::size_t i = 0; i < bytes.size(); ++i)
    {
      if (i < 600 || i % 5 == 0)
      {
        const int bit = static_cast<int>(engine() % 8);
        damage.emplace_back(i, [bit](char c) { return static_cast<char>(c ^ (1 << bit)); });
      }
      if (i % 15 == 0)
      {
        const char value = static_cast<char>(engine() % 256);
        damage.emplace_back(i, [value](char) { return value; });
      }
      if (i % 35 == 0)
        damage.emplace_back(i, [](char c) { return static_cast<char>(c ^ 0x80); });
    }
    int refused = 0, accepted = 0, differs = 0, openvdbDisagrees = 0;
    unexplained = 0;
    for (const auto& d : damage)
    {
      std::vector<char> copy = bytes;
      copy[d.first] = d.second(copy[d.first]);
      if (copy[d.first] == bytes[d.first])
        continue;
      Save(bad, copy, copy.size());
      const auto r = Read(bad);
      if (!r.Image)
      {
        ++refused;
        unexplained += r.Errors == 0;
        continue;
      }
      ++accepted;
      const bool same = SameArrays(r.Image, original.Image);
      differs += !same;

      // Compare with OpenVDB's own reading of the damaged file.
      openvdb::GridPtrVecPtr grids;
      try
      {
        grids = ReadWithOpenVDB(bad);
      }
      catch (const std::exception&)
      {
        ++openvdbDisagrees; // the walk accepted what OpenVDB refuses
        continue;
      }
      int e[6];
      r.Image->GetExtent(e);
      for (const auto& g : *grids)
      {
        vtkDataArray* a = r.Image->GetPointData()->GetArray(g->getName().c_str());
        if (!a)
        {
          ++openvdbDisagrees;
          continue;
        }
        const vtkIdType bad1 = g->isType<openvdb::FloatGrid>()
          ? CountMismatches(*openvdb::gridPtrCast<openvdb::FloatGrid>(g), a, e)
          : CountMismatches(*openvdb::gridPtrCast<openvdb::Vec3SGrid>(g), a, e);
        openvdbDisagrees += bad1 != 0;
      }
    }
    INFO(refused << " refused, " << accepted << " accepted (" << differs
                 << " with other values), of " << damage.size());
    CHECK(unexplained == 0);
    CHECK(openvdbDisagrees == 0);
    CHECK(refused > 0);
  }
}

TEST_CASE("VDB index extents up to +-2^30", "[vdbio][limits]")
{
  // OpenVDB's parallel dense copy overflows beyond +-2^30 (docs/robustness.md): the last
  // voxels inside read and write; one voxel further is refused by the reader and the writer.
  openvdb::initialize();
  const int limit = 1 << 30;
  const std::string file = Scratch("far.vdb");
  // A foreign file with voxels at (x, 0, 0) and `second`.
  auto writeVoxels = [&](int x, const openvdb::Coord& second, float secondValue)
  {
    auto grid = openvdb::FloatGrid::create(0.0f);
    grid->setName("density");
    grid->tree().setValueOn(openvdb::Coord(x, 0, 0), 1.0f);
    grid->tree().setValueOn(second, secondValue);
    WriteForeign(file, { grid }, openvdb::io::COMPRESS_ZIP | openvdb::io::COMPRESS_ACTIVE_MASK);
  };
  for (int x : { limit - 2, -limit })
  {
    INFO("voxel at x = " << x);
    writeVoxels(x, openvdb::Coord(x + 1, 3, 2), 2.0f);
    const auto r = Read(file);
    REQUIRE(r.Image);
    CHECK(r.Image->GetScalarComponentAsDouble(x, 0, 0, 0) == 1.0);
    CHECK(r.Image->GetScalarComponentAsDouble(x + 1, 3, 2, 0) == 2.0);
    CHECK(Write(r.Image, Scratch("far-back.vdb")).Status == 1);
  }
  for (int x : { limit - 1, -limit - 2 })
  {
    INFO("voxel at x = " << x);
    writeVoxels(x, openvdb::Coord(x + 1, 0, 0), 1.0f);
    const auto r = Read(file);
    CHECK_FALSE(r.Image);
    CHECK(r.LastError.find("beyond the +-2^30") != std::string::npos);
  }
  const int extent[6] = { limit - 2, limit, 0, 1, 0, 1 };
  auto image = SparseRandom(3, extent, 1);
  const auto w = Write(image, Scratch("far-image.vdb"));
  CHECK(w.Status == 0);
  CHECK(w.LastError.find("beyond the +-2^30") != std::string::npos);
}
