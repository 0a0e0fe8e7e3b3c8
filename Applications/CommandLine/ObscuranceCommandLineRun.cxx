// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ObscuranceCommandLineRun.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageAlgorithm.h"
#include "vtkImageAppendComponents.h"
#include "vtkImageConcentricSpheresSource.h"
#include "vtkImageCubePhantomSource.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkImageSaliency.h"
#include "vtkImageVesselTreeSource.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObscuranceTransferFunctionPresets.h"
#include "vtkObscuranceTransferFunctionReader.h"
#include "vtkObscuranceVolumeReader.h"
#include "vtkObscuranceVolumeShading.h"
#ifdef OBSCURANCE_CLI_HAS_VDB
#include "vtkObscuranceVDBWriter.h"
#endif
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkViewpointSaliency.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLImageDataWriter.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

namespace
{
// Field data of the .vti written for a phantom: its name, so that a rerun from the file
// (--use-input-obscurance) gets the phantom's look.
const char* const PhantomField = "ObscurancePhantom";

/// A failure with the exit status it leads to.
struct Failure
{
  int Status;
  std::string Message;
};

/// Collects VTK error and warning events of the objects it watches (so that VTK does not
/// print its own multi-line messages) and keeps the first error's text.
class MessageCollector
{
public:
  MessageCollector()
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(
      [](vtkObject*, unsigned long event, void* self, void* data)
      {
        auto collector = static_cast<MessageCollector*>(self);
        std::string text = data ? static_cast<const char*>(data) : "";
        // "ERROR: In file, line N\nvtkClass (0x...): message": keep the message.
        const auto at = text.find("): ");
        if (at != std::string::npos)
        {
          text = text.substr(at + 3);
        }
        while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
        {
          text.pop_back();
        }
        if (event == vtkCommand::ErrorEvent)
        {
          if (collector->Errors.empty())
          {
            collector->Errors = text;
          }
        }
        else
        {
          std::cerr << "warning: " << text << "\n";
        }
      });
  }
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    object->AddObserver(vtkCommand::WarningEvent, this->Callback);
  }
  /// The first error since the last call (then forgotten), empty when none.
  std::string Take()
  {
    std::string first;
    std::swap(first, this->Errors);
    return first;
  }

private:
  vtkNew<vtkCallbackCommand> Callback;
  std::string Errors;
};

/// A one-line progress bar on stderr for the algorithms it watches.
class ProgressBar
{
public:
  explicit ProgressBar(bool enabled)
    : Enabled(enabled)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(
      [](vtkObject* caller, unsigned long event, void* self, void* data)
      {
        auto bar = static_cast<ProgressBar*>(self);
        if (event == vtkCommand::ProgressEvent && data)
        {
          bar->Show(caller, *static_cast<double*>(data));
        }
        else if (event == vtkCommand::EndEvent)
        {
          bar->Finish();
        }
      });
  }
  void Watch(vtkAlgorithm* algorithm, const std::string& label)
  {
    if (!this->Enabled)
    {
      return;
    }
    this->Labels.emplace_back(algorithm, label);
    algorithm->AddObserver(vtkCommand::ProgressEvent, this->Callback);
    algorithm->AddObserver(vtkCommand::EndEvent, this->Callback);
  }

  /// Steps that are not VTK algorithms (the renders): the bar at `fraction` under `label`.
  void Report(const std::string& label, double fraction)
  {
    if (this->Enabled)
    {
      this->Current = label;
      this->Draw(fraction);
    }
  }
  void Finish()
  {
    if (this->Shown >= 0)
    {
      this->Shown = -1;
      std::cerr << "\r" << std::string(64, ' ') << "\r" << std::flush;
    }
  }

private:
  void Show(vtkObject* caller, double fraction)
  {
    for (const auto& entry : this->Labels)
    {
      if (entry.first == caller)
      {
        this->Current = entry.second;
      }
    }
    this->Draw(fraction);
  }
  void Draw(double fraction)
  {
    const int percent = std::max(0, std::min(100, static_cast<int>(fraction * 100.0)));
    if (percent == this->Shown)
    {
      return;
    }
    this->Shown = percent;
    const int width = 30;
    const int filled = percent * width / 100;
    std::cerr << "\r" << std::left << std::setw(24) << this->Current.substr(0, 24) << " ["
              << std::string(filled, '#') << std::string(width - filled, '.') << "] " << std::right
              << std::setw(3) << percent << "%" << std::flush;
  }

  bool Enabled;
  int Shown = -1;
  std::string Current;
  std::vector<std::pair<vtkObject*, std::string>> Labels; // who reports, under which name
  vtkNew<vtkCallbackCommand> Callback;
};

