// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// ObscuranceWorker: computes obscurances in a background thread for ObscuranceViewer (its
// request and its result are the two structs before it).
#ifndef ObscuranceWorker_h
#define ObscuranceWorker_h

#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkImageObscurancePreview.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSmartPointer.h"

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

/// What the obscurance depends on; the worker gets its own copies of the functions.
struct ObscuranceRequest
{
  vtkSmartPointer<vtkPiecewiseFunction> Opacity;
  vtkSmartPointer<vtkColorTransferFunction> Colour; // null: no spectral obscurance
  int Rho = vtkImageObscurance::SquareRoot;
  double MaxDistance = 64.0;
  std::vector<int> Stages; // direction counts, computed and published in order
  // The first PreviewStages stages are APPROXIMATE previews (vtkImageObscurancePreview: the
  // exact obscurance of the density averaged over f x f x f blocks, on the coarse grid, which
  // the shading upsamples on the GPU; f as ObscuranceWorker::PreviewBudget picks it); the
  // others are exact at full resolution.  No spectral preview: a request with a colour
  // function computes every stage exactly.
  int PreviewStages = 0;
  unsigned long Generation = 0;
};

/// A finished obscurance, with the request's generation and the stage's direction count.
struct ObscuranceResult
{
  vtkSmartPointer<vtkImageData> Obscurance;
  int Directions = 0;
  bool Preview = false; // approximate (vtkImageObscurancePreview), on the coarse grid
  int ShrinkFactor = 1; // of a preview: its density is averaged over f x f x f blocks
  double Seconds = 0.0;
  unsigned long Generation = 0;
};

/**
 * Computes obscurances in one background thread.  Submit() replaces any pending request and
 * cancels the running one (its filter is aborted at its next progress event); Take() hands
 * over the results finished since its last call.  The worker reads only its own deep copy of the
 * volume and its own copies of the transfer functions, so the main thread may edit and
 * render while it runs.
 */
class ObscuranceWorker
{
public:
  /// Starts the thread on a deep copy of `volume`.
  explicit ObscuranceWorker(vtkImageData* volume);
  /// Cancels the running computation and joins the thread.
  ~ObscuranceWorker();

  /// Queues a request (its functions are copied here); returns its generation.
  unsigned long Submit(ObscuranceRequest request);

  /// The results finished since the last call, oldest first.
  std::vector<ObscuranceResult> Take();

  /// True while a request is queued or being computed.
  bool Busy();

  /// The direction count being computed now, 0 when idle.
  int CurrentDirections() const { return this->Current.load(); }

  /**
   * Called in the worker thread at each progress event of a computation, with its number of
   * directions and progress; set it before the first Submit.  The test uses it to hold a
   * computation until the window has rendered frames, which it can only do if the
   * computation does not block it.
   */
  std::function<void(int, double)> ProgressHook;

  /**
   * Seconds a preview may take; set it before the first Submit.  0 (default): every preview
   * averages 2 x 2 x 2 blocks.  Otherwise each preview's time sets the next one's block size
   * (NextShrinkFactor): the smallest from 2 to 4 whose predicted time fits, so that a large
   * volume on a slow machine still follows the slider, more coarsely.
   */
  double PreviewBudget = 0.0;

  /// The block size of the preview after one of block size `f` that took `seconds`: the
  /// smallest g in [2, 4] with seconds * (f / g)^3 <= budget (the voxels scale as 1 / g^3),
  /// else 4; always 2 without a budget.
  static int NextShrinkFactor(int f, double seconds, double budget);

private:
  void Run();

  bool Compute(
    const ObscuranceRequest& request, int directions, bool preview, ObscuranceResult& result);

  vtkNew<vtkImageData> Volume;
  vtkNew<vtkImageObscurancePreview> Preview;
  int PreviewShrink = 2; // of the next preview (worker thread only)
  std::thread Thread;
  std::mutex Mutex;
  std::condition_variable Wake;
  bool Quit = false;
  ObscuranceRequest Pending;
  bool HasPending = false;
  std::vector<ObscuranceResult> Finished;
  std::atomic<unsigned long> Latest{ 0 };
  std::atomic<bool> Working{ false };
  std::atomic<int> Current{ 0 };
};

#endif
