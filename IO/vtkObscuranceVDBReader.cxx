// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkObscuranceVDBReader.h"

#include "FileChecks/vtkObscuranceVDBFileChecksum.h"
#include "FileChecks/vtkObscuranceVDBFileLayout.h"
#include "FileChecks/vtkObscuranceVDBFormatScope.h"
#include "FileChecks/vtkObscuranceVDBTreeLayout.h"

#include "vtkDataObject.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "vtksys/SystemTools.hxx"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>
#include <openvdb/tree/LeafManager.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

vtkStandardNewMacro(vtkObscuranceVDBReader);

namespace
{
struct FileGrid
{
  std::string Name;
  std::string Type;
  int Components = 0; // 0: a type this reader does not read
  bool ActiveScalars = false;
  int Order = std::numeric_limits<int>::max(); // vtk_grid_index: the write order
  bool HasExtent = false;                      // from vtk_extent_min/max
  openvdb::CoordBBox Extent;
  openvdb::math::Transform::ConstPtr Transform;
};

// Size and modification time (in the file system's resolution) of a file.
std::pair<std::uintmax_t, std::filesystem::file_time_type> FileStamp(const std::string& fileName)
{
  std::error_code error;
  const auto size = std::filesystem::file_size(fileName, error);
  const auto time = std::filesystem::last_write_time(fileName, error);
  return { size, time };
}

int ComponentsOf(const openvdb::GridBase& grid)
{
  if (grid.isType<openvdb::FloatGrid>())
  {
    return 1;
  }
  if (grid.isType<openvdb::Vec3SGrid>())
  {
    return 3;
  }
  return 0;
}

// Sets every inactive value (voxels and tiles) to the background: files may store any
// value under an inactive voxel, and the dense copy copies values regardless of state.
template <typename GridT>
void ResetInactiveValues(GridT& grid)
{
  using TreeT = typename GridT::TreeType;
  const auto background = grid.background();
  openvdb::tree::LeafManager<TreeT> leaves(grid.tree());
  leaves.foreach (
    [&](typename TreeT::LeafNodeType& leaf, std::size_t)
    {
      for (auto it = leaf.beginValueOff(); it; ++it)
      {
        it.setValue(background);
      }
    });
  auto tiles = grid.tree().beginValueOff();
  tiles.setMaxDepth(TreeT::ValueOffIter::LEAF_DEPTH - 1); // tiles only, voxels done above
  for (; tiles; ++tiles)
  {
    tiles.setValue(background);
  }
}

template <typename GridT>
void CopyToImage(GridT& grid, const int extent[6], float* data)
{
  using ValueT = typename GridT::ValueType;
  ResetInactiveValues(grid);
  const openvdb::CoordBBox bbox(openvdb::Coord(extent[0], extent[2], extent[4]),
    openvdb::Coord(extent[1], extent[3], extent[5]));
  openvdb::tools::Dense<ValueT, openvdb::tools::LayoutXYZ> dense(
    bbox, reinterpret_cast<ValueT*>(data));
  openvdb::tools::copyToDense(grid, dense);
}
}

struct vtkObscuranceVDBReader::Internals
{
  std::vector<FileGrid> Grids; // every grid of the file, in file order
  std::vector<int> ToRead;     // indices into Grids
  int Scalars = -1;            // index into Grids of the active scalars
  openvdb::CoordBBox WholeExtent;
  // Grids already read whole by RequestInformation (those with no recorded extent).
  std::map<std::string, openvdb::GridBase::Ptr> Loaded;
  // The file as RequestInformation walked it: RequestData reads only that file.
  std::pair<std::uintmax_t, std::filesystem::file_time_type> Checked;

  void Clear()
  {
    this->Grids.clear();
    this->ToRead.clear();
    this->Scalars = -1;
    this->WholeExtent = openvdb::CoordBBox();
    this->Loaded.clear();
  }
};

vtkObscuranceVDBReader::vtkObscuranceVDBReader()
  : Internal(new Internals)
{
  openvdb::initialize();
  this->SetNumberOfInputPorts(0);
}

vtkObscuranceVDBReader::~vtkObscuranceVDBReader()
{
  this->SetFileName(nullptr);
  this->SetScalarsGridName(nullptr);
}

void vtkObscuranceVDBReader::AddGridName(const char* name)
{
  if (name)
  {
    this->GridNames.emplace_back(name);
    this->Modified();
  }
}