using Timings = std::vector<std::pair<std::string, double>>;

void Timed(Timings& timings, const std::string& step, const std::function<void()>& work)
{
  const auto start = std::chrono::steady_clock::now();
  work();
  const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
  timings.emplace_back(step, seconds.count());
}

std::string Lower(std::string text)
{
  std::transform(
    text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

bool HasExtension(const std::string& path, const char* extension)
{
  return Lower(vtksys::SystemTools::GetFilenameLastExtension(path)) == extension;
}

std::string JsonString(const std::string& text)
{
  std::ostringstream out;
  out << '"';
  for (unsigned char c : text)
  {
    if (c == '"' || c == '\\')
    {
      out << '\\' << c;
    }
    else if (c < 32)
    {
      out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec
          << std::setfill(' ');
    }
    else
    {
      out << c;
    }
  }
  out << '"';
  return out.str();
}

/// The look of a phantom, used when no preset or file is given.
void PhantomLook(const std::string& phantom, vtkPiecewiseFunction* opacity,
  vtkColorTransferFunction* color, vtkVolumeProperty* property)
{
  property->ShadeOn();
  property->SetAmbient(0.2);
  property->SetDiffuse(0.8);
  property->SetSpecular(0.2);
  if (phantom == "cube")
  {
    // The paper's colours (Fig. 4); labels need nearest interpolation, or the floor gets
    // fringes of the walls' labels.
    opacity->AddPoint(0.0, 0.0);
    opacity->AddPoint(0.5, 1.0);
    opacity->AddPoint(3.0, 1.0);
    color->AddRGBPoint(1.0, 0.2, 0.8, 0.2);
    color->AddRGBPoint(2.0, 0.2, 0.3, 0.9);
    color->AddRGBPoint(3.0, 1.0, 1.0, 1.0);
    property->SetInterpolationTypeToNearest();
  }
  else
  {
    // Spheres (64, 128, 255) and vessels (lumen 220): an 8-bit angiography-like ramp.
    opacity->AddPoint(0.0, 0.0);
    opacity->AddPoint(40.0, 0.0);
    opacity->AddPoint(phantom == "spheres" ? 60.0 : 120.0, phantom == "spheres" ? 0.15 : 0.6);
    opacity->AddPoint(255.0, 1.0);
    color->AddRGBPoint(40.0, 0.6, 0.1, 0.1);
    color->AddRGBPoint(140.0, 0.9, 0.6, 0.3);
    color->AddRGBPoint(255.0, 1.0, 0.95, 0.85);
    property->SetInterpolationTypeToLinear();
  }
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
}

/// Everything one run builds.
class Command
{
public:
  explicit Command(const ObscuranceCommandLineOptions& options)
    : Options(options)
    , Progress(options.Progress == 1 ||
        (options.Progress == -1 && !options.Quiet && isatty(fileno(stderr))))
  {
  }

  int Run();

private:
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

  const ObscuranceCommandLineOptions& Options;
  ProgressBar Progress;
  MessageCollector Messages;
  Timings Steps;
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

void Command::Check()
{
  const auto& o = this->Options;
#ifndef OBSCURANCE_CLI_HAS_VDB
  // (A .vdb input is refused by the reader, with the same words.)
  if (!o.Output.empty() && HasExtension(o.Output, ".vdb"))
  {
    throw Failure{ ObscuranceExitBadInput,
      o.Output +
        ": .vdb files need OpenVDB support, and this build of obscurance has none (the "
        "Obscurance::IO module); use .vti" };
  }
#endif
  if (!o.Png.empty())
  {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
    {
      throw Failure{ ObscuranceExitFailure,
        "--png: rendering needs an X display (DISPLAY is unset); run under xvfb-run -a" };
    }
  }
  for (const std::string& path : { o.Output, o.Png, o.ReportJson })
  {
    if (path.empty())
    {
      continue;
    }
    const std::string folder = vtksys::SystemTools::GetFilenamePath(path);
    if (!folder.empty() && !vtksys::SystemTools::FileIsDirectory(folder))
    {
      throw Failure{ ObscuranceExitBadInput, path + ": the folder " + folder + " does not exist" };
    }
  }
  this->NeedSpectral = o.SpectralObscurance ||
    std::find(o.Modes.begin(), o.Modes.end(), RenderMode::Spectral) != o.Modes.end();
  this->NeedSaliency = o.ComputeSaliency || o.View != ViewChoice::Angles ||
    std::any_of(o.Modes.begin(), o.Modes.end(), RenderModeNeedsSaliency);
  this->NeedObscurance = this->NeedSpectral || this->NeedSaliency || !o.Output.empty() ||
    std::any_of(o.Modes.begin(), o.Modes.end(), RenderModeNeedsObscurance);
}

void Command::Read()
{
  const auto& o = this->Options;
  if (!o.Phantom.empty())
  {
    vtkSmartPointer<vtkImageAlgorithm> source;
    if (o.Phantom == "cube")
    {
      auto cube = vtkSmartPointer<vtkImageCubePhantomSource>::New();
      cube->SetSize(o.PhantomSize);
      source = cube;
    }
    else if (o.Phantom == "vessels")
    {
      auto vessels = vtkSmartPointer<vtkImageVesselTreeSource>::New();
      vessels->SetSize(std::max(16, o.PhantomSize));
      source = vessels;
    }
    else
    {
      auto spheres = vtkSmartPointer<vtkImageConcentricSpheresSource>::New();
      spheres->SetSize(o.PhantomSize);
      source = spheres;
    }
    this->Messages.Watch(source);
    this->Progress.Watch(source, "phantom " + o.Phantom);
    Timed(this->Steps, "generate the " + o.Phantom + " phantom", [&] { source->Update(); });
    const std::string error = this->Messages.Take();
    if (!error.empty() || !source->GetOutput()->GetPointData()->GetScalars())
    {
      throw Failure{ ObscuranceExitFailure, "phantom " + o.Phantom + ": " + error };
    }
    this->Input = source->GetOutput();
    this->InputName = o.Phantom + " phantom (" + std::to_string(o.PhantomSize) + "^3)";
    return;
  }

  const std::string& path = o.Input;
  this->InputName = vtksys::SystemTools::GetFilenameName(path);
  // Every format, raw data and DICOM: the same reader as the viewer and the examples.
  vtkNew<vtkObscuranceVolumeReader> reader;
  reader->SetFileName(path.c_str());
  if (o.Raw)
  {
    reader->SetRawDimensions(o.RawDimensions[0], o.RawDimensions[1], o.RawDimensions[2]);
    reader->SetRawScalarTypeFromName(o.RawType.c_str()); // the parser checked the name
    reader->SetRawSpacing(o.RawSpacing[0], o.RawSpacing[1], o.RawSpacing[2]);
    reader->SetRawOrigin(o.RawOrigin[0], o.RawOrigin[1], o.RawOrigin[2]);
    reader->SetRawBigEndian(o.RawBigEndian);
    reader->SetRawHeaderBytes(o.RawHeaderBytes);
  }
  if (!o.DICOMSeries.empty())
  {
    reader->SetDICOMSeries(o.DICOMSeries.c_str());
  }
  this->Messages.Watch(reader);
  this->Messages.Watch(reader->GetExecutive());
  this->Progress.Watch(reader, "read");
  std::string step = "read " + this->InputName;
  Timed(this->Steps, step, [&] { reader->Update(); });
  this->Messages.Take();
  const std::string error = reader->GetErrorMessage();
  if (!error.empty())
  {
    throw Failure{ ObscuranceExitBadInput, error };
  }
  this->Steps.back().first += std::string(" (") + reader->GetFormatName() + ")";
  this->Input = reader->GetOutput();
  if (*reader->GetDICOMSeriesDescription())
  {
    this->InputName += std::string(" (DICOM series ") + reader->GetDICOMSeriesDescription() + ")";
  }
}

void Command::SelectArray()
{
  const auto& o = this->Options;
  vtkPointData* points = this->Input->GetPointData();
  vtkDataArray* array = nullptr;
  if (!o.ArrayName.empty())
  {
    array = points->GetArray(o.ArrayName.c_str());
    if (!array)
    {
      std::string names;
      for (int i = 0; i < points->GetNumberOfArrays(); ++i)
      {
        const char* name = points->GetArrayName(i);
        names += std::string(names.empty() ? "" : ", ") + (name ? name : "(unnamed)");
      }
      throw Failure{ ObscuranceExitBadInput,
        this->InputName + ": no point array '" + o.ArrayName + "' (it has: " + names + ")" };
    }
  }
  else
  {
    array = points->GetScalars();
    for (int i = 0; !array && i < points->GetNumberOfArrays(); ++i)
    {
      const char* name = points->GetArrayName(i);
      if (points->GetArray(i) &&
        (!name ||
          (std::string(name) != "Obscurance" && std::string(name) != "SpectralObscurance" &&
            std::string(name) != "Saliency")))
      {
        array = points->GetArray(i);
      }
    }
    if (!array)
    {
      throw Failure{ ObscuranceExitBadInput, this->InputName + ": no numeric point array" };
    }
  }
  if (o.Component >= array->GetNumberOfComponents())
  {
    throw Failure{ ObscuranceExitBadInput,
      "--component " + std::to_string(o.Component) + ": the array '" +
        (array->GetName() ? array->GetName() : "") + "' has " +
        std::to_string(array->GetNumberOfComponents()) + " component(s)" };
  }
  vtkSmartPointer<vtkDataArray> scalars = array;
  if (array->GetNumberOfComponents() != 1)
  {
    scalars.TakeReference(vtkDataArray::CreateDataArray(array->GetDataType()));
    scalars->SetNumberOfComponents(1);
    scalars->SetNumberOfTuples(array->GetNumberOfTuples());
    scalars->CopyComponent(0, array, o.Component);
  }
  scalars->SetName(array->GetName() ? array->GetName() : "scalars");
  this->Scalars = scalars;
  this->Volume = vtkSmartPointer<vtkImageData>::New();
  this->Volume->CopyStructure(this->Input);
  this->Volume->GetPointData()->SetScalars(scalars);
  scalars->GetRange(this->ScalarRange, 0);
  if (!std::isfinite(this->ScalarRange[0]) || !std::isfinite(this->ScalarRange[1]))
  {
    throw Failure{ ObscuranceExitBadInput, this->InputName + ": the scalars are not finite" };
  }
  const int* dims = this->Volume->GetDimensions();
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    throw Failure{ ObscuranceExitBadInput,
      this->InputName + ": a volume needs at least 2 voxels per axis, this one is " +
        std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]) };
  }
}

