// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Interactive obscurance viewer: the paper's interactive editing (Ruiz et al. 2008, section
// 5.1).  A render window with sliders for low, high and the opacity transfer function's
// threshold and window, and keys for the shading mode, the rho function, the number of
// directions, dmax and a help overlay.
//
// Low and high are shader uniforms and show on the next frame.  Everything else that
// changes the obscurance (the opacity function, rho, dmax, the directions) recomputes it in
// a background thread, so the window never blocks: while a slider moves the obscurance is
// recomputed as a PREVIEW, an approximation (vtkImageObscurancePreview: the exact
// obscurance, with the coarse number of directions (12), of the density averaged over 2x2x2
// blocks, on the coarse grid, which the shading upsamples on the GPU; 3x3x3 or 4x4x4 when
// previews take longer than --preview-budget), and when it stops it
// is computed exactly at full resolution with the fine number (162).  --no-preview makes
// the coarse stage full-resolution too (exact, 12 directions).  A newer request cancels a
// running computation (AbortExecute), and the main thread swaps each result in from a
// repeating timer.
//
// --test drives the same code without a user: it waits for the first refinement, moves the
// threshold slider as a user would (start and move events), waits for the coarse obscurance
// of its last position, releases it (end event), waits for the refined obscurance, moves the
// low slider, presses r twice (the first request must be cancelled), checks what it saw and
// writes a screenshot.
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageConcentricSpheresSource.h"
#include "vtkImageCubePhantomSource.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkImageVesselTreeSource.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObscuranceTransferFunctionPresets.h"
#include "vtkObscuranceVolumeShading.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkProperty2D.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSliderRepresentation2D.h"
#include "vtkSliderWidget.h"
#include "vtkSmartPointer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include "ObscuranceInputOptions.h"
#include "ObscuranceWorker.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

const char* const RhoNames[] = { "all-or-nothing", "linear", "exponential", "square root" };
const char* const ModeNames[] = { "modulate", "spectral", "obscurance only" };
const int FineChoices[] = { 42, 162, 642 };
// The window: the square picture (--width pixels) at the top left, the control panel to its
// right, the status line in a bar along the bottom; none of them covers another.
const int PanelPixels = 260;
const int StatusPixels = 44; // two rows of 14-point text

struct Options
{
  // The input flags of the obscurance program, read by the same vtkObscuranceVolumeReader
  // (Source.Input is the file or folder; empty: a phantom).
  ObscuranceInputOptions Source;
  bool PrintGeometry = false;
  double ViewUp[3] = { 0.0, 0.0, 0.0 }; // --view-up; zero: the scene's default
  std::string Phantom = "vessels";
  std::string Preset; // empty: the phantom's own look, ct-bone for files
  int Volume = 128;
  int Width = 800;
  int Coarse = 12;
  int Fine = 162;
  bool Preview = true;
  double PreviewBudget = 0.25; // seconds; 0: always 2x2x2 blocks
  bool Test = false;
  std::string Screenshot;
  std::string Timings; // --timings: JSON of the test's computation times
  double Timeout = 300.0;
};

void Usage(std::ostream& os, const char* program)
{
  os << "Usage: " << program << " [options]\n\n"
     << "Interactive obscurance-based volume rendering (Ruiz et al. 2008).  Sliders: low, high\n"
     << "(shader uniforms, immediate), opacity threshold and window (recompute the obscurance:\n"
     << "coarse while the slider moves, refined when it stops, in a background thread).\n"
     << "Keys (press h in the window for this list):\n"
     << "  m  shading mode: modulate, spectral (colour bleeding), obscurance only\n"
     << "  r  rho function: all-or-nothing, linear, exponential, square root\n"
     << "  d  refined number of directions: 42, 162, 642\n"
     << "  + / -  dmax x2 / /2\n"
     << "  o  obscurance on / off        a  ambient-only on / off\n"
     << "  h  help overlay               q  quit\n"
     << "Mouse: rotate (left), pan (middle), zoom (right / wheel).\n\n"
     << "  INPUT (or --input)  a volume instead of a phantom; the input flags:\n"
     << ObscuranceInputOptions::Help()
     << "  --view-up X,Y,Z     the world direction shown upwards, seen from -y (default: z\n"
     << "                      for DICOM series and phantoms, -z for other CT and MRI files)\n"
     << "  --print-geometry    print the volume's dimensions, origin, spacing, direction\n"
     << "                      and range as JSON and exit (no window)\n"
     << "  --phantom NAME      vessels (default), cube, spheres\n"
     << "  --preset NAME       colours and initial opacity: ct-bone, ct-soft-tissue,\n"
     << "                      angiography, mri (default: the phantom's own; ct-bone for files)\n"
     << "  --volume N          phantom size N^3 (default 128)\n"
     << "  --width W           the picture's width and height (default 800; the control\n"
     << "                      panel and the status bar come beside and below it)\n"
     << "  --coarse N          directions while editing (default 12)\n"
     << "  --fine N            directions of the refinement (default 162)\n"
     << "  --no-preview        the coarse stage at full resolution (default: a preview, the\n"
     << "                      APPROXIMATE obscurance of the 2x-downsampled density)\n"
     << "  --preview-budget S  seconds a preview may take (default 0.25): when one takes\n"
     << "                      longer, the next averages 3x3x3 or 4x4x4 blocks; 0: always 2\n"
     << "  --test              scripted interaction: drive the sliders, check, exit (0: passed)\n"
     << "  --screenshot FILE   with --test: PNG of the final frame\n"
     << "  --timings FILE      with --test: the time of every preview and refinement, as JSON\n"
     << "  --timeout S         with --test: fail after S seconds (default 300)\n"
     << "  --help              this text\n";
}

