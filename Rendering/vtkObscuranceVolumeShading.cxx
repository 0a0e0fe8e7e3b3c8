// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkObscuranceVolumeShading.h"

#include "vtkObscuranceShaderReplacements.h"
#include "vtkObscuranceShadingInputs.h"
#include "vtkObscuranceShadingTextures.h"

#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkImageObscurance.h"
#include "vtkImageSaliency.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShaderProperty.h"
#include "vtkSmartPointer.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkUniforms.h"
#include "vtkVolume.h"
#include "vtkWeakPointer.h"

#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkObscuranceVolumeShading);

using namespace vtkObscuranceShading;

//------------------------------------------------------------------------------
class vtkObscuranceVolumeShading::vtkInternals
{
public:
  // Observed objects.
  vtkWeakPointer<vtkVolume> ObservedVolume;
  unsigned long VolumeTag = 0;
  struct ObservedMapper
  {
    vtkWeakPointer<vtkGPUVolumeRayCastMapper> Mapper;
    unsigned long StartTag = 0;
    unsigned long EndTag = 0;
  };
  std::vector<ObservedMapper> ObservedMappers;

  vtkSmartPointer<vtkAlgorithmOutput> ObscuranceConnection;
  vtkSmartPointer<vtkAlgorithmOutput> SaliencyConnection;
  vtkWeakPointer<vtkRenderer> Renderer;

  ShaderReplacements Replacements;
  ShadingTextures Textures;

  bool Active = false;
  std::string RefusalReason;
  bool WarnedSpectral = false;
  bool WarnedSaliency = false;
};