void Command::BuildTransferFunction()
{
  const auto& o = this->Options;
  // A phantom, or a volume this program wrote from one, keeps the phantom's look.
  std::string phantom = o.Phantom;
  auto recorded =
    vtkStringArray::SafeDownCast(this->Input->GetFieldData()->GetAbstractArray(PhantomField));
  if (phantom.empty() && recorded && recorded->GetNumberOfValues() == 1)
  {
    phantom = recorded->GetValue(0);
  }
  if (!o.TransferFunctionFile.empty())
  {
    vtkNew<vtkObscuranceTransferFunctionReader> reader;
    this->Messages.Watch(reader);
    reader->SetFileName(o.TransferFunctionFile.c_str());
    reader->SetScalarRange(this->ScalarRange);
    if (!reader->Read())
    {
      this->Messages.Take();
      std::ostringstream message;
      message << "--tf " << o.TransferFunctionFile;
      if (reader->GetErrorLine() > 0)
      {
        message << ":" << reader->GetErrorLine() << ":" << reader->GetErrorColumn();
      }
      message << ": " << reader->GetErrorMessage();
      throw Failure{ ObscuranceExitBadInput, message.str() };
    }
    this->Opacity->DeepCopy(reader->GetScalarOpacity());
    this->Color->DeepCopy(reader->GetColor());
    if (reader->GetGradientOpacity())
    {
      this->GradientOpacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
      this->GradientOpacity->DeepCopy(reader->GetGradientOpacity());
      this->Property->SetGradientOpacity(this->GradientOpacity);
    }
    this->Property->SetScalarOpacity(this->Opacity);
    this->Property->SetColor(this->Color);
    // The cube phantom's values are labels: interpolated, the floor gets fringes of the
    // walls' colours, whatever the file says.
    if (phantom == "cube")
    {
      this->Property->SetInterpolationTypeToNearest();
    }
    else
    {
      this->Property->SetInterpolationTypeToLinear();
    }
    this->Property->ShadeOn();
    this->Property->SetAmbient(0.2);
    this->Property->SetDiffuse(0.8);
    this->Property->SetSpecular(0.2);
    this->TransferFunctionName =
      "file " + vtksys::SystemTools::GetFilenameName(o.TransferFunctionFile);
    return;
  }
  if (o.Preset.empty() && (phantom == "cube" || phantom == "vessels" || phantom == "spheres"))
  {
    PhantomLook(phantom, this->Opacity, this->Color, this->Property);
    this->TransferFunctionName = phantom + " phantom's own";
    return;
  }
  vtkNew<vtkObscuranceTransferFunctionPresets> presets;
  this->Messages.Watch(presets);
  presets->SetPresetFromName(o.Preset.empty() ? "ct-bone" : o.Preset.c_str());
  presets->SetScalarRange(this->ScalarRange);
  if (o.TransferFunctionUnits == "data")
  {
    presets->SetRangeModeToDataUnits();
  }
  else if (o.TransferFunctionUnits == "relative")
  {
    presets->SetRangeModeToRelative();
  }
  if (!presets->Build(this->Opacity, this->Color) || !presets->Apply(this->Property))
  {
    throw Failure{ ObscuranceExitBadInput, "--preset: " + this->Messages.Take() };
  }
  // Apply() made new functions; keep ours, which the obscurance filter also uses.
  this->Property->SetScalarOpacity(this->Opacity);
  this->Property->SetColor(this->Color);
  this->TransferFunctionName = std::string("preset ") + presets->GetPresetAsString() + " (" +
    (presets->UsesDataUnits() ? "data units" : "mapped onto the scalar range") + ")";
}

