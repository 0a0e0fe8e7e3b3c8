// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The viewer's window and controls (ObscuranceViewerWindow.h); its --test script is
// ObscuranceViewerTest.cxx.
#include "ObscuranceViewerWindow.h"

#include "ObscuranceViewerTest.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkCoordinate.h"
#include "vtkImageObscurance.h"
#include "vtkProperty2D.h"
#include "vtkSliderRepresentation2D.h"
#include "vtkTextProperty.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <sstream>

namespace
{
const char* const ModeNames[] = { "modulate", "spectral", "obscurance only" };
const int FineChoices[] = { 42, 162, 642 };
// The window: the square picture (--width pixels) at the top left, the control panel to its
// right, the status line in a bar along the bottom; none of them covers another.
const int PanelPixels = 260;
const int StatusPixels = 44; // two rows of 14-point text

/// A vtkCommand that calls a function; the function returns true when it consumed the event
/// (observers of lower priority, such as the interactor style, then do not see it).
class FunctionCommand : public vtkCommand
{
public:
  static FunctionCommand* New() { return new FunctionCommand; }
  std::function<bool(vtkObject*, unsigned long)> Function;
  void Execute(vtkObject* caller, unsigned long event, void*) override
  {
    if (this->Function && this->Function(caller, event))
    {
      this->AbortFlagOn();
    }
  }
};

} // namespace

ObscuranceViewerWindow::ObscuranceViewerWindow(
  const ObscuranceViewerOptions& options, vtkImageData* volume, const ObscuranceViewerScene& scene)
  : Opt(options)
  , Sc(scene)
  , Threshold(scene.Threshold)
  , Window(scene.Window)
{
  this->Image = volume;
  const double* spacing = volume->GetSpacing();
  this->MaxDistance = vtkImageObscurance::ComputeAutomaticMaxDistance(spacing);
  this->Fine = options.Fine;
  scene.FillColours(this->Colour);
  scene.FillOpacity(this->Threshold, this->Window, this->Opacity);

  this->Mapper->SetInputData(volume);
  // Fixed half-voxel sampling with jittered ray starts, also while a slider moves: the
  // automatic sample distance follows the frame rate and broke the volume into stripes
  // while dragging, and an unjittered ray grid draws wood-grain bands (docs/banding.md).
  this->Mapper->AutoAdjustSampleDistancesOff();
  this->Mapper->SetSampleDistance(0.5 * std::min(spacing[0], std::min(spacing[1], spacing[2])));
  this->Mapper->SetUseJittering(1);
  this->Property->SetColor(this->Colour);
  this->Property->SetScalarOpacity(this->Opacity);
  this->Property->SetInterpolationType(
    scene.Preset == "cube" ? VTK_NEAREST_INTERPOLATION : VTK_LINEAR_INTERPOLATION);
  this->Property->ShadeOn();
  this->Volume->SetMapper(this->Mapper);
  this->Volume->SetProperty(this->Property);
  // The picture on the left, square; the controls in a panel of their own on the right,
  // so that no slider or text covers the volume.
  this->Renderer->AddVolume(this->Volume);
  this->Renderer->SetBackground(0.08, 0.08, 0.1);
  const int width = options.Width + PanelPixels, height = options.Width + StatusPixels;
  this->PictureShare = static_cast<double>(options.Width) / width;
  this->StatusShare = static_cast<double>(StatusPixels) / height;
  this->Renderer->SetViewport(0.0, this->StatusShare, this->PictureShare, 1.0);
  this->Panel->SetBackground(0.16, 0.16, 0.19);
  this->Panel->SetViewport(this->PictureShare, this->StatusShare, 1.0, 1.0);
  this->Panel->InteractiveOff(); // the camera interactor stays on the picture
  this->StatusBar->SetBackground(0.12, 0.12, 0.14);
  this->StatusBar->SetViewport(0.0, 0.0, 1.0, this->StatusShare);
  this->StatusBar->InteractiveOff();
  // The controls and texts are drawn by a transparent layer over the whole window (a
  // slider in a renderer whose viewport does not start at the window's corner is drawn
  // shifted by that corner in VTK 9.1), placed over the panel and the status bar; it takes
  // no camera interaction, so the mouse still turns the picture.
  this->Overlay->SetLayer(1);
  this->Overlay->InteractiveOff();
  this->RenderWindow->SetNumberOfLayers(2);
  this->RenderWindow->AddRenderer(this->Renderer);
  this->RenderWindow->AddRenderer(this->Panel);
  this->RenderWindow->AddRenderer(this->StatusBar);
  this->RenderWindow->AddRenderer(this->Overlay);
  this->RenderWindow->SetSize(width, height);
  this->RenderWindow->SetMultiSamples(0);
  this->RenderWindow->SetWindowName("Obscurance viewer");
  this->Interactor->SetRenderWindow(this->RenderWindow);
  this->Interactor->SetInteractorStyle(this->Style);
  this->PlaceCamera();
  this->Shading->SetVolume(this->Volume);

  this->Status->GetTextProperty()->SetFontSize(14);
  this->Status->SetPosition(8, 6);
  this->Overlay->AddActor2D(this->Status);
  this->Help->GetTextProperty()->SetFontSize(14);
  this->Help->GetTextProperty()->SetVerticalJustificationToTop();
  // In the panel, below the sliders.
  this->Help->GetPositionCoordinate()->SetCoordinateSystemToNormalizedDisplay();
  this->Help->SetPosition(
    this->PictureShare + 0.05 * (1.0 - this->PictureShare), this->PanelY(0.36));
  this->Help->SetInput("h  this help\nm  mode\nr  rho function\nd  refined directions\n"
                       "+/- dmax x2 / 2\no  obscurance on/off\na  ambient only\nq  quit\n"
                       "low, high: instant\nthreshold, window: coarse\nwhile moving, refined\n"
                       "when released");
  this->Help->SetVisibility(0); // h shows it
  this->Overlay->AddActor2D(this->Help);

  const double span = scene.Range[1] - scene.Range[0];
  // Four sliders in the panel's upper part, 15% of its height apart.
  auto row = [this](int k) { return this->PanelY(0.90 - 0.15 * k); };
  this->LowSlider = this->MakeSlider("low", 0.0, 1.0, 0.0, row(0));
  this->HighSlider = this->MakeSlider("high", 0.0, 1.0, 1.0, row(1));
  this->ThresholdSlider =
    this->MakeSlider("opacity threshold", scene.Range[0], scene.Range[1], this->Threshold, row(2));
  this->WindowSlider = this->MakeSlider("opacity window", 1e-3 * span, span, this->Window, row(3));

  vtkNew<FunctionCommand> key;
  key->Function = [this](vtkObject*, unsigned long) { return this->OnKey(); };
  this->Interactor->AddObserver(vtkCommand::CharEvent, key, 1.0);
  vtkNew<FunctionCommand> timer;
  timer->Function = [this](vtkObject*, unsigned long)
  {
    this->OnTimer();
    return false;
  };
  this->Interactor->AddObserver(vtkCommand::TimerEvent, timer);
  vtkNew<FunctionCommand> frame;
  frame->Function = [this](vtkObject*, unsigned long)
  {
    ++this->Frames;
    return false;
  };
  this->RenderWindow->AddObserver(vtkCommand::EndEvent, frame);

  this->Worker.reset(new ObscuranceWorker(volume));
  this->Worker->PreviewBudget = options.PreviewBudget;
  if (options.Test)
  {
    this->Test.reset(new ObscuranceViewerTest(*this));
    ObscuranceViewerTest* test = this->Test.get();
    const int fine = this->Fine; // fixed during the test
    this->Worker->ProgressHook = [test, fine](int directions, double)
    { test->OnProgress(directions == fine); };
  }
}

