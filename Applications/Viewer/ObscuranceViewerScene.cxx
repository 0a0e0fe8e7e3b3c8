// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ObscuranceViewerScene.h"

#include "ObscurancePhantomSource.h"
#include "ObscuranceViewerOptions.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageAlgorithm.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObscuranceTransferFunctionPresets.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"

#include <algorithm>
#include <iostream>

namespace
{
bool IsPresetName(const std::string& name)
{
  return vtkObscuranceTransferFunctionPresets::GetPresetFromName(name.c_str()) >= 0;
}

/// A preset's functions placed on the scene's range (the presets' Automatic mode).
bool BuildPreset(const ObscuranceViewerScene& scene, vtkPiecewiseFunction* opacity,
  vtkColorTransferFunction* colour)
{
  vtkNew<vtkObscuranceTransferFunctionPresets> presets;
  presets->SetPresetFromName(scene.Preset.c_str());
  presets->SetScalarRange(scene.Range[0], scene.Range[1]);
  return presets->Build(opacity, colour);
}

} // namespace

bool ObscuranceViewerScene::Load(
  const ObscuranceViewerOptions& o, vtkSmartPointer<vtkImageData>& volume)
{
  if (!o.Source.Input.empty())
  {
    // The obscurance program's reader and flags: every format, raw data and DICOM series,
    // with the patient geometry kept as the image's origin and direction (docs/dicom.md).
    std::string error, format;
    volume = o.Source.Read(error, &format);
    this->PatientAxes = format == "DICOM";
    if (!volume)
    {
      std::cerr << "error: " << error << "\n";
      return false;
    }
    vtkDataArray* scalars = volume->GetPointData()->GetScalars();
    if (!scalars && volume->GetPointData()->GetNumberOfArrays() > 0)
    {
      volume->GetPointData()->SetActiveScalars(volume->GetPointData()->GetArrayName(0));
      scalars = volume->GetPointData()->GetScalars();
    }
    if (!scalars || scalars->GetNumberOfComponents() != 1)
    {
      std::cerr << o.Source.Input << " has no one-component point scalars\n";
      return false;
    }
    this->Preset = o.Preset.empty() ? "ct-bone" : o.Preset;
  }
  else
  {
    // The parser took only the phantoms that ObscuranceNewPhantomSource knows.
    vtkSmartPointer<vtkImageAlgorithm> source = ObscuranceNewPhantomSource(o.Phantom, o.Volume);
    source->Update();
    volume = source->GetOutput();
    this->Preset = o.Preset.empty() ? o.Phantom : o.Preset;
  }
  volume->GetPointData()->GetScalars()->GetRange(this->Range);
  const double lo = this->Range[0];
  const double span = this->Range[1] - this->Range[0];
  if (!(span > 0.0))
  {
    std::cerr << "The volume is constant: nothing to render\n";
    return false;
  }
  if (IsPresetName(this->Preset))
  {
    this->RampFromPreset();
  }
  else if (this->Preset == "cube")
  {
    this->Threshold = 0.5;
    this->Window = 0.5;
    this->MaxOpacity = 1.0;
  }
  else if (this->Preset == "spheres")
  {
    this->Threshold = 32.0;
    this->Window = 160.0;
    this->MaxOpacity = 0.5;
  }
  else
  {
    this->Threshold = lo + 40.0 / 255.0 * span;
    this->Window = 60.0 / 255.0 * span;
    this->MaxOpacity = 0.8;
  }
  return true;
}

void ObscuranceViewerScene::FillColours(vtkColorTransferFunction* colour) const
{
  colour->RemoveAllPoints();
  if (IsPresetName(this->Preset))
  {
    BuildPreset(*this, nullptr, colour);
  }
  else if (this->Preset == "cube")
  {
    colour->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
    colour->AddRGBPoint(1.0, 0.1, 0.8, 0.1);
    colour->AddRGBPoint(2.0, 0.1, 0.2, 0.9);
    colour->AddRGBPoint(3.0, 1.0, 1.0, 1.0);
  }
  else if (this->Preset == "spheres")
  {
    colour->AddRGBPoint(64.0, 0.9, 0.7, 0.5);
    colour->AddRGBPoint(128.0, 0.8, 0.3, 0.3);
    colour->AddRGBPoint(255.0, 1.0, 1.0, 0.9);
  }
  else
  {
    colour->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
    colour->AddRGBPoint(60.0, 0.9, 0.35, 0.25);
    colour->AddRGBPoint(220.0, 1.0, 0.9, 0.8);
  }
}

/**
 * The slider form of a preset's opacity: the threshold is where it starts to rise, the
 * window how far it takes to reach 90% of its maximum, which becomes MaxOpacity.
 */
void ObscuranceViewerScene::RampFromPreset()
{
  vtkNew<vtkPiecewiseFunction> opacity;
  if (!BuildPreset(*this, opacity, nullptr) || opacity->GetSize() < 2)
  {
    return;
  }
  double node[4], top = 0.0;
  for (int i = 0; i < opacity->GetSize(); ++i)
  {
    opacity->GetNodeValue(i, node);
    top = std::max(top, node[1]);
  }
  double start = this->Range[0], end = this->Range[1];
  for (int i = 0; i < opacity->GetSize(); ++i)
  {
    opacity->GetNodeValue(i, node);
    if (node[1] <= 0.0)
    {
      start = node[0];
    }
    else if (node[1] >= 0.9 * top)
    {
      end = node[0];
      break;
    }
  }
  this->Threshold = std::max(start, this->Range[0]);
  this->Window = std::max(end - this->Threshold, 1e-3 * (this->Range[1] - this->Range[0]));
  this->MaxOpacity = top;
}

void ObscuranceViewerScene::FillOpacity(
  double threshold, double window, vtkPiecewiseFunction* opacity) const
{
  opacity->RemoveAllPoints();
  const double low = this->Range[0], high = this->Range[1];
  const double step = 1e-3 * (high - low);
  const double top = std::min(std::max(threshold, low) + std::max(window, step), high);
  const double start = std::max(low, std::min(threshold, top - step));
  opacity->AddPoint(low, 0.0);
  if (start - low >= step)
  {
    opacity->AddPoint(start, 0.0);
  }
  opacity->AddPoint(top, this->MaxOpacity);
  if (high - top >= step)
  {
    opacity->AddPoint(high, this->MaxOpacity);
  }
}
