// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the obscurance-shading rendering tests: small phantom scenes, their
// obscurance, frame capture without re-rendering, and an error catcher.
#ifndef ObscuranceShadingTestUtilities_h
#define ObscuranceShadingTestUtilities_h

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageCubePhantomSource.h"
#include "vtkImageData.h"
#include "vtkImageMapToColors.h"
#include "vtkImageObscurance.h"
#include "vtkImageVesselTreeSource.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkObscuranceVolumeShading.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace ObscuranceShadingTest
{
/// Fails the test with a message (returns false so that `return Check(...)` reads well).
inline bool Check(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::printf("ERROR: check failed: %s\n", what.c_str());
  }
  return condition;
}

/// Catches vtkErrorMacro / vtkWarningMacro output of an object (it is then not printed).
class MessageCatcher
{
public:
  explicit MessageCatcher(vtkObject* object)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(
      [](vtkObject*, unsigned long event, void* client, void* data)
      {
        auto* self = static_cast<MessageCatcher*>(client);
        const std::string text = data ? static_cast<const char*>(data) : "";
        (event == vtkCommand::ErrorEvent ? self->Errors : self->Warnings).push_back(text);
      });
    object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    object->AddObserver(vtkCommand::WarningEvent, this->Callback);
  }
  bool ErrorContains(const std::string& text) const
  {
    for (const auto& e : this->Errors)
    {
      if (e.find(text) != std::string::npos)
      {
        return true;
      }
    }
    return false;
  }
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;

private:
  vtkNew<vtkCallbackCommand> Callback;
};

/// Counts the mapper's UpdateShaderEvents: VTK 9.1 raises one per frame that reuses the
/// shader, none on frames that (re)build it.  Keeps the fragment source of the last one.
class ShaderEventCounter
{
public:
  explicit ShaderEventCounter(vtkObject* mapper)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(
      [](vtkObject*, unsigned long, void* client, void* data)
      {
        auto* self = static_cast<ShaderEventCounter*>(client);
        ++self->Count;
        if (auto* program = static_cast<vtkShaderProgram*>(data))
        {
          self->Program = program;
        }
      });
    mapper->AddObserver(vtkCommand::UpdateShaderEvent, this->Callback);
  }
  int Count = 0;
  vtkShaderProgram* Program = nullptr;

private:
  vtkNew<vtkCallbackCommand> Callback;
};

/// The RGB pixels of the frame just rendered (no re-render).
inline std::vector<unsigned char> Capture(vtkRenderWindow* window)
{
  const int* size = window->GetSize();
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, /*front=*/0, pixels, /*right=*/0);
  return std::vector<unsigned char>(
    pixels->GetPointer(0), pixels->GetPointer(0) + pixels->GetNumberOfValues());
}

/// Mean of the RGB values in a (2r+1)^2 square around display position (x, y).
inline double MeanLuminance(
  const std::vector<unsigned char>& rgb, int width, int x, int y, int r = 2)
{
  double sum = 0.0;
  int count = 0;
  const int height = static_cast<int>(rgb.size() / 3 / width);
  for (int j = y - r; j <= y + r; ++j)
  {
    for (int i = x - r; i <= x + r; ++i)
    {
      if (i < 0 || j < 0 || i >= width || j >= height)
      {
        continue;
      }
      const std::size_t p = 3 * (static_cast<std::size_t>(j) * width + i);
      sum += (rgb[p] + rgb[p + 1] + rgb[p + 2]) / 3.0;
      ++count;
    }
  }
  return count ? sum / count : 0.0;
}

/// Number of values that differ between two captures.
inline std::size_t CountDifferences(
  const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  if (a.size() != b.size())
  {
    return std::max(a.size(), b.size());
  }
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    n += a[i] != b[i];
  }
  return n;
}

/// The cube phantom of Fig. 4 (labels 0 empty, 1 green, 2 blue, 3 white).
inline vtkSmartPointer<vtkImageData> CubePhantom(int size)
{
  vtkNew<vtkImageCubePhantomSource> cube;
  cube->SetSize(size);
  cube->Update();
  return cube->GetOutput();
}

/// The paper's colours for the cube's labels (left wall green, right wall blue, floor white).
inline void CubeTransferFunctions(vtkColorTransferFunction* colour, vtkPiecewiseFunction* opacity)
{
  colour->RemoveAllPoints();
  colour->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  colour->AddRGBPoint(1.0, 0.1, 0.8, 0.1);
  colour->AddRGBPoint(2.0, 0.1, 0.2, 0.9);
  colour->AddRGBPoint(3.0, 1.0, 1.0, 1.0);
  opacity->RemoveAllPoints();
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.5, 0.0);
  opacity->AddPoint(1.0, 1.0);
  opacity->AddPoint(3.0, 1.0);
}

/// The cube phantom as RGBA colours (dependent components): colour and opacity interpolate
/// smoothly across the walls' surfaces, which labels cannot (a label interpolated between 3
/// and 0 passes through the other walls' labels).
inline vtkSmartPointer<vtkImageData> CubePhantomRGBA(vtkImageData* labels)
{
  vtkNew<vtkLookupTable> table;
  table->SetNumberOfTableValues(4);
  table->SetRange(0.0, 3.0);
  table->SetTableValue(0, 0.0, 0.0, 0.0, 0.0);
  table->SetTableValue(1, 0.1, 0.8, 0.1, 1.0);
  table->SetTableValue(2, 0.1, 0.2, 0.9, 1.0);
  table->SetTableValue(3, 1.0, 1.0, 1.0, 1.0);
  vtkNew<vtkImageMapToColors> colours;
  colours->SetInputData(labels);
  colours->SetLookupTable(table);
  colours->SetOutputFormatToRGBA();
  colours->Update();
  return colours->GetOutput();
}

