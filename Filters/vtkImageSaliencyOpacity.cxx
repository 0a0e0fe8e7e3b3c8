#include "vtkImageSaliencyOpacity.h"

#include "vtkObscurancePassPointData.h"
#include "vtkSaliencyInputs.h"

#include "vtkAlgorithmOutput.h"
#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

// New, the constructor, destructor, GetMTime and the saliency input plumbing.
vtkSaliencyInputsCxxMacro(vtkImageSaliencyOpacity);

namespace
{
/// Global structured index (x, y, z) -> position in an image of the given extent.
struct Indexer
{
  int Extent[6];
  vtkIdType Nx, Nxy;
  explicit Indexer(const int extent[6])
  {
    std::copy(extent, extent + 6, this->Extent);
    this->Nx = extent[1] - extent[0] + 1;
    this->Nxy = this->Nx * (extent[3] - extent[2] + 1);
  }
  vtkIdType operator()(int x, int y, int z) const
  {
    return (x - this->Extent[0]) + this->Nx * (y - this->Extent[2]) +
      this->Nxy * (z - this->Extent[4]);
  }
};

/// Opacity of every output voxel from the volume's scalars (a table for 8/16-bit types).
struct OpacityWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, vtkPiecewiseFunction* function, int component, const Indexer& in,
    const int out[6], float* opacity) const
  {
    using T = vtk::GetAPIType<ArrayT>;
    const auto tuples = vtk::DataArrayTupleRange(array);
    function->GetValue(0.0); // builds the function's internal state before the threads read it
    // 8 and 16-bit values index a table; wider types evaluate the function per voxel.
    constexpr bool tabulate = std::is_integral<T>::value && sizeof(T) <= 2;
    std::vector<float> table;
    long lowest = 0;
    if constexpr (tabulate)
    {
      lowest = static_cast<long>(std::numeric_limits<T>::lowest());
      const long count = static_cast<long>(std::numeric_limits<T>::max()) - lowest + 1;
      table.resize(static_cast<std::size_t>(count));
      for (long v = 0; v < count; ++v)
      {
        table[v] = static_cast<float>(function->GetValue(static_cast<double>(v + lowest)));
      }
    }
    const int nx = out[1] - out[0] + 1;
    const int ny = out[3] - out[2] + 1;
    const int nz = out[5] - out[4] + 1;
    vtkSMPTools::For(0, static_cast<vtkIdType>(ny) * nz, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType row = begin; row < end; ++row)
      {
        const int y = out[2] + static_cast<int>(row % ny);
        const int z = out[4] + static_cast<int>(row / ny);
        const vtkIdType source = in(out[0], y, z);
        float* o = opacity + row * nx;
        for (int i = 0; i < nx; ++i)
        {
          const double value = static_cast<double>(tuples[source + i][component]);
          if constexpr (tabulate)
          {
            o[i] = table[static_cast<long>(value) - lowest];
          }
          else
          {
            o[i] = std::isnan(value) ? 0.0f : static_cast<float>(function->GetValue(value));
          }
        }
      }
    });
  }
};

/// Modulates the opacities in place by the saliency of the same voxels.
struct ModulateWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, const Indexer& in, const int out[6], int mode, double threshold,
    double gain, float* opacity) const
  {
    const auto values = vtk::DataArrayValueRange<1>(array);
    const int nx = out[1] - out[0] + 1;
    const int ny = out[3] - out[2] + 1;
    const int nz = out[5] - out[4] + 1;
    vtkSMPTools::For(0, static_cast<vtkIdType>(ny) * nz, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType row = begin; row < end; ++row)
      {
        const int y = out[2] + static_cast<int>(row % ny);
        const int z = out[4] + static_cast<int>(row / ny);
        const vtkIdType source = in(out[0], y, z);
        float* o = opacity + row * nx;
        for (int i = 0; i < nx; ++i)
        {
          o[i] = static_cast<float>(vtkImageSaliencyOpacity::ModulateOpacity(
            o[i], static_cast<double>(values[source + i]), mode, threshold, gain));
        }
      }
    });
  }
};

