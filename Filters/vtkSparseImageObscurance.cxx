// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSparseImageObscurance.h"

#include "obscurance/Directions.h"
#include "obscurance/Settings.h"
#include "vtkObscuranceParameters.h"
#include "vtkSparseObscuranceInternals.h"
#include "vtkSparseObscuranceVDB.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

// The kernel (the active voxels bucketed by line and swept with the paper's line sweep) is
// in vtkSparseObscuranceSweep.h, the collection of the active voxels and the sweep of every
// direction pair in vtkSparseObscuranceInternals.h; this file is the VTK class around them.

vtkStandardNewMacro(vtkSparseImageObscurance);
vtkObscuranceParametersCxxMacro(vtkSparseImageObscurance);

//------------------------------------------------------------------------------
vtkSparseImageObscurance::vtkSparseImageObscurance()
  : Internals(new vtkInternals)
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
vtkSparseImageObscurance::~vtkSparseImageObscurance()
{
  this->SetOpacityTransferFunction(nullptr);
  delete this->Internals;
}

//------------------------------------------------------------------------------
int vtkSparseImageObscurance::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkSparseImageObscurance::GetMTime()
{
  return vtkObscuranceParameters::WithFunctions(
    this->Superclass::GetMTime(), this->OpacityTransferFunction);
}

//------------------------------------------------------------------------------
bool vtkSparseImageObscurance::HasVDBSupport()
{
  return vtkSparseObscuranceVDB::IsAvailable();
}

//------------------------------------------------------------------------------
bool vtkSparseImageObscurance::ValidateParameters(const double spacing[3])
{
  if (std::isnan(this->Threshold))
  {
    vtkErrorMacro("Threshold must not be NaN");
    return false;
  }
  return vtkObscuranceParameters::Validate(this, spacing);
}

