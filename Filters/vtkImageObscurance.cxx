// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkImageObscurance.h"

#include "vtkObscuranceCoreAdapters.h"
#include "vtkObscuranceParameters.h"
#include "vtkObscurancePassPointData.h"
#include "vtkObscurancePieceRequest.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "obscurance/Directions.h"
#include "obscurance/Obscurance.h"

#include <algorithm>
#include <cmath>
#include <vector>

// The computation is the core's (Core/, no VTK): this file is the VTK class around it.

vtkStandardNewMacro(vtkImageObscurance);
vtkObscuranceParametersCxxMacro(vtkImageObscurance);
vtkCxxSetObjectMacro(vtkImageObscurance, ColorTransferFunction, vtkColorTransferFunction);

//------------------------------------------------------------------------------
vtkImageObscurance::vtkImageObscurance()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
vtkImageObscurance::~vtkImageObscurance()
{
  this->SetOpacityTransferFunction(nullptr);
  this->SetColorTransferFunction(nullptr);
}

//------------------------------------------------------------------------------
vtkMTimeType vtkImageObscurance::GetMTime()
{
  return vtkObscuranceParameters::WithFunctions(
    this->Superclass::GetMTime(), this->OpacityTransferFunction, this->ColorTransferFunction);
}

//------------------------------------------------------------------------------
namespace vtkObscuranceDefaults
{
int NumberOfDirections()
{
  return obscurance::DefaultNumberOfDirections;
}

double MaxDistance()
{
  return obscurance::AutomaticMaxDistanceFactor;
}

int DistanceFunction()
{
  return obscurance::DefaultDistanceFunction;
}
}

//------------------------------------------------------------------------------
bool vtkImageObscurance::IsValidNumberOfDirections(int count)
{
  return obscurance::IsValidDirectionCount(count);
}

int vtkImageObscurance::GetNumberOfValidDirectionCounts()
{
  return obscurance::NumberOfDirectionCounts;
}

int vtkImageObscurance::GetValidDirectionCount(int index)
{
  return index >= 0 && index < obscurance::NumberOfDirectionCounts
    ? obscurance::DirectionCounts[index]
    : 0;
}

const char* vtkImageObscurance::GetValidDirectionCountsAsString()
{
  return obscurance::DirectionCountsText();
}

int vtkImageObscurance::GetDefaultNumberOfDirections()
{
  return obscurance::DefaultNumberOfDirections;
}

const char* vtkImageObscurance::GetDistanceFunctionName(int function)
{
  return obscurance::DistanceFunctionName(function);
}

const char* vtkImageObscurance::GetDistanceFunctionOptionName(int function)
{
  return obscurance::DistanceFunctionOptionName(function);
}

const char* vtkImageObscurance::GetDistanceFunctionOptionNamesAsString()
{
  return obscurance::DistanceFunctionOptionNamesText();
}

int vtkImageObscurance::GetDistanceFunctionFromName(const char* name)
{
  return obscurance::DistanceFunctionFromName(name);
}

double vtkImageObscurance::ComputeAutomaticMaxDistance(const double spacing[3])
{
  return obscurance::AutomaticMaxDistance(spacing);
}

const char* vtkImageObscurance::GetObscuranceArrayName()
{
  return obscurance::ObscuranceArrayName;
}

const char* vtkImageObscurance::GetSpectralObscuranceArrayName()
{
  return obscurance::SpectralObscuranceArrayName;
}

