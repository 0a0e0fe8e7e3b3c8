// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkImageSaliency.h"

#include "vtkObscuranceCoreAdapters.h"
#include "vtkObscurancePassPointData.h"
#include "vtkObscurancePieceRequest.h"

#include "obscurance/Saliency.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <string>
#include <utility>

// The computation is the core's (Core/Saliency.cxx); this class is its VTK pipeline.

vtkStandardNewMacro(vtkImageSaliency);

//------------------------------------------------------------------------------
const char* vtkImageSaliency::GetSaliencyArrayName()
{
  return obscurance::SaliencyArrayName;
}

//------------------------------------------------------------------------------
vtkImageSaliency::vtkImageSaliency()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, obscurance::ObscuranceArrayName);
}

//------------------------------------------------------------------------------
const char* vtkImageSaliency::GetWeightFunctionAsString()
{
  return obscurance::SaliencyWeightFunctionName(this->WeightFunction);
}

//------------------------------------------------------------------------------
bool vtkImageSaliency::ComputeNormalization(
  int radius, int weightFunction, const double spacing[3], double normalization[3])
{
  return obscurance::ComputeSaliencyNormalization(radius, weightFunction, spacing, normalization);
}

//------------------------------------------------------------------------------
int vtkImageSaliency::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkDataObject::SetPointDataActiveScalarInfo(outputVector->GetInformationObject(0), VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkImageSaliency::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The [0, 1] scale is the maximum over the whole volume; otherwise the neighbourhood
  // (an invalid radius fails later in RequestData; any halo will do until then).
  return vtkObscurancePieceRequest::RequestHaloExtent(inputVector, outputVector,
    [this](vtkInformation*, const int*, long long halo[3])
    {
      const long long radius =
        std::min(obscurance::MaxSaliencyRadius, std::max(0, this->NeighborhoodRadius));
      halo[0] = halo[1] = halo[2] =
        this->NeedsWholeVolume() ? vtkObscurancePieceRequest::WholeAxis : radius;
    });
}

//------------------------------------------------------------------------------
int vtkImageSaliency::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Validate: the core's checks of the request first, then the array's.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  this->SaliencyMaximum = 0.0;
  this->NumberOfNonFiniteVoxels = 0;
  if (!input || !output)
  {
    vtkErrorMacro("Input and output must be vtkImageData");
    return 0;
  }
  output->Initialize();

  int outExtent[6];
  int whole[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), outExtent);
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  obscurance::SaliencyOptions options;
  options.NeighborhoodRadius = this->NeighborhoodRadius;
  options.WeightFunction = this->WeightFunction;
  options.NormalizeGradient = this->NormalizeGradient;
  options.ScaleToUnitRange = this->ScaleToUnitRange;
  options.ScaleMaximum = this->ScaleMaximum;
  options.OutputGradient = this->OutputGradient;
  options.WholeExtent = whole;
  double spacing[3];
  input->GetSpacing(spacing);
  const std::string problem =
    obscurance::CheckSaliencyRequest(input->GetExtent(), spacing, outExtent, options);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return 0;
  }

  vtkDataArray* obscuranceArray = this->GetInputArrayToProcess(0, inputVector);
  if (!obscuranceArray)
  {
    vtkErrorMacro("No obscurance array: the input has no point array '"
      << (this->GetInputArrayInformation(0)->Get(vtkDataObject::FIELD_NAME())
             ? this->GetInputArrayInformation(0)->Get(vtkDataObject::FIELD_NAME())
             : "")
      << "' (run vtkImageObscurance first, or choose the array with SetInputArrayToProcess)");
    return 0;
  }
  const int components = obscuranceArray->GetNumberOfComponents();
  if (components != 1 && components != 3)
  {
    const char* name = obscuranceArray->GetName();
    vtkErrorMacro("The obscurance array '" << (name ? name : "") << "' has " << components
                                           << " components: expected 1 (Obscurance) or 3 "
                                              "(SpectralObscurance, reduced by luminance)");
    return 0;
  }
  if (obscuranceArray->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    vtkErrorMacro("The obscurance array must have one tuple per point");
    return 0;
  }
  vtkSmartPointer<vtkDataArray> copy;
  obscurance::ImageView view;
  if (!vtkObscuranceCoreAdapters::ViewOf(
        this, input, vtkObscuranceCoreAdapters::Readable(obscuranceArray, copy), 0, view))
  {
    return 0;
  }
  options.Luminance = components == 3;
  options.Progress = vtkObscuranceCoreAdapters::ProgressOf(this);

  // Compute.
  vtkObscuranceCoreAdapters::UseSMPToolsThreads();
  obscurance::SaliencyResult result = obscurance::ComputeSaliency(view, outExtent, options);
  if (!result.Error.empty())
  {
    vtkErrorMacro(<< result.Error);
    return 0;
  }
  if (result.Aborted)
  {
    return 1; // no result, no error
  }
  this->SaliencyMaximum = result.SaliencyMaximum;
  this->NumberOfNonFiniteVoxels = result.NumberOfNonFiniteVoxels;
  if (result.NumberOfNonFiniteVoxels > 0)
  {
    vtkWarningMacro(<< result.NumberOfNonFiniteVoxels
                    << " voxels have a non-finite obscurance gradient: their saliency is 0");
  }

  // Output.
  const vtkIdType outVoxels = obscurance::NumberOfVoxels(outExtent);
  output->SetExtent(outExtent);
  output->SetOrigin(input->GetOrigin());
  output->SetSpacing(spacing);
  output->SetDirectionMatrix(input->GetDirectionMatrix());
  if (this->ScaleToUnitRange)
  {
    vtkNew<vtkDoubleArray> scale;
    scale->SetName(obscurance::SaliencyMaximumArrayName);
    scale->SetNumberOfTuples(1);
    scale->SetValue(0, result.ScaleMaximum);
    output->GetFieldData()->AddArray(scale);
  }
  if (this->PassInputArrays)
  {
    vtkObscurancePassPointData(input, outExtent, output);
  }
  // Added, then made active: SetScalars() would replace a passed array that is active.
  output->GetPointData()->AddArray(vtkObscuranceCoreAdapters::AdoptFloats(
    std::move(result.Saliency), outVoxels, 1, obscurance::SaliencyArrayName));
  output->GetPointData()->SetActiveScalars(obscurance::SaliencyArrayName);
  if (result.Gradient)
  {
    output->GetPointData()->AddArray(vtkObscuranceCoreAdapters::AdoptFloats(
      std::move(result.Gradient), outVoxels, 3, obscurance::ObscuranceGradientArrayName));
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkImageSaliency::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NeighborhoodRadius: " << this->NeighborhoodRadius << "\n";
  os << indent << "WeightFunction: " << this->GetWeightFunctionAsString() << "\n";
  os << indent << "NormalizeGradient: " << (this->NormalizeGradient ? "On" : "Off") << "\n";
  os << indent << "ScaleToUnitRange: " << (this->ScaleToUnitRange ? "On" : "Off") << "\n";
  os << indent << "ScaleMaximum: " << this->ScaleMaximum << "\n";
  os << indent << "OutputGradient: " << (this->OutputGradient ? "On" : "Off") << "\n";
  os << indent << "PassInputArrays: " << (this->PassInputArrays ? "On" : "Off") << "\n";
  os << indent << "SaliencyMaximum: " << this->SaliencyMaximum << "\n";
  os << indent << "NumberOfNonFiniteVoxels: " << this->NumberOfNonFiniteVoxels << "\n";
}