ObscuranceViewerWindow::~ObscuranceViewerWindow()
{
  this->Worker.reset(); // joins the thread before the VTK objects go
}

int ObscuranceViewerWindow::Run()
{
  this->Interactor->Initialize();
  this->Recompute({ this->Opt.Coarse, this->Fine });
  this->UpdateStatus();
  this->RenderWindow->Render();
  this->Interactor->CreateRepeatingTimer(30);
  this->Start = Clock::now();
  this->Interactor->Start();
  return this->ExitCode;
}

vtkSmartPointer<vtkSliderWidget> ObscuranceViewerWindow::MakeSlider(
  const char* title, double min, double max, double value, double y)
{
  const double margin = 0.1 * (1.0 - this->PictureShare); // a tenth of the panel's width
  vtkNew<vtkSliderRepresentation2D> rep;
  rep->SetMinimumValue(min);
  rep->SetMaximumValue(max);
  rep->SetValue(value);
  rep->SetTitleText(title);
  rep->GetPoint1Coordinate()->SetCoordinateSystemToNormalizedDisplay();
  rep->GetPoint1Coordinate()->SetValue(this->PictureShare + margin, y);
  rep->GetPoint2Coordinate()->SetCoordinateSystemToNormalizedDisplay();
  rep->GetPoint2Coordinate()->SetValue(1.0 - margin, y);
  rep->SetSliderLength(0.02);
  rep->SetSliderWidth(0.03);
  rep->SetTubeWidth(0.008);
  rep->SetLabelHeight(0.025);
  rep->SetTitleHeight(0.025);
  rep->SetLabelFormat(max - min > 10.0 ? "%.0f" : "%.2f");
  auto widget = vtkSmartPointer<vtkSliderWidget>::New();
  widget->SetInteractor(this->Interactor);
  widget->SetRepresentation(rep);
  widget->SetCurrentRenderer(this->Overlay); // over the panel, not over the picture
  widget->SetDefaultRenderer(this->Overlay);
  widget->SetAnimationModeToJump();
  widget->EnabledOn();
  vtkNew<FunctionCommand> moved;
  vtkSliderWidget* w = widget;
  moved->Function = [this, w](vtkObject*, unsigned long event)
  {
    this->OnSlider(w, event == vtkCommand::EndInteractionEvent);
    return false;
  };
  widget->AddObserver(vtkCommand::InteractionEvent, moved);
  widget->AddObserver(vtkCommand::EndInteractionEvent, moved);
  return widget;
}

