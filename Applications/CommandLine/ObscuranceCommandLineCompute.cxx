// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The computations of a run: the obscurance (or the input's), the saliency and the most or
// least salient viewpoint.
#include "ObscuranceCommand.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkImageSaliency.h"
#include "vtkMatrix3x3.h"
#include "vtkPointData.h"

#include "obscurance/Saliency.h"
#include "obscurance/Settings.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

void ObscuranceCommand::ComputeObscurance()
{
  const auto& o = this->Options;
  if (o.UseInputObscurance)
  {
    vtkPointData* points = this->Input->GetPointData();
    vtkDataArray* obscurance = points->GetArray(obscurance::ObscuranceArrayName);
    if (!obscurance || obscurance->GetNumberOfComponents() != 1)
    {
      throw Failure{ ObscuranceExitBadInput,
        "--use-input-obscurance: " + this->InputName +
          " has no one-component point array 'Obscurance' (write one with --output)" };
    }
    this->Obscurance = vtkSmartPointer<vtkImageData>::New();
    this->Obscurance->CopyStructure(this->Input);
    this->Obscurance->GetPointData()->SetScalars(obscurance);
    vtkDataArray* spectral = points->GetArray(obscurance::SpectralObscuranceArrayName);
    if (spectral && spectral->GetNumberOfComponents() == 3)
    {
      this->Obscurance->GetPointData()->AddArray(spectral);
    }
    else if (this->NeedSpectral)
    {
      throw Failure{ ObscuranceExitBadInput,
        "--use-input-obscurance: " + this->InputName +
          " has no SpectralObscurance array (write one with --spectral --output)" };
    }
    vtkDataArray* saliency = points->GetArray(obscurance::SaliencyArrayName);
    if (saliency && saliency->GetNumberOfComponents() == 1)
    {
      this->Saliency = vtkSmartPointer<vtkImageData>::New();
      this->Saliency->CopyStructure(this->Input);
      this->Saliency->GetPointData()->SetScalars(saliency);
    }
    return;
  }
  vtkNew<vtkImageObscurance> filter;
  this->Messages.Watch(filter);
  this->Progress.Watch(filter, "obscurance");
  filter->SetInputData(this->Volume);
  filter->SetNumberOfDirections(o.Directions);
  if (o.MaxDistance > 0.0)
  {
    filter->SetMaxDistance(o.MaxDistance);
  }
  filter->SetDistanceFunction(o.DistanceFunction);
  filter->SetDensityMode(o.DensityMode);
  filter->SetOpacityTransferFunction(this->Opacity);
  if (this->NeedSpectral)
  {
    filter->SetColorTransferFunction(this->Color);
  }
  filter->SetAmbientColor(o.AmbientColor[0], o.AmbientColor[1], o.AmbientColor[2]);
  std::ostringstream step;
  step << "obscurance (" << o.Directions << " directions"
       << (this->NeedSpectral ? ", spectral" : "") << ")";
  this->Timed(step.str(), [&] { filter->Update(); });
  const std::string error = this->Messages.Take();
  if (!error.empty() ||
    !filter->GetOutput()->GetPointData()->GetArray(obscurance::ObscuranceArrayName))
  {
    throw Failure{ ObscuranceExitFailure, "vtkImageObscurance: " + error };
  }
  this->MaxDistance = filter->GetMaxDistance();
  this->Obscurance = filter->GetOutput();
}

void ObscuranceCommand::ComputeSaliency()
{
  if (this->Saliency)
  {
    return; // from the input
  }
  const auto& o = this->Options;
  vtkNew<vtkImageSaliency> filter;
  this->Messages.Watch(filter);
  this->Progress.Watch(filter, "saliency");
  filter->SetInputData(this->Obscurance);
  filter->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, obscurance::ObscuranceArrayName);
  filter->SetNeighborhoodRadius(o.SaliencyRadius);
  filter->SetWeightFunction(o.SaliencyWeight);
  this->Timed("saliency", [&] { filter->Update(); });
  const std::string error = this->Messages.Take();
  if (!error.empty() ||
    !filter->GetOutput()->GetPointData()->GetArray(obscurance::SaliencyArrayName))
  {
    throw Failure{ ObscuranceExitFailure, "vtkImageSaliency: " + error };
  }
  this->Saliency = vtkSmartPointer<vtkImageData>::New();
  this->Saliency->CopyStructure(this->Volume);
  this->Saliency->GetPointData()->SetScalars(
    filter->GetOutput()->GetPointData()->GetArray(obscurance::SaliencyArrayName));
}

void ObscuranceCommand::ComputeViews()
{
  const auto& o = this->Options;
  vtkNew<vtkImageData> volume; // the saliency as a second array of the volume
  volume->CopyStructure(this->Volume);
  volume->GetPointData()->SetScalars(this->Scalars);
  volume->GetPointData()->AddArray(this->Saliency->GetPointData()->GetScalars());
  this->Messages.Watch(this->Views);
  this->Progress.Watch(this->Views, "viewpoints");
  this->Views->SetInputData(volume);
  this->Views->SetOpacityTransferFunction(this->Opacity);
  this->Views->SetNumberOfViewpoints(o.Viewpoints);
  this->Timed("viewpoint saliency (" + std::to_string(o.Viewpoints) + " views)",
    [&] { this->Views->Update(); });
  const std::string error = this->Messages.Take();
  if (!error.empty() || this->Views->GetMostSalientView() < 0)
  {
    throw Failure{ ObscuranceExitFailure, "vtkViewpointSaliency: " + error };
  }
  this->ChosenView = o.View == ViewChoice::Best ? this->Views->GetMostSalientView()
                                                : this->Views->GetLeastSalientView();
  // The viewpoint in world axes (the filter's are the image's; the camera goes through the
  // direction matrix), for the printout and the report.
  double u[3];
  this->Views->GetViewpointDirection(this->ChosenView, u);
  const double* d = this->Volume->GetDirectionMatrix()->GetData();
  double norm = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    this->ChosenDirection[i] = d[3 * i] * u[0] + d[3 * i + 1] * u[1] + d[3 * i + 2] * u[2];
    norm += this->ChosenDirection[i] * this->ChosenDirection[i];
  }
  for (double& c : this->ChosenDirection)
  {
    c /= std::sqrt(norm);
  }
  if (!o.Quiet)
  {
    std::ostringstream line;
    line << std::fixed << std::setprecision(3)
         << (o.View == ViewChoice::Best ? "best view: " : "worst view: ") << "viewpoint "
         << this->ChosenView << " of " << o.Viewpoints << ", camera from the centre along ("
         << this->ChosenDirection[0] << ", " << this->ChosenDirection[1] << ", "
         << this->ChosenDirection[2] << ")\n";
    std::cout << line.str();
  }
}
