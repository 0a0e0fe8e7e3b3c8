// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ObscuranceWorker.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkImageObscurance.h"
#include "vtkPointData.h"

#include <chrono>

ObscuranceWorker::ObscuranceWorker(vtkImageData* volume)
{
  this->Volume->DeepCopy(volume);
  this->Thread = std::thread([this] { this->Run(); });
}

ObscuranceWorker::~ObscuranceWorker()
{
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Quit = true;
  }
  ++this->Latest; // cancels a running computation
  this->Wake.notify_one();
  this->Thread.join();
}

unsigned long ObscuranceWorker::Submit(ObscuranceRequest request)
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

std::vector<ObscuranceResult> ObscuranceWorker::Take()
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  std::vector<ObscuranceResult> results;
  results.swap(this->Finished);
  return results;
}

bool ObscuranceWorker::Busy()
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  return this->HasPending || this->Working.load();
}

int ObscuranceWorker::NextShrinkFactor(int f, double seconds, double budget)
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

void ObscuranceWorker::Run()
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

bool ObscuranceWorker::Compute(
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
    !output->GetPointData()->GetArray(vtkImageObscurance::GetObscuranceArrayName()))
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