void Command::ComputeObscurance()
{
  const auto& o = this->Options;
  if (o.UseInputObscurance)
  {
    vtkPointData* points = this->Input->GetPointData();
    vtkDataArray* obscurance = points->GetArray("Obscurance");
    if (!obscurance || obscurance->GetNumberOfComponents() != 1)
    {
      throw Failure{ ObscuranceExitBadInput,
        "--use-input-obscurance: " + this->InputName +
          " has no one-component point array 'Obscurance' (write one with --output)" };
    }
    this->Obscurance = vtkSmartPointer<vtkImageData>::New();
    this->Obscurance->CopyStructure(this->Input);
    this->Obscurance->GetPointData()->SetScalars(obscurance);
    vtkDataArray* spectral = points->GetArray("SpectralObscurance");
    if (spectral && spectral->GetNumberOfComponents() == 3)
    {
      this->Obscurance->GetPointData()->AddArray(spectral);
    }
    else if (this->NeedSpectral)
    {
      throw Failure{ ObscuranceExitBadInput,
        "--use-input-obscurance: " + this->InputName +
          " has no SpectralObscurance array (write one with --spectral --output)" };
    }
    vtkDataArray* saliency = points->GetArray("Saliency");
    if (saliency && saliency->GetNumberOfComponents() == 1)
    {
      this->Saliency = vtkSmartPointer<vtkImageData>::New();
      this->Saliency->CopyStructure(this->Input);
      this->Saliency->GetPointData()->SetScalars(saliency);
    }
    return;
  }
  vtkNew<vtkImageObscurance> filter;
  this->Messages.Watch(filter);
  this->Progress.Watch(filter, "obscurance");
  filter->SetInputData(this->Volume);
  filter->SetNumberOfDirections(o.Directions);
  if (o.MaxDistance > 0.0)
  {
    filter->SetMaxDistance(o.MaxDistance);
  }
  filter->SetDistanceFunction(o.DistanceFunction);
  filter->SetDensityMode(o.DensityMode);
  filter->SetOpacityTransferFunction(this->Opacity);
  if (this->NeedSpectral)
  {
    filter->SetColorTransferFunction(this->Color);
  }
  filter->SetAmbientColor(o.AmbientColor[0], o.AmbientColor[1], o.AmbientColor[2]);
  std::ostringstream step;
  step << "obscurance (" << o.Directions << " directions"
       << (this->NeedSpectral ? ", spectral" : "") << ")";
  Timed(this->Steps, step.str(), [&] { filter->Update(); });
  const std::string error = this->Messages.Take();
  if (!error.empty() || !filter->GetOutput()->GetPointData()->GetArray("Obscurance"))
  {
    throw Failure{ ObscuranceExitFailure, "vtkImageObscurance: " + error };
  }
  this->MaxDistance = filter->GetMaxDistance();
  this->Obscurance = filter->GetOutput();
}

