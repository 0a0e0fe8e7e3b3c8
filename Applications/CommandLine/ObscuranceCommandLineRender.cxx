// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The renders of a run: one offscreen GPU ray cast per --mode, each written as a PNG.
#include "ObscuranceCommand.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkObscuranceVolumeShading.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <string>

void ObscuranceCommand::Render()
{
  const auto& o = this->Options;
  vtkNew<vtkGPUVolumeRayCastMapper> mapper;
  mapper->SetInputData(this->Volume);
  const double* spacing = this->Volume->GetSpacing();
  const double smallest = std::min(spacing[0], std::min(spacing[1], spacing[2]));
  // Half-voxel steps and jittered ray starts: longer steps, or every ray starting on the
  // same sampling grid, give wood-grain bands on flat walls (docs/banding.md measures them).
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(o.SampleDistance > 0.0 ? o.SampleDistance : 0.5 * smallest);
  mapper->SetUseJittering(o.Jittering);
  if (!o.Shading)
  {
    this->Property->ShadeOff(); // VTK's default: the transfer function's colour, unlit
  }
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(this->Property);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(o.Background[0], o.Background[1], o.Background[2]);
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(o.Width, o.Height);
  window->AddRenderer(renderer);
  this->Messages.Watch(mapper);
  this->Messages.Watch(window);
  this->PlaceCamera(renderer);

  vtkNew<vtkObscuranceVolumeShading> shading;
  this->Messages.Watch(shading);
  shading->SetVolume(volume);
  if (this->Obscurance)
  {
    shading->SetObscuranceImage(this->Obscurance);
  }
  if (this->Saliency)
  {
    shading->SetSaliencyImage(this->Saliency);
  }
  if (this->Property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION)
  {
    shading->SetInterpolationTypeToNearest();
  }

  vtkNew<vtkVolume> mapVolume;
  vtkNew<vtkGPUVolumeRayCastMapper> mapMapper;
  if (std::find(o.Modes.begin(), o.Modes.end(), RenderMode::SaliencyMap) != o.Modes.end())
  {
    this->BuildSaliencyMap(mapVolume, mapMapper, mapper);
  }

  const std::string stem = o.Png.substr(0, o.Png.size() - 4);
  bool checked = false;
  // The renders raise no progress of their own (1.5 to 3 s each on llvmpipe): the bar
  // advances by image, half of each at the render, the rest when its PNG is written.
  const double images = static_cast<double>(o.Modes.size());
  double done = 0.0;
  for (RenderMode mode : o.Modes)
  {
    const std::string step = std::string("render ") + RenderModeName(mode);
    this->Progress.Report(step, done / images);
    const std::string file =
      o.Modes.size() == 1 ? o.Png : stem + "-" + RenderModeName(mode) + ".png";
    renderer->RemoveAllViewProps();
    renderer->AddVolume(mode == RenderMode::SaliencyMap ? mapVolume.Get() : volume.Get());
    this->SetShadingMode(shading, mode);

    this->Timed(step, [&] { window->Render(); });
    this->Progress.Report(step, (done + 0.5) / images);
    if (!checked)
    {
      checked = true;
      if (!mapper->IsRenderSupported(window, this->Property))
      {
        throw Failure{ ObscuranceExitFailure,
          "vtkGPUVolumeRayCastMapper is not supported by this OpenGL context" };
      }
    }
    std::string error = this->Messages.Take();
    if (shading->GetEnabled() && !shading->IsActive())
    {
      error = std::string("obscurance shading refused: ") + shading->GetRefusalReason();
    }
    if (!error.empty())
    {
      throw Failure{ ObscuranceExitFailure, step + ": " + error };
    }
    this->WriteImage(window, file);
    this->Images.push_back(file);
    done += 1.0;
    this->Progress.Report(step, done / images);
  }
  this->Progress.Finish();
}

