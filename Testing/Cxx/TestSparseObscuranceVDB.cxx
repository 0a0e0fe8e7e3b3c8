// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSparseImageObscurance::WriteVDB read back with OpenVDB itself: the grid, its active
// voxels, values, background and index-to-world transform.  Built only with OpenVDB.
#include "ObscuranceTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObscuranceVDBReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSparseImageObscurance.h"
#include "vtksys/SystemTools.hxx"

#include <catch2/catch.hpp>

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>

#include <random>

TEST_CASE("sparse obscurance: WriteVDB writes a FloatGrid that OpenVDB reads back", "[valgrind]")
{
  REQUIRE(vtkSparseImageObscurance::HasVDBSupport());
  std::mt19937 engine(5);
  const int extent[6] = { -2, 9, 3, 12, 0, 7 };
  const double spacing[3] = { 0.5, 1.0, 2.0 };
  const double origin[3] = { 10.0, -3.0, 1.5 };
  auto image = ObscuranceTest::MakeImage(
    extent, VTK_UNSIGNED_CHAR,
    [&](int, int, int, int) { return engine() % 4 == 0 ? 1.0 + engine() % 3 : 0.0; }, 1, spacing,
    origin);
  image->SetDirectionMatrix(0, 0, 1, 1, 0, 0, 0, 1, 0);
  vtkNew<vtkSparseImageObscurance> sparse;
  sparse->SetInputData(image);
  sparse->SetMaxDistance(4.0);
  sparse->SetInactiveValue(0.75f);
  sparse->Update();
  vtkPolyData* out = sparse->GetOutput();
  REQUIRE(out->GetNumberOfPoints() > 50);

  const std::string folder = vtksys::SystemTools::GetCurrentWorkingDirectory();
  const std::string path = folder + "/TestSparseObscuranceVDB.vdb";
  REQUIRE(sparse->WriteVDB(path.c_str()));

  openvdb::initialize();
  openvdb::io::File file(path);
  file.open();
  // The grid has the filters' array name, so that the reader gives the array the shading finds.
  openvdb::GridBase::Ptr base = file.readGrid("Obscurance");
  file.close();
  auto grid = openvdb::gridPtrCast<openvdb::FloatGrid>(base);
  REQUIRE(grid);
  CHECK(grid->background() == 0.75f);
  CHECK(static_cast<vtkIdType>(grid->activeVoxelCount()) == out->GetNumberOfPoints());
  CHECK(grid->metaValue<double>("threshold") == 0.0);
  CHECK(grid->metaValue<int32_t>("number_of_directions") == 42);

  vtkDataArray* values = out->GetPointData()->GetArray("Obscurance");
  vtkDataArray* index = out->GetPointData()->GetArray("VoxelIndex");
  auto accessor = grid->getConstAccessor();
  double worstValue = 0.0, worstPosition = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    const openvdb::Coord ijk(static_cast<int>(index->GetComponent(i, 0)),
      static_cast<int>(index->GetComponent(i, 1)), static_cast<int>(index->GetComponent(i, 2)));
    CHECK(accessor.isValueOn(ijk));
    worstValue = std::max(worstValue, std::abs(accessor.getValue(ijk) - values->GetTuple1(i)));
    const openvdb::Vec3d world = grid->indexToWorld(ijk);
    double expected[3];
    int voxel[3] = { ijk.x(), ijk.y(), ijk.z() };
    image->TransformIndexToPhysicalPoint(voxel, expected);
    for (int c = 0; c < 3; ++c)
    {
      worstPosition = std::max(worstPosition, std::abs(world[c] - expected[c]));
    }
  }
  CHECK(worstValue == 0.0);
  CHECK(worstPosition <= 1e-9);
  // An inactive voxel reads as the background.
  CHECK(accessor.getValue(openvdb::Coord(1000, 1000, 1000)) == 0.75f);
  vtksys::SystemTools::RemoveFile(path);
}

TEST_CASE("sparse obscurance: WriteVDB read back gives the array the shading looks for")
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(12, 10, 8);
  image->AllocateScalars(VTK_FLOAT, 1);
  auto* v = static_cast<float*>(image->GetScalarPointer());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    v[i] = static_cast<float>((i * 7) % 5);
  }
  vtkNew<vtkSparseImageObscurance> sparse;
  sparse->SetInputData(image);
  sparse->SetNumberOfDirections(12);
  sparse->Update();
  const std::string path =
    vtksys::SystemTools::GetCurrentWorkingDirectory() + "/TestSparseObscuranceVDBName.vdb";
  REQUIRE(sparse->WriteVDB(path.c_str()));
  vtkNew<vtkObscuranceVDBReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  // vtkObscuranceVolumeShading's default ObscuranceArrayName, the CLI's input obscurance.
  CHECK(reader->GetOutput()->GetPointData()->GetArray("Obscurance") != nullptr);
  CHECK(reader->GetOutput()->GetPointData()->GetArray("obscurance") == nullptr);
}
