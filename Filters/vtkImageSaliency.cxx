#include "vtkImageSaliency.h"

#include "vtkObscuranceParameters.h"
#include "vtkObscurancePassPointData.h"

#include "vtkObscurancePieceRequest.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <new>
#include <vector>

vtkStandardNewMacro(vtkImageSaliency);

#include "vtkImageSaliencyKernel.h"

//------------------------------------------------------------------------------
vtkImageSaliency::vtkImageSaliency()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Obscurance");
}

//------------------------------------------------------------------------------
const char* vtkImageSaliency::GetWeightFunctionAsString()
{
  switch (this->WeightFunction)
  {
    case Distance:
      return "Distance";
    case InverseDistance:
      return "InverseDistance";
    default:
      return "Uniform";
  }
}

//------------------------------------------------------------------------------
bool vtkImageSaliency::ComputeNormalization(
  int radius, int weightFunction, const double spacing[3], double normalization[3])
{
  if (radius < 1 || radius > MaxRadius)
  {
    return false;
  }
  for (int j = 0; j < 3; ++j)
  {
    if (!(spacing[j] > 0.0) || !std::isfinite(spacing[j]))
    {
      return false;
    }
    normalization[j] = 0.0;
  }
  for (int dz = -radius; dz <= radius; ++dz)
    for (int dy = -radius; dy <= radius; ++dy)
      for (int dx = -radius; dx <= radius; ++dx)
      {
        const double r[3] = { dx * spacing[0], dy * spacing[1], dz * spacing[2] };
        const double w = Weight(weightFunction, std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]));
        for (int j = 0; j < 3; ++j)
        {
          normalization[j] += w * r[j] * r[j];
        }
      }
  return true;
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
    [this](vtkInformation*, const int*, long long halo[3]) {
      const long long radius = std::min(MaxRadius, std::max(0, this->NeighborhoodRadius));
      halo[0] = halo[1] = halo[2] =
        this->NeedsWholeVolume() ? vtkObscurancePieceRequest::WholeAxis : radius;
    });
}