bool IsDirectionCount(int n)
{
  return n == 12 || n == 42 || n == 162 || n == 642 || n == 2562;
}

bool Parse(int argc, char* argv[], Options& o, int& status)
{
  // The project's one parser (and the obscurance program's input flags): --flag value or
  // --flag=value, strict numbers, the first problem reported.
  ObscuranceArgumentParser p;
  o.Source.AddTo(p);
  p.AddText("--phantom", o.Phantom);
  p.AddText("--preset", o.Preset);
  p.AddText("--screenshot", o.Screenshot);
  p.AddOption("--volume",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 16, 1024, o.Volume); });
  p.AddOption("--width",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 200, 4096, o.Width); });
  p.AddOption("--coarse",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 1, 1 << 20, o.Coarse); });
  p.AddOption("--fine",
    [&](const std::string& f, const std::string& v) { return p.Int(f, v, 1, 1 << 20, o.Fine); });
  p.AddOption("--timeout",
    [&](const std::string& f, const std::string& v)
    { return p.Number(f, v, 0.0, 1e9, o.Timeout, true); });
  p.AddOption("--view-up",
    [&](const std::string& f, const std::string& v)
    {
      const double* u = o.ViewUp;
      if (!p.Triple(f, v, -1e30, 1e30, o.ViewUp))
      {
        return false;
      }
      return u[0] * u[0] + u[1] * u[1] + u[2] * u[2] > 0.0 ||
        p.Fail(f + ": the up vector must not be zero, got '" + v + "'");
    });
  p.AddSwitch("--test", [&] { o.Test = true; });
  p.AddText("--timings", o.Timings);
  p.AddSwitch("--no-preview", [&] { o.Preview = false; });
  p.AddOption("--preview-budget",
    [&](const std::string& f, const std::string& v)
    { return p.Number(f, v, 0.0, 1e9, o.PreviewBudget); });
  p.AddSwitch("--print-geometry", [&] { o.PrintGeometry = true; });
  p.AddHelp("-h,--help");
  if (!p.ParseProgramArguments(
        argc, argv, [&](std::ostream& os) { Usage(os, argv[0]); }, status))
  {
    return false;
  }
  if (o.Phantom != "vessels" && o.Phantom != "cube" && o.Phantom != "spheres")
  {
    status =
      ObscuranceArgumentParser::UsageError(argv[0], std::string("Unknown phantom: ") + o.Phantom);
    return false;
  }
  if (!o.Preset.empty() &&
    vtkObscuranceTransferFunctionPresets::GetPresetFromName(o.Preset.c_str()) < 0)
  {
    status =
      ObscuranceArgumentParser::UsageError(argv[0], std::string("Unknown preset: ") + o.Preset);
    return false;
  }
  if (!IsDirectionCount(o.Coarse) || !IsDirectionCount(o.Fine))
  {
    status = ObscuranceArgumentParser::UsageError(
      argv[0], "--coarse and --fine must be 12, 42, 162, 642 or 2562");
    return false;
  }
  if (o.Volume < 16 || o.Volume > 1024 || o.Width < 200 || o.Width > 4096 || !(o.Timeout > 0))
  {
    status = ObscuranceArgumentParser::UsageError(
      argv[0], "--volume must be in [16, 1024], --width in [200, 4096], --timeout > 0");
    return false;
  }
  return true;
}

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

/// Transfer-function defaults of a scene.
struct Scene
{
  std::string Preset; // cube, spheres, vessels (the phantoms' own) or a preset's name
  double Range[2] = { 0.0, 255.0 };
  double Threshold = 40.0;
  double Window = 60.0;
  double MaxOpacity = 0.8;
  bool PatientAxes = false; // a DICOM series: z is the patient's head, -y the front
};

bool IsPresetName(const std::string& name)
{
  return vtkObscuranceTransferFunctionPresets::GetPresetFromName(name.c_str()) >= 0;
}

