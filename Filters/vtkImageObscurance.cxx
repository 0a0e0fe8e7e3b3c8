#include "vtkImageObscurance.h"

#include "vtkObscuranceAccumulators.h"
#include "vtkObscuranceBundleLayout.h" // MaxIndex
#include "vtkObscuranceDenseSweep.h"
#include "vtkObscurancePassPointData.h"
#include "vtkObscuranceDirections.h"
#include "vtkObscuranceParameters.h"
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

#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

// The kernel lives in private headers (the files named above): the density and colour
// sources, the rho tables, the paper's line sweep, the constant-line skipping, the bundle
// layout and sweep, and the accumulators.  This file is the VTK class around it.

vtkStandardNewMacro(vtkImageObscurance);
vtkObscuranceParametersCxxMacro(vtkImageObscurance);
vtkCxxSetObjectMacro(vtkImageObscurance, ColorTransferFunction, vtkColorTransferFunction);

namespace
{
/// Checks the extents RequestData works on; reports the first problem.
bool ValidateExtents(vtkImageObscurance* self, const int inExtent[6], const int outExtent[6])
{
  for (int j = 0; j < 3; ++j)
  {
    if (inExtent[2 * j] > inExtent[2 * j + 1] || outExtent[2 * j] > outExtent[2 * j + 1])
    {
      vtkErrorWithObjectMacro(self, "Input has no voxels (zero-length axis " << j << ")");
      return false;
    }
    if (outExtent[2 * j] < inExtent[2 * j] || outExtent[2 * j + 1] > inExtent[2 * j + 1])
    {
      vtkErrorWithObjectMacro(self, "Input extent does not cover the requested output extent");
      return false;
    }
    // Line keys and windows are sums of up to three indices in int: keep them in range.
    if (inExtent[2 * j] < -MaxIndex || inExtent[2 * j + 1] > MaxIndex)
    {
      vtkErrorWithObjectMacro(self, "Input extent [" << inExtent[2 * j] << ", "
                                                     << inExtent[2 * j + 1] << "] on axis " << j
                                                     << " exceeds the supported indices +-"
                                                     << MaxIndex);
      return false;
    }
  }
  return true;
}

/// The accumulators of one execution, freed unless handed to the output arrays.
struct Accumulators
{
  std::unique_ptr<void, decltype(&std::free)> Sums{ nullptr, &std::free };
  std::unique_ptr<void, decltype(&std::free)> ColourSums{ nullptr, &std::free };