//------------------------------------------------------------------------------
int vtkSparseImageObscurance::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  int whole[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  int extent[6];
  std::copy(whole, whole + 6, extent);
  // Every voxel of the whole extent matters (lines cross it all); slabs split it along z.
  if (this->SlabThickness > 0 && whole[4] <= whole[5])
  {
    const long z0 =
      whole[4] + static_cast<long>(this->Internals->CurrentSlab) * this->SlabThickness;
    extent[4] = static_cast<int>(std::min<long>(z0, whole[5]));
    extent[5] = static_cast<int>(std::min<long>(z0 + this->SlabThickness - 1, whole[5]));
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSparseImageObscurance::StopStreaming(vtkInformation* request, int result)
{
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  this->Internals->CurrentSlab = 0;
  this->Internals->Clear();
  return result;
}

//------------------------------------------------------------------------------
int vtkSparseImageObscurance::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkInternals& internals = *this->Internals;
  if (!input || !output)
  {
    vtkErrorMacro("The input must be vtkImageData");
    return this->StopStreaming(request, 0);
  }
  output->Initialize();

  int whole[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  double spacing[3];
  input->GetSpacing(spacing);
  if (internals.CurrentSlab == 0)
  {
    internals.Clear();
    internals.HasResult = false;
    internals.Peak = 0;
    this->NumberOfActiveVoxels = 0;
    this->NumberOfInputVoxels = 0;
    this->PeakMemoryBytes = 0;
    for (int j = 0; j < 3; ++j)
    {
      if (whole[2 * j] > whole[2 * j + 1])
      {
        vtkErrorMacro("Input has no voxels (zero-length axis " << j << ")");
        return this->StopStreaming(request, 0);
      }
    }
    if (!this->ValidateParameters(spacing))
    {
      return this->StopStreaming(request, 0);
    }
    std::copy(whole, whole + 6, internals.WholeExtent);
    input->GetOrigin(internals.Origin);
    std::copy(spacing, spacing + 3, internals.Spacing);
    std::copy(input->GetDirectionMatrix()->GetData(), input->GetDirectionMatrix()->GetData() + 9,
      internals.Direction);
    const long depth = static_cast<long>(whole[5]) - whole[4] + 1;
    internals.NumberOfSlabs = this->SlabThickness > 0
      ? static_cast<int>((depth + this->SlabThickness - 1) / this->SlabThickness)
      : 1;
    if (internals.NumberOfSlabs > 1)
    {
      request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    }
  }

  // This pass's slab: what RequestUpdateExtent asked for.
  int slab[6];
  std::copy(internals.WholeExtent, internals.WholeExtent + 6, slab);
  if (internals.NumberOfSlabs > 1)
  {
    slab[4] = internals.WholeExtent[4] + internals.CurrentSlab * this->SlabThickness;
    slab[5] = std::min(internals.WholeExtent[5], slab[4] + this->SlabThickness - 1);
  }
  const int* extent = input->GetExtent();
  for (int j = 0; j < 3; ++j)
  {
    if (extent[2 * j] > slab[2 * j] || extent[2 * j + 1] < slab[2 * j + 1])
    {
      vtkErrorMacro("The input's extent does not cover the requested extent");
      return this->StopStreaming(request, 0);
    }
  }

  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector);
  if (!vtkObscuranceParameters::ValidateInputArray(this, scalars, input->GetNumberOfPoints()))
  {
    return this->StopStreaming(request, 0);
  }
  if (internals.ScalarType != VTK_VOID && internals.ScalarType != scalars->GetDataType())
  {
    vtkErrorMacro("The input's scalar type changed between slabs");
    return this->StopStreaming(request, 0);
  }
  internals.ScalarType = scalars->GetDataType();
  vtkPiecewiseFunction* opacity =
    this->DensityMode == Opacity ? this->OpacityTransferFunction : nullptr;
  internals.DensityType = opacity ? VTK_FLOAT : internals.ScalarType;

  bool collected = false;
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(
      collected = internals.Collect(
        static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)) + this->InputComponent,
        scalars->GetNumberOfComponents(), extent, slab, this->Threshold, opacity));
    default:
      vtkErrorMacro("Unsupported scalar type " << scalars->GetDataTypeAsString());
      return this->StopStreaming(request, 0);
  }
  if (!collected)
  {
    vtkErrorMacro("Cannot store the active voxels (more than 2^32 - 1 or out of memory)");
    return this->StopStreaming(request, 0);
  }
  this->NumberOfInputVoxels += static_cast<vtkIdType>(slab[1] - slab[0] + 1) *
    (slab[3] - slab[2] + 1) * (slab[5] - slab[4] + 1);
  if (++internals.CurrentSlab < internals.NumberOfSlabs)
  {
    this->UpdateProgress(0.1 * internals.CurrentSlab / internals.NumberOfSlabs);
    return 1; // the pipeline calls again for the next slab
  }
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  internals.CurrentSlab = 0;

  const double dmax = this->ResolveMaxDistance(internals.Spacing);
  if (this->AutomaticMaxDistance)
  {
    this->MaxDistance = dmax; // report the value used, without touching MTime
  }
  const vtkIdType count = internals.Count;
  vtkSparseObscuranceRawBuffer sums;
  if (!sums.Resize(static_cast<std::size_t>(std::max<vtkIdType>(count, 1)) * sizeof(float)))
  {
    vtkErrorMacro("Cannot allocate the results of " << count << " active voxels");
    return this->StopStreaming(request, 0);
  }
  std::memset(sums.As<void>(), 0, sums.Size());
  internals.Account(static_cast<vtkTypeInt64>(sums.Size()));
  // Each pair lays out the active voxels by line here (16 bytes a voxel).
  vtkSparseObscuranceRawBuffer entries;
  if (!entries.Resize(static_cast<std::size_t>(std::max<vtkIdType>(count, 1)) * sizeof(LineEntry)))
  {
    vtkErrorMacro("Cannot allocate the line buffers for " << count << " active voxels");
    return this->StopStreaming(request, 0);
  }
  internals.Account(static_cast<vtkTypeInt64>(entries.Size()));

  const std::vector<obscurance::Vector3> directions =
    obscurance::GenerateDirections(this->NumberOfDirections);
  bool completed = false;
  switch (internals.DensityType)
  {
    vtkTemplateMacro(completed = internals.Sweep<VTK_TT>(this, directions, dmax,
                       this->DistanceFunction, sums.As<std::uint32_t>(), entries.As<LineEntry>()));
  }
  internals.Account(-static_cast<vtkTypeInt64>(entries.Size()));
  entries.Reset();
  if (!completed)
  {
    this->PeakMemoryBytes = internals.Peak;
    internals.Clear();
    return 1; // aborted (or failed with an error already reported): empty output
  }

  // Fixed-point sums of (1 - rho) become obscurances in place, as in the dense filter.
  const double unit = 1.0 / (ObscuranceScaleFor(directions.size()) * directions.size());
  unsigned char* bytes = sums.As<unsigned char>();
  vtkSMPTools::For(0, count,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        std::uint32_t sum;
        std::memcpy(&sum, bytes + 4 * i, 4);
        const float value = static_cast<float>(std::max(0.0, 1.0 - sum * unit));
        std::memcpy(bytes + 4 * i, &value, 4);
      }
    });
  internals.Account(-static_cast<vtkTypeInt64>(internals.Density.Size()));
  internals.Density.Reset();

  // The output: world positions, obscurance and voxel indices.
  vtkNew<vtkFloatArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(count);
  internals.Account(static_cast<vtkTypeInt64>(count) * 3 * sizeof(float));
  const int* index = internals.Index.As<int>();
  const double* o = internals.Origin;
  const double* s = internals.Spacing;
  const double* m = internals.Direction; // row major
  float* xyz = coordinates->GetPointer(0);
  vtkSMPTools::For(0, count,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const double p[3] = { index[3 * i] * s[0], index[3 * i + 1] * s[1],
          index[3 * i + 2] * s[2] };
        for (int r = 0; r < 3; ++r)
        {
          xyz[3 * i + r] =
            static_cast<float>(o[r] + m[3 * r] * p[0] + m[3 * r + 1] * p[1] + m[3 * r + 2] * p[2]);
        }
      }
    });
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  output->SetPoints(points);

  vtkNew<vtkFloatArray> obscurance;
  obscurance->SetName(obscurance::ObscuranceArrayName);
  obscurance->SetArray(
    static_cast<float*>(sums.Release()), count, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  output->GetPointData()->SetScalars(obscurance);
  vtkNew<vtkIntArray> voxelIndex;
  voxelIndex->SetName("VoxelIndex");
  voxelIndex->SetNumberOfComponents(3);
  voxelIndex->SetArray(static_cast<int*>(internals.Index.Release()), 3 * count, 0,
    vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  output->GetPointData()->AddArray(voxelIndex);

  this->NumberOfActiveVoxels = count;
  this->PeakMemoryBytes = internals.Peak;
  internals.Clear();
  internals.HasResult = true;
  return 1;
}

//------------------------------------------------------------------------------
vtkTypeInt64 vtkSparseImageObscurance::GetOutputMemoryBytes()
{
  vtkPolyData* output = this->GetOutput();
  if (!output)
  {
    return 0;
  }
  // vtkDataObject::GetActualMemorySize is in KiB and counts empty cell arrays; count the
  // arrays that hold the result exactly.
  vtkTypeInt64 bytes = 0;
  if (output->GetPoints())
  {
    vtkDataArray* p = output->GetPoints()->GetData();
    bytes += static_cast<vtkTypeInt64>(p->GetNumberOfValues()) * p->GetDataTypeSize();
  }
  vtkPointData* pd = output->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = pd->GetArray(i);
    bytes += a ? static_cast<vtkTypeInt64>(a->GetNumberOfValues()) * a->GetDataTypeSize() : 0;
  }
  return bytes;
}