void Command::ComputeSaliency()
{
  if (this->Saliency)
  {
    return; // from the input
  }
  const auto& o = this->Options;
  vtkNew<vtkImageSaliency> filter;
  this->Messages.Watch(filter);
  this->Progress.Watch(filter, "saliency");
  filter->SetInputData(this->Obscurance);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Obscurance");
  filter->SetNeighborhoodRadius(o.SaliencyRadius);
  filter->SetWeightFunction(o.SaliencyWeight);
  Timed(this->Steps, "saliency", [&] { filter->Update(); });
  const std::string error = this->Messages.Take();
  if (!error.empty() || !filter->GetOutput()->GetPointData()->GetArray("Saliency"))
  {
    throw Failure{ ObscuranceExitFailure, "vtkImageSaliency: " + error };
  }
  this->Saliency = vtkSmartPointer<vtkImageData>::New();
  this->Saliency->CopyStructure(this->Volume);
  this->Saliency->GetPointData()->SetScalars(
    filter->GetOutput()->GetPointData()->GetArray("Saliency"));
}

void Command::ComputeViews()
{
  const auto& o = this->Options;
  vtkNew<vtkImageData> volume; // the saliency as a second array of the volume
  volume->CopyStructure(this->Volume);
  volume->GetPointData()->SetScalars(this->Scalars);
  volume->GetPointData()->AddArray(this->Saliency->GetPointData()->GetScalars());
  this->Messages.Watch(this->Views);
  this->Progress.Watch(this->Views, "viewpoints");
  this->Views->SetInputData(volume);
  this->Views->SetOpacityTransferFunction(this->Opacity);
  this->Views->SetNumberOfViewpoints(o.Viewpoints);
  Timed(this->Steps, "viewpoint saliency (" + std::to_string(o.Viewpoints) + " views)",
    [&] { this->Views->Update(); });
  const std::string error = this->Messages.Take();
  if (!error.empty() || this->Views->GetMostSalientView() < 0)
  {
    throw Failure{ ObscuranceExitFailure, "vtkViewpointSaliency: " + error };
  }
  this->ChosenView = o.View == ViewChoice::Best ? this->Views->GetMostSalientView()
                                                : this->Views->GetLeastSalientView();
  // The viewpoint in world axes (the filter's are the image's; the camera goes through the
  // direction matrix), for the printout and the report.
  double u[3];
  this->Views->GetViewpointDirection(this->ChosenView, u);
  const double* d = this->Volume->GetDirectionMatrix()->GetData();
  double norm = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    this->ChosenDirection[i] = d[3 * i] * u[0] + d[3 * i + 1] * u[1] + d[3 * i + 2] * u[2];
    norm += this->ChosenDirection[i] * this->ChosenDirection[i];
  }
  for (double& c : this->ChosenDirection)
  {
    c /= std::sqrt(norm);
  }
  if (!o.Quiet)
  {
    std::ostringstream line;
    line << std::fixed << std::setprecision(3)
         << (o.View == ViewChoice::Best ? "best view: " : "worst view: ") << "viewpoint "
         << this->ChosenView << " of " << o.Viewpoints << ", camera from the centre along ("
         << this->ChosenDirection[0] << ", " << this->ChosenDirection[1] << ", "
         << this->ChosenDirection[2] << ")\n";
    std::cout << line.str();
  }
}

