// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkViewpointSaliency.h"

#include "vtkObscuranceCoreAdapters.h"
#include "vtkSaliencyInputs.h"

#include "obscurance/ViewpointSaliency.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

// New, the constructor, destructor, GetMTime and the saliency input plumbing.
vtkSaliencyInputsCxxMacro(vtkViewpointSaliency);

//------------------------------------------------------------------------------
int vtkViewpointSaliency::GetDefaultNumberOfViewpoints()
{
  return obscurance::DefaultNumberOfViewpoints;
}

// The computation is the core's (Core/ViewpointSaliency.cxx); this class is its VTK
// pipeline, its table and its cameras.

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
  // Validate: the core's checks of the request first, then the arrays'.
  this->MostSalientView = this->LeastSalientView = this->MostSalientPerUnitAreaView = -1;
  this->Directions.clear();
  vtkTable* output;
  vtkImageData *volume, *saliencyImage;
  if (!vtkSaliencyInputs::Get(this, inputVector, outputVector, output, volume, saliencyImage))
  {
    return 0;
  }
  obscurance::PiecewiseFunction opacity;
  obscurance::ViewpointSaliencyOptions options;
  options.NumberOfViewpoints = this->NumberOfViewpoints;
  options.AreaOpacityThreshold = this->AreaOpacityThreshold;
  if (this->OpacityTransferFunction)
  {
    vtkObscuranceCoreAdapters::CopyFunction(this->OpacityTransferFunction, opacity);
    options.Opacity = &opacity;
  }
  int extent[6];
  volume->GetExtent(extent);
  double spacing[3];
  volume->GetSpacing(spacing);
  const std::string problem =
    obscurance::CheckViewpointSaliencyRequest(extent, saliencyImage->GetExtent(), spacing, options);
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
  const vtkIdType n = volume->GetNumberOfPoints();
  if (scalars->GetNumberOfTuples() != n || saliency->GetNumberOfTuples() != n)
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
  const obscurance::ViewpointSaliencyResult result =
    obscurance::ComputeViewpointSaliency(volumeView, saliencyView, options);
  if (!result.Error.empty())
  {
    vtkErrorMacro(<< result.Error);
    return 0;
  }
  if (result.Aborted || this->GetAbortExecute())
  {
    output->Initialize();
    return 1; // aborted: no result, no error
  }

  // The table: one row per view.
  const vtkIdType views = static_cast<vtkIdType>(result.Saliency.size());
  vtkNew<vtkDoubleArray> directionColumn;
  directionColumn->SetName("ViewpointDirection");
  directionColumn->SetNumberOfComponents(3);
  directionColumn->SetNumberOfTuples(views);
  std::copy(result.Directions.begin(), result.Directions.end(), directionColumn->GetPointer(0));
  output->AddColumn(directionColumn);
  for (const auto& column : { std::make_pair("Saliency", &result.Saliency),
         std::make_pair("VoxelSaliency", &result.VoxelSaliency),
         std::make_pair("ProjectedArea", &result.ProjectedArea),
         std::make_pair("SaliencyPerUnitArea", &result.SaliencyPerUnitArea) })
  {
    vtkNew<vtkDoubleArray> values;
    values->SetName(column.first);
    values->SetNumberOfTuples(views);
    std::copy(column.second->begin(), column.second->end(), values->GetPointer(0));
    output->AddColumn(values);
  }
  this->Directions = result.Directions;
  this->MostSalientView = result.MostSalientView;
  this->LeastSalientView = result.LeastSalientView;
  this->MostSalientPerUnitAreaView = result.MostSalientPerUnitAreaView;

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
