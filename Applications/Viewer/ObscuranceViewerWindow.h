// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef ObscuranceViewerWindow_h
#define ObscuranceViewerWindow_h

#include "ObscuranceViewerOptions.h"
#include "ObscuranceViewerScene.h"
#include "ObscuranceWorker.h"

#include "vtkColorTransferFunction.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkObscuranceVolumeShading.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSliderWidget.h"
#include "vtkSmartPointer.h"
#include "vtkTextActor.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

class ObscuranceViewerTest;

/**
 * @brief The viewer's window and controls: the picture, the sliders, the keys, the status
 * line, and the worker that recomputes the obscurance in the background.
 *
 * The window: the square picture (--width pixels) at the top left, the control panel to
 * its right, the status line in a bar along the bottom; none of them covers another.  A
 * repeating timer swaps in each obscurance the worker finished.  With --test, an
 * ObscuranceViewerTest drives the same window from that timer and checks what it sees.
 */
class ObscuranceViewerWindow
{
public:
  ObscuranceViewerWindow(const ObscuranceViewerOptions& options, vtkImageData* volume,
    const ObscuranceViewerScene& scene);
  ~ObscuranceViewerWindow();

  /// Opens the window and runs its event loop; the exit status (the test's result).
  int Run();

private:
  friend class ObscuranceViewerTest; // the --test script drives the controls and reads the state

  using Clock = std::chrono::steady_clock;

  vtkSmartPointer<vtkSliderWidget> MakeSlider(
    const char* title, double min, double max, double value, double y);
  static double Value(vtkSliderWidget* w);
  static void SetValue(vtkSliderWidget* w, double v);
  /// A height in the panel (0 its bottom, 1 its top) in normalised window coordinates.
  double PanelY(double y) const { return this->StatusShare + y * (1.0 - this->StatusShare); }
  void PlaceCamera();
  /// Asks the worker for the obscurance of the current parameters, one stage per count.
  void Recompute(std::vector<int> stages);
  void OnSlider(vtkSliderWidget* w, bool end);
  bool OnKey();
  void UpdateStatus();
  void OnTimer();

  const ObscuranceViewerOptions Opt;
  const ObscuranceViewerScene Sc;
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
  std::unique_ptr<ObscuranceViewerTest> Test; // --test only; its hook runs in the worker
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
};

#endif
