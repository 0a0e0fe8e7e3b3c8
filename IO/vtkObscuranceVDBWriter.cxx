// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkObscuranceVDBWriter.h"

#include "FileChecks/vtkObscuranceVDBFileChecksum.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkErrorCode.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>

#include <cmath>
#include <set>
#include <sstream>

vtkStandardNewMacro(vtkObscuranceVDBWriter);

namespace
{
// Fills `out` (float, `components` per tuple) from any numeric array, setting to the
// background every tuple within the tolerance of it, so that OpenVDB's conversion can run
// with tolerance 0 (with a positive tolerance it would also merge nearly constant active
// blocks into tiles and change active values).
struct ConvertWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, float* out, float background, double tolerance, bool clip)
  {
    const auto tuples = vtk::DataArrayTupleRange(array);
    const int components = array->GetNumberOfComponents();
    vtkSMPTools::For(0, tuples.size(),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType t = begin; t < end; ++t)
        {
          float* o = out + t * components;
          bool nearBackground = clip;
          for (int c = 0; c < components; ++c)
          {
            o[c] = static_cast<float>(tuples[t][c]);
            nearBackground = nearBackground &&
              std::abs(static_cast<double>(o[c]) - static_cast<double>(background)) <= tolerance;
          }
          if (nearBackground)
          {
            std::fill(o, o + components, background);
          }
        }
      });
  }
};

// Index coordinates of the tuples with a NaN component: OpenVDB's dense conversion takes
// them for background (NaN compares unordered), so they are set active afterwards.
std::vector<openvdb::Coord> FindNaNs(const float* data, const int extent[6], int components)
{
  const vtkIdType nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  const vtkIdType nz = extent[5] - extent[4] + 1;
  vtkSMPThreadLocal<std::vector<openvdb::Coord>> found;
  vtkSMPTools::For(0, nz,
    [&](vtkIdType z0, vtkIdType z1)
    {
      auto& local = found.Local();
      for (vtkIdType z = z0; z < z1; ++z)
      {
        const float* slice = data + z * nx * ny * components;
        for (vtkIdType i = 0; i < nx * ny * components; ++i)
        {
          if (std::isnan(slice[i]))
          {
            const vtkIdType t = i / components;
            local.emplace_back(static_cast<int>(extent[0] + t % nx),
              static_cast<int>(extent[2] + t / nx), static_cast<int>(extent[4] + z));
            i = (t + 1) * components - 1; // next tuple
          }
        }
      }
    });
  std::vector<openvdb::Coord> all;
  for (auto& local : found)
  {
    all.insert(all.end(), local.begin(), local.end());
  }
  return all;
}

// An integer scalar array straight into a FloatGrid: OpenVDB's leaf conversion casts each
// voxel to float (the same static_cast as ConvertWorker), which saves the float copy, four
// times the size of a uint8 volume.  Integers have no NaN.
template <typename T>
openvdb::FloatGrid::Ptr MakeGridFromIntegers(const T* data, const int extent[6], float background)
{
  const openvdb::CoordBBox bbox(openvdb::Coord(extent[0], extent[2], extent[4]),
    openvdb::Coord(extent[1], extent[3], extent[5]));
  openvdb::tools::Dense<T, openvdb::tools::LayoutXYZ> dense(bbox, const_cast<T*>(data));
  auto grid = openvdb::FloatGrid::create(background);
  openvdb::tools::copyFromDense(dense, *grid, 0.0f);
  return grid;
}

// The integer types written without a float copy (with Tolerance 0), else nullptr.
openvdb::GridBase::Ptr MakeGridWithoutCopy(vtkDataArray* array, const int extent[6], float bg)
{
  if (array->GetNumberOfComponents() != 1 || !array->HasStandardMemoryLayout())
  {
    return nullptr;
  }
  void* p = array->GetVoidPointer(0); // no copy: the layout is the standard one
  switch (array->GetDataType())
  {
    case VTK_UNSIGNED_CHAR:
      return MakeGridFromIntegers(static_cast<const unsigned char*>(p), extent, bg);
    case VTK_SIGNED_CHAR:
      return MakeGridFromIntegers(static_cast<const signed char*>(p), extent, bg);
    case VTK_CHAR:
      return MakeGridFromIntegers(static_cast<const char*>(p), extent, bg);
    case VTK_UNSIGNED_SHORT:
      return MakeGridFromIntegers(static_cast<const unsigned short*>(p), extent, bg);
    case VTK_SHORT:
      return MakeGridFromIntegers(static_cast<const short*>(p), extent, bg);
    default:
      return nullptr;
  }
}

