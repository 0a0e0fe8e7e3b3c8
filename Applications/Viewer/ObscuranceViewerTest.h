// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef ObscuranceViewerTest_h
#define ObscuranceViewerTest_h

#include "ObscuranceWorker.h"

#include "vtkImageData.h"
#include "vtkSmartPointer.h"

#include <atomic>
#include <string>
#include <vector>

class ObscuranceViewerWindow;

/**
 * @brief ObscuranceViewer --test: drives the window's own code without a user.
 *
 * It waits for the first refinement, moves the threshold slider as a user would (start and
 * move events), waits for the coarse obscurance of its last position, releases it (end
 * event), waits for the refined obscurance, moves the low slider, presses r twice (the first
 * request must be cancelled), checks what it saw, the layout and the opacity edge case, and
 * writes the timings and a screenshot.  The window calls OnResult() and OnTick() from its
 * timer, the worker OnProgress() from its thread; Finish() sets the window's exit status
 * and ends its event loop.
 */
class ObscuranceViewerTest
{
public:
  explicit ObscuranceViewerTest(ObscuranceViewerWindow& viewer);

  /**
   * Worker thread, at each progress event; `refinement`: of the fine direction count.  The
   * drag's refinement waits for frames (HoldRefinement), and while the test presses two
   * keys the first one's job waits for the second one.
   */
  void OnProgress(bool refinement);
  /// Main thread: a result the window has just shown.
  void OnResult(const ObscuranceResult& r);
  /// Main thread, every timer tick: the script's next step; `busy`: the worker is.
  void OnTick(bool busy);

private:
  /// The picture alone (its viewport, no text, no sliders), as an RGB image.
  vtkSmartPointer<vtkImageData> Capture(bool overlaysToo = false);
  /// Prints "ok: WHAT" or "FAILED: WHAT"; a failure fails the test.
  bool Check(bool condition, const std::string& what);
  void CheckLayout();
  void ReportTimings();
  void Finish();
  void HoldRefinement();

  ObscuranceViewerWindow& Viewer;

  // Step and Held are read by the worker thread's progress hook.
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

#endif
