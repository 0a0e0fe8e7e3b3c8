#include "vtkViewpointSaliency.h"

#include "vtkSaliencyInputs.h"

#include "obscurance/Directions.h"
#include "ObscuranceLineGeometry.h"
#include "vtkObscuranceParameters.h"

#include "vtkAlgorithmOutput.h"
#include "vtkArrayDispatch.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <thread>
#include <type_traits>

// New, the constructor, destructor, GetMTime and the saliency input plumbing.
vtkSaliencyInputsCxxMacro(vtkViewpointSaliency);

#include "vtkViewpointSaliencyKernel.h"

//------------------------------------------------------------------------------
int vtkViewpointSaliency::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector*)
{
  return 1;
}

//------------------------------------------------------------------------------
int vtkViewpointSaliency::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Every view needs every voxel.
  for (int port = 0; port < 2; ++port)
  {
    for (int c = 0; c < inputVector[port]->GetNumberOfInformationObjects(); ++c)
    {
      vtkInformation* inInfo = inputVector[port]->GetInformationObject(c);
      if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
      {
        int whole[6];
        inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
        inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), whole, 6);
      }
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkViewpointSaliency::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->MostSalientView = this->LeastSalientView = this->MostSalientPerUnitAreaView = -1;
  this->Directions.clear();
  vtkTable* output;
  vtkImageData *volume, *saliencyImage;
  if (!vtkSaliencyInputs::Get(this, inputVector, outputVector, output, volume, saliencyImage))
  {
    return 0;
  }

  if (!obscurance::IsValidDirectionCount(this->NumberOfViewpoints))
  {
    vtkErrorMacro(
      "NumberOfViewpoints must be 12, 42, 162, 642 or 2562, not " << this->NumberOfViewpoints);
    return 0;
  }
  if (!this->OpacityTransferFunction)
  {
    vtkErrorMacro("No OpacityTransferFunction: visibility needs the rendering's opacity");
    return 0;
  }
  int extent[6];
  volume->GetExtent(extent);
  for (int j = 0; j < 3; ++j)
  {
    if (extent[2 * j] > extent[2 * j + 1])
    {
      vtkErrorMacro("The volume has no voxels (zero-length axis " << j << ")");
      return 0;
    }
  }
  if (!std::equal(extent, extent + 6, saliencyImage->GetExtent()))
  {
    vtkErrorMacro("The saliency image's extent differs from the volume's");
    return 0;
  }
  double spacing[3];
  volume->GetSpacing(spacing);
  if (!vtkObscuranceParameters::ValidateSpacing(this, spacing, "Volume"))
  {
    return 0;
  }

  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector);
  vtkDataArray* saliency = this->GetInputArrayToProcess(1, saliencyImage);
  if (!vtkSaliencyInputs::ValidateArrays(this, scalars, this->InputComponent, saliency))
  {
    return 0;
  }
  const vtkIdType n = volume->GetNumberOfPoints();
  if (scalars->GetNumberOfTuples() != n || saliency->GetNumberOfTuples() != n)
  {
    vtkErrorMacro("The scalars and the saliency must have one tuple per voxel");
    return 0;
  }

  // Per voxel: opacity and opacity x saliency, x fastest; a y-fastest copy for the views
  // whose first minor axis is y (major axis x).
  const int dims[3] = { extent[1] - extent[0] + 1, extent[3] - extent[2] + 1,
    extent[5] - extent[4] + 1 };
  Layout layoutX, layoutY;
  const int xFirst[3] = { 0, 1, 2 };
  std::copy(xFirst, xFirst + 3, layoutX.Axes);
  std::copy(dims, dims + 3, layoutX.Size);
  layoutX.Alpha.resize(static_cast<std::size_t>(n));
  layoutX.Weighted.resize(static_cast<std::size_t>(n));
  OpacityWorker opacityWorker;
  if (!vtkArrayDispatch::Dispatch::Execute(
        scalars, opacityWorker, this->OpacityTransferFunction, this->InputComponent, layoutX.Alpha))
  {
    opacityWorker(scalars, this->OpacityTransferFunction, this->InputComponent, layoutX.Alpha);
  }
  SaliencyWorker saliencyWorker;
  if (!vtkArrayDispatch::Dispatch::Execute(
        saliency, saliencyWorker, layoutX.Alpha, layoutX.Weighted))
  {
    saliencyWorker(saliency, layoutX.Alpha, layoutX.Weighted);
  }
  const std::vector<obscurance::Vector3> directions =
    obscurance::GenerateDirections(this->NumberOfViewpoints);
  const obscurance::Vector3 s(spacing[0], spacing[1], spacing[2]);
  bool majorX = false;
  for (const auto& u : directions)
  {
    majorX = majorX || ObscuranceLineGeometry::MajorAxis(u / s) == 0;
  }
  if (majorX)
  {
    Transpose(layoutX, layoutY);
    FindRowRanges(layoutY);
  }
  FindRowRanges(layoutX);
  const Layout* layouts[3] = { &layoutX, &layoutY, nullptr };

  std::vector<View> views(directions.size());
  for (std::size_t i = 0; i < directions.size(); ++i)
  {
    SetUpView(directions[i], extent, spacing, layouts, views[i]);
  }
  std::map<int, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < views.size(); ++i)
  {
    groups[views[i].Group].push_back(i);
  }
  std::vector<std::vector<std::size_t>> batches;
  for (const auto& group : groups)
  {
    for (std::size_t begin = 0; begin < group.second.size(); begin += ViewsPerBatch)
    {
      const std::size_t end = std::min(group.second.size(), begin + ViewsPerBatch);
      batches.emplace_back(group.second.begin() + begin, group.second.begin() + end);
    }
  }
  this->UpdateProgress(0.1);

  std::vector<double> viewSaliency(views.size(), 0.0);
  std::vector<double> viewArea(views.size(), 0.0);
  std::atomic<int> done(0);
  std::atomic<bool> abort(false);
  const std::thread::id mainThread = std::this_thread::get_id();
  const double threshold = this->AreaOpacityThreshold;
  vtkSMPTools::For(
    0, static_cast<vtkIdType>(batches.size()), 1, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType b = begin; b < end && !abort; ++b)
      {
        std::vector<View*> batch;
        for (std::size_t i : batches[b])
        {
          batch.push_back(&views[i]);
        }
        SweepBatch(batch, threshold, viewSaliency, viewArea, batches[b], abort);
        done += static_cast<int>(batch.size());
        if (std::this_thread::get_id() == mainThread)
        {
          this->UpdateProgress(0.1 + 0.9 * done / static_cast<double>(views.size()));
          if (this->GetAbortExecute())
          {
            abort = true;
          }
        }
      }
    });
  if (abort || this->GetAbortExecute())
  {
    output->Initialize();
    return 1; // aborted: no result, no error
  }

  vtkNew<vtkDoubleArray> directionColumn;
  directionColumn->SetName("ViewpointDirection");
  directionColumn->SetNumberOfComponents(3);
  directionColumn->SetNumberOfTuples(static_cast<vtkIdType>(views.size()));
  vtkNew<vtkDoubleArray> saliencyColumn;
  saliencyColumn->SetName("Saliency");
  saliencyColumn->SetNumberOfTuples(static_cast<vtkIdType>(views.size()));
  vtkNew<vtkDoubleArray> voxelColumn;
  voxelColumn->SetName("VoxelSaliency");
  voxelColumn->SetNumberOfTuples(static_cast<vtkIdType>(views.size()));
  vtkNew<vtkDoubleArray> areaColumn;
  areaColumn->SetName("ProjectedArea");
  areaColumn->SetNumberOfTuples(static_cast<vtkIdType>(views.size()));
  vtkNew<vtkDoubleArray> densityColumn;
  densityColumn->SetName("SaliencyPerUnitArea");
  densityColumn->SetNumberOfTuples(static_cast<vtkIdType>(views.size()));
  double best = -1.0, worst = 0.0, bestDensity = -1.0;
  for (std::size_t i = 0; i < views.size(); ++i)
  {
    const auto id = static_cast<vtkIdType>(i);
    const double image = viewSaliency[i] * views[i].PixelArea;
    const double density = viewArea[i] > 0.0 ? image / viewArea[i] : 0.0;
    directionColumn->SetTuple(id, views[i].U);
    saliencyColumn->SetValue(id, image);
    voxelColumn->SetValue(id, viewSaliency[i]);
    areaColumn->SetValue(id, viewArea[i]);
    densityColumn->SetValue(id, density);
    for (int j = 0; j < 3; ++j)
    {
      this->Directions.push_back(views[i].U[j]);
    }
    if (image > best)
    {
      best = image;
      this->MostSalientView = static_cast<int>(i);
    }
    if (i == 0 || image < worst)
    {
      worst = image;
      this->LeastSalientView = static_cast<int>(i);
    }
    if (density > bestDensity)
    {
      bestDensity = density;
      this->MostSalientPerUnitAreaView = static_cast<int>(i);
    }
  }
  output->AddColumn(directionColumn);
  output->AddColumn(saliencyColumn);
  output->AddColumn(voxelColumn);
  output->AddColumn(areaColumn);
  output->AddColumn(densityColumn);

  // Camera placement: the centre and bounding radius in world space.
  const double centreIndex[3] = { 0.5 * (extent[0] + extent[1]), 0.5 * (extent[2] + extent[3]),
    0.5 * (extent[4] + extent[5]) };
  volume->TransformContinuousIndexToPhysicalPoint(centreIndex, this->Center);
  double diagonal = 0.0;
  for (int j = 0; j < 3; ++j)
  {
    const double length = (extent[2 * j + 1] - extent[2 * j]) * spacing[j];
    diagonal += length * length;
  }
  this->Radius =
    std::max(0.5 * std::sqrt(diagonal), 0.5 * std::min({ spacing[0], spacing[1], spacing[2] }));
  std::copy(volume->GetDirectionMatrix()->GetData(), volume->GetDirectionMatrix()->GetData() + 9,
    this->DirectionMatrix);
  this->AddCameraColumns(output);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkViewpointSaliency::AddCameraColumns(vtkTable* output) const
{
  // PlaceCamera's result for each view, so that a client that holds only the table (a
  // ParaView client, a script reading a file) can put its camera on any view.
  const vtkIdType views = this->GetNumberOfViews();
  vtkNew<vtkDoubleArray> position, focalPoint, viewUp, parallelScale;
  position->SetName("CameraPosition");
  focalPoint->SetName("CameraFocalPoint");
  viewUp->SetName("CameraViewUp");
  parallelScale->SetName("CameraParallelScale");
  for (vtkDoubleArray* column : { position.Get(), focalPoint.Get(), viewUp.Get() })
  {
    column->SetNumberOfComponents(3);
    column->SetNumberOfTuples(views);
  }
  parallelScale->SetNumberOfTuples(views);
  vtkNew<vtkCamera> camera;
  for (vtkIdType v = 0; v < views; ++v)
  {
    this->PlaceCamera(camera, static_cast<int>(v));
    position->SetTuple(v, camera->GetPosition());
    focalPoint->SetTuple(v, camera->GetFocalPoint());
    viewUp->SetTuple(v, camera->GetViewUp());
    parallelScale->SetValue(v, camera->GetParallelScale());
  }
  for (vtkDoubleArray* column :
    { position.Get(), focalPoint.Get(), viewUp.Get(), parallelScale.Get() })
  {
    output->AddColumn(column);
  }
  // The best views' rows, as field data of the table.
  for (const auto& named : { std::make_pair("MostSalientView", this->MostSalientView),
         std::make_pair("LeastSalientView", this->LeastSalientView),
         std::make_pair("MostSalientPerUnitAreaView", this->MostSalientPerUnitAreaView) })
  {
    vtkNew<vtkIntArray> index;
    index->SetName(named.first);
    index->InsertNextValue(named.second);
    output->GetFieldData()->AddArray(index);
  }
}