void Command::WriteOutput()
{
  const auto& o = this->Options;
  vtkNew<vtkImageData> output;
  output->CopyStructure(this->Input);
  output->GetFieldData()->ShallowCopy(this->Input->GetFieldData());
  if (!o.Phantom.empty())
  {
    vtkNew<vtkStringArray> phantom;
    phantom->SetName(PhantomField);
    phantom->InsertNextValue(o.Phantom);
    output->GetFieldData()->AddArray(phantom);
  }
  vtkPointData* points = output->GetPointData();
  points->ShallowCopy(this->Input->GetPointData());
  for (const char* name : { "Obscurance", "SpectralObscurance" })
  {
    if (vtkDataArray* array = this->Obscurance->GetPointData()->GetArray(name))
    {
      points->AddArray(array);
    }
  }
  if (this->Saliency)
  {
    points->AddArray(this->Saliency->GetPointData()->GetScalars());
  }
#ifdef OBSCURANCE_CLI_HAS_VDB
  if (HasExtension(o.Output, ".vdb"))
  {
    // Every point array becomes a grid (1 component: FloatGrid, 3: Vec3SGrid).
    vtkNew<vtkObscuranceVDBWriter> vdb;
    this->Messages.Watch(vdb);
    vdb->SetInputData(output);
    vdb->SetFileName(o.Output.c_str());
    int vdbWritten = 0;
    Timed(this->Steps, "write " + vtksys::SystemTools::GetFilenameName(o.Output),
      [&] { vdbWritten = vdb->Write(); });
    const std::string vdbError = this->Messages.Take();
    if (!vdbWritten || !vdbError.empty())
    {
      throw Failure{ ObscuranceExitFailure, o.Output + ": cannot write it: " + vdbError };
    }
    return;
  }
#endif
  vtkNew<vtkXMLImageDataWriter> writer;
  this->Messages.Watch(writer);
  this->Progress.Watch(writer, "write");
  writer->SetInputData(output);
  writer->SetFileName(o.Output.c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  // LZ4: several times faster than VTK's default zlib on float arrays, a little larger.
  writer->SetCompressorTypeToLZ4();
  int written = 0;
  Timed(this->Steps, "write " + vtksys::SystemTools::GetFilenameName(o.Output),
    [&] { written = writer->Write(); });
  const std::string error = this->Messages.Take();
  if (!written || !error.empty())
  {
    throw Failure{ ObscuranceExitFailure, o.Output + ": cannot write it: " + error };
  }
}

void Command::Render()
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

  // The saliency map: saliency gives the colour, the volume the opacity (two dependent
  // components: the first goes through the colour function, the second through the opacity).
  vtkNew<vtkVolume> mapVolume;
  vtkNew<vtkGPUVolumeRayCastMapper> mapMapper;
  if (std::find(o.Modes.begin(), o.Modes.end(), RenderMode::SaliencyMap) != o.Modes.end())
  {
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
    mapMapper->SetUseJittering(o.Jittering);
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

  const std::string stem = o.Png.substr(0, o.Png.size() - 4);
  bool checked = false;
  // The renders raise no progress of their own (1.5 to 3 s each on llvmpipe): the bar
  // advances by image, half of each at the render, the rest when its PNG is written.
  const double images = static_cast<double>(o.Modes.size());
  double done = 0.0;
  for (RenderMode mode : o.Modes)
  {
    this->Progress.Report(std::string("render ") + RenderModeName(mode), done / images);
    const std::string file =
      o.Modes.size() == 1 ? o.Png : stem + "-" + RenderModeName(mode) + ".png";
    renderer->RemoveAllViewProps();
    renderer->AddVolume(mode == RenderMode::SaliencyMap ? mapVolume.Get() : volume.Get());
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
    shading->SetSaliencyOpacityMode(mode == RenderMode::Saliency
        ? o.SaliencyOpacityMode
        : vtkObscuranceVolumeShading::NoSaliency);
    shading->SetSaliencyThreshold(o.SaliencyThreshold);
    shading->SetSaliencyGain(o.SaliencyGain);

    Timed(this->Steps, std::string("render ") + RenderModeName(mode), [&] { window->Render(); });
    this->Progress.Report(std::string("render ") + RenderModeName(mode), (done + 0.5) / images);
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
      throw Failure{ ObscuranceExitFailure,
        std::string("render ") + RenderModeName(mode) + ": " + error };
    }
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff(); // the frame is still in the back buffer
    vtkNew<vtkPNGWriter> writer;
    this->Messages.Watch(writer);
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName(file.c_str());
    writer->Write();
    error = this->Messages.Take();
    if (!error.empty() || writer->GetErrorCode() != 0)
    {
      throw Failure{ ObscuranceExitFailure, file + ": cannot write the image: " + error };
    }
    this->Images.push_back(file);
    done += 1.0;
    this->Progress.Report(std::string("render ") + RenderModeName(mode), done / images);
  }
  this->Progress.Finish();
}

