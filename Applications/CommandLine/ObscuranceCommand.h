// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#ifndef ObscuranceCommand_h
#define ObscuranceCommand_h

#include "ObscuranceCommandLineRun.h" // the options and the exit statuses
#include "ObscuranceMessageCollector.h"
#include "ObscuranceProgressBar.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSmartPointer.h"
#include "vtkViewpointSaliency.h"
#include "vtkVolumeProperty.h"

#include <functional>
#include <string>
#include <utility>
#include <vector>

class vtkGPUVolumeRayCastMapper;
class vtkObscuranceVolumeShading;
class vtkRenderWindow;
class vtkRenderer;
class vtkVolume;

/**
 * @brief One run of the `obscurance` program: everything it builds, step by step.
 *
 * Run() calls the steps in order, each in the file of its name: Check (here, in
 * ObscuranceCommandLineRun.cxx), Read and SelectArray (ObscuranceCommandLineRead.cxx),
 * BuildTransferFunction (...TransferFunction.cxx), ComputeObscurance, ComputeSaliency and
 * ComputeViews (...Compute.cxx), WriteOutput and Report (...Write.cxx), Render
 * (...Render.cxx).  A step that fails throws a Failure with the program's exit status;
 * Run() prints its message and returns the status.
 */
class ObscuranceCommand
{
public:
  explicit ObscuranceCommand(const ObscuranceCommandLineOptions& options);

  /// The exit status (ObscuranceExitStatus).
  int Run();

private:
  /// A failure with the exit status it leads to.
  struct Failure
  {
    int Status;
    std::string Message;
  };

  // Field data of the .vti written for a phantom: its name, so that a rerun from the file
  // (--use-input-obscurance) gets the phantom's look.
  static constexpr const char* PhantomField = "ObscurancePhantom";

  void Check(); // early checks that need no computation
  void Read();
  void SelectArray();
  void BuildTransferFunction();
  void ComputeObscurance();
  void ComputeSaliency();
  void ComputeViews();
  void WriteOutput();
  void Render();
  void Report();

  ///@{
  /// The parts of Render().
  void PlaceCamera(vtkRenderer* renderer);
  void BuildSaliencyMap(
    vtkVolume* mapVolume, vtkGPUVolumeRayCastMapper* mapMapper, vtkGPUVolumeRayCastMapper* mapper);
  void SetShadingMode(vtkObscuranceVolumeShading* shading, RenderMode mode);
  void WriteImage(vtkRenderWindow* window, const std::string& file);
  ///@}

  /// Runs `work` and records its seconds under `step` (the summary and --report-json).
  void Timed(const std::string& step, const std::function<void()>& work);

  /// Case-insensitive: the last extension of `path` is `extension` (".vdb").
  static bool HasExtension(const std::string& path, const char* extension);

  const ObscuranceCommandLineOptions& Options;
  ObscuranceProgressBar Progress;
  ObscuranceMessageCollector Messages;
  std::vector<std::pair<std::string, double>> Steps; // name and seconds of each step
  std::string InputName;

  vtkSmartPointer<vtkImageData> Input;  // as read
  vtkSmartPointer<vtkImageData> Volume; // one-component scalars: what is computed and drawn
  vtkSmartPointer<vtkDataArray> Scalars;
  double ScalarRange[2] = { 0.0, 1.0 };

  vtkNew<vtkPiecewiseFunction> Opacity;
  vtkNew<vtkColorTransferFunction> Color;
  vtkSmartPointer<vtkPiecewiseFunction> GradientOpacity;
  vtkNew<vtkVolumeProperty> Property;
  std::string TransferFunctionName;

  bool NeedObscurance = false, NeedSpectral = false, NeedSaliency = false;
  vtkSmartPointer<vtkImageData> Obscurance; // arrays Obscurance [, SpectralObscurance]
  vtkSmartPointer<vtkImageData> Saliency;   // array Saliency
  double MaxDistance = 0.0;
  vtkNew<vtkViewpointSaliency> Views;
  int ChosenView = -1;
  double ChosenDirection[3] = { 0.0, 0.0, 0.0 }; // world axes, from the centre to the camera
  std::vector<std::string> Images;
};

#endif
