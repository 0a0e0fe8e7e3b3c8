// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkImageObscurancePreview.h"

#include "vtkObscuranceCoreAdapters.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "obscurance/Preview.h"

#include <algorithm>

// The computation is the core's (Core/Preview.cxx): this file is the VTK class around it.

vtkStandardNewMacro(vtkImageObscurancePreview);
vtkCxxSetObjectMacro(vtkImageObscurancePreview, OpacityTransferFunction, vtkPiecewiseFunction);

//------------------------------------------------------------------------------
vtkImageObscurancePreview::vtkImageObscurancePreview()
  : ShrinkFactor(obscurance::DefaultShrinkFactor)
  , NumberOfDirections(obscurance::DefaultPreviewDirections)
  , MaxDistance(obscurance::AutomaticMaxDistanceFactor)
  , DistanceFunction(obscurance::DefaultDistanceFunction)
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
vtkImageObscurancePreview::~vtkImageObscurancePreview()
{
  this->SetOpacityTransferFunction(nullptr);
}

//------------------------------------------------------------------------------
void vtkImageObscurancePreview::SetMaxDistance(double dmax)
{
  if (this->MaxDistance != dmax || this->AutomaticMaxDistance)
  {
    this->MaxDistance = dmax;
    this->AutomaticMaxDistance = false;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkImageData* vtkImageObscurancePreview::GetCoarseDensity()
{
  return this->CoarseDensity;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkImageObscurancePreview::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->OpacityTransferFunction)
  {
    time = std::max(time, this->OpacityTransferFunction->GetMTime());
  }
  return time;
}

//------------------------------------------------------------------------------
int vtkImageObscurancePreview::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int whole[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  double spacing[3] = { 1, 1, 1 }, origin[3] = { 0, 0, 0 };
  double direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  if (inInfo->Has(vtkDataObject::SPACING()))
  {
    inInfo->Get(vtkDataObject::SPACING(), spacing);
  }
  if (inInfo->Has(vtkDataObject::ORIGIN()))
  {
    inInfo->Get(vtkDataObject::ORIGIN(), origin);
  }
  if (inInfo->Has(vtkDataObject::DIRECTION()))
  {
    inInfo->Get(vtkDataObject::DIRECTION(), direction);
  }
  const obscurance::CoarseGrid grid =
    obscurance::CoarseGridOf(whole, spacing, origin, direction, this->ShrinkFactor);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), grid.Extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), grid.Spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), grid.Origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkImageObscurancePreview::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Blocks and occluders span the volume: the preview always needs the whole input.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  int whole[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), whole, 6);
  return 1;
}

//------------------------------------------------------------------------------
int vtkImageObscurancePreview::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("Input and output must be vtkImageData");
    return 0;
  }
  output->Initialize();
  this->CoarseDensity = nullptr;

  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector);
  if (!scalars || scalars->GetNumberOfTuples() != input->GetNumberOfPoints() ||
    input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("No point array with one value per voxel to process");
    return 0;
  }
  if (this->InputComponent < 0 || this->InputComponent >= scalars->GetNumberOfComponents())
  {
    vtkErrorMacro("InputComponent " << this->InputComponent << " does not exist in '"
                                    << (scalars->GetName() ? scalars->GetName() : "") << "' ("
                                    << scalars->GetNumberOfComponents() << " components)");
    return 0;
  }
  obscurance::ImageView view;
  if (!vtkObscuranceCoreAdapters::ViewOf(this, input, scalars, this->InputComponent, view))
  {
    return 0;
  }
  obscurance::PiecewiseFunction opacity;
  obscurance::PreviewOptions options;
  options.ShrinkFactor = this->ShrinkFactor;
  options.NumberOfDirections = this->NumberOfDirections;
  options.AutomaticMaxDistance = this->AutomaticMaxDistance;
  options.MaxDistance = this->MaxDistance;
  options.DistanceFunction = this->DistanceFunction;
  options.DensityMode = this->DensityMode;
  if (this->OpacityTransferFunction)
  {
    vtkObscuranceCoreAdapters::CopyFunction(this->OpacityTransferFunction, opacity);
    options.Opacity = &opacity;
  }
  options.Progress = vtkObscuranceCoreAdapters::ProgressOf(this);
  vtkObscuranceCoreAdapters::UseSMPToolsThreads();
  obscurance::PreviewResult result = obscurance::ComputePreview(view, options);
  if (!result.Obscurance.Error.empty())
  {
    vtkErrorMacro(<< result.Obscurance.Error);
    return 0;
  }
  if (this->AutomaticMaxDistance)
  {
    this->MaxDistance = result.Obscurance.MaxDistance; // the value used, without MTime
  }
  if (result.Obscurance.Aborted)
  {
    return 1; // no result, no error
  }

  // The coarse grid, placed as RequestInformation announced it.
  double spacing[3];
  input->GetSpacing(spacing);
  obscurance::CoarseGrid grid = obscurance::CoarseGridOf(input->GetExtent(), spacing,
    input->GetOrigin(), input->GetDirectionMatrix()->GetData(), this->ShrinkFactor);
  const vtkIdType coarseVoxels = obscurance::NumberOfVoxels(grid.Extent);
  auto coarse = vtkSmartPointer<vtkImageData>::New();
  coarse->SetExtent(grid.Extent);
  coarse->SetSpacing(grid.Spacing);
  coarse->SetOrigin(grid.Origin);
  coarse->SetDirectionMatrix(input->GetDirectionMatrix());
  vtkNew<vtkFloatArray> density;
  density->SetName("CoarseDensity");
  density->SetArray(
    result.CoarseDensity.release(), coarseVoxels, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  coarse->GetPointData()->SetScalars(density);

  output->SetExtent(grid.Extent);
  output->SetSpacing(grid.Spacing);
  output->SetOrigin(grid.Origin);
  output->SetDirectionMatrix(input->GetDirectionMatrix());
  vtkNew<vtkFloatArray> obscuranceArray;
  obscuranceArray->SetName(obscurance::ObscuranceArrayName);
  obscuranceArray->SetArray(
    result.Obscurance.Obscurance.release(), coarseVoxels, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  output->GetPointData()->SetScalars(obscuranceArray);
  this->CoarseDensity = coarse;
  return 1;
}

//------------------------------------------------------------------------------
void vtkImageObscurancePreview::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ShrinkFactor: " << this->ShrinkFactor << "\n";
  os << indent << "NumberOfDirections: " << this->NumberOfDirections << "\n";
  os << indent << "MaxDistance: " << this->MaxDistance << "\n";
  os << indent << "AutomaticMaxDistance: " << (this->AutomaticMaxDistance ? "On" : "Off") << "\n";
  os << indent << "DistanceFunction: " << this->DistanceFunction << "\n";
  os << indent << "DensityMode: " << this->DensityMode << "\n";
  os << indent << "OpacityTransferFunction: " << this->OpacityTransferFunction << "\n";
  os << indent << "InputComponent: " << this->InputComponent << "\n";
}