//------------------------------------------------------------------------------
bool vtkSparseImageObscurance::CopyToImage(vtkImageData* image)
{
  vtkPolyData* output = this->GetOutput();
  vtkDataArray* values =
    output ? output->GetPointData()->GetArray(obscurance::ObscuranceArrayName) : nullptr;
  vtkIntArray* index =
    output ? vtkIntArray::SafeDownCast(output->GetPointData()->GetArray("VoxelIndex")) : nullptr;
  if (!image)
  {
    vtkErrorMacro("CopyToImage needs an image");
    return false;
  }
  if (!this->Internals->HasResult || !values || !index)
  {
    vtkErrorMacro("CopyToImage: no result (run Update() first)");
    return false;
  }
  const int* e = image->GetExtent();
  if (e[0] > e[1] || e[2] > e[3] || e[4] > e[5])
  {
    vtkErrorMacro("CopyToImage: the image's extent is empty (set it first)");
    return false;
  }
  image->SetOrigin(this->Internals->Origin);
  image->SetSpacing(this->Internals->Spacing);
  image->SetDirectionMatrix(this->Internals->Direction);
  image->AllocateScalars(VTK_FLOAT, 1);
  vtkFloatArray* target = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  target->SetName(obscurance::ObscuranceArrayName);
  float* out = target->GetPointer(0);
  std::fill(out, out + target->GetNumberOfValues(), this->InactiveValue);
  const vtkIdType rowStride = e[1] - e[0] + 1;
  const vtkIdType sliceStride = rowStride * (e[3] - e[2] + 1);
  const int* ijk = index->GetPointer(0);
  const float* v = vtkFloatArray::SafeDownCast(values)->GetPointer(0);
  vtkSMPTools::For(0, index->GetNumberOfTuples(),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const int* p = ijk + 3 * i;
        if (p[0] >= e[0] && p[0] <= e[1] && p[1] >= e[2] && p[1] <= e[3] && p[2] >= e[4] &&
          p[2] <= e[5])
        {
          out[(p[0] - e[0]) + (p[1] - e[2]) * rowStride + (p[2] - e[4]) * sliceStride] = v[i];
        }
      }
    });
  return true;
}