void vtkObscuranceVDBReader::ClearGridNames()
{
  if (!this->GridNames.empty())
  {
    this->GridNames.clear();
    this->Modified();
  }
}

int vtkObscuranceVDBReader::GetNumberOfGridNames() const
{
  return static_cast<int>(this->GridNames.size());
}

const char* vtkObscuranceVDBReader::GetGridName(int index) const
{
  return index >= 0 && index < this->GetNumberOfGridNames() ? this->GridNames[index].c_str()
                                                            : nullptr;
}

int vtkObscuranceVDBReader::GetNumberOfFileGrids() const
{
  return static_cast<int>(this->Internal->Grids.size());
}

const char* vtkObscuranceVDBReader::GetFileGridName(int index) const
{
  return index >= 0 && index < this->GetNumberOfFileGrids()
    ? this->Internal->Grids[index].Name.c_str()
    : nullptr;
}

const char* vtkObscuranceVDBReader::GetFileGridType(int index) const
{
  return index >= 0 && index < this->GetNumberOfFileGrids()
    ? this->Internal->Grids[index].Type.c_str()
    : nullptr;
}

int vtkObscuranceVDBReader::GetFileGridNumberOfComponents(int index) const
{
  return index >= 0 && index < this->GetNumberOfFileGrids()
    ? this->Internal->Grids[index].Components
    : 0;
}

bool vtkObscuranceVDBReader::HasFileGrid(const char* name) const
{
  if (!name)
  {
    return false;
  }
  for (const auto& grid : this->Internal->Grids)
  {
    if (grid.Name == name)
    {
      return true;
    }
  }
  return false;
}

bool vtkObscuranceVDBReader::CanReadFile(const char* fileName)
{
  if (!fileName)
  {
    return false;
  }
  std::ifstream in(fileName, std::ios::binary);
  unsigned char magic[8] = { 0 };
  in.read(reinterpret_cast<char*>(magic), 8);
  if (in.gcount() != 8)
  {
    return false;
  }
  // A little-endian 64-bit OPENVDB_MAGIC.
  std::uint64_t value = 0;
  for (int i = 7; i >= 0; --i)
  {
    value = (value << 8) | magic[i];
  }
  return value == static_cast<std::uint64_t>(openvdb::OPENVDB_MAGIC);
}

int vtkObscuranceVDBReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  Internals& internal = *this->Internal;
  internal.Clear();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName set");
    return 0;
  }
  const std::string fileName = this->FileName;
  if (!vtksys::SystemTools::FileExists(fileName, true))
  {
    vtkErrorMacro("Cannot read " << fileName << ": no such file");
    return 0;
  }
  if (!CanReadFile(this->FileName))
  {
    vtkErrorMacro("Cannot read " << fileName << ": not an OpenVDB file (no VDB magic number)");
    return 0;
  }
  bool verified = false; // the checksum matched
  if (this->VerifyChecksum)
  {
    std::string error;
    const auto result = vtkObscuranceVDBFileChecksum::Verify(fileName, error);
    verified = result == vtkObscuranceVDBFileChecksum::Result::Valid;
    if (result == vtkObscuranceVDBFileChecksum::Result::Mismatch ||
      result == vtkObscuranceVDBFileChecksum::Result::Unreadable)
    {
      vtkErrorMacro("Cannot read " << fileName << ": " << error);
      return 0;
    }
  }

  {
    // The header, then every grid's metadata, transform and tree, walked with bounds
    // checks before OpenVDB reads any of it: OpenVDB 10 writes past its buffers or
    // allocates without bound on some damaged files (docs/openvdb.md).  Chunks are also
    // decompressed, unless the checksum already vouches for the bytes.
    std::string error = vtkObscuranceVDBFormatScope::CheckLibrary();
    vtkObscuranceVDBFileLayout::Layout layout;
    if (!error.empty() || !vtkObscuranceVDBFileLayout::Check(fileName, error, &layout) ||
      (this->VerifyLayout &&
        !vtkObscuranceVDBTreeLayout::Check(fileName, layout, !verified, error)))
    {
      vtkErrorMacro("Cannot read " << fileName << ": " << error);
      return 0;
    }
    internal.Checked = FileStamp(fileName);
  }

  double spacing[3], origin[3];
  vtkNew<vtkMatrix3x3> direction;
  try
  {
    // No delayed loading: it memory-maps the file, and a file truncated or replaced while
    // mapped would end the process with SIGBUS instead of an exception.
    openvdb::io::File file(fileName);
    file.open(false);
    const openvdb::GridPtrVecPtr metadata = file.readAllGridMetadata();
    for (const auto& grid : *metadata)
    {
      FileGrid info;
      info.Name = grid->getName();
      info.Type = grid->valueType();
      info.Components = ComponentsOf(*grid);
      info.Transform = grid->constTransformPtr();
      if (auto scalars = grid->getMetadata<openvdb::BoolMetadata>("vtk_active_scalars"))
      {
        info.ActiveScalars = scalars->value();
      }
      if (auto order = grid->getMetadata<openvdb::Int32Metadata>("vtk_grid_index"))
      {
        info.Order = order->value();
      }
      auto lo = grid->getMetadata<openvdb::Vec3IMetadata>("vtk_extent_min");
      auto hi = grid->getMetadata<openvdb::Vec3IMetadata>("vtk_extent_max");
      if (lo && hi)
      {
        info.HasExtent = true;
        info.Extent = openvdb::CoordBBox(openvdb::Coord(lo->value()), openvdb::Coord(hi->value()));
        if (info.Extent.empty())
        {
          vtkErrorMacro(
            "Cannot read " << fileName << ": grid '" << info.Name << "' records an empty extent");
          return 0;
        }
      }
      internal.Grids.push_back(info);
    }

    // OpenVDB lists grids by name: back to the order they were written in (foreign grids,
    // with no recorded order, after those of our writer, by name).
    std::stable_sort(internal.Grids.begin(), internal.Grids.end(),
      [](const FileGrid& a, const FileGrid& b) { return a.Order < b.Order; });

    // The grids to read.
    auto find = [&](const std::string& name)
    {
      for (std::size_t i = 0; i < internal.Grids.size(); ++i)
        if (internal.Grids[i].Name == name)
          return static_cast<int>(i);
      return -1;
    };
    auto listing = [&]()
    {
      std::ostringstream os;
      for (const auto& g : internal.Grids)
        os << (&g == &internal.Grids.front() ? "" : ", ") << "'" << g.Name << "' (" << g.Type
           << ")";
      return internal.Grids.empty() ? std::string("none") : os.str();
    };
    auto choose = [&](const std::string& name, const char* what)
    {
      const int index = find(name);
      if (index < 0)
      {
        vtkErrorMacro("Cannot read " << fileName << ": no grid named '" << name << "'" << what
                                     << "; the file has " << listing());
        return false;
      }
      if (internal.Grids[index].Components == 0)
      {
        vtkErrorMacro("Cannot read grid '" << name << "' of " << fileName << ": it is a "
                                           << internal.Grids[index].Type
                                           << " grid; only float and vec3s grids can be read");
        return false;
      }
      if (std::find(internal.ToRead.begin(), internal.ToRead.end(), index) == internal.ToRead.end())
      {
        internal.ToRead.push_back(index);
      }
      return true;
    };
    if (this->GridNames.empty())
    {
      for (std::size_t i = 0; i < internal.Grids.size(); ++i)
      {
        if (internal.Grids[i].Components == 0)
        {
          vtkWarningMacro("Grid '" << internal.Grids[i].Name << "' of " << fileName
                                   << " skipped: it is a " << internal.Grids[i].Type
                                   << " grid; only float and vec3s grids are read");
        }
        else if (find(internal.Grids[i].Name) == static_cast<int>(i))
        {
          internal.ToRead.push_back(static_cast<int>(i));
        }
      }
    }
    for (const std::string& name : this->GridNames)
    {
      if (!choose(name, ""))
      {
        return 0;
      }
    }
    if (this->ScalarsGridName && *this->ScalarsGridName)
    {
      if (!choose(this->ScalarsGridName, " (ScalarsGridName)"))
      {
        return 0;
      }
      internal.Scalars = find(this->ScalarsGridName);
      if (internal.Grids[internal.Scalars].Components != 1)
      {
        vtkErrorMacro("ScalarsGridName '" << this->ScalarsGridName << "' is a "
                                          << internal.Grids[internal.Scalars].Type
                                          << " grid: the active scalars must be a float grid");
        return 0;
      }
    }
    if (internal.ToRead.empty())
    {
      vtkErrorMacro("Cannot read "
        << fileName << ": it has no float or vec3s grid (grids: " << listing() << ")");
      return 0;
    }
    for (int index : internal.ToRead)
    {
      if (internal.Scalars < 0 && internal.Grids[index].ActiveScalars &&
        internal.Grids[index].Components == 1)
      {
        internal.Scalars = index;
      }
    }
    for (int index : internal.ToRead)
    {
      if (internal.Scalars < 0 && internal.Grids[index].Components == 1)
      {
        internal.Scalars = index;
      }
    }

    // One transform, linear and without shear.
    const FileGrid& first = internal.Grids[internal.ToRead.front()];
    for (int index : internal.ToRead)
    {
      if (*internal.Grids[index].Transform != *first.Transform)
      {
        vtkErrorMacro("Cannot read grids '" << first.Name << "' and '" << internal.Grids[index].Name
                                            << "' of " << fileName
                                            << " into one image: their transforms differ; "
                                               "read them separately");
        return 0;
      }
    }
    if (!first.Transform->isLinear())
    {
      vtkErrorMacro("Cannot read " << fileName << ": the transform of grid '" << first.Name << "' ("
                                   << first.Transform->mapType()
                                   << ") is not linear; vtkImageData needs a regular lattice");
      return 0;
    }
    const openvdb::Mat4d m = first.Transform->baseMap()->getAffineMap()->getMat4();
    for (int k = 0; k < 3; ++k)
    {
      const openvdb::Vec3d axis(m(k, 0), m(k, 1), m(k, 2));
      spacing[k] = axis.length();
      origin[k] = m(3, k);
      if (!(spacing[k] > 0.0) || !std::isfinite(spacing[k]) || !std::isfinite(origin[k]))
      {
        vtkErrorMacro("Cannot read " << fileName << ": the grid transform is degenerate");
        return 0;
      }
      for (int r = 0; r < 3; ++r)
      {
        direction->SetElement(r, k, axis[r] / spacing[k]);
      }
    }
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
      {
        double dot = 0.0;
        for (int r = 0; r < 3; ++r)
          dot += direction->GetElement(r, a) * direction->GetElement(r, b);
        if (std::abs(dot - (a == b ? 1.0 : 0.0)) > 1e-6)
        {
          vtkErrorMacro("Cannot read " << fileName
                                       << ": the grid transform shears (its axes "
                                          "are not orthogonal), which vtkImageData "
                                          "cannot represent");
          return 0;
        }
      }

    // The whole extent: recorded extents, or the active voxels of grids without one.
    for (int index : internal.ToRead)
    {
      FileGrid& info = internal.Grids[index];
      if (!info.HasExtent)
      {
        openvdb::GridBase::Ptr grid = file.readGrid(info.Name);
        info.Extent = grid->evalActiveVoxelBoundingBox();
        internal.Loaded[info.Name] = grid;
      }
      if (!info.Extent.empty())
      {
        internal.WholeExtent.expand(info.Extent);
      }
    }
    file.close();
  }
  catch (const std::exception& e)
  {
    internal.Clear();
    vtkErrorMacro("Cannot read " << fileName << ": " << e.what());
    return 0;
  }

  int wholeExtent[6] = { 0, -1, 0, -1, 0, -1 };
  if (!internal.WholeExtent.empty())
  {
    for (int k = 0; k < 3; ++k)
    {
      // OpenVDB's parallel dense copy halves boxes with (min + max) >> 1 in 32 bits, which
      // overflows (and writes out of bounds) beyond +-2^30 (a damaged node origin, say).
      const int limit = 1 << 30;
      if (internal.WholeExtent.min()[k] < -limit || internal.WholeExtent.max()[k] > limit - 1)
      {
        vtkErrorMacro("Cannot read "
          << fileName << ": the grids reach index "
          << (internal.WholeExtent.min()[k] < -limit ? internal.WholeExtent.min()[k]
                                                     : internal.WholeExtent.max()[k])
          << " on axis " << k << ", beyond the +-2^30 that OpenVDB's dense copy supports");
        internal.Clear();
        return 0;
      }
      wholeExtent[2 * k] = internal.WholeExtent.min()[k];
      wholeExtent[2 * k + 1] = internal.WholeExtent.max()[k];
    }
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), wholeExtent, 6);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::DIRECTION(), direction->GetData(), 9);
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  if (internal.Scalars >= 0)
  {
    vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  }
  return 1;
}

int vtkObscuranceVDBReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  Internals& internal = *this->Internal;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  if (!output || internal.ToRead.empty())
  {
    vtkErrorMacro("Nothing to read (RequestInformation failed)");
    return 0;
  }
  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  output->SetExtent(extent);
  output->SetSpacing(outInfo->Get(vtkDataObject::SPACING()));
  output->SetOrigin(outInfo->Get(vtkDataObject::ORIGIN()));
  output->SetDirectionMatrix(outInfo->Get(vtkDataObject::DIRECTION()));
  const vtkIdType points = output->GetNumberOfPoints();
  if (points == 0)
  {
    return 1; // an empty whole extent: every chosen grid is empty
  }

  int wholeExtent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), wholeExtent);
  const bool subExtent = !std::equal(extent, extent + 6, wholeExtent);
  // World box of the update extent, half a voxel wider, for reading only the nodes it
  // touches.
  openvdb::BBoxd world;
  {
    const auto& transform = *internal.Grids[internal.ToRead.front()].Transform;
    for (int corner = 0; corner < 8; ++corner)
    {
      const openvdb::Vec3d ijk((corner & 1) ? extent[1] + 1.0 : extent[0] - 1.0,
        (corner & 2) ? extent[3] + 1.0 : extent[2] - 1.0,
        (corner & 4) ? extent[5] + 1.0 : extent[4] - 1.0);
      world.expand(transform.indexToWorld(ijk));
    }
  }

  if (FileStamp(this->FileName) != internal.Checked)
  {
    vtkErrorMacro("Cannot read " << this->FileName
                                 << ": the file changed after it was checked (UpdateInformation); "
                                    "update the reader again");
    return 0;
  }
  try
  {
    openvdb::io::File file(this->FileName);
    file.open(false);
    for (std::size_t n = 0; n < internal.ToRead.size(); ++n)
    {
      const FileGrid& info = internal.Grids[internal.ToRead[n]];
      openvdb::GridBase::Ptr grid;
      auto loaded = internal.Loaded.find(info.Name);
      if (loaded != internal.Loaded.end())
      {
        grid = loaded->second->deepCopyGrid();
      }
      else
      {
        grid = subExtent ? file.readGrid(info.Name, world) : file.readGrid(info.Name);
      }
      if (ComponentsOf(*grid) != info.Components)
      {
        vtkErrorMacro("Grid '" << info.Name << "' of " << this->FileName
                               << " changed type while reading: the file is corrupt");
        return 0;
      }
      vtkNew<vtkFloatArray> array;
      array->SetName(info.Name.c_str());
      array->SetNumberOfComponents(info.Components);
      if (!array->Allocate(points * info.Components))
      {
        vtkErrorMacro("Cannot allocate " << points << " voxels for grid '" << info.Name << "'");
        return 0;
      }
      array->SetNumberOfTuples(points);
      if (info.Components == 1)
      {
        CopyToImage(static_cast<openvdb::FloatGrid&>(*grid), extent, array->GetPointer(0));
      }
      else
      {
        CopyToImage(static_cast<openvdb::Vec3SGrid&>(*grid), extent, array->GetPointer(0));
      }
      if (internal.ToRead[n] == internal.Scalars)
      {
        output->GetPointData()->SetScalars(array);
      }
      else
      {
        output->GetPointData()->AddArray(array);
      }
      this->UpdateProgress(static_cast<double>(n + 1) / internal.ToRead.size());
    }
    file.close();
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    vtkErrorMacro("Cannot read " << this->FileName << ": " << e.what());
    return 0;
  }
  return 1;
}

void vtkObscuranceVDBReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "GridNames:";
  if (this->GridNames.empty())
  {
    os << " (every float and vec3s grid)";
  }
  for (const auto& name : this->GridNames)
  {
    os << " '" << name << "'";
  }
  os << "\n";
  os << indent << "ScalarsGridName: " << (this->ScalarsGridName ? this->ScalarsGridName : "(none)")
     << "\n";
  os << indent << "VerifyChecksum: " << (this->VerifyChecksum ? "On" : "Off") << "\n";
  os << indent << "VerifyLayout: " << (this->VerifyLayout ? "On" : "Off") << "\n";
  os << indent << "File grids: " << this->Internal->Grids.size() << "\n";
  for (const auto& grid : this->Internal->Grids)
  {
    os << indent.GetNextIndent() << grid.Name << " (" << grid.Type << ")\n";
  }
}