/// A preset's functions placed on the scene's range (the presets' Automatic mode).
bool BuildPreset(
  const Scene& scene, vtkPiecewiseFunction* opacity, vtkColorTransferFunction* colour)
{
  vtkNew<vtkObscuranceTransferFunctionPresets> presets;
  presets->SetPresetFromName(scene.Preset.c_str());
  presets->SetScalarRange(scene.Range[0], scene.Range[1]);
  return presets->Build(opacity, colour);
}

void FillColours(const Scene& scene, vtkColorTransferFunction* colour)
{
  colour->RemoveAllPoints();
  if (IsPresetName(scene.Preset))
  {
    BuildPreset(scene, nullptr, colour);
  }
  else if (scene.Preset == "cube")
  {
    colour->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
    colour->AddRGBPoint(1.0, 0.1, 0.8, 0.1);
    colour->AddRGBPoint(2.0, 0.1, 0.2, 0.9);
    colour->AddRGBPoint(3.0, 1.0, 1.0, 1.0);
  }
  else if (scene.Preset == "spheres")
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
void RampFromPreset(Scene& scene)
{
  vtkNew<vtkPiecewiseFunction> opacity;
  if (!BuildPreset(scene, opacity, nullptr) || opacity->GetSize() < 2)
  {
    return;
  }
  double node[4], top = 0.0;
  for (int i = 0; i < opacity->GetSize(); ++i)
  {
    opacity->GetNodeValue(i, node);
    top = std::max(top, node[1]);
  }
  double start = scene.Range[0], end = scene.Range[1];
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
  scene.Threshold = std::max(start, scene.Range[0]);
  scene.Window = std::max(end - scene.Threshold, 1e-3 * (scene.Range[1] - scene.Range[0]));
  scene.MaxOpacity = top;
}

/**
 * Opacity: 0 up to the threshold, a linear ramp over the window, then MaxOpacity.  Every
 * node lies within the scalar range and no two are closer than 1e-3 of it: VTK sizes the
 * opacity lookup texture by the smallest node spacing, and a node at Range[1] + 1e-6 (a
 * threshold plus window beyond the data's maximum) asked for 268,435,456 texels.
 */
void FillOpacity(const Scene& scene, double threshold, double window, vtkPiecewiseFunction* opacity)
{
  opacity->RemoveAllPoints();
  const double low = scene.Range[0], high = scene.Range[1];
  const double step = 1e-3 * (high - low);
  const double top = std::min(std::max(threshold, low) + std::max(window, step), high);
  const double start = std::max(low, std::min(threshold, top - step));
  opacity->AddPoint(low, 0.0);
  if (start - low >= step)
  {
    opacity->AddPoint(start, 0.0);
  }
  opacity->AddPoint(top, scene.MaxOpacity);
  if (high - top >= step)
  {
    opacity->AddPoint(high, scene.MaxOpacity);
  }
}

/// The check of FillOpacity's promise (--test): nodes inside the range, 1e-3 of it apart.
bool OpacityNodesSpaced(const Scene& scene, vtkPiecewiseFunction* opacity)
{
  const double step = 1e-3 * (scene.Range[1] - scene.Range[0]);
  double node[4], previous = 0.0;
  for (int i = 0; i < opacity->GetSize(); ++i)
  {
    opacity->GetNodeValue(i, node);
    if (node[0] < scene.Range[0] || node[0] > scene.Range[1] ||
      (i > 0 && node[0] - previous < 0.999 * step))
    {
      return false;
    }
    previous = node[0];
  }
  return opacity->GetSize() >= 2;
}

double MeanLuminance(vtkImageData* image)
{
  vtkDataArray* a = image->GetPointData()->GetScalars();
  const int c = a->GetNumberOfComponents();
  double sum = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    sum += 0.2126 * a->GetComponent(i, 0) + 0.7152 * a->GetComponent(i, 1 % c) +
      0.0722 * a->GetComponent(i, 2 % c);
  }
  return a->GetNumberOfTuples() ? sum / a->GetNumberOfTuples() : 0.0;
}

double MeanAbsoluteDifference(vtkImageData* a, vtkImageData* b)
{
  vtkDataArray* x = a->GetPointData()->GetScalars();
  vtkDataArray* y = b->GetPointData()->GetScalars();
  if (x->GetNumberOfValues() != y->GetNumberOfValues() || x->GetNumberOfValues() == 0)
  {
    return -1.0;
  }
  double sum = 0.0;
  for (vtkIdType i = 0; i < x->GetNumberOfValues(); ++i)
  {
    sum += std::abs(x->GetVariantValue(i).ToDouble() - y->GetVariantValue(i).ToDouble());
  }
  return sum / x->GetNumberOfValues();
}

