#include "vtkImageObscurancePreview.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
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
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

vtkStandardNewMacro(vtkImageObscurancePreview);
vtkCxxSetObjectMacro(vtkImageObscurancePreview, OpacityTransferFunction, vtkPiecewiseFunction);

namespace
{
/// The coarse grid of a fine one: extent 0 .. ceil(n / f) - 1, spacing f s, origin at the
/// centre of the first block.
struct CoarseGrid
{
  int Extent[6];
  double Spacing[3];
  double Origin[3];

  CoarseGrid(const int fine[6], const double spacing[3], const double origin[3],
    const double* direction, int f)
  {
    double shift[3];
    for (int c = 0; c < 3; ++c)
    {
      const int n = fine[2 * c + 1] - fine[2 * c] + 1;
      this->Extent[2 * c] = 0;
      this->Extent[2 * c + 1] = (n + f - 1) / f - 1;
      this->Spacing[c] = f * spacing[c];
      shift[c] = (fine[2 * c] + 0.5 * (f - 1)) * spacing[c];
    }
    for (int r = 0; r < 3; ++r)
    {
      this->Origin[r] = origin[r];
      for (int c = 0; c < 3; ++c)
      {
        this->Origin[r] += direction[3 * r + c] * shift[c];
      }
    }
  }
};

/// Block means of per-voxel densities; `density(value)` maps a scalar to its density.  Each
/// fine row is read once, in order; a block's sum still runs over its voxels in memory order.
template <typename T, typename Density>
void AverageBlocks(const T* scalars, int stride, const int fineDims[3], int f,
  const int coarseDims[3], float* out, const Density& density)
{
  const vtkIdType fineSlice = static_cast<vtkIdType>(fineDims[0]) * fineDims[1];
  vtkSMPTools::For(0, coarseDims[2], [&](vtkIdType k0, vtkIdType k1) {
    std::vector<double> sums(static_cast<std::size_t>(coarseDims[0]));
    for (vtkIdType K = k0; K < k1; ++K)
    {
      const int z0 = static_cast<int>(f * K), z1 = std::min(fineDims[2], z0 + f);
      for (int J = 0; J < coarseDims[1]; ++J)
      {
        const int y0 = f * J, y1 = std::min(fineDims[1], y0 + f);
        std::fill(sums.begin(), sums.end(), 0.0);
        for (int z = z0; z < z1; ++z)
        {
          for (int y = y0; y < y1; ++y)
          {
            const T* line = scalars + (z * fineSlice + static_cast<vtkIdType>(y) * fineDims[0]) * stride;
            for (int I = 0, x = 0; I < coarseDims[0]; ++I)
            {
              const int xEnd = std::min(fineDims[0], x + f);
              double sum = sums[I];
              for (; x < xEnd; ++x)
              {
                sum += density(line[x * stride]);
              }
              sums[I] = sum;
            }
          }
        }
        float* row = out + (K * coarseDims[1] + J) * static_cast<vtkIdType>(coarseDims[0]);
        const int rows = (z1 - z0) * (y1 - y0);
        for (int I = 0; I < coarseDims[0]; ++I)
        {
          const int count = rows * (std::min(fineDims[0], f * I + f) - f * I);
          row[I] = static_cast<float>(sums[I] / count);
        }
      }
    }
  });
}

template <typename T>
void ComputeCoarseDensity(const T* scalars, int stride, const int fineDims[3], int f,
  const int coarseDims[3], float* out, vtkPiecewiseFunction* opacity)
{
  if (!opacity)
  {
    AverageBlocks(scalars, stride, fineDims, f, coarseDims, out,
      [](T value) { return static_cast<double>(value); });
  }
  else if (std::is_integral<T>::value && sizeof(T) <= 2)
  {
    // One GetValue per representable value (65536 at most), then lookups.
    const long lowest = static_cast<long>(std::numeric_limits<T>::lowest());
    const long highest = static_cast<long>(std::numeric_limits<T>::max());
    std::vector<float> table(static_cast<std::size_t>(highest - lowest + 1));
    for (long v = lowest; v <= highest; ++v)
    {
      table[static_cast<std::size_t>(v - lowest)] =
        static_cast<float>(opacity->GetValue(static_cast<double>(v)));
    }
    const float* t = table.data();
    AverageBlocks(scalars, stride, fineDims, f, coarseDims, out,
      [t](T value) {
        return static_cast<double>(
          t[static_cast<long>(value) - static_cast<long>(std::numeric_limits<T>::lowest())]);
      });
  }
  else
  {
    AverageBlocks(scalars, stride, fineDims, f, coarseDims, out,
      [opacity](T value) {
        return static_cast<double>(static_cast<float>(opacity->GetValue(static_cast<double>(value))));
      });
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkImageObscurancePreview::vtkImageObscurancePreview()
  : Exact(vtkSmartPointer<vtkImageObscurance>::New())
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
  const CoarseGrid grid(whole, spacing, origin, direction, this->ShrinkFactor);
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

  double spacing[3];
  input->GetSpacing(spacing);
  vtkNew<vtkDoubleArray> directions;
  if (!vtkImageObscurance::GetDirections(this->NumberOfDirections, directions))
  {
    vtkErrorMacro("NumberOfDirections must be 12, 42, 162, 642 or 2562, not "
      << this->NumberOfDirections);
    return 0;
  }
  const double dmax = this->AutomaticMaxDistance
    ? 64.0 * std::min({ spacing[0], spacing[1], spacing[2] })
    : this->MaxDistance;
  if (!(dmax > 0.0) || !std::isfinite(dmax))
  {
    vtkErrorMacro("MaxDistance must be positive and finite, not " << dmax);
    return 0;
  }
  if (this->AutomaticMaxDistance)
  {
    this->MaxDistance = dmax; // report the value used, without touching MTime
  }
  if (this->DensityMode == 1 && !this->OpacityTransferFunction)
  {
    vtkErrorMacro("The Opacity density mode needs an OpacityTransferFunction");
    return 0;
  }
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
                                    << (scalars->GetName() ? scalars->GetName() : "")
                                    << "' (" << scalars->GetNumberOfComponents()
                                    << " components)");
    return 0;
  }