bool Covers(const int outer[6], const int inner[6])
{
  for (int j = 0; j < 3; ++j)
  {
    if (inner[2 * j] < outer[2 * j] || inner[2 * j + 1] > outer[2 * j + 1])
    {
      return false;
    }
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
const char* vtkImageSaliencyOpacity::GetModeAsString()
{
  return this->Mode == ThresholdGain ? "ThresholdGain" : "Multiply";
}

//------------------------------------------------------------------------------
double vtkImageSaliencyOpacity::ModulateOpacity(
  double opacity, double saliency, int mode, double threshold, double gain)
{
  if (std::isnan(opacity) || std::isnan(saliency))
  {
    return 0.0;
  }
  const double alpha = std::min(1.0, std::max(0.0, opacity));
  double result;
  if (mode == ThresholdGain)
  {
    result = saliency < threshold ? 0.0 : alpha * gain;
  }
  else
  {
    result = alpha * saliency;
  }
  return std::min(1.0, std::max(0.0, result));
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
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData *output, *volume, *saliencyImage;
  if (!vtkSaliencyInputs::Get(this, inputVector, outputVector, output, volume, saliencyImage))
  {
    return 0;
  }
  if (!this->OpacityTransferFunction)
  {
    vtkErrorMacro("No OpacityTransferFunction: there is no opacity to modulate");
    return 0;
  }

  int outExtent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), outExtent);
  for (int j = 0; j < 3; ++j)
  {
    if (outExtent[2 * j] > outExtent[2 * j + 1])
    {
      vtkErrorMacro("The volume has no voxels (zero-length axis " << j << ")");
      return 0;
    }
  }
  if (!Covers(volume->GetExtent(), outExtent) || !Covers(saliencyImage->GetExtent(), outExtent))
  {
    vtkErrorMacro("The volume or the saliency image does not cover the requested extent");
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

  output->SetExtent(outExtent);
  output->SetOrigin(volume->GetOrigin());
  output->SetSpacing(volume->GetSpacing());
  output->SetDirectionMatrix(volume->GetDirectionMatrix());
  const vtkIdType outVoxels = output->GetNumberOfPoints();
  vtkNew<vtkFloatArray> modulated;
  modulated->SetName("ModulatedOpacity");
  modulated->SetNumberOfTuples(outVoxels);

  const Indexer volumeIndex(volume->GetExtent());
  OpacityWorker opacityWorker;
  if (!vtkArrayDispatch::Dispatch::Execute(scalars, opacityWorker, this->OpacityTransferFunction,
        this->InputComponent, volumeIndex, outExtent, modulated->GetPointer(0)))
  {
    opacityWorker(scalars, this->OpacityTransferFunction, this->InputComponent, volumeIndex,
      outExtent, modulated->GetPointer(0));
  }
  this->UpdateProgress(0.5);
  if (this->GetAbortExecute())
  {
    output->Initialize();
    return 1; // aborted: no result, no error
  }
  const Indexer saliencyIndex(saliencyImage->GetExtent());
  ModulateWorker modulateWorker;
  if (!vtkArrayDispatch::Dispatch::Execute(saliency, modulateWorker, saliencyIndex, outExtent,
        this->Mode, this->Threshold, this->Gain, modulated->GetPointer(0)))
  {
    modulateWorker(saliency, saliencyIndex, outExtent, this->Mode, this->Threshold, this->Gain,
      modulated->GetPointer(0));
  }

  // The volume's arrays come along (the scalars stay available by name).
  vtkObscurancePassPointData(volume, outExtent, output);
  // Added, then made active: SetScalars() would replace (drop) the volume's scalars.
  output->GetPointData()->AddArray(modulated);
  output->GetPointData()->SetActiveScalars("ModulatedOpacity");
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
