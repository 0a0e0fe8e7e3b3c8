#include "vtkSparseObscuranceVDB.h"

#if OBSCURANCE_HAVE_OPENVDB
#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Prune.h>

#include <exception>
#endif

//------------------------------------------------------------------------------
bool vtkSparseObscuranceVDB::IsAvailable()
{
#if OBSCURANCE_HAVE_OPENVDB
  return true;
#else
  return false;
#endif
}

//------------------------------------------------------------------------------
bool vtkSparseObscuranceVDB::Write(const char* fileName, const Grid& grid, std::string& error)
{
#if OBSCURANCE_HAVE_OPENVDB
  try
  {
    openvdb::initialize();
    openvdb::FloatGrid::Ptr out = openvdb::FloatGrid::create(grid.Background);
    out->setName("obscurance");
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
#else
  (void)grid;
  error = std::string("cannot write ") + fileName +
    ": the project was built without OpenVDB (OBSCURANCE_USE_OPENVDB off)";
  return false;
#endif
}
