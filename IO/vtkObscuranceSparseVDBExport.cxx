// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSparseImageObscurance::WriteVDB's OpenVDB side.  Obscurance::Filters needs nothing beyond
// VTK, so the writing lives here and is registered with the filter (vtkSparseObscuranceVDB.h)
// when this library loads.
#include "vtkSparseObscuranceVDB.h"

#include "obscurance/Settings.h" // ObscuranceArrayName

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>

#include <exception>
#include <string>

namespace
{
/// One FloatGrid named as the filters name their array ("Obscurance", so that the VDB reader
/// gives the array the shading and the programs look for): the active voxels at their structured
/// indices, the image's index-to-world transform, the filter's parameters as metadata.
bool WriteSparseObscurance(
  const char* fileName, const vtkSparseObscuranceVDB::Grid& grid, std::string& error)
{
  try
  {
    openvdb::initialize();
    openvdb::FloatGrid::Ptr out = openvdb::FloatGrid::create(grid.Background);
    out->setName(obscurance::ObscuranceArrayName);
    // Index to world: origin + direction * diag(spacing) * ijk.  OpenVDB multiplies row
    // vectors, so the matrix is the transpose with the translation in the last row.
    openvdb::math::Mat4d m = openvdb::math::Mat4d::identity();
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        m(c, r) = grid.Direction[3 * r + c] * grid.Spacing[c];
      }
      m(3, r) = grid.Origin[r];
    }
    out->setTransform(openvdb::math::Transform::createLinearTransform(m));
    openvdb::FloatGrid::Accessor accessor = out->getAccessor();
    for (vtkIdType i = 0; i < grid.Count; ++i)
    {
      const int* p = grid.Index + 3 * i;
      accessor.setValueOn(openvdb::Coord(p[0], p[1], p[2]), grid.Values[i]);
    }
    out->insertMeta("threshold", openvdb::DoubleMetadata(grid.Threshold));
    out->insertMeta("number_of_directions", openvdb::Int32Metadata(grid.NumberOfDirections));
    out->insertMeta("max_distance", openvdb::DoubleMetadata(grid.MaxDistance));
    out->insertMeta("distance_function", openvdb::StringMetadata(grid.DistanceFunction));
    openvdb::io::File file(fileName);
    file.write(openvdb::GridPtrVec{ out });
    file.close();
    return true;
  }
  catch (const std::exception& e)
  {
    error = std::string("cannot write ") + fileName + ": " + e.what();
    return false;
  }
}

// Registered when the library loads (a shared library's static initialisation).
[[maybe_unused]] const bool Registered =
  (vtkSparseObscuranceVDB::RegisterWriter(&WriteSparseObscurance), true);
}