void Command::Report()
{
  const auto& o = this->Options;
  double total = 0.0;
  for (const auto& step : this->Steps)
  {
    total += step.second;
  }
  if (!o.Quiet)
  {
    std::ostringstream table;
    table << std::fixed << std::setprecision(3);
    const int* dims = this->Volume->GetDimensions();
    table << this->InputName << ": " << dims[0] << "x" << dims[1] << "x" << dims[2] << ", "
          << this->Scalars->GetDataTypeAsString() << ", range " << this->ScalarRange[0] << " .. "
          << this->ScalarRange[1] << "; transfer function: " << this->TransferFunctionName << "\n";
    for (const auto& step : this->Steps)
    {
      table << "  " << std::left << std::setw(44) << step.first << std::right << std::setw(9)
            << step.second << " s\n";
    }
    table << "  " << std::left << std::setw(44) << "total" << std::right << std::setw(9) << total
          << " s\n";
    for (const auto& image : this->Images)
    {
      table << "wrote " << image << "\n";
    }
    if (!o.Output.empty())
    {
      table << "wrote " << o.Output << "\n";
    }
    std::cout << table.str();
  }
  if (o.ReportJson.empty())
  {
    return;
  }
  std::ofstream json(o.ReportJson);
  const int* dims = this->Volume->GetDimensions();
  static const char* const rho[] = { "all-or-nothing", "linear", "exponential", "sqrt" };
  json << std::setprecision(9) << "{\n  \"input\": " << JsonString(this->InputName)
       << ",\n  \"dimensions\": [" << dims[0] << ", " << dims[1] << ", " << dims[2] << "]"
       << ",\n  \"scalar_range\": [" << this->ScalarRange[0] << ", " << this->ScalarRange[1]
       << "],\n  \"transfer_function\": " << JsonString(this->TransferFunctionName)
       << ",\n  \"obscurance\": " << (this->Obscurance ? "true" : "false")
       << ",\n  \"directions\": " << o.Directions << ",\n  \"max_distance\": " << this->MaxDistance
       << ",\n  \"rho\": " << JsonString(rho[o.DistanceFunction])
       << ",\n  \"density\": " << JsonString(o.DensityMode ? "opacity" : "intensity")
       << ",\n  \"spectral\": " << (this->NeedSpectral ? "true" : "false")
       << ",\n  \"saliency\": " << (this->Saliency ? "true" : "false")
       << ",\n  \"view\": " << this->ChosenView << ",\n  \"view_direction\": ["
       << this->ChosenDirection[0] << ", " << this->ChosenDirection[1] << ", "
       << this->ChosenDirection[2] << "],\n  \"images\": [";
  for (std::size_t i = 0; i < this->Images.size(); ++i)
  {
    json << (i ? ", " : "") << JsonString(this->Images[i]);
  }
  json << "],\n  \"timings\": [";
  for (std::size_t i = 0; i < this->Steps.size(); ++i)
  {
    json << (i ? "," : "") << "\n    {\"step\": " << JsonString(this->Steps[i].first)
         << ", \"seconds\": " << this->Steps[i].second << "}";
  }
  json << "\n  ],\n  \"total_seconds\": " << total << "\n}\n";
  if (!json)
  {
    throw Failure{ ObscuranceExitFailure, o.ReportJson + ": cannot write the report" };
  }
}

int Command::Run()
{
  try
  {
    this->Check();
    this->Read();
    this->SelectArray();
    this->BuildTransferFunction();
    if (this->NeedObscurance)
    {
      this->ComputeObscurance();
    }
    if (this->NeedSaliency)
    {
      this->ComputeSaliency();
    }
    if (this->Options.View != ViewChoice::Angles)
    {
      this->ComputeViews();
    }
    if (!this->Options.Output.empty())
    {
      this->WriteOutput();
    }
    if (!this->Options.Png.empty())
    {
      this->Render();
    }
    this->Report();
  }
  catch (const Failure& failure)
  {
    this->Progress.Finish(); // the error starts a line of its own
    std::cerr << "obscurance: error: " << failure.Message << "\n";
    return failure.Status;
  }
  return ObscuranceExitSuccess;
}
} // namespace

//------------------------------------------------------------------------------
int RunObscuranceCommand(const ObscuranceCommandLineOptions& options)
{
  Command command(options);
  return command.Run();
}