//------------------------------------------------------------------------------
bool vtkSparseImageObscurance::WriteVDB(const char* fileName)
{
  vtkPolyData* output = this->GetOutput();
  vtkFloatArray* values = output
    ? vtkFloatArray::SafeDownCast(output->GetPointData()->GetArray(obscurance::ObscuranceArrayName))
    : nullptr;
  vtkIntArray* index =
    output ? vtkIntArray::SafeDownCast(output->GetPointData()->GetArray("VoxelIndex")) : nullptr;
  if (!fileName || !*fileName)
  {
    vtkErrorMacro("WriteVDB needs a file name");
    return false;
  }
  if (!this->Internals->HasResult || !values || !index)
  {
    vtkErrorMacro("WriteVDB: no result (run Update() first)");
    return false;
  }
  vtkSparseObscuranceVDB::Grid grid;
  grid.Count = index->GetNumberOfTuples();
  grid.Index = index->GetPointer(0);
  grid.Values = values->GetPointer(0);
  grid.Background = this->InactiveValue;
  std::copy(this->Internals->Origin, this->Internals->Origin + 3, grid.Origin);
  std::copy(this->Internals->Spacing, this->Internals->Spacing + 3, grid.Spacing);
  std::copy(this->Internals->Direction, this->Internals->Direction + 9, grid.Direction);
  grid.Threshold = this->Threshold;
  grid.NumberOfDirections = this->NumberOfDirections;
  grid.MaxDistance = this->MaxDistance;
  grid.DistanceFunction = this->GetDistanceFunctionAsString();
  std::string error;
  if (!vtkSparseObscuranceVDB::Write(fileName, grid, error))
  {
    vtkErrorMacro("WriteVDB: " << error);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkSparseImageObscurance::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Threshold: " << this->Threshold << "\n";
  vtkObscuranceParameters::Print(this, os, indent);
  os << indent << "SlabThickness: " << this->SlabThickness << "\n";
  os << indent << "InactiveValue: " << this->InactiveValue << "\n";
  os << indent << "NumberOfActiveVoxels: " << this->NumberOfActiveVoxels << "\n";
  os << indent << "NumberOfInputVoxels: " << this->NumberOfInputVoxels << "\n";
  os << indent << "PeakMemoryBytes: " << this->PeakMemoryBytes << "\n";
}
