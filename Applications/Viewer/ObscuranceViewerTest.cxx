// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The viewer's --test script (ObscuranceViewerTest.h).
#include "ObscuranceViewerTest.h"

#include "ObscuranceViewerWindow.h"

#include "vtkCoordinate.h"
#include "vtkDataArray.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkSliderRepresentation2D.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <thread>

namespace
{
using Clock = std::chrono::steady_clock;

/// The check of FillOpacity's promise (--test): nodes inside the range, 1e-3 of it apart.
bool OpacityNodesSpaced(const ObscuranceViewerScene& scene, vtkPiecewiseFunction* opacity)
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
} // namespace

ObscuranceViewerTest::ObscuranceViewerTest(ObscuranceViewerWindow& viewer)
  : Viewer(viewer)
{
}

/// The picture alone (its viewport, no text, no sliders), as an RGB image.
vtkSmartPointer<vtkImageData> ObscuranceViewerTest::Capture(bool overlaysToo)
{
  std::vector<vtkProp*> overlays = { this->Viewer.Status, this->Viewer.Help };
  for (vtkSliderWidget* w : { this->Viewer.LowSlider.Get(), this->Viewer.HighSlider.Get(),
         this->Viewer.ThresholdSlider.Get(), this->Viewer.WindowSlider.Get() })
  {
    overlays.push_back(w->GetRepresentation());
  }
  std::vector<int> visible;
  for (vtkProp* p : overlays)
  {
    visible.push_back(p->GetVisibility());
    p->SetVisibility(overlaysToo ? visible.back() : 0);
  }
  this->Viewer.RenderWindow->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(this->Viewer.RenderWindow);
  grab->SetViewport(0.0, this->Viewer.StatusShare, this->Viewer.PictureShare, 1.0);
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

bool ObscuranceViewerTest::Check(bool condition, const std::string& what)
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
void ObscuranceViewerTest::CheckLayout()
{
  bool inPanel =
    this->Viewer.Help->GetPositionCoordinate()->GetValue()[0] >= this->Viewer.PictureShare;
  for (vtkSliderWidget* w : { this->Viewer.LowSlider.Get(), this->Viewer.HighSlider.Get(),
         this->Viewer.ThresholdSlider.Get(), this->Viewer.WindowSlider.Get() })
  {
    auto rep = static_cast<vtkSliderRepresentation2D*>(w->GetRepresentation());
    const double* p1 = rep->GetPoint1Coordinate()->GetValue();
    const double* p2 = rep->GetPoint2Coordinate()->GetValue();
    inPanel &= p1[0] >= this->Viewer.PictureShare && p2[0] <= 1.0 &&
      p1[1] > this->Viewer.StatusShare && p1[1] < 1.0;
  }
  this->Check(inPanel, "the sliders and the help lie in the control panel");

  this->Viewer.Help->SetVisibility(1); // the help shown too: it must stay off the picture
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
        difference = std::max(difference, std::abs(a->GetComponent(i, c) - b->GetComponent(i, c)));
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

  this->Viewer.RenderWindow->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(this->Viewer.RenderWindow);
  grab->SetViewport(this->Viewer.PictureShare, this->Viewer.StatusShare, 1.0, 1.0);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkDataArray* panel = grab->GetOutput()->GetPointData()->GetScalars();
  vtkIdType marks = 0;
  for (vtkIdType i = 0; i < panel->GetNumberOfTuples(); ++i)
  {
    marks += std::abs(panel->GetComponent(i, 0) - 0.16 * 255) > 20.0;
  }
  this->Check(marks > panel->GetNumberOfTuples() / 100, "the panel shows the controls");
  this->Viewer.Help->SetVisibility(0);

  this->Viewer.Sc.FillOpacity(this->Viewer.Sc.Range[1],
    this->Viewer.Sc.Range[1] - this->Viewer.Sc.Range[0], this->Viewer.Opacity);
  this->Viewer.RenderWindow->Render();
  this->Check(OpacityNodesSpaced(this->Viewer.Sc, this->Viewer.Opacity),
    "threshold + window beyond the maximum: opacity nodes within the range, spaced");
  this->Viewer.Sc.FillOpacity(this->Viewer.Threshold, this->Viewer.Window, this->Viewer.Opacity);
}

/// The times of the previews and exact obscurances the test computed: printed, and written
/// to --timings.  Reported, not checked: the targets live in docs/benchmarks/clinical.md.
void ObscuranceViewerTest::ReportTimings()
{
  std::vector<double> sorted = this->PreviewSeconds;
  std::sort(sorted.begin(), sorted.end());
  if (!sorted.empty())
  {
    std::printf("previews: %zu, median %.3f s, max %.3f s (worker time of each Update)\n",
      sorted.size(), sorted[sorted.size() / 2], sorted.back());
  }
  if (this->Viewer.Opt.Timings.empty())
  {
    return;
  }
  int d[3];
  this->Viewer.Image->GetDimensions(d);
  std::ofstream out(this->Viewer.Opt.Timings);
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
      << "  \"preview\": " << (this->Viewer.Opt.Preview ? "true" : "false") << ",\n"
      << "  \"preview_budget_seconds\": " << this->Viewer.Opt.PreviewBudget << ",\n"
      << "  \"hardware_concurrency\": " << std::thread::hardware_concurrency() << ",\n"
      << "  \"preview_median_seconds\": " << (sorted.empty() ? 0.0 : sorted[sorted.size() / 2])
      << ",\n  \"previews\": ";
  list(this->PreviewSeconds, this->PreviewDirections, this->PreviewShrinks);
  out << ",\n  \"exact\": ";
  list(this->ExactSeconds, this->ExactDirections, {});
  out << "\n}\n";
  this->Check(out.good(), "timings written to " + this->Viewer.Opt.Timings);
}

void ObscuranceViewerTest::Finish()
{
  this->ReportTimings();
  // Back to the first low, so that the layout check sees the volume at its brightest.
  this->Viewer.Shading->SetLow(this->InitialLow);
  ObscuranceViewerWindow::SetValue(this->Viewer.LowSlider, this->Viewer.Shading->GetLow());
  this->Viewer.UpdateStatus();
  this->CheckLayout();
  if (!this->Viewer.Opt.Screenshot.empty())
  {
    this->Viewer.RenderWindow->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(this->Viewer.RenderWindow);
    grab->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName(this->Viewer.Opt.Screenshot.c_str());
    writer->Write();
    this->Check(
      writer->GetErrorCode() == 0, "screenshot written to " + this->Viewer.Opt.Screenshot);
  }
  this->Viewer.ExitCode = this->Failed ? EXIT_FAILURE : EXIT_SUCCESS;
  std::cout << (this->Failed ? "viewer test FAILED\n" : "viewer test passed\n");
  this->Viewer.Interactor->TerminateApp();
}

/**
 * Worker thread, test only: the first progress event of the drag's refinement waits until
 * the window has rendered two frames since the request (at most 20 s), so the check that
 * frames were rendered meanwhile does not depend on how fast either runs.  A computation
 * that blocked the window would time out here and fail that check.
 */
void ObscuranceViewerTest::HoldRefinement()
{
  if (this->Step.load() != 3 || this->Held.exchange(true))
  {
    return;
  }
  const auto start = Clock::now();
  while (this->Viewer.BusyFrames - this->Viewer.BusyFramesAtSubmit < 2 &&
    Clock::now() - start < std::chrono::seconds(20))
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void ObscuranceViewerTest::OnProgress(bool refinement)
{
  if (refinement)
  {
    this->HoldRefinement();
  }
  // While the test presses two keys, the first one's job waits for the second one.
  const auto start = Clock::now();
  while (this->HoldJobs.load() && Clock::now() - start < std::chrono::seconds(20))
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void ObscuranceViewerTest::OnResult(const ObscuranceResult& r)
{
  (r.Preview ? this->PreviewSeconds : this->ExactSeconds).push_back(r.Seconds);
  (r.Preview ? this->PreviewDirections : this->ExactDirections).push_back(r.Directions);
  if (r.Preview)
  {
    this->PreviewShrinks.push_back(r.ShrinkFactor);
  }
  this->SawCancelled |= this->CancelledGeneration && r.Generation == this->CancelledGeneration;
  if (this->Step == 3 && r.Generation == this->DragGeneration && r.Directions == this->Viewer.Fine)
  {
    this->RefinedImage = this->Capture();
    this->FramesDuringRefinement = this->Viewer.BusyFrames - this->Viewer.BusyFramesAtSubmit;
    this->Step = 4;
  }
}

void ObscuranceViewerTest::OnTick(bool busy)
{
  const double elapsed = std::chrono::duration<double>(Clock::now() - this->Viewer.Start).count();
  if (elapsed > this->Viewer.Opt.Timeout)
  {
    this->Check(
      false, "finished within --timeout (stuck at step " + std::to_string(this->Step.load()) + ")");
    this->Finish();
    return;
  }
  vtkSliderWidget* threshold = this->Viewer.ThresholdSlider;
  switch (this->Step.load())
  {
    case 0: // the first refinement
      if (this->Viewer.Shown.Directions == this->Viewer.Fine && !busy)
      {
        this->Check(this->Viewer.Shading->IsActive(), "obscurance shading is active");
        this->InitialImage = this->Capture();
        threshold->InvokeEvent(vtkCommand::StartInteractionEvent);
        this->Step = 1;
      }
      break;
    case 1: // drag the threshold slider over three ticks
    {
      const double span = this->Viewer.Sc.Range[1] - this->Viewer.Sc.Range[0];
      ObscuranceViewerWindow::SetValue(
        threshold, ObscuranceViewerWindow::Value(threshold) + 0.05 * span);
      threshold->InvokeEvent(vtkCommand::InteractionEvent);
      this->Check(this->Viewer.SubmittedStages == std::vector<int>{ this->Viewer.Opt.Coarse },
        "moving the slider asks for the coarse obscurance only");
      if (++this->DragTicks == 3)
      {
        this->Step = 2;
      }
      break;
    }
    case 2: // the coarse obscurance of the last position is shown: release the slider
      if (this->Viewer.Shown.Generation == this->Viewer.Submitted)
      {
        this->CoarseImage = this->Capture();
        const int before = this->Viewer.Submissions;
        this->Step = 3; // before the request: the worker's hook looks at it
        threshold->InvokeEvent(vtkCommand::EndInteractionEvent);
        this->Check(this->Viewer.Submissions == before + 1 &&
            this->Viewer.SubmittedStages == std::vector<int>{ this->Viewer.Fine },
          "releasing the slider asks for the refinement only (the coarse one is shown)");
        this->DragGeneration = this->Viewer.Submitted;
      }
      break;
    case 3: // waiting in TestResult for the refined obscurance
      break;
    case 4: // low/high: uniforms, no job
    {
      const int before = this->Viewer.Submissions;
      this->InitialLow = this->Viewer.Shading->GetLow();
      ObscuranceViewerWindow::SetValue(this->Viewer.LowSlider, 0.9);
      this->Viewer.LowSlider->InvokeEvent(vtkCommand::InteractionEvent);
      this->Viewer.LowSlider->InvokeEvent(vtkCommand::EndInteractionEvent);
      this->Check(this->Viewer.Submissions == before, "moving low starts no computation");
      this->Check(this->Viewer.Shading->GetLow() == 0.9, "low is 0.9");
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
      std::printf("frames rendered in all: %d\n", this->Viewer.Frames);
      this->Check(lLow < lRefined, "raising low darkens the image");
      this->Step = 5;
      break;
    }
    case 5: // two quick key presses: the first request is cancelled, never shown
    {
      const int rho = this->Viewer.Rho;
      this->HoldJobs = true; // the first job cannot finish before the second key
      this->Viewer.Interactor->SetKeyCode('r');
      this->Viewer.Interactor->InvokeEvent(vtkCommand::CharEvent);
      this->CancelledGeneration = this->Viewer.Submitted;
      this->Viewer.Interactor->SetKeyCode('r');
      this->Viewer.Interactor->InvokeEvent(vtkCommand::CharEvent);
      this->HoldJobs = false;
      this->Check(this->Viewer.Rho == (rho + 2) % 4, "the r key changes rho");
      this->Check(
        this->Viewer.Submitted != this->CancelledGeneration, "each key press asks for a job");
      this->Step = 6;
      break;
    }
    case 6:
      if (this->Viewer.Shown.Generation == this->Viewer.Submitted &&
        this->Viewer.Shown.Directions == this->Viewer.Fine)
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