template <typename GridT>
typename GridT::Ptr MakeGrid(const float* data, const int extent[6], float background)
{
  using ValueT = typename GridT::ValueType;
  const int components = openvdb::VecTraits<ValueT>::Size;
  const openvdb::CoordBBox bbox(openvdb::Coord(extent[0], extent[2], extent[4]),
    openvdb::Coord(extent[1], extent[3], extent[5]));
  // VTK's x-fastest layout is OpenVDB's LayoutXYZ; the buffer is only read.
  openvdb::tools::Dense<ValueT, openvdb::tools::LayoutXYZ> dense(
    bbox, reinterpret_cast<ValueT*>(const_cast<float*>(data)));
  auto grid = GridT::create(ValueT(background));
  openvdb::tools::copyFromDense(dense, *grid, openvdb::zeroVal<ValueT>());

  const auto nans = FindNaNs(data, extent, components);
  if (!nans.empty())
  {
    auto accessor = grid->getAccessor();
    for (const auto& ijk : nans)
    {
      accessor.setValueOn(ijk, dense.getValue(ijk));
    }
  }
  return grid;
}

bool IsIdentity(vtkMatrix3x3* m)
{
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (m->GetElement(r, c) != (r == c ? 1.0 : 0.0))
        return false;
  return true;
}

bool IsOrthonormal(vtkMatrix3x3* m)
{
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
    {
      double dot = 0.0;
      for (int r = 0; r < 3; ++r)
        dot += m->GetElement(r, a) * m->GetElement(r, b);
      if (!(std::abs(dot - (a == b ? 1.0 : 0.0)) <= 1e-9))
        return false;
    }
  return true;
}

// world = origin + direction * (spacing * ijk).  OpenVDB applies matrices to row vectors:
// row k is the world step of index axis k, row 3 the translation.
openvdb::math::Transform::Ptr MakeTransform(vtkImageData* image)
{
  const double* s = image->GetSpacing();
  const double* o = image->GetOrigin();
  vtkMatrix3x3* d = image->GetDirectionMatrix();
  if (IsIdentity(d))
  {
    return openvdb::math::Transform::Ptr(
      new openvdb::math::Transform(openvdb::math::MapBase::Ptr(new openvdb::math::ScaleTranslateMap(
        openvdb::Vec3d(s[0], s[1], s[2]), openvdb::Vec3d(o[0], o[1], o[2])))));
  }
  openvdb::Mat4d m = openvdb::Mat4d::identity();
  for (int k = 0; k < 3; ++k)
  {
    for (int r = 0; r < 3; ++r)
    {
      m(k, r) = d->GetElement(r, k) * s[k];
    }
    m(3, k) = o[k];
  }
  return openvdb::math::Transform::createLinearTransform(m);
}
}

vtkObscuranceVDBWriter::vtkObscuranceVDBWriter()
{
  openvdb::initialize();
}

vtkObscuranceVDBWriter::~vtkObscuranceVDBWriter()
{
  this->SetFileName(nullptr);
}

void vtkObscuranceVDBWriter::AddArrayName(const char* name)
{
  if (name)
  {
    this->ArrayNames.emplace_back(name);
    this->Modified();
  }
}

void vtkObscuranceVDBWriter::ClearArrayNames()
{
  if (!this->ArrayNames.empty())
  {
    this->ArrayNames.clear();
    this->Modified();
  }
}

int vtkObscuranceVDBWriter::GetNumberOfArrayNames() const
{
  return static_cast<int>(this->ArrayNames.size());
}

const char* vtkObscuranceVDBWriter::GetArrayName(int index) const
{
  if (index < 0 || index >= this->GetNumberOfArrayNames())
  {
    return nullptr;
  }
  return this->ArrayNames[index].c_str();
}

vtkImageData* vtkObscuranceVDBWriter::GetInput()
{
  return vtkImageData::SafeDownCast(this->Superclass::GetInput());
}

int vtkObscuranceVDBWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkObscuranceVDBWriter::Write()
{
  this->WriteSucceeded = false;
  this->SetErrorCode(vtkErrorCode::NoError);
  this->Superclass::Write();
  if (!this->WriteSucceeded && this->GetErrorCode() == vtkErrorCode::NoError)
  {
    // The pipeline stopped before WriteData (no input, or not a vtkImageData).
    vtkErrorMacro("Nothing written: the input is missing or is not a vtkImageData");
    this->SetErrorCode(vtkErrorCode::UnknownError);
  }
  return this->WriteSucceeded ? 1 : 0;
}

void vtkObscuranceVDBWriter::WriteData()
{
  this->WriteSucceeded = false;
  auto fail = [this](unsigned long code, const std::string& message)
  {
    vtkErrorMacro(<< message);
    this->SetErrorCode(code);
  };
  vtkImageData* image = this->GetInput();
  if (!image)
  {
    fail(vtkErrorCode::UnknownError, "The input is not a vtkImageData");
    return;
  }
  if (!this->FileName || !*this->FileName)
  {
    fail(vtkErrorCode::NoFileNameError, "No FileName set");
    return;
  }
  if (!std::isfinite(this->BackgroundValue))
  {
    fail(vtkErrorCode::UnknownError, "BackgroundValue must be finite");
    return;
  }
  if (image->GetNumberOfPoints() < 1)
  {
    fail(vtkErrorCode::UnknownError, "The input image has no points");
    return;
  }
  const double* spacing = image->GetSpacing();
  for (int k = 0; k < 3; ++k)
  {
    if (!std::isfinite(spacing[k]) || spacing[k] == 0.0 || !std::isfinite(image->GetOrigin()[k]))
    {
      fail(vtkErrorCode::UnknownError,
        "The image's spacing must be finite and non-zero and "
        "its origin finite");
      return;
    }
  }
  if (!IsOrthonormal(image->GetDirectionMatrix()))
  {
    fail(vtkErrorCode::UnknownError,
      "The image's direction matrix is not orthonormal: a grid transform with shear "
      "could not be read back as vtkImageData");
    return;
  }

  // The arrays: chosen ones must be right; implicit ones are skipped with a warning.
  vtkPointData* pd = image->GetPointData();
  std::vector<std::pair<std::string, vtkDataArray*>> arrays;
  if (this->ArrayNames.empty())
  {
    for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
    {
      vtkAbstractArray* abstract = pd->GetAbstractArray(i);
      vtkDataArray* array = pd->GetArray(i);
      const std::string name = abstract->GetName() && *abstract->GetName()
        ? abstract->GetName()
        : "array" + std::to_string(i);
      if (!array || (array->GetNumberOfComponents() != 1 && array->GetNumberOfComponents() != 3))
      {
        vtkWarningMacro("Point array '" << name
                                        << "' skipped: only numeric arrays with 1 or 3 "
                                           "components become grids");
        continue;
      }
      arrays.emplace_back(name, array);
    }
  }
  else
  {
    for (const std::string& name : this->ArrayNames)
    {
      vtkDataArray* array = pd->GetArray(name.c_str());
      if (!array)
      {
        fail(vtkErrorCode::UnknownError,
          pd->GetAbstractArray(name.c_str()) ? "Point array '" + name + "' is not numeric"
                                             : "The input has no point array named '" + name + "'");
        return;
      }
      if (array->GetNumberOfComponents() != 1 && array->GetNumberOfComponents() != 3)
      {
        fail(vtkErrorCode::UnknownError,
          "Point array '" + name + "' has " + std::to_string(array->GetNumberOfComponents()) +
            " components: only 1 (FloatGrid) or 3 (Vec3SGrid) can be written");
        return;
      }
      arrays.emplace_back(name, array);
    }
  }
  if (arrays.empty())
  {
    fail(vtkErrorCode::UnknownError,
      "Nothing to write: the input has no point array with 1 or "
      "3 components");
    return;
  }
  std::set<std::string> names;
  for (const auto& entry : arrays)
  {
    if (!names.insert(entry.first).second)
    {
      fail(vtkErrorCode::UnknownError, "Two grids would be named '" + entry.first + "'");
      return;
    }
  }

  int extent[6];
  image->GetExtent(extent);
  // OpenVDB's parallel dense copy halves boxes with (min + max) >> 1 in 32 bits, which
  // overflows (and writes out of bounds) beyond +-2^30.
  for (int e : extent)
  {
    if (e < -(1 << 30) || e > (1 << 30) - 1)
    {
      fail(vtkErrorCode::UnknownError,
        "The image extent reaches index " + std::to_string(e) +
          ", beyond the +-2^30 that OpenVDB's dense copy supports");
      return;
    }
  }
  const float background = static_cast<float>(this->BackgroundValue);
  vtkDataArray* activeScalars = pd->GetScalars();
  try
  {
    const auto transform = MakeTransform(image);
    openvdb::GridPtrVec grids;
    std::vector<float> converted;
    for (std::size_t a = 0; a < arrays.size(); ++a)
    {
      vtkDataArray* array = arrays[a].second;
      const int components = array->GetNumberOfComponents();
      const float* data = nullptr;
      openvdb::GridBase::Ptr grid;
      auto* floats = vtkArrayDownCast<vtkFloatArray>(array);
      if (floats && this->Tolerance == 0.0)
      {
        data = floats->GetPointer(0); // written without a copy
      }
      else if (this->Tolerance == 0.0)
      {
        grid = MakeGridWithoutCopy(array, extent, background); // 8- and 16-bit integers
      }
      if (!data && !grid)
      {
        converted.resize(static_cast<std::size_t>(array->GetNumberOfValues()));
        ConvertWorker worker;
        if (!vtkArrayDispatch::Dispatch::Execute(
              array, worker, converted.data(), background, this->Tolerance, true))
        {
          worker(array, converted.data(), background, this->Tolerance, true);
        }
        data = converted.data();
      }
      if (!grid)
      {
        grid = components == 1
          ? openvdb::GridBase::Ptr(MakeGrid<openvdb::FloatGrid>(data, extent, background))
          : openvdb::GridBase::Ptr(MakeGrid<openvdb::Vec3SGrid>(data, extent, background));
      }
      grid->setName(arrays[a].first);
      grid->setTransform(transform->copy());
      grid->insertMeta("vtk_array_name", openvdb::StringMetadata(arrays[a].first));
      grid->insertMeta("vtk_source_type", openvdb::StringMetadata(array->GetDataTypeAsString()));
      grid->insertMeta(
        "vtk_extent_min", openvdb::Vec3IMetadata(openvdb::Vec3i(extent[0], extent[2], extent[4])));
      grid->insertMeta(
        "vtk_extent_max", openvdb::Vec3IMetadata(openvdb::Vec3i(extent[1], extent[3], extent[5])));
      grid->insertMeta("vtk_active_scalars", openvdb::BoolMetadata(array == activeScalars));
      // OpenVDB lists a file's grids by name; this keeps the order they were written in.
      grid->insertMeta("vtk_grid_index", openvdb::Int32Metadata(static_cast<int>(a)));
      grids.push_back(grid);
      this->UpdateProgress(static_cast<double>(a + 1) / (arrays.size() + 1));
      if (this->GetAbortExecute())
      {
        fail(vtkErrorCode::UnknownError, "Aborted: nothing written");
        return;
      }
    }
    openvdb::MetaMap fileMetadata;
    fileMetadata.insertMeta("vtk_writer", openvdb::StringMetadata("vtkObscuranceVDBWriter"));
    fileMetadata.insertMeta(vtkObscuranceVDBFileChecksum::MetadataName(),
      openvdb::StringMetadata(vtkObscuranceVDBFileChecksum::Placeholder()));
    openvdb::io::File file(this->FileName);
    file.write(grids, fileMetadata);
    file.close();
  }
  catch (const std::exception& e)
  {
    fail(vtkErrorCode::CannotOpenFileError,
      std::string("Cannot write ") + this->FileName + ": " + e.what());
    return;
  }
  std::string error;
  if (!vtkObscuranceVDBFileChecksum::Seal(this->FileName, error))
  {
    fail(vtkErrorCode::CannotOpenFileError, error);
    return;
  }
  this->UpdateProgress(1.0);
  this->WriteSucceeded = true;
}

void vtkObscuranceVDBWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ArrayNames:";
  if (this->ArrayNames.empty())
  {
    os << " (every point array with 1 or 3 components)";
  }
  for (const auto& name : this->ArrayNames)
  {
    os << " '" << name << "'";
  }
  os << "\n";
  os << indent << "BackgroundValue: " << this->BackgroundValue << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
}