void ObscuranceCommand::PlaceCamera(vtkRenderer* renderer)
{
  const auto& o = this->Options;
  vtkCamera* camera = renderer->GetActiveCamera();
  if (this->ChosenView >= 0)
  {
    this->Views->PlaceCamera(camera, this->ChosenView);
    if (o.ViewUpGiven)
    {
      // The user's up, made perpendicular to the view (kept unless nearly along it).
      double up[3] = { o.ViewUp[0], o.ViewUp[1], o.ViewUp[2] };
      const double* w = this->ChosenDirection;
      const double along = up[0] * w[0] + up[1] * w[1] + up[2] * w[2];
      double norm = 0.0;
      for (int i = 0; i < 3; ++i)
      {
        up[i] -= along * w[i];
        norm += up[i] * up[i];
      }
      if (norm >
        1e-6 * (o.ViewUp[0] * o.ViewUp[0] + o.ViewUp[1] * o.ViewUp[1] + o.ViewUp[2] * o.ViewUp[2]))
      {
        camera->SetViewUp(up);
      }
    }
  }
  else
  {
    // The front: -y made perpendicular to the up vector (from +z when up is along y).
    double up[3] = { o.ViewUp[0], o.ViewUp[1], o.ViewUp[2] };
    const double length = std::sqrt(up[0] * up[0] + up[1] * up[1] + up[2] * up[2]);
    for (double& c : up)
    {
      c /= length;
    }
    double front[3] = { 0.0, -1.0, 0.0 };
    if (std::abs(up[1]) > 0.999)
    {
      front[1] = 0.0;
      front[2] = 1.0;
    }
    const double along = front[0] * up[0] + front[1] * up[1] + front[2] * up[2];
    for (int i = 0; i < 3; ++i)
    {
      front[i] -= along * up[i];
    }
    double centre[3];
    this->Volume->GetCenter(centre);
    camera->SetFocalPoint(centre);
    camera->SetPosition(centre[0] + front[0], centre[1] + front[1], centre[2] + front[2]);
    camera->SetViewUp(up);
    renderer->ResetCamera();
    camera->Azimuth(o.Azimuth);
    camera->Elevation(o.Elevation);
    camera->OrthogonalizeViewUp();
  }
  camera->Roll(o.Roll);
  camera->Zoom(o.Zoom);
  renderer->ResetCameraClippingRange();
}

void ObscuranceCommand::BuildSaliencyMap(
  vtkVolume* mapVolume, vtkGPUVolumeRayCastMapper* mapMapper, vtkGPUVolumeRayCastMapper* mapper)
{
  // The saliency map: saliency gives the colour, the volume the opacity (two dependent
  // components: the first goes through the colour function, the second through the opacity).
  vtkNew<vtkFloatArray> pair;
  pair->SetNumberOfComponents(2);
  pair->SetNumberOfTuples(this->Scalars->GetNumberOfTuples());
  pair->SetName("SaliencyAndScalars");
  pair->CopyComponent(0, this->Saliency->GetPointData()->GetScalars(), 0);
  pair->CopyComponent(1, this->Scalars, 0);
  vtkNew<vtkImageData> image;
  image->CopyStructure(this->Volume);
  image->GetPointData()->SetScalars(pair);
  mapMapper->SetInputData(image);
  mapMapper->AutoAdjustSampleDistancesOff();
  mapMapper->SetSampleDistance(mapper->GetSampleDistance());
  mapMapper->SetUseJittering(this->Options.Jittering);
  this->Messages.Watch(mapMapper);
  vtkNew<vtkColorTransferFunction> blueToRed;
  blueToRed->SetColorSpaceToHSV();
  blueToRed->HSVWrapOff();
  blueToRed->AddRGBPoint(0.0, 0.0, 0.0, 1.0);
  blueToRed->AddRGBPoint(1.0, 1.0, 0.0, 0.0);
  vtkNew<vtkVolumeProperty> property;
  property->IndependentComponentsOff();
  property->SetColor(blueToRed);
  property->SetScalarOpacity(this->Opacity);
  property->SetInterpolationType(this->Property->GetInterpolationType());
  property->ShadeOff();
  mapVolume->SetMapper(mapMapper);
  mapVolume->SetProperty(property);
}

void ObscuranceCommand::SetShadingMode(vtkObscuranceVolumeShading* shading, RenderMode mode)
{
  const auto& o = this->Options;
  shading->SetEnabled(mode != RenderMode::Plain && mode != RenderMode::SaliencyMap);
  shading->SetMode(mode == RenderMode::ObscuranceOnly ? vtkObscuranceVolumeShading::ObscuranceOnly
      : mode == RenderMode::Spectral                  ? vtkObscuranceVolumeShading::Spectral
                                                      : vtkObscuranceVolumeShading::Modulate);
  shading->SetAmbientOnly(o.AmbientOnly);
  if (mode == RenderMode::LowHigh && !o.LowHighGiven)
  {
    shading->SetLowHigh(0.3, 0.7);
  }
  else
  {
    shading->SetLowHigh(o.Low, o.High);
  }
  shading->SetSaliencyOpacityMode(
    mode == RenderMode::Saliency ? o.SaliencyOpacityMode : vtkObscuranceVolumeShading::NoSaliency);
  shading->SetSaliencyThreshold(o.SaliencyThreshold);
  shading->SetSaliencyGain(o.SaliencyGain);
}

void ObscuranceCommand::WriteImage(vtkRenderWindow* window, const std::string& file)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff(); // the frame is still in the back buffer
  vtkNew<vtkPNGWriter> writer;
  this->Messages.Watch(writer);
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(file.c_str());
  writer->Write();
  const std::string error = this->Messages.Take();
  if (!error.empty() || writer->GetErrorCode() != 0)
  {
    throw Failure{ ObscuranceExitFailure, file + ": cannot write the image: " + error };
  }
}
