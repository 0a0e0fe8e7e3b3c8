// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkImageSaliencyOpacity.h"

#include "vtkObscuranceCoreAdapters.h"
#include "vtkObscurancePassPointData.h"
#include "vtkSaliencyInputs.h"

#include "obscurance/Saliency.h"

#include "vtkAlgorithmOutput.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <string>
#include <utility>

// New, the constructor, destructor, GetMTime and the saliency input plumbing.
vtkSaliencyInputsCxxMacro(vtkImageSaliencyOpacity);

// The computation is the core's (Core/Saliency.cxx); this class is its VTK pipeline.

//------------------------------------------------------------------------------
const char* vtkImageSaliencyOpacity::GetModeAsString()
{
  return this->Mode == ThresholdGain ? "ThresholdGain" : "Multiply";
}

//------------------------------------------------------------------------------
double vtkImageSaliencyOpacity::ModulateOpacity(
  double opacity, double saliency, int mode, double threshold, double gain)
{
  return obscurance::ModulateOpacity(opacity, saliency, mode, threshold, gain);
}

//------------------------------------------------------------------------------
int vtkImageSaliencyOpacity::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkDataObject::SetPointDataActiveScalarInfo(outputVector->GetInformationObject(0), VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkImageSaliencyOpacity::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Validate: the core's checks of the request first, then the arrays'.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData *output, *volume, *saliencyImage;
  if (!vtkSaliencyInputs::Get(this, inputVector, outputVector, output, volume, saliencyImage))
  {
    return 0;
  }
  int outExtent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), outExtent);
  obscurance::PiecewiseFunction opacity;
  obscurance::SaliencyOpacityOptions options;
  options.Mode = this->Mode;
  options.Threshold = this->Threshold;
  options.Gain = this->Gain;
  if (this->OpacityTransferFunction)
  {
    vtkObscuranceCoreAdapters::CopyFunction(this->OpacityTransferFunction, opacity);
    options.Opacity = &opacity;
  }
  const std::string problem = obscurance::CheckSaliencyOpacityRequest(
    volume->GetExtent(), saliencyImage->GetExtent(), outExtent, options);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return 0;
  }

  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector);
  vtkDataArray* saliency = this->GetInputArrayToProcess(1, saliencyImage);
  if (!vtkSaliencyInputs::ValidateArrays(this, scalars, this->InputComponent, saliency))
  {
    return 0;
  }
  if (scalars->GetNumberOfTuples() != volume->GetNumberOfPoints() ||
    saliency->GetNumberOfTuples() != saliencyImage->GetNumberOfPoints())
  {
    vtkErrorMacro("The scalars and the saliency must have one tuple per voxel");
    return 0;
  }
  vtkSmartPointer<vtkDataArray> scalarsCopy, saliencyCopy;
  obscurance::ImageView volumeView, saliencyView;
  if (!vtkObscuranceCoreAdapters::ViewOf(this, volume,
        vtkObscuranceCoreAdapters::Readable(scalars, scalarsCopy), this->InputComponent,
        volumeView) ||
    !vtkObscuranceCoreAdapters::ViewOf(this, saliencyImage,
      vtkObscuranceCoreAdapters::Readable(saliency, saliencyCopy), 0, saliencyView))
  {
    return 0;
  }
  options.Progress = vtkObscuranceCoreAdapters::ProgressOf(this);

  // Compute.
  vtkObscuranceCoreAdapters::UseSMPToolsThreads();
  obscurance::SaliencyOpacityResult result =
    obscurance::ComputeSaliencyOpacity(volumeView, saliencyView, outExtent, options);
  if (!result.Error.empty())
  {
    vtkErrorMacro(<< result.Error);
    return 0;
  }
  if (result.Aborted)
  {
    return 1; // no result, no error
  }

  // Output: the volume's arrays come along (the scalars stay available by name).
  output->SetExtent(outExtent);
  output->SetOrigin(volume->GetOrigin());
  output->SetSpacing(volume->GetSpacing());
  output->SetDirectionMatrix(volume->GetDirectionMatrix());
  vtkObscurancePassPointData(volume, outExtent, output);
  // Added, then made active: SetScalars() would replace (drop) the volume's scalars.
  output->GetPointData()->AddArray(
    vtkObscuranceCoreAdapters::AdoptFloats(std::move(result.ModulatedOpacity),
      obscurance::NumberOfVoxels(outExtent), 1, obscurance::ModulatedOpacityArrayName));
  output->GetPointData()->SetActiveScalars(obscurance::ModulatedOpacityArrayName);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkImageSaliencyOpacity::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << this->GetModeAsString() << "\n";
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "Gain: " << this->Gain << "\n";
  os << indent << "OpacityTransferFunction: " << this->OpacityTransferFunction << "\n";
  os << indent << "InputComponent: " << this->InputComponent << "\n";
}