/// The vessel-tree phantom (a stand-in for the aneurism data set).
inline vtkSmartPointer<vtkImageData> VesselPhantom(int size)
{
  vtkNew<vtkImageVesselTreeSource> vessels;
  vessels->SetSize(size);
  vessels->Update();
  return vessels->GetOutput();
}

inline void VesselTransferFunctions(vtkColorTransferFunction* colour, vtkPiecewiseFunction* opacity)
{
  colour->RemoveAllPoints();
  colour->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  colour->AddRGBPoint(60.0, 0.9, 0.35, 0.25);
  colour->AddRGBPoint(220.0, 1.0, 0.9, 0.8);
  opacity->RemoveAllPoints();
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(40.0, 0.0);
  opacity->AddPoint(100.0, 0.8);
  opacity->AddPoint(255.0, 1.0);
}

/// Obscurance of `input` (Opacity density through `opacity`; spectral with `colour`).
inline vtkSmartPointer<vtkImageData> ComputeObscurance(vtkImageData* input, int rho,
  vtkPiecewiseFunction* opacity, vtkColorTransferFunction* colour = nullptr, int directions = 42)
{
  vtkNew<vtkImageObscurance> obscurance;
  obscurance->SetInputData(input);
  obscurance->SetDistanceFunction(rho);
  obscurance->SetNumberOfDirections(directions);
  obscurance->SetDensityModeToOpacity();
  obscurance->SetOpacityTransferFunction(opacity);
  obscurance->SetColorTransferFunction(colour);
  obscurance->Update();
  return obscurance->GetOutput();
}

/// An image with the geometry of `like` and a constant "Obscurance" (and optionally a
/// constant "SpectralObscurance" and "Saliency").
inline vtkSmartPointer<vtkImageData> ConstantObscurance(
  vtkImageData* like, float value, bool spectral = false, float saliency = -1.f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->CopyStructure(like);
  const vtkIdType n = image->GetNumberOfPoints();
  auto add = [&](const char* name, int comps, float v)
  {
    vtkNew<vtkFloatArray> array;
    array->SetName(name);
    array->SetNumberOfComponents(comps);
    array->SetNumberOfTuples(n);
    array->FillValue(v);
    image->GetPointData()->AddArray(array);
  };
  add("Obscurance", 1, value);
  if (spectral)
  {
    add("SpectralObscurance", 3, value);
  }
  if (saliency >= 0.f)
  {
    add("Saliency", 1, saliency);
  }
  return image;
}

/// A volume with a GPU mapper on `input`, fixed sampling (automatic sampling depends on how
/// long frames take), in its own renderer covering `viewport`.
struct VolumeView
{
  vtkNew<vtkGPUVolumeRayCastMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkColorTransferFunction> Colour;
  vtkNew<vtkPiecewiseFunction> Opacity;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkObscuranceVolumeShading> Shading;

  void Setup(vtkImageData* input, vtkRenderWindow* window, double x0 = 0.0, double x1 = 1.0,
    double sampleDistance = 0.5)
  {
    this->Mapper->SetInputData(input);
    this->Mapper->AutoAdjustSampleDistancesOff();
    this->Mapper->SetSampleDistance(sampleDistance);
    this->Property->SetColor(this->Colour);
    this->Property->SetScalarOpacity(this->Opacity);
    this->Property->ShadeOn();
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->SetBackground(0.0, 0.0, 0.0);
    this->Renderer->SetViewport(x0, 0.0, x1, 1.0);
    window->AddRenderer(this->Renderer);
  }

  /// Looks into the cube's open corner, as in Fig. 4.
  void CubeCamera()
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetPosition(3.0, 2.4, 2.0);
    camera->SetViewUp(0.0, 0.0, 1.0);
    this->Renderer->ResetCamera();
    camera->Zoom(1.1);
  }

  void ObliqueCamera(double azimuth = 30.0, double elevation = 20.0, double zoom = 1.0)
  {
    this->Renderer->ResetCamera();
    this->Renderer->GetActiveCamera()->Azimuth(azimuth);
    this->Renderer->GetActiveCamera()->Elevation(elevation);
    this->Renderer->GetActiveCamera()->OrthogonalizeViewUp();
    this->Renderer->ResetCamera();
    this->Renderer->GetActiveCamera()->Zoom(zoom);
  }
};

/// Checks that the shading visibly changes the image of `window`: renders it with every
/// shading in `shadings` disabled, then enabled, and counts the values that differ.
inline bool ChangesImage(vtkRenderWindow* window,
  const std::vector<vtkObscuranceVolumeShading*>& shadings, double minimumFraction)
{
  for (auto* shading : shadings)
  {
    shading->EnabledOff();
  }
  window->Render();
  const auto plain = Capture(window);
  for (auto* shading : shadings)
  {
    shading->EnabledOn();
  }
  window->Render();
  const auto shaded = Capture(window);
  const double fraction = double(CountDifferences(plain, shaded)) / double(plain.size());
  std::printf("obscurance changes %.1f%% of the image values\n", 100.0 * fraction);
  return Check(fraction >= minimumFraction, "the obscurance visibly changes the image");
}

/// A test window: no multisampling, fixed size.
inline void SetupWindow(vtkRenderWindow* window, int width, int height)
{
  window->SetMultiSamples(0);
  window->SetSize(width, height);
}
} // namespace ObscuranceShadingTest

#endif