//------------------------------------------------------------------------------
bool vtkViewpointSaliency::GetViewpointDirection(int view, double direction[3]) const
{
  if (view < 0 || view >= this->GetNumberOfViews())
  {
    return false;
  }
  std::copy(
    this->Directions.begin() + 3 * view, this->Directions.begin() + 3 * view + 3, direction);
  return true;
}

//------------------------------------------------------------------------------
bool vtkViewpointSaliency::PlaceCamera(vtkCamera* camera, int view) const
{
  double u[3];
  if (!camera || !this->GetViewpointDirection(view, u))
  {
    return false;
  }
  double w[3];
  const double* d = this->DirectionMatrix;
  for (int i = 0; i < 3; ++i)
  {
    w[i] = d[3 * i] * u[0] + d[3 * i + 1] * u[1] + d[3 * i + 2] * u[2];
  }
  const double norm = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  for (double& c : w)
  {
    c /= norm;
  }
  // View up: the world axis least aligned with the view direction, made orthogonal to it.
  int axis = 0;
  for (int j = 1; j < 3; ++j)
  {
    if (std::abs(w[j]) < std::abs(w[axis]))
    {
      axis = j;
    }
  }
  double up[3] = { 0, 0, 0 };
  up[axis] = 1.0;
  const double along = up[axis] * w[axis];
  double upNorm = 0.0;
  for (int j = 0; j < 3; ++j)
  {
    up[j] -= along * w[j];
    upNorm += up[j] * up[j];
  }
  upNorm = std::sqrt(upNorm);
  const double distance = 3.0 * this->Radius;
  camera->SetFocalPoint(this->Center);
  camera->SetPosition(this->Center[0] + distance * w[0], this->Center[1] + distance * w[1],
    this->Center[2] + distance * w[2]);
  camera->SetViewUp(up[0] / upNorm, up[1] / upNorm, up[2] / upNorm);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(this->Radius);
  camera->SetClippingRange(distance - 1.01 * this->Radius, distance + 1.01 * this->Radius);
  return true;
}

//------------------------------------------------------------------------------
void vtkViewpointSaliency::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfViewpoints: " << this->NumberOfViewpoints << "\n";
  os << indent << "OpacityTransferFunction: " << this->OpacityTransferFunction << "\n";
  os << indent << "InputComponent: " << this->InputComponent << "\n";
  os << indent << "AreaOpacityThreshold: " << this->AreaOpacityThreshold << "\n";
  os << indent << "MostSalientView: " << this->MostSalientView << "\n";
  os << indent << "LeastSalientView: " << this->LeastSalientView << "\n";
  os << indent << "MostSalientPerUnitAreaView: " << this->MostSalientPerUnitAreaView << "\n";
  os << indent << "NumberOfViews: " << this->GetNumberOfViews() << "\n";
  os << indent << "Center: (" << this->Center[0] << ", " << this->Center[1] << ", "
     << this->Center[2] << ")\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "DirectionMatrix: (" << this->DirectionMatrix[0];
  for (int i = 1; i < 9; ++i)
  {
    os << ", " << this->DirectionMatrix[i];
  }
  os << ")\n";
}