//------------------------------------------------------------------------------
int vtkImageSaliency::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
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

  if (this->NeighborhoodRadius < 1 || this->NeighborhoodRadius > MaxRadius)
  {
    vtkErrorMacro("NeighborhoodRadius must be 1 (3^3 voxels) or 2 (5^3 voxels), not "
      << this->NeighborhoodRadius);
    return 0;
  }
  const int R = this->NeighborhoodRadius;

  int outExtent[6];
  int whole[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), outExtent);
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  const int* inExtent = input->GetExtent();
  int target[6];
  const bool wholeVolume = this->NeedsWholeVolume();
  std::copy(wholeVolume ? whole : outExtent, (wholeVolume ? whole : outExtent) + 6, target);
  for (int j = 0; j < 3; ++j)
  {
    if (inExtent[2 * j] > inExtent[2 * j + 1] || outExtent[2 * j] > outExtent[2 * j + 1])
    {
      vtkErrorMacro("Input has no voxels (zero-length axis " << j << ")");
      return 0;
    }
    const int needLo = std::max(whole[2 * j], target[2 * j] - R);
    const int needHi = std::min(whole[2 * j + 1], target[2 * j + 1] + R);
    if (outExtent[2 * j] < whole[2 * j] || outExtent[2 * j + 1] > whole[2 * j + 1] ||
      needLo < inExtent[2 * j] || needHi > inExtent[2 * j + 1])
    {
      vtkErrorMacro("Input extent does not cover the requested output extent and its halo");
      return 0;
    }
  }

  double spacing[3];
  input->GetSpacing(spacing);
  if (!vtkObscuranceParameters::ValidateSpacing(this, spacing, "Input"))
  {
    return 0;
  }

  vtkDataArray* obscurance = this->GetInputArrayToProcess(0, inputVector);
  if (!obscurance)
  {
    vtkErrorMacro("No obscurance array: the input has no point array '"
      << (this->GetInputArrayInformation(0)->Get(vtkDataObject::FIELD_NAME())
             ? this->GetInputArrayInformation(0)->Get(vtkDataObject::FIELD_NAME())
             : "")
      << "' (run vtkImageObscurance first, or choose the array with SetInputArrayToProcess)");
    return 0;
  }
  const int components = obscurance->GetNumberOfComponents();
  if (components != 1 && components != 3)
  {
    vtkErrorMacro("The obscurance array '" << (obscurance->GetName() ? obscurance->GetName() : "")
                                           << "' has " << components
                                           << " components: expected 1 (Obscurance) or 3 "
                                              "(SpectralObscurance, reduced by luminance)");
    return 0;
  }
  if (obscurance->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    vtkErrorMacro("The obscurance array must have one tuple per point");
    return 0;
  }

  output->SetExtent(outExtent);
  output->SetOrigin(input->GetOrigin());
  output->SetSpacing(spacing);
  output->SetDirectionMatrix(input->GetDirectionMatrix());
  const vtkIdType outVoxels = output->GetNumberOfPoints();

  vtkNew<vtkFloatArray> saliency;
  saliency->SetName("Saliency");
  vtkNew<vtkFloatArray> gradient;
  gradient->SetName("ObscuranceGradient");
  gradient->SetNumberOfComponents(3);
  // The whole volume is computed when only a piece is output (ScaleToUnitRange).
  const bool direct = SameExtent(target, outExtent);
  std::vector<float> wholeSaliency;
  bool allocated = false;
  try // VTK's arrays report a failed allocation, or throw std::bad_alloc
  {
    allocated = saliency->Allocate(outVoxels) &&
      (!this->OutputGradient || gradient->Allocate(3 * outVoxels));
    if (allocated && !direct)
    {
      wholeSaliency.resize(static_cast<std::size_t>(target[1] - target[0] + 1) *
        (target[3] - target[2] + 1) * (target[5] - target[4] + 1));
    }
  }
  catch (const std::bad_alloc&)
  {
    allocated = false;
  }
  if (!allocated)
  {
    vtkErrorMacro("Cannot allocate the saliency of " << outVoxels << " voxels");
    output->Initialize();
    return 0;
  }
  saliency->SetNumberOfTuples(outVoxels);
  if (this->OutputGradient)
  {
    gradient->SetNumberOfTuples(outVoxels);
  }

  GradientJob job;
  job.Filter = this;
  job.Input = obscurance;
  job.Luminance = components == 3;
  std::copy(inExtent, inExtent + 6, job.InExtent);
  std::copy(whole, whole + 6, job.Whole);
  std::copy(target, target + 6, job.Target);
  std::copy(outExtent, outExtent + 6, job.Out);
  job.K.Build(R, this->WeightFunction, spacing, this->NormalizeGradient);
  job.Saliency = direct ? saliency->GetPointer(0) : wholeSaliency.data();
  job.Gradient = this->OutputGradient ? gradient->GetPointer(0) : nullptr;
  if (!job.Run())
  {
    output->Initialize();
    return 1; // aborted: no result, no error
  }
  this->SaliencyMaximum = job.Maximum;
  this->NumberOfNonFiniteVoxels = job.NonFinite;
  if (job.NonFinite > 0)
  {
    vtkWarningMacro(<< job.NonFinite
                    << " voxels have a non-finite obscurance gradient: their saliency is 0");
  }

  if (this->ScaleToUnitRange)
  {
    // Dividing by the maximum itself (not multiplying by its inverse) makes it exactly 1.
    // A fixed ScaleMaximum may be below some values: those are clamped to 1.
    const double scaleMaximum = wholeVolume ? job.Maximum : this->ScaleMaximum;
    const float maximum = static_cast<float>(scaleMaximum);
    const bool zero = !(maximum > 0.0f);
    const auto scaled = [zero, maximum](float value) {
      return zero ? 0.0f : std::min(1.0f, value / maximum);
    };
    float* out = saliency->GetPointer(0);
    const float* in = job.Saliency;
    const int nx = outExtent[1] - outExtent[0] + 1;
    const int ny = outExtent[3] - outExtent[2] + 1;
    const vtkIdType tx = target[1] - target[0] + 1;
    const vtkIdType ty = target[3] - target[2] + 1;
    if (direct)
    {
      vtkSMPTools::For(0, outVoxels, [&](vtkIdType begin, vtkIdType end) {
        for (vtkIdType id = begin; id < end; ++id)
        {
          out[id] = scaled(out[id]);
        }
      });
    }
    else
    {
      // Rows of the piece inside the whole volume's buffer.
      vtkSMPTools::For(0, static_cast<vtkIdType>(ny) * (outExtent[5] - outExtent[4] + 1),
        [&](vtkIdType begin, vtkIdType end) {
          for (vtkIdType row = begin; row < end; ++row)
          {
            const vtkIdType y = row % ny + outExtent[2] - target[2];
            const vtkIdType z = row / ny + outExtent[4] - target[4];
            const float* source = in + (outExtent[0] - target[0]) + tx * (y + ty * z);
            float* destination = out + row * nx;
            for (int i = 0; i < nx; ++i)
            {
              destination[i] = scaled(source[i]);
            }
          }
        });
    }
    vtkNew<vtkDoubleArray> scale;
    scale->SetName("SaliencyMaximum");
    scale->SetNumberOfTuples(1);
    scale->SetValue(0, scaleMaximum);
    output->GetFieldData()->AddArray(scale);
  }

  if (this->PassInputArrays)
  {
    vtkObscurancePassPointData(input, outExtent, output);
  }
  // Added, then made active: SetScalars() would replace a passed array that is active.
  output->GetPointData()->AddArray(saliency);
  output->GetPointData()->SetActiveScalars("Saliency");
  if (this->OutputGradient)
  {
    output->GetPointData()->AddArray(gradient);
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