  bool Allocate(vtkIdType voxels, bool colour)
  {
    this->Sums.reset(AllocateAccumulators(voxels));
    this->ColourSums.reset(colour ? AllocateAccumulators(3 * voxels) : nullptr);
    return this->Sums && (!colour || this->ColourSums);
  }
};
} // namespace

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
bool vtkImageObscurance::GetDirections(int count, vtkDoubleArray* directions)
{
  if (!directions)
  {
    return false;
  }
  directions->SetNumberOfComponents(3);
  directions->SetNumberOfTuples(0);
  const std::vector<glm::dvec3> generated = vtkObscuranceDirections::Generate(count);
  if (generated.empty())
  {
    return false;
  }
  directions->SetNumberOfTuples(static_cast<vtkIdType>(generated.size()));
  for (std::size_t i = 0; i < generated.size(); ++i)
  {
    directions->SetTuple3(static_cast<vtkIdType>(i), generated[i].x, generated[i].y, generated[i].z);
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
    [this](vtkInformation* inInfo, const int whole[6], long long halo[3]) {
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
  const int* inExtent = input->GetExtent();
  if (!ValidateExtents(this, inExtent, outExtent))
  {
    return 0;
  }

  double spacing[3];
  input->GetSpacing(spacing);
  if (!this->ValidateParameters(spacing))
  {
    return 0;
  }
  const double dmax = this->ResolveMaxDistance(spacing);
  if (this->AutomaticMaxDistance)
  {
    this->MaxDistance = dmax; // report the value used, without touching MTime
  }

  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector);
  const vtkIdType inVoxels = input->GetNumberOfPoints();
  if (!vtkObscuranceParameters::ValidateInputArray(this, scalars, inVoxels))
  {
    return 0;
  }

  // Lines are swept over the whole input extent; each line's window is limited to dmax
  // around the output voxels it carries, so a larger input costs nothing extra.
  SweepSettings settings;
  std::copy(inExtent, inExtent + 6, settings.InExtent);
  std::copy(outExtent, outExtent + 6, settings.OutExtent);

  const vtkIdType outVoxels = static_cast<vtkIdType>(outExtent[1] - outExtent[0] + 1) *
    (outExtent[3] - outExtent[2] + 1) * (outExtent[5] - outExtent[4] + 1);
  output->SetExtent(outExtent);
  output->SetOrigin(input->GetOrigin());
  output->SetSpacing(spacing);
  output->SetDirectionMatrix(input->GetDirectionMatrix());

  // Allocate: fixed-point sums first; they become the float outputs in place.
  const bool colourOn = this->ColorTransferFunction != nullptr;
  Accumulators sums;
  if (!sums.Allocate(outVoxels, colourOn))
  {
    vtkErrorMacro("Cannot allocate the output for " << outVoxels << " voxels");
    return 0;
  }

  const std::vector<glm::dvec3> directions =
    vtkObscuranceDirections::Generate(this->NumberOfDirections);
  settings.Directions = &directions;
  std::copy(spacing, spacing + 3, settings.Spacing);
  settings.MaxDistance = dmax;
  settings.Function = this->DistanceFunction;
  settings.ColourTable = nullptr;
  settings.Ambient = this->AmbientColor;
  settings.Obscurance = static_cast<std::uint32_t*>(sums.Sums.get());
  settings.Spectral = static_cast<std::int32_t*>(sums.ColourSums.get());
  settings.ObscuranceScale = ObscuranceScaleFor(directions.size());
  settings.SpectralScale = 1.0;
  settings.Filter = this;

  Dispatcher dispatcher;
  dispatcher.Settings = settings;
  dispatcher.Mode = this->DensityMode;
  dispatcher.Opacity = this->OpacityTransferFunction;
  dispatcher.Colour = this->ColorTransferFunction;
  dispatcher.Stride = scalars->GetNumberOfComponents();
  dispatcher.VisibleOnly = this->VisibleVoxelsOnly;
  if (this->VisibleVoxelsOnly)
  {
    scalars->GetRange(dispatcher.DataRange, this->InputComponent);
  }

  // Sweep.
  bool completed = false;
  try
  {
    switch (scalars->GetDataType())
    {
      vtkTemplateMacro(completed = dispatcher.Run(
                         static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)) +
                           this->InputComponent,
                         inVoxels));
      default:
        vtkErrorMacro("Unsupported scalar type " << scalars->GetDataTypeAsString());
        return 0;
    }
  }
  catch (const std::bad_alloc&)
  {
    // Per-voxel opacities or colours of a wide-type input (see the class's memory warning).
    vtkErrorMacro("Cannot allocate the working memory for " << inVoxels << " input voxels");
    output->Initialize();
    return 0;
  }
  this->NumberOfNaNVoxels = dispatcher.NaNCount;
  if (!completed)
  {
    output->Initialize();
    return 1; // aborted: no result, no error
  }
  if (this->NumberOfNaNVoxels > 0)
  {
    vtkWarningMacro(<< this->NumberOfNaNVoxels
                    << " NaN voxels: they never occlude and get obscurance 1");
  }

  // Convert: the sums hold sum(1 - rho) (and sum(ambient - rho C)); the results are one
  // (the ambient colour) minus their means.
  ConvertAccumulators(sums.Sums.get(), sums.ColourSums.get(), outVoxels, directions.size(),
    dispatcher.Settings.ObscuranceScale, dispatcher.Settings.SpectralScale, this->AmbientColor);
  vtkNew<vtkFloatArray> obscurance;
  obscurance->SetName("Obscurance");
  obscurance->SetArray(static_cast<float*>(sums.Sums.release()), outVoxels, 0,
    vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  if (this->PassInputArrays)
  {
    vtkObscurancePassPointData(input, outExtent, output);
  }
  // Added, then made active: SetScalars() would replace a passed array that is active.
  output->GetPointData()->AddArray(obscurance);
  output->GetPointData()->SetActiveScalars("Obscurance");
  if (colourOn)
  {
    vtkNew<vtkFloatArray> spectral;
    spectral->SetName("SpectralObscurance");
    spectral->SetNumberOfComponents(3);
    spectral->SetArray(static_cast<float*>(sums.ColourSums.release()), 3 * outVoxels, 0,
      vtkAbstractArray::VTK_DATA_ARRAY_FREE);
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