double ObscuranceViewerWindow::Value(vtkSliderWidget* w)
{
  return static_cast<vtkSliderRepresentation*>(w->GetRepresentation())->GetValue();
}

void ObscuranceViewerWindow::SetValue(vtkSliderWidget* w, double v)
{
  static_cast<vtkSliderRepresentation*>(w->GetRepresentation())->SetValue(v);
}

void ObscuranceViewerWindow::PlaceCamera()
{
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  double c[3];
  this->Image->GetCenter(c);
  camera->SetFocalPoint(c);
  const double* up = this->Opt.ViewUp;
  if (up[0] != 0.0 || up[1] != 0.0 || up[2] != 0.0)
  {
    // --view-up: from -y (from +z when up is along y), as the obscurance program.
    const double n = std::sqrt(up[0] * up[0] + up[1] * up[1] + up[2] * up[2]);
    double front[3] = { 0.0, -1.0, 0.0 };
    if (std::abs(up[1]) > 0.999 * n)
    {
      front[1] = 0.0;
      front[2] = 1.0;
    }
    camera->SetPosition(c[0] + front[0], c[1] + front[1], c[2] + front[2]);
    camera->SetViewUp(up[0] / n, up[1] / n, up[2] / n);
    camera->Azimuth(30.0);
    camera->Elevation(20.0);
  }
  else if (this->Sc.Preset == "cube")
  {
    camera->SetPosition(c[0] + 3.0, c[1] + 2.4, c[2] + 2.0);
    camera->SetViewUp(0.0, 0.0, 1.0);
  }
  else if (this->Sc.PatientAxes)
  {
    // A DICOM series is in patient axes: from the front (-y), head (+z) up.
    camera->SetPosition(c[0], c[1] - 1.0, c[2]);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->Azimuth(30.0);
    camera->Elevation(20.0);
  }
  else if (this->Sc.Preset == "ct-bone" || this->Sc.Preset == "ct-soft-tissue" ||
    this->Sc.Preset == "mri")
  {
    camera->SetPosition(c[0], c[1] - 1.0, c[2]);
    camera->SetViewUp(0.0, 0.0, -1.0);
    camera->Azimuth(30.0);
    camera->Elevation(30.0);
  }
  else
  {
    camera->SetPosition(c[0], c[1], c[2] + 1.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->Elevation(-70.0);
    camera->Azimuth(30.0);
  }
  camera->OrthogonalizeViewUp();
  this->Renderer->ResetCamera();
  camera->Zoom(1.2);
}

void ObscuranceViewerWindow::Recompute(std::vector<int> stages)
{
  ObscuranceRequest r;
  r.Opacity = this->Opacity;
  r.Colour = this->Shading->GetMode() == vtkObscuranceVolumeShading::Spectral
    ? this->Colour.GetPointer()
    : nullptr;
  r.Rho = this->Rho;
  r.MaxDistance = this->MaxDistance;
  r.Stages = std::move(stages);
  // The coarse stage (while a slider moves, and first after a key) is the preview.
  r.PreviewStages = this->Opt.Preview && r.Stages.front() == this->Opt.Coarse &&
      (r.Stages.size() > 1 || r.Stages.front() != this->Fine)
    ? 1
    : 0;
  this->SubmittedStages = r.Stages;
  this->Submitted = this->Worker->Submit(std::move(r));
  this->BusyFramesAtSubmit = this->BusyFrames.load();
  ++this->Submissions;
}

void ObscuranceViewerWindow::OnSlider(vtkSliderWidget* w, bool end)
{
  if (w == this->LowSlider || w == this->HighSlider)
  {
    // Uniforms: no recomputation.  The setters clamp low <= high; show what was kept.
    if (w == this->LowSlider)
      this->Shading->SetLow(Value(w));
    else
      this->Shading->SetHigh(Value(w));
    SetValue(this->LowSlider, this->Shading->GetLow());
    SetValue(this->HighSlider, this->Shading->GetHigh());
  }
  else
  {
    this->Threshold = Value(this->ThresholdSlider);
    this->Window = Value(this->WindowSlider);
    this->Sc.FillOpacity(this->Threshold, this->Window, this->Opacity);
    if (!end)
    {
      this->Recompute({ this->Opt.Coarse });
    }
    else if (this->Shown.Generation == this->Submitted && this->SubmittedStages.size() == 1)
    {
      this->Recompute({ this->Fine }); // the coarse one of this function is on screen
    }
    else
    {
      this->Recompute({ this->Opt.Coarse, this->Fine });
    }
  }
  this->UpdateStatus();
  this->RenderWindow->Render();
}

bool ObscuranceViewerWindow::OnKey()
{
  const char key = this->Interactor->GetKeyCode();
  bool recompute = false;
  switch (key)
  {
    case 'h':
      this->Help->SetVisibility(!this->Help->GetVisibility());
      break;
    case 'm':
      this->Shading->SetMode((this->Shading->GetMode() + 1) % 3);
      // Spectral needs the colour work, which the other modes skip.
      recompute = this->Shading->GetMode() == vtkObscuranceVolumeShading::Spectral;
      break;
    case 'r':
      this->Rho = (this->Rho + 1) % (vtkImageObscurance::SquareRoot + 1);
      recompute = true;
      break;
    case 'd':
    {
      int i = 0;
      while (i < 3 && FineChoices[i] != this->Fine)
        ++i;
      this->Fine = FineChoices[(i + 1) % 3];
      recompute = true;
      break;
    }
    case '+':
    case '=':
      this->MaxDistance *= 2.0;
      recompute = true;
      break;
    case '-':
      this->MaxDistance = std::max(this->MaxDistance / 2.0, 1e-3);
      recompute = true;
      break;
    case 'o':
      this->Shading->SetEnabled(!this->Shading->GetEnabled());
      break;
    case 'a':
      this->Shading->SetAmbientOnly(!this->Shading->GetAmbientOnly());
      break;
    default:
      return false; // the interactor style's keys (q quits)
  }
  if (recompute)
  {
    this->Recompute({ this->Opt.Coarse, this->Fine });
  }
  this->UpdateStatus();
  this->RenderWindow->Render();
  return true;
}

void ObscuranceViewerWindow::UpdateStatus()
{
  std::ostringstream s;
  s.precision(3);
  s << ModeNames[this->Shading->GetMode()] << (this->Shading->GetEnabled() ? "" : " (off)")
    << (this->Shading->GetAmbientOnly() ? ", ambient only" : "") << ", "
    << vtkImageObscurance::GetDistanceFunctionOptionName(this->Rho) << ", dmax "
    << this->MaxDistance << ", low " << this->Shading->GetLow() << ", high "
    << this->Shading->GetHigh() << "\n";
  if (this->Shown.Directions)
  {
    s << "obscurance: " << (this->Shown.Preview ? "preview (approximate), " : "")
      << this->Shown.Directions << " directions (" << this->Shown.Seconds << " s)";
  }
  else
  {
    s << "obscurance: none yet";
  }
  const int computing = this->Worker->CurrentDirections();
  if (computing)
  {
    s << ", computing " << computing << " directions...";
  }
  const std::string text = s.str();
  if (text != this->StatusText)
  {
    this->StatusText = text;
    this->Status->SetInput(text.c_str());
    this->StatusChanged = true;
  }
}

void ObscuranceViewerWindow::OnTimer()
{
  std::vector<ObscuranceResult> results = this->Worker->Take();
  // Interactively only the newest result matters; the test looks at each.
  if (!this->Opt.Test && results.size() > 1)
  {
    results.erase(results.begin(), results.end() - 1);
  }
  for (const ObscuranceResult& r : results)
  {
    this->Shading->SetObscuranceImage(r.Obscurance);
    this->Shown = r;
    if (r.Preview)
    {
      int d[3];
      r.Obscurance->GetDimensions(d);
      std::cout << "obscurance: preview (approximate: " << r.ShrinkFactor
                << "x-downsampled density, " << d[0] << " x " << d[1] << " x " << d[2] << "), "
                << r.Directions << " directions in " << r.Seconds << " s\n";
    }
    else
    {
      std::cout << "obscurance: " << r.Directions << " directions in " << r.Seconds << " s\n";
    }
    this->UpdateStatus();
    this->RenderWindow->Render();
    if (this->Opt.Test)
    {
      this->Test->OnResult(r);
    }
  }
  this->UpdateStatus();
  const bool busy = this->Worker->Busy();
  // The test renders every tick while a job runs, as a user orbiting the volume would:
  // those frames prove that the computation does not block the window.
  if (this->Opt.Test && busy)
  {
    ++this->BusyFrames;
  }
  if (this->StatusChanged || (this->Opt.Test && busy))
  {
    this->StatusChanged = false;
    this->RenderWindow->Render();
  }
  if (this->Opt.Test)
  {
    this->Test->OnTick(busy);
  }
}