/// The viewer: scene, widgets, keys, the worker and the optional test script.
class Viewer
{
public:
  Viewer(const Options& options, vtkImageData* volume, const Scene& scene)
    : Opt(options)
    , Sc(scene)
    , Threshold(scene.Threshold)
    , Window(scene.Window)
  {
    this->Image = volume;
    const double* spacing = volume->GetSpacing();
    this->MaxDistance = 64.0 * std::min(spacing[0], std::min(spacing[1], spacing[2]));
    this->Fine = options.Fine;
    FillColours(scene, this->Colour);
    FillOpacity(scene, this->Threshold, this->Window, this->Opacity);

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
    this->ThresholdSlider = this->MakeSlider(
      "opacity threshold", scene.Range[0], scene.Range[1], this->Threshold, row(2));
    this->WindowSlider =
      this->MakeSlider("opacity window", 1e-3 * span, span, this->Window, row(3));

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
      const int fine = this->Fine; // fixed during the test
      this->Worker->ProgressHook = [this, fine](int directions, double)
      {
        if (directions == fine)
        {
          this->HoldRefinement();
        }
        // While the test presses two keys, the first one's job waits for the second one.
        const auto start = Clock::now();
        while (this->HoldJobs.load() && Clock::now() - start < std::chrono::seconds(20))
        {
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
      };
    }
  }

  ~Viewer()
  {
    this->Worker.reset(); // joins the thread before the VTK objects go
  }

  int Run()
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

private:
  vtkSmartPointer<vtkSliderWidget> MakeSlider(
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

  static double Value(vtkSliderWidget* w)
  {
    return static_cast<vtkSliderRepresentation*>(w->GetRepresentation())->GetValue();
  }

  static void SetValue(vtkSliderWidget* w, double v)
  {
    static_cast<vtkSliderRepresentation*>(w->GetRepresentation())->SetValue(v);
  }

  /// A height in the panel (0 its bottom, 1 its top) in normalised window coordinates.
  double PanelY(double y) const { return this->StatusShare + y * (1.0 - this->StatusShare); }

  void PlaceCamera()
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

  /// Asks the worker for the obscurance of the current parameters, one stage per count.
  void Recompute(std::vector<int> stages)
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

  void OnSlider(vtkSliderWidget* w, bool end)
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
      FillOpacity(this->Sc, this->Threshold, this->Window, this->Opacity);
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

  bool OnKey()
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
        this->Rho = (this->Rho + 1) % 4;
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

  void UpdateStatus()
  {
    std::ostringstream s;
    s.precision(3);
    s << ModeNames[this->Shading->GetMode()] << (this->Shading->GetEnabled() ? "" : " (off)")
      << (this->Shading->GetAmbientOnly() ? ", ambient only" : "") << ", " << RhoNames[this->Rho]
      << ", dmax " << this->MaxDistance << ", low " << this->Shading->GetLow() << ", high "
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

  void OnTimer()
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
        (r.Preview ? this->PreviewSeconds : this->ExactSeconds).push_back(r.Seconds);
        (r.Preview ? this->PreviewDirections : this->ExactDirections).push_back(r.Directions);
        if (r.Preview)
        {
          this->PreviewShrinks.push_back(r.ShrinkFactor);
        }
        this->TestResult(r);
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
      this->TestStep(busy);
    }
  }

  // --- scripted test --------------------------------------------------------------------
  /// The picture alone (its viewport, no text, no sliders), as an RGB image.
  vtkSmartPointer<vtkImageData> Capture(bool overlaysToo = false)
  {
    std::vector<vtkProp*> overlays = { this->Status, this->Help };
    for (vtkSliderWidget* w : { this->LowSlider.Get(), this->HighSlider.Get(),
           this->ThresholdSlider.Get(), this->WindowSlider.Get() })
    {
      overlays.push_back(w->GetRepresentation());
    }
    std::vector<int> visible;
    for (vtkProp* p : overlays)
    {
      visible.push_back(p->GetVisibility());
      p->SetVisibility(overlaysToo ? visible.back() : 0);
    }
    this->RenderWindow->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(this->RenderWindow);
    grab->SetViewport(0.0, this->StatusShare, this->PictureShare, 1.0);
    grab->ReadFrontBufferOff();
    grab->Update();
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->DeepCopy(grab->GetOutput());
    for (size_t i = 0; i < overlays.size(); ++i)
    {
      overlays[i]->SetVisibility(visible[i]);
    }
    return image;
  }

  bool Check(bool condition, const std::string& what)
  {
    std::cout << (condition ? "ok: " : "FAILED: ") << what << "\n";
    this->Failed |= !condition;
    return condition;
  }