  int fineDims[3];
  input->GetDimensions(fineDims);
  CoarseGrid grid(input->GetExtent(), spacing, input->GetOrigin(),
    input->GetDirectionMatrix()->GetData(), this->ShrinkFactor);
  auto coarse = vtkSmartPointer<vtkImageData>::New();
  coarse->SetExtent(grid.Extent);
  coarse->SetSpacing(grid.Spacing);
  coarse->SetOrigin(grid.Origin);
  coarse->SetDirectionMatrix(input->GetDirectionMatrix());
  int coarseDims[3];
  coarse->GetDimensions(coarseDims);
  vtkNew<vtkFloatArray> density;
  density->SetName("CoarseDensity");
  density->SetNumberOfTuples(coarse->GetNumberOfPoints());
  vtkPiecewiseFunction* opacity = this->DensityMode == 1 ? this->OpacityTransferFunction : nullptr;
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(ComputeCoarseDensity(
      static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)) + this->InputComponent,
      scalars->GetNumberOfComponents(), fineDims, this->ShrinkFactor, coarseDims,
      density->GetPointer(0), opacity));
    default:
      vtkErrorMacro("Unsupported scalar type " << scalars->GetDataTypeAsString());
      return 0;
  }
  coarse->GetPointData()->SetScalars(density);

  // The exact obscurance of the coarse density; its progress is this filter's, and an abort
  // of this filter aborts it.
  vtkImageObscurance* exact = this->Exact;
  vtkNew<vtkCallbackCommand> forward;
  forward->SetClientData(this);
  forward->SetCallback([](vtkObject* caller, unsigned long, void* self, void*) {
    auto* preview = static_cast<vtkImageObscurancePreview*>(self);
    auto* inner = static_cast<vtkImageObscurance*>(caller);
    preview->UpdateProgress(inner->GetProgress());
    if (preview->GetAbortExecute())
    {
      inner->SetAbortExecute(1);
    }
  });
  const unsigned long observer = exact->AddObserver(vtkCommand::ProgressEvent, forward);
  exact->SetInputData(coarse);
  exact->SetNumberOfDirections(this->NumberOfDirections);
  exact->SetMaxDistance(dmax);
  exact->SetDistanceFunction(this->DistanceFunction);
  exact->SetDensityModeToIntensity();
  exact->SetAbortExecute(0); // an abort of an earlier run must not carry over
  exact->Update();
  exact->RemoveObserver(observer);
  vtkImageData* result = exact->GetOutput();
  if (this->GetAbortExecute())
  {
    exact->SetInputData(nullptr);
    return 1; // aborted: no result, no error
  }
  if (!result->GetPointData()->GetArray("Obscurance"))
  {
    vtkErrorMacro("The coarse obscurance failed (see vtkImageObscurance's error)");
    return 0;
  }
  output->ShallowCopy(result);
  exact->SetInputData(nullptr); // the coarse density stays in CoarseDensity only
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
