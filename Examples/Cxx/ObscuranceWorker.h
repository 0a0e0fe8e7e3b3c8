// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// ObscuranceWorker: computes obscurances in a background thread for ObscuranceViewer.
#ifndef ObscuranceWorker_h
#define ObscuranceWorker_h

#include "vtkCallbackCommand.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkImageObscurancePreview.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <atomic>
#include <chrono>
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
  explicit ObscuranceWorker(vtkImageData* volume)
  {
    this->Volume->DeepCopy(volume);
    this->Thread = std::thread([this] { this->Run(); });
  }

  ~ObscuranceWorker()
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Quit = true;
    }
    ++this->Latest; // cancels a running computation
    this->Wake.notify_one();
    this->Thread.join();
  }

  /// Queues a request (its functions are copied here); returns its generation.
  unsigned long Submit(ObscuranceRequest request)
  {
    auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
    opacity->DeepCopy(request.Opacity);
    request.Opacity = opacity;
    if (request.Colour)
    {
      auto colour = vtkSmartPointer<vtkColorTransferFunction>::New();
      colour->DeepCopy(request.Colour);
      request.Colour = colour;
    }
    std::lock_guard<std::mutex> lock(this->Mutex);
    request.Generation = ++this->Latest;
    this->Pending = request;
    this->HasPending = true;
    this->Wake.notify_one();
    return request.Generation;
  }

  /// The results finished since the last call, oldest first.
  std::vector<ObscuranceResult> Take()
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    std::vector<ObscuranceResult> results;
    results.swap(this->Finished);
    return results;
  }

  /// True while a request is queued or being computed.
  bool Busy()
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    return this->HasPending || this->Working.load();
  }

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
  static int NextShrinkFactor(int f, double seconds, double budget)
  {
    if (!(budget > 0.0))
    {
      return 2;
    }
    for (int g = 2; g < 4; ++g)
    {
      const double scale = static_cast<double>(f) / g;
      if (seconds * scale * scale * scale <= budget)
      {
        return g;
      }
    }
    return 4;
  }

private:
  void Run()
  {
    for (;;)
    {
      ObscuranceRequest request;
      {
        std::unique_lock<std::mutex> lock(this->Mutex);
        this->Wake.wait(lock, [this] { return this->Quit || this->HasPending; });
        if (this->Quit)
        {
          return;
        }
        request = this->Pending;
        this->HasPending = false;
        this->Working = true;
      }
      for (std::size_t stage = 0; stage < request.Stages.size(); ++stage)
      {
        if (request.Generation != this->Latest.load())
        {
          break; // superseded
        }
        const bool preview = static_cast<int>(stage) < request.PreviewStages && !request.Colour;
        ObscuranceResult result;
        if (this->Compute(request, request.Stages[stage], preview, result))
        {
          std::lock_guard<std::mutex> lock(this->Mutex);
          this->Finished.push_back(result);
        }
      }
      this->Current = 0;
      this->Working = false;
    }
  }

  bool Compute(
    const ObscuranceRequest& request, int directions, bool preview, ObscuranceResult& result)
  {
    this->Current = directions;
    const auto start = std::chrono::steady_clock::now();
    vtkSmartPointer<vtkAlgorithm> filter;
    if (preview)
    {
      // One filter for every preview: only the opacity function changes between edits.
      vtkImageObscurancePreview* p = this->Preview;
      p->SetInputData(this->Volume);
      p->SetNumberOfDirections(directions);
      p->SetMaxDistance(request.MaxDistance);
      p->SetDistanceFunction(request.Rho);
      p->SetDensityModeToOpacity();
      p->SetOpacityTransferFunction(request.Opacity);
      p->SetShrinkFactor(this->PreviewShrink);
      p->SetAbortExecute(0); // it may have been aborted for an earlier request
      filter = p;
    }
    else
    {
      vtkNew<vtkImageObscurance> exact;
      exact->SetInputData(this->Volume);
      exact->SetNumberOfDirections(directions);
      exact->SetMaxDistance(request.MaxDistance);
      exact->SetDistanceFunction(request.Rho);
      exact->SetDensityModeToOpacity();
      exact->SetOpacityTransferFunction(request.Opacity);
      exact->SetColorTransferFunction(request.Colour);
      filter = exact.GetPointer();
    }
    // Progress events come once per direction pair: abort there when superseded.
    struct Cancel
    {
      ObscuranceWorker* Self;
      unsigned long Generation;
      int Directions;
    } cancel{ this, request.Generation, directions };
    vtkNew<vtkCallbackCommand> progress;
    progress->SetClientData(&cancel);
    progress->SetCallback(
      [](vtkObject* caller, unsigned long, void* data, void*)
      {
        auto* c = static_cast<Cancel*>(data);
        auto* f = static_cast<vtkAlgorithm*>(caller);
        if (c->Self->ProgressHook)
        {
          c->Self->ProgressHook(c->Directions, f->GetProgress());
        }
        if (c->Self->Latest.load() != c->Generation)
        {
          f->SetAbortExecute(1);
        }
      });
    filter->AddObserver(vtkCommand::ProgressEvent, progress);
    filter->Update();
    filter->RemoveObserver(progress);
    vtkImageData* output = vtkImageData::SafeDownCast(filter->GetOutputDataObject(0));
    if (request.Generation != this->Latest.load() || !output ||
      !output->GetPointData()->GetArray("Obscurance"))
    {
      return false; // cancelled (or failed, with an error already reported)
    }
    // A copy: the preview filter is reused, and the shading reads the image on later frames.
    result.Obscurance = vtkSmartPointer<vtkImageData>::New();
    result.Obscurance->ShallowCopy(output);
    result.Directions = directions;
    result.Preview = preview;
    result.Generation = request.Generation;
    const auto elapsed = std::chrono::steady_clock::now() - start;
    result.Seconds = std::chrono::duration<double>(elapsed).count();
    if (preview)
    {
      result.ShrinkFactor = this->PreviewShrink;
      this->PreviewShrink =
        NextShrinkFactor(this->PreviewShrink, result.Seconds, this->PreviewBudget);
    }
    return true;
  }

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