//------------------------------------------------------------------------------
vtkObscuranceVolumeShading::vtkObscuranceVolumeShading()
  : ObscuranceArrayName(vtkImageObscurance::GetObscuranceArrayName())
  , SpectralObscuranceArrayName(vtkImageObscurance::GetSpectralObscuranceArrayName())
  , SaliencyArrayName(vtkImageSaliency::GetSaliencyArrayName())
  , Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkObscuranceVolumeShading::~vtkObscuranceVolumeShading()
{
  this->Uninstall();
  this->SetVolume(nullptr);
  this->SetObscuranceImage(nullptr);
  this->SetSaliencyImage(nullptr);
  delete this->Internals;
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::SetVolume(vtkVolume* volume)
{
  if (volume == this->Volume)
  {
    return;
  }
  // The old volume renders as it did before us.
  this->Uninstall();
  if (this->Volume)
  {
    this->Volume->UnRegister(this);
  }
  this->Volume = volume;
  if (this->Volume)
  {
    this->Volume->Register(this);
  }
  this->Internals->RefusalReason.clear();
  this->UpdateObservers();
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::SetObscuranceImage(vtkImageData* image)
{
  vtkSetObjectBodyMacro(ObscuranceImage, vtkImageData, image);
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::SetSaliencyImage(vtkImageData* image)
{
  vtkSetObjectBodyMacro(SaliencyImage, vtkImageData, image);
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::SetObscuranceConnection(vtkAlgorithmOutput* output)
{
  if (output != this->Internals->ObscuranceConnection)
  {
    this->Internals->ObscuranceConnection = output;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkAlgorithmOutput* vtkObscuranceVolumeShading::GetObscuranceConnection()
{
  return this->Internals->ObscuranceConnection;
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::SetSaliencyConnection(vtkAlgorithmOutput* output)
{
  if (output != this->Internals->SaliencyConnection)
  {
    this->Internals->SaliencyConnection = output;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkAlgorithmOutput* vtkObscuranceVolumeShading::GetSaliencyConnection()
{
  return this->Internals->SaliencyConnection;
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::SetRenderer(vtkRenderer* renderer)
{
  if (renderer != this->Internals->Renderer)
  {
    this->Internals->Renderer = renderer;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkRenderer* vtkObscuranceVolumeShading::GetRenderer()
{
  return this->Internals->Renderer;
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::SetLow(double low)
{
  if (std::isnan(low))
  {
    vtkWarningMacro("Low is NaN: ignored");
    return; // a NaN would pass the clamps and reach the shader
  }
  low = std::min(std::max(low, 0.0), this->High);
  if (low != this->Low)
  {
    this->Low = low;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::SetHigh(double high)
{
  if (std::isnan(high))
  {
    vtkWarningMacro("High is NaN: ignored");
    return; // a NaN would pass the clamps and reach the shader
  }
  high = std::max(std::min(high, 1.0), this->Low);
  if (high != this->High)
  {
    this->High = high;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::SetLowHigh(double low, double high)
{
  if (std::isnan(low) || std::isnan(high))
  {
    vtkWarningMacro("Low or High is NaN: ignored");
    return;
  }
  high = std::min(std::max(high, 0.0), 1.0);
  low = std::min(std::max(low, 0.0), high);
  if (low != this->Low || high != this->High)
  {
    this->Low = low;
    this->High = high;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkObscuranceVolumeShading::GetModeAsString()
{
  switch (this->Mode)
  {
    case Spectral:
      return "Spectral";
    case ObscuranceOnly:
      return "ObscuranceOnly";
    default:
      return "Modulate";
  }
}

//------------------------------------------------------------------------------
const char* vtkObscuranceVolumeShading::GetSaliencyOpacityModeAsString()
{
  switch (this->SaliencyOpacityMode)
  {
    case Multiply:
      return "Multiply";
    case ThresholdGain:
      return "ThresholdGain";
    default:
      return "NoSaliency";
  }
}

//------------------------------------------------------------------------------
bool vtkObscuranceVolumeShading::IsActive() const
{
  return this->Internals->Active;
}

//------------------------------------------------------------------------------
const char* vtkObscuranceVolumeShading::GetRefusalReason() const
{
  return this->Internals->RefusalReason.c_str();
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internals->Textures.Release(vtkOpenGLRenderWindow::SafeDownCast(window));
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::UpdateObservers()
{
  auto* internals = this->Internals;
  if (internals->ObservedVolume != this->Volume)
  {
    if (internals->ObservedVolume)
    {
      internals->ObservedVolume->RemoveObserver(internals->VolumeTag);
    }
    internals->ObservedVolume = this->Volume;
    internals->VolumeTag = this->Volume ? this->Volume->AddObserver(vtkCommand::ModifiedEvent, this,
                                            &vtkObscuranceVolumeShading::OnVolumeModified)
                                        : 0;
  }

  // The GPU mapper: the volume's own, or the two inside a vtkSmartVolumeMapper (full and
  // low resolution; the CPU one ignores shader properties).
  std::vector<vtkGPUVolumeRayCastMapper*> gpuMappers;
  vtkAbstractVolumeMapper* mapper = this->Volume ? this->Volume->GetMapper() : nullptr;
  if (auto* smart = vtkSmartVolumeMapper::SafeDownCast(mapper))
  {
    gpuMappers = GetGPUMappers(smart);
  }
  else if (auto* gpu = vtkGPUVolumeRayCastMapper::SafeDownCast(mapper))
  {
    gpuMappers.push_back(gpu);
  }
  if (mapper && gpuMappers.empty())
  {
    const std::string why = std::string("the volume's mapper is a ") + mapper->GetClassName() +
      "; obscurance shading needs a vtkGPUVolumeRayCastMapper or a vtkSmartVolumeMapper";
    if (why != internals->RefusalReason)
    {
      vtkErrorMacro(<< why);
      internals->RefusalReason = why;
    }
  }

  bool same = gpuMappers.size() == internals->ObservedMappers.size();
  for (std::size_t i = 0; same && i < gpuMappers.size(); ++i)
  {
    same = internals->ObservedMappers[i].Mapper == gpuMappers[i];
  }
  if (!same)
  {
    for (auto& observed : internals->ObservedMappers)
    {
      if (observed.Mapper)
      {
        observed.Mapper->RemoveObserver(observed.StartTag);
        observed.Mapper->RemoveObserver(observed.EndTag);
      }
    }
    internals->ObservedMappers.clear();
    for (vtkGPUVolumeRayCastMapper* gpu : gpuMappers)
    {
      vtkInternals::ObservedMapper observed;
      observed.Mapper = gpu;
      observed.StartTag = gpu->AddObserver(
        vtkCommand::VolumeMapperRenderStartEvent, this, &vtkObscuranceVolumeShading::OnRenderStart);
      observed.EndTag = gpu->AddObserver(
        vtkCommand::VolumeMapperRenderEndEvent, this, &vtkObscuranceVolumeShading::OnRenderEnd);
      internals->ObservedMappers.push_back(observed);
    }
  }
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::OnVolumeModified(vtkObject*, unsigned long, void*)
{
  // A new mapper or a new shader property: follow it.
  this->UpdateObservers();
  const ShaderReplacements& replacements = this->Internals->Replacements;
  if (replacements.IsInstalled() && this->Volume &&
    replacements.GetProperty() != this->Volume->GetShaderProperty())
  {
    this->Uninstall();
  }
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::Uninstall()
{
  auto* internals = this->Internals;
  internals->Active = false;
  internals->Replacements.Uninstall();
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::Refuse(const std::string& why)
{
  if (why != this->Internals->RefusalReason)
  {
    vtkErrorMacro(<< why << "; the volume renders without obscurance");
    this->Internals->RefusalReason = why;
  }
  this->Uninstall();
}

//------------------------------------------------------------------------------
bool vtkObscuranceVolumeShading::UpdateImages(vtkImageData*& obscurance, vtkImageData*& saliency)
{
  obscurance = this->ObscuranceImage;
  saliency = this->SaliencyImage;
  struct Connected
  {
    vtkAlgorithmOutput* Output;
    vtkImageData** Image;
    const char* Name;
  };
  for (const Connected& connected :
    { Connected{ this->Internals->ObscuranceConnection, &obscurance, "ObscuranceConnection" },
      Connected{ this->Internals->SaliencyConnection, &saliency, "SaliencyConnection" } })
  {
    vtkAlgorithm* producer = connected.Output ? connected.Output->GetProducer() : nullptr;
    if (!producer)
    {
      continue;
    }
    const int port = connected.Output->GetIndex();
    if (!producer->GetExecutive()->Update(port))
    {
      this->Refuse(std::string("the update of ") + connected.Name + " (" +
        producer->GetClassName() + ") failed");
      return false;
    }
    *connected.Image = vtkImageData::SafeDownCast(producer->GetOutputDataObject(port));
    if (!*connected.Image)
    {
      vtkDataObject* output = producer->GetOutputDataObject(port);
      this->Refuse(std::string(connected.Name) + " produces a " +
        (output ? output->GetClassName() : "null data object") + ", not a vtkImageData");
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::OnRenderStart(vtkObject* caller, unsigned long, void*)
{
  auto* internals = this->Internals;
  internals->Active = false;
  const bool hasObscurance = this->ObscuranceImage || internals->ObscuranceConnection;
  if (!this->Enabled || !this->Volume || !hasObscurance)
  {
    this->Uninstall();
    return;
  }

  // 1. Validation: everything this frame needs, or why it renders without obscurance.
  ShadingRequest request;
  if (!this->UpdateImages(request.ObscuranceImage, request.SaliencyImage))
  {
    return;
  }
  request.Volume = this->Volume;
  request.Renderer = internals->Renderer;
  request.ObscuranceArrayName = this->ObscuranceArrayName;
  request.SpectralObscuranceArrayName = this->SpectralObscuranceArrayName;
  request.SaliencyArrayName = this->SaliencyArrayName;
  request.WantSaliency = this->SaliencyOpacityMode != NoSaliency;
  const ShadingInputs inputs = CheckShadingInputs(caller, request);
  if (inputs.Status == ShadingInputs::Skip)
  {
    this->Uninstall();
    return;
  }
  if (inputs.Status == ShadingInputs::Refuse)
  {
    this->Refuse(inputs.Reason);
    return;
  }
  if (inputs.SaliencyMissing && !internals->WarnedSaliency)
  {
    vtkWarningMacro(<< "SaliencyOpacityMode is " << this->GetSaliencyOpacityModeAsString()
                    << " but there is no saliency array '" << this->SaliencyArrayName
                    << "': opacity is not changed");
  }
  internals->WarnedSaliency = inputs.SaliencyMissing;

  // 2. Texture upload (only what changed).
  if (!internals->Textures.Upload(inputs.Window, inputs.Obscurance, inputs.Spectral,
        inputs.Saliency, inputs.Dims, this->InterpolationType))
  {
    this->Refuse("could not create the obscurance textures");
    return;
  }
  internals->RefusalReason.clear();

  // 3. Replacements: installed again only when a feature or the shader property changed.
  Features features;
  features.Spectral = inputs.Spectral != nullptr;
  features.Saliency = inputs.Saliency != nullptr;
  features.AmbientOnly = this->AmbientOnly;
  vtkShaderProperty* property = this->Volume->GetShaderProperty();
  if (!internals->Replacements.IsInstalled(property, features))
  {
    internals->Replacements.Install(property, features);
  }

  // 4. Per-frame state: the textures bound for the whole render, the uniforms (the mapper
  // uploads custom uniforms on every draw, rebuild or not).
  internals->Textures.Activate();
  this->SetFrameUniforms(features.Spectral, features.Saliency);
  vtkUniforms* uniforms = property->GetFragmentCustomUniforms();
  uniforms->SetUniform3f(FieldScaleUniform, inputs.TextureScale);
  uniforms->SetUniform3f(FieldShiftUniform, inputs.TextureShift);
  internals->Active = true;
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::SetFrameUniforms(bool spectral, bool saliency)
{
  auto* internals = this->Internals;
  int mode = this->Mode;
  if (mode == Spectral && !spectral)
  {
    if (!internals->WarnedSpectral)
    {
      vtkWarningMacro(<< "Spectral mode needs the point array '"
                      << this->SpectralObscuranceArrayName << "': rendering as Modulate");
      internals->WarnedSpectral = true;
    }
    mode = Modulate;
  }
  else if (mode == Spectral)
  {
    internals->WarnedSpectral = false;
  }
  vtkUniforms* uniforms = this->Volume->GetShaderProperty()->GetFragmentCustomUniforms();
  uniforms->SetUniformi(ModeUniform, mode);
  uniforms->SetUniformf(LowUniform, static_cast<float>(this->Low));
  uniforms->SetUniformf(HighUniform, static_cast<float>(this->High));
  uniforms->SetUniformi(FieldTextureUniform, internals->Textures.GetFieldUnit());
  if (spectral)
  {
    uniforms->SetUniformi(SpectralTextureUniform, internals->Textures.GetSpectralUnit());
  }
  if (saliency)
  {
    uniforms->SetUniformi(SaliencyModeUniform, this->SaliencyOpacityMode);
    uniforms->SetUniformf(SaliencyThresholdUniform, static_cast<float>(this->SaliencyThreshold));
    uniforms->SetUniformf(SaliencyGainUniform, static_cast<float>(this->SaliencyGain));
  }
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::OnRenderEnd(vtkObject*, unsigned long, void*)
{
  this->Internals->Textures.Deactivate();
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Volume: " << this->Volume << "\n";
  os << indent << "ObscuranceImage: " << this->ObscuranceImage << "\n";
  os << indent << "SaliencyImage: " << this->SaliencyImage << "\n";
  os << indent << "ObscuranceConnection: " << this->Internals->ObscuranceConnection.Get() << "\n";
  os << indent << "SaliencyConnection: " << this->Internals->SaliencyConnection.Get() << "\n";
  os << indent << "Renderer: " << this->Internals->Renderer.GetPointer() << "\n";
  os << indent << "ObscuranceArrayName: " << this->ObscuranceArrayName << "\n";
  os << indent << "SpectralObscuranceArrayName: " << this->SpectralObscuranceArrayName << "\n";
  os << indent << "SaliencyArrayName: " << this->SaliencyArrayName << "\n";
  os << indent << "InterpolationType: "
     << (this->InterpolationType == VTK_NEAREST_INTERPOLATION ? "Nearest" : "Linear") << "\n";
  os << indent << "Enabled: " << (this->Enabled ? "On" : "Off") << "\n";
  os << indent << "Mode: " << this->GetModeAsString() << "\n";
  os << indent << "AmbientOnly: " << (this->AmbientOnly ? "On" : "Off") << "\n";
  os << indent << "Low: " << this->Low << "\n";
  os << indent << "High: " << this->High << "\n";
  os << indent << "SaliencyOpacityMode: " << this->GetSaliencyOpacityModeAsString() << "\n";
  os << indent << "SaliencyThreshold: " << this->SaliencyThreshold << "\n";
  os << indent << "SaliencyGain: " << this->SaliencyGain << "\n";
  os << indent << "Active: " << (this->Internals->Active ? "yes" : "no") << "\n";
  os << indent << "RefusalReason: "
     << (this->Internals->RefusalReason.empty() ? "(none)" : this->Internals->RefusalReason)
     << "\n";
}