  /**
   * The layout and the opacity edge case, on the final frame: the sliders and the help lie
   * in the panel; the picture with its overlays shown equals the picture without them, but
   * for the status line at its bottom (so nothing covers the volume); the panel shows the
   * sliders; a threshold and a window beyond the data's maximum give an opacity function
   * whose nodes lie within the range, 1e-3 of it apart.
   */
  void CheckLayout()
  {
    bool inPanel = this->Help->GetPositionCoordinate()->GetValue()[0] >= this->PictureShare;
    for (vtkSliderWidget* w : { this->LowSlider.Get(), this->HighSlider.Get(),
           this->ThresholdSlider.Get(), this->WindowSlider.Get() })
    {
      auto rep = static_cast<vtkSliderRepresentation2D*>(w->GetRepresentation());
      const double* p1 = rep->GetPoint1Coordinate()->GetValue();
      const double* p2 = rep->GetPoint2Coordinate()->GetValue();
      inPanel &=
        p1[0] >= this->PictureShare && p2[0] <= 1.0 && p1[1] > this->StatusShare && p1[1] < 1.0;
    }
    this->Check(inPanel, "the sliders and the help lie in the control panel");

    this->Help->SetVisibility(1); // the help shown too: it must stay off the picture
    vtkSmartPointer<vtkImageData> bare = this->Capture();
    vtkSmartPointer<vtkImageData> dressed = this->Capture(true);
    const int* d = bare->GetDimensions();
    vtkDataArray* a = bare->GetPointData()->GetScalars();
    vtkDataArray* b = dressed->GetPointData()->GetScalars();
    vtkIdType covered = 0, drawn = 0;
    for (int y = 0; y < d[1]; ++y)
    {
      for (int x = 0; x < d[0]; ++x)
      {
        const vtkIdType i = static_cast<vtkIdType>(y) * d[0] + x;
        double difference = 0.0, light = 0.0;
        for (int c = 0; c < 3; ++c)
        {
          difference =
            std::max(difference, std::abs(a->GetComponent(i, c) - b->GetComponent(i, c)));
          light = std::max(light, a->GetComponent(i, c));
        }
        covered += difference > 2.0;
        drawn += light > 40.0;
      }
    }
    std::printf("picture %dx%d: %lld pixels of the volume, %lld covered by controls\n", d[0], d[1],
      static_cast<long long>(drawn), static_cast<long long>(covered));
    this->Check(drawn > d[0] * d[1] / 400, "the picture shows the volume");
    this->Check(covered == 0, "no control covers the picture");

    this->RenderWindow->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(this->RenderWindow);
    grab->SetViewport(this->PictureShare, this->StatusShare, 1.0, 1.0);
    grab->ReadFrontBufferOff();
    grab->Update();
    vtkDataArray* panel = grab->GetOutput()->GetPointData()->GetScalars();
    vtkIdType marks = 0;
    for (vtkIdType i = 0; i < panel->GetNumberOfTuples(); ++i)
    {
      marks += std::abs(panel->GetComponent(i, 0) - 0.16 * 255) > 20.0;
    }
    this->Check(marks > panel->GetNumberOfTuples() / 100, "the panel shows the controls");
    this->Help->SetVisibility(0);

    FillOpacity(this->Sc, this->Sc.Range[1], this->Sc.Range[1] - this->Sc.Range[0], this->Opacity);
    this->RenderWindow->Render();
    this->Check(OpacityNodesSpaced(this->Sc, this->Opacity),
      "threshold + window beyond the maximum: opacity nodes within the range, spaced");
    FillOpacity(this->Sc, this->Threshold, this->Window, this->Opacity);
  }

  /// The times of the previews and exact obscurances the test computed: printed, and written
  /// to --timings.  Reported, not checked: the targets live in docs/benchmarks/clinical.md.
  void ReportTimings()
  {
    std::vector<double> sorted = this->PreviewSeconds;
    std::sort(sorted.begin(), sorted.end());
    if (!sorted.empty())
    {
      std::printf("previews: %zu, median %.3f s, max %.3f s (worker time of each Update)\n",
        sorted.size(), sorted[sorted.size() / 2], sorted.back());
    }
    if (this->Opt.Timings.empty())
    {
      return;
    }
    int d[3];
    this->Image->GetDimensions(d);
    std::ofstream out(this->Opt.Timings);
    // Previews also give their block size (shrinks); exact results have none.
    auto list = [&out](const std::vector<double>& seconds, const std::vector<int>& directions,
                  const std::vector<int>& shrinks)
    {
      out << "[";
      for (size_t i = 0; i < seconds.size(); ++i)
      {
        out << (i ? ", " : "") << "{\"directions\": " << directions[i];
        if (i < shrinks.size())
        {
          out << ", \"shrink_factor\": " << shrinks[i];
        }
        out << ", \"seconds\": " << seconds[i] << "}";
      }
      out << "]";
    };
    out << "{\n  \"dimensions\": [" << d[0] << ", " << d[1] << ", " << d[2] << "],\n"
        << "  \"preview\": " << (this->Opt.Preview ? "true" : "false") << ",\n"
        << "  \"preview_budget_seconds\": " << this->Opt.PreviewBudget << ",\n"
        << "  \"hardware_concurrency\": " << std::thread::hardware_concurrency() << ",\n"
        << "  \"preview_median_seconds\": " << (sorted.empty() ? 0.0 : sorted[sorted.size() / 2])
        << ",\n  \"previews\": ";
    list(this->PreviewSeconds, this->PreviewDirections, this->PreviewShrinks);
    out << ",\n  \"exact\": ";
    list(this->ExactSeconds, this->ExactDirections, {});
    out << "\n}\n";
    this->Check(out.good(), "timings written to " + this->Opt.Timings);
  }