//------------------------------------------------------------------------------
bool vtkImageObscurance::GetDirections(int count, vtkDoubleArray* directions)
{
  if (!directions)
  {
    return false;
  }
  directions->SetNumberOfComponents(3);
  directions->SetNumberOfTuples(0);
  const std::vector<obscurance::Vector3> generated = obscurance::GenerateDirections(count);
  if (generated.empty())
  {
    return false;
  }
  directions->SetNumberOfTuples(static_cast<vtkIdType>(generated.size()));
  for (std::size_t i = 0; i < generated.size(); ++i)
  {
    directions->SetTuple3(
      static_cast<vtkIdType>(i), generated[i].x, generated[i].y, generated[i].z);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkImageObscurance::ValidateParameters(const double spacing[3])
{
  if (!vtkObscuranceParameters::Validate(this, spacing))
  {
    return false;
  }
  for (int c = 0; c < 3; ++c)
  {
    if (!std::isfinite(this->AmbientColor[c]))
    {
      vtkErrorMacro("AmbientColor must be finite");
      return false;
    }
  }
  if (this->VisibleVoxelsOnly && !this->OpacityTransferFunction)
  {
    vtkErrorMacro("VisibleVoxelsOnly needs an OpacityTransferFunction (what is visible)");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkImageObscurance::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkDataObject::SetPointDataActiveScalarInfo(outputVector->GetInformationObject(0), VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkImageObscurance::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Occluders farther than dmax do not count, so a halo of dmax gives exact pieces.
  return vtkObscurancePieceRequest::RequestHaloExtent(inputVector, outputVector,
    [this](vtkInformation* inInfo, const int whole[6], long long halo[3])
    {
      double spacing[3] = { 1, 1, 1 };
      if (inInfo->Has(vtkDataObject::SPACING()))
      {
        inInfo->Get(vtkDataObject::SPACING(), spacing);
      }
      vtkObscurancePieceRequest::DistanceHalo(
        this->ResolveMaxDistance(spacing), spacing, whole, halo);
    });
}

//------------------------------------------------------------------------------
int vtkImageObscurance::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Validate.
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  this->NumberOfNaNVoxels = 0;
  if (!input || !output)
  {
    vtkErrorMacro("Input and output must be vtkImageData");
    return 0;
  }
  output->Initialize();

  int outExtent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), outExtent);
  double spacing[3];
  input->GetSpacing(spacing);
  if (!this->ValidateParameters(spacing))
  {
    return 0;
  }
  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector);
  if (!vtkObscuranceParameters::ValidateInputArray(this, scalars, input->GetNumberOfPoints()))
  {
    return 0;
  }
  obscurance::ImageView view;
  if (!vtkObscuranceCoreAdapters::ViewOf(this, input, scalars, this->InputComponent, view))
  {
    return 0;
  }

  obscurance::PiecewiseFunction opacity;
  obscurance::ObscuranceOptions options;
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
  if (this->ColorTransferFunction)
  {
    options.Colour = vtkObscuranceCoreAdapters::ColourOf(this->ColorTransferFunction);
  }
  std::copy(this->AmbientColor, this->AmbientColor + 3, options.Ambient);
  options.VisibleVoxelsOnly = this->VisibleVoxelsOnly;
  double range[2];
  if (this->VisibleVoxelsOnly)
  {
    scalars->GetRange(range, this->InputComponent);
    options.DataRange = range;
  }
  options.Progress = vtkObscuranceCoreAdapters::ProgressOf(this);

  obscurance::ObscuranceResult result =
    vtkObscuranceCoreAdapters::Compute(view, outExtent, options);
  this->NumberOfNaNVoxels = result.NumberOfNaNVoxels;
  if (!result.Error.empty())
  {
    vtkErrorMacro(<< result.Error);
    return 0;
  }
  if (this->AutomaticMaxDistance)
  {
    this->MaxDistance = result.MaxDistance; // report the value used, without touching MTime
  }
  if (result.Aborted)
  {
    return 1; // no result, no error
  }
  if (this->NumberOfNaNVoxels > 0)
  {
    vtkWarningMacro(<< this->NumberOfNaNVoxels
                    << " NaN voxels: they never occlude and get obscurance 1");
  }

  const vtkIdType outVoxels = obscurance::NumberOfVoxels(outExtent);
  output->SetExtent(outExtent);
  output->SetOrigin(input->GetOrigin());
  output->SetSpacing(spacing);
  output->SetDirectionMatrix(input->GetDirectionMatrix());
  vtkNew<vtkFloatArray> obscuranceArray;
  obscuranceArray->SetName(obscurance::ObscuranceArrayName);
  obscuranceArray->SetArray(
    result.Obscurance.release(), outVoxels, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  if (this->PassInputArrays)
  {
    vtkObscurancePassPointData(input, outExtent, output);
  }
  // Added, then made active: SetScalars() would replace a passed array that is active.
  output->GetPointData()->AddArray(obscuranceArray);
  output->GetPointData()->SetActiveScalars(obscurance::ObscuranceArrayName);
  if (result.Spectral)
  {
    vtkNew<vtkFloatArray> spectral;
    spectral->SetName(obscurance::SpectralObscuranceArrayName);
    spectral->SetNumberOfComponents(3);
    spectral->SetArray(
      result.Spectral.release(), 3 * outVoxels, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
    output->GetPointData()->AddArray(spectral);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkImageObscurance::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  vtkObscuranceParameters::Print(this, os, indent);
  os << indent << "ColorTransferFunction: " << this->ColorTransferFunction << "\n";
  os << indent << "AmbientColor: (" << this->AmbientColor[0] << ", " << this->AmbientColor[1]
     << ", " << this->AmbientColor[2] << ")\n";
  os << indent << "PassInputArrays: " << (this->PassInputArrays ? "On" : "Off") << "\n";
  os << indent << "VisibleVoxelsOnly: " << (this->VisibleVoxelsOnly ? "On" : "Off") << "\n";
  os << indent << "NumberOfNaNVoxels: " << this->NumberOfNaNVoxels << "\n";
}