  void Finish()
  {
    this->ReportTimings();
    // Back to the first low, so that the layout check sees the volume at its brightest.
    this->Shading->SetLow(this->InitialLow);
    SetValue(this->LowSlider, this->Shading->GetLow());
    this->UpdateStatus();
    this->CheckLayout();
    if (!this->Opt.Screenshot.empty())
    {
      this->RenderWindow->Render();
      vtkNew<vtkWindowToImageFilter> grab;
      grab->SetInput(this->RenderWindow);
      grab->ReadFrontBufferOff();
      vtkNew<vtkPNGWriter> writer;
      writer->SetInputConnection(grab->GetOutputPort());
      writer->SetFileName(this->Opt.Screenshot.c_str());
      writer->Write();
      this->Check(writer->GetErrorCode() == 0, "screenshot written to " + this->Opt.Screenshot);
    }
    this->ExitCode = this->Failed ? EXIT_FAILURE : EXIT_SUCCESS;
    std::cout << (this->Failed ? "viewer test FAILED\n" : "viewer test passed\n");
    this->Interactor->TerminateApp();
  }

  /**
   * Worker thread, test only: the first progress event of the drag's refinement waits until
   * the window has rendered two frames since the request (at most 20 s), so the check that
   * frames were rendered meanwhile does not depend on how fast either runs.  A computation
   * that blocked the window would time out here and fail that check.
   */
  void HoldRefinement()
  {
    if (this->Step.load() != 3 || this->Held.exchange(true))
    {
      return;
    }
    const auto start = Clock::now();
    while (this->BusyFrames - this->BusyFramesAtSubmit < 2 &&
      Clock::now() - start < std::chrono::seconds(20))
    {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }

  void TestResult(const ObscuranceResult& r)
  {
    this->SawCancelled |= this->CancelledGeneration && r.Generation == this->CancelledGeneration;
    if (this->Step == 3 && r.Generation == this->DragGeneration && r.Directions == this->Fine)
    {
      this->RefinedImage = this->Capture();
      this->FramesDuringRefinement = this->BusyFrames - this->BusyFramesAtSubmit;
      this->Step = 4;
    }
  }

  void TestStep(bool busy)
  {
    const double elapsed = std::chrono::duration<double>(Clock::now() - this->Start).count();
    if (elapsed > this->Opt.Timeout)
    {
      this->Check(false,
        "finished within --timeout (stuck at step " + std::to_string(this->Step.load()) + ")");
      this->Finish();
      return;
    }
    vtkSliderWidget* threshold = this->ThresholdSlider;
    switch (this->Step.load())
    {
      case 0: // the first refinement
        if (this->Shown.Directions == this->Fine && !busy)
        {
          this->Check(this->Shading->IsActive(), "obscurance shading is active");
          this->InitialImage = this->Capture();
          threshold->InvokeEvent(vtkCommand::StartInteractionEvent);
          this->Step = 1;
        }
        break;
      case 1: // drag the threshold slider over three ticks
      {
        const double span = this->Sc.Range[1] - this->Sc.Range[0];
        SetValue(threshold, Value(threshold) + 0.05 * span);
        threshold->InvokeEvent(vtkCommand::InteractionEvent);
        this->Check(this->SubmittedStages == std::vector<int>{ this->Opt.Coarse },
          "moving the slider asks for the coarse obscurance only");
        if (++this->DragTicks == 3)
        {
          this->Step = 2;
        }
        break;
      }
      case 2: // the coarse obscurance of the last position is shown: release the slider
        if (this->Shown.Generation == this->Submitted)
        {
          this->CoarseImage = this->Capture();
          const int before = this->Submissions;
          this->Step = 3; // before the request: the worker's hook looks at it
          threshold->InvokeEvent(vtkCommand::EndInteractionEvent);
          this->Check(this->Submissions == before + 1 &&
              this->SubmittedStages == std::vector<int>{ this->Fine },
            "releasing the slider asks for the refinement only (the coarse one is shown)");
          this->DragGeneration = this->Submitted;
        }
        break;
      case 3: // waiting in TestResult for the refined obscurance
        break;
      case 4: // low/high: uniforms, no job
      {
        const int before = this->Submissions;
        this->InitialLow = this->Shading->GetLow();
        SetValue(this->LowSlider, 0.9);
        this->LowSlider->InvokeEvent(vtkCommand::InteractionEvent);
        this->LowSlider->InvokeEvent(vtkCommand::EndInteractionEvent);
        this->Check(this->Submissions == before, "moving low starts no computation");
        this->Check(this->Shading->GetLow() == 0.9, "low is 0.9");
        vtkSmartPointer<vtkImageData> low = this->Capture();

        const double dragged = MeanAbsoluteDifference(this->InitialImage, this->RefinedImage);
        const double refined = MeanAbsoluteDifference(this->CoarseImage, this->RefinedImage);
        const double lRefined = MeanLuminance(this->RefinedImage);
        const double lLow = MeanLuminance(low);
        std::printf("mean |initial - after drag| %.3f, |coarse - refined| %.3f, frames "
                    "rendered while the drag's jobs ran %d, luminance refined %.2f, low 0.9 "
                    "%.2f\n",
          dragged, refined, this->FramesDuringRefinement, lRefined, lLow);
        this->Check(dragged > 0.05, "the new opacity threshold changed the image");
        this->Check(refined > 0.01, "the refined obscurance differs from the coarse one");
        this->Check(this->FramesDuringRefinement >= 2,
          "the window rendered frames while the refinement was being computed");
        std::printf("frames rendered in all: %d\n", this->Frames);
        this->Check(lLow < lRefined, "raising low darkens the image");
        this->Step = 5;
        break;
      }
      case 5: // two quick key presses: the first request is cancelled, never shown
      {
        const int rho = this->Rho;
        this->HoldJobs = true; // the first job cannot finish before the second key
        this->Interactor->SetKeyCode('r');
        this->Interactor->InvokeEvent(vtkCommand::CharEvent);
        this->CancelledGeneration = this->Submitted;
        this->Interactor->SetKeyCode('r');
        this->Interactor->InvokeEvent(vtkCommand::CharEvent);
        this->HoldJobs = false;
        this->Check(this->Rho == (rho + 2) % 4, "the r key changes rho");
        this->Check(this->Submitted != this->CancelledGeneration, "each key press asks for a job");
        this->Step = 6;
        break;
      }
      case 6:
        if (this->Shown.Generation == this->Submitted && this->Shown.Directions == this->Fine)
        {
          this->Check(!this->SawCancelled, "a superseded request shows no result");
          this->Finish();
          this->Step = 7;
        }
        break;
      default:
        break;
    }
  }

  const Options Opt;
  const Scene Sc;
  vtkSmartPointer<vtkImageData> Image;
  double Threshold;
  double Window;
  double MaxDistance = 64.0;
  int Rho = vtkImageObscurance::SquareRoot;
  int Fine = 162;

  vtkNew<vtkColorTransferFunction> Colour;
  vtkNew<vtkPiecewiseFunction> Opacity;
  vtkNew<vtkGPUVolumeRayCastMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;  // the picture
  vtkNew<vtkRenderer> Panel;     // the sliders and the help
  vtkNew<vtkRenderer> StatusBar; // the status line's background
  vtkNew<vtkRenderer> Overlay;   // the sliders and texts, over the panel and the bar
  double PictureShare = 1.0;     // of the window's width: the picture's
  double StatusShare = 0.0;      // of its height: the status bar's
  vtkNew<vtkRenderWindow> RenderWindow;
  vtkNew<vtkRenderWindowInteractor> Interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> Style;
  vtkNew<vtkObscuranceVolumeShading> Shading;
  vtkNew<vtkTextActor> Status;
  vtkNew<vtkTextActor> Help;
  vtkSmartPointer<vtkSliderWidget> LowSlider, HighSlider, ThresholdSlider, WindowSlider;
  std::unique_ptr<ObscuranceWorker> Worker;

  ObscuranceResult Shown;
  unsigned long Submitted = 0;
  std::vector<int> SubmittedStages;
  int Submissions = 0;
  int Frames = 0;
  std::atomic<int> BusyFrames{ 0 };
  std::atomic<int> BusyFramesAtSubmit{ 0 };
  std::string StatusText;
  bool StatusChanged = false;
  int ExitCode = EXIT_SUCCESS;
  Clock::time_point Start;

  // Test state (Step and Held are read by the worker thread's progress hook).
  std::atomic<int> Step{ 0 };
  std::atomic<bool> Held{ false };
  std::atomic<bool> HoldJobs{ false };
  int DragTicks = 0;
  unsigned long DragGeneration = 0;
  int FramesDuringRefinement = 0;
  unsigned long CancelledGeneration = 0;
  bool SawCancelled = false;
  bool Failed = false;
  double InitialLow = 0.0;
  std::vector<double> PreviewSeconds, ExactSeconds;
  std::vector<int> PreviewDirections, ExactDirections;
  std::vector<int> PreviewShrinks;
  vtkSmartPointer<vtkImageData> InitialImage, CoarseImage, RefinedImage;
};

bool LoadVolume(const Options& o, vtkSmartPointer<vtkImageData>& volume, Scene& scene)
{
  if (!o.Source.Input.empty())
  {
    // The obscurance program's reader and flags: every format, raw data and DICOM series,
    // with the patient geometry kept as the image's origin and direction (docs/dicom.md).
    std::string error, format;
    volume = o.Source.Read(error, &format);
    scene.PatientAxes = format == "DICOM";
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
    scene.Preset = o.Preset.empty() ? "ct-bone" : o.Preset;
  }
  else if (o.Phantom == "cube")
  {
    vtkNew<vtkImageCubePhantomSource> source;
    source->SetSize(o.Volume);
    source->Update();
    volume = source->GetOutput();
    scene.Preset = o.Preset.empty() ? "cube" : o.Preset;
  }
  else if (o.Phantom == "spheres")
  {
    vtkNew<vtkImageConcentricSpheresSource> source;
    source->SetSize(o.Volume);
    source->Update();
    volume = source->GetOutput();
    scene.Preset = o.Preset.empty() ? "spheres" : o.Preset;
  }
  else
  {
    vtkNew<vtkImageVesselTreeSource> source;
    source->SetSize(o.Volume);
    source->Update();
    volume = source->GetOutput();
    scene.Preset = o.Preset.empty() ? "vessels" : o.Preset;
  }
  volume->GetPointData()->GetScalars()->GetRange(scene.Range);
  const double lo = scene.Range[0];
  const double span = scene.Range[1] - scene.Range[0];
  if (!(span > 0.0))
  {
    std::cerr << "The volume is constant: nothing to render\n";
    return false;
  }
  if (IsPresetName(scene.Preset))
  {
    RampFromPreset(scene);
  }
  else if (scene.Preset == "cube")
  {
    scene.Threshold = 0.5;
    scene.Window = 0.5;
    scene.MaxOpacity = 1.0;
  }
  else if (scene.Preset == "spheres")
  {
    scene.Threshold = 32.0;
    scene.Window = 160.0;
    scene.MaxOpacity = 0.5;
  }
  else
  {
    scene.Threshold = lo + 40.0 / 255.0 * span;
    scene.Window = 60.0 / 255.0 * span;
    scene.MaxOpacity = 0.8;
  }
  return true;
}
/// --print-geometry: what the viewer renders, in numbers, without a window.
int PrintGeometry(const Options& o)
{
  vtkSmartPointer<vtkImageData> volume;
  Scene scene;
  if (!LoadVolume(o, volume, scene))
  {
    return 2;
  }
  const int* d = volume->GetDimensions();
  const double* origin = volume->GetOrigin();
  const double* spacing = volume->GetSpacing();
  const double* m = volume->GetDirectionMatrix()->GetData();
  std::cout.precision(10);
  std::cout << "{\"dimensions\": [" << d[0] << ", " << d[1] << ", " << d[2] << "], \"origin\": ["
            << origin[0] << ", " << origin[1] << ", " << origin[2] << "], \"spacing\": ["
            << spacing[0] << ", " << spacing[1] << ", " << spacing[2] << "], \"direction\": [";
  for (int i = 0; i < 9; ++i)
  {
    std::cout << (i ? ", " : "") << m[i];
  }
  std::cout << "], \"range\": [" << scene.Range[0] << ", " << scene.Range[1] << "]}\n";
  return EXIT_SUCCESS;
}
} // namespace

int main(int argc, char* argv[])
{
  Options options;
  int status = EXIT_SUCCESS;
  if (!Parse(argc, argv, options, status))
  {
    return status;
  }
  if (options.PrintGeometry)
  {
    return PrintGeometry(options);
  }
  if (!std::getenv("DISPLAY") || !*std::getenv("DISPLAY"))
  {
    std::cerr << "No X display: the viewer needs one (for a test without one: xvfb-run -a "
                 "-s \"-screen 0 1280x1024x24\" "
              << argv[0] << " --test)\n";
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkImageData> volume;
  Scene scene;
  if (!LoadVolume(options, volume, scene))
  {
    return 2; // bad input, as the obscurance program
  }
  Viewer viewer(options, volume, scene);
  return viewer.Run();
}
