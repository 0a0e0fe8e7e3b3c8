#include "vtkObscuranceVolumeShading.h"

#include "vtkObscuranceVolumeShadingFS.h" // generated from vtkObscuranceVolumeShadingFS.glsl

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMultiVolume.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkShaderProperty.h"
#include "vtkSmartPointer.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkTextureObject.h"
#include "vtkUniforms.h"
#include "vtkVolume.h"
#include "vtkVolumeInputHelper.h"
#include "vtkVolumeProperty.h"
#include "vtkVolumeTexture.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkObscuranceVolumeShading);

namespace
{
// Uniform names; they must match vtkObscuranceVolumeShadingFS.glsl.
const char* const FieldTextureUniform = "obsc_fieldTexture";
const char* const SpectralTextureUniform = "obsc_spectralTexture";
const char* const ModeUniform = "obsc_mode";
const char* const LowUniform = "obsc_low";
const char* const HighUniform = "obsc_high";
const char* const SaliencyModeUniform = "obsc_saliencyMode";
const char* const SaliencyThresholdUniform = "obsc_saliencyThreshold";
const char* const SaliencyGainUniform = "obsc_saliencyGain";

/// The named sections of the embedded GLSL file ("//@@ Name" starts one).
std::map<std::string, std::string> ParseSections(const char* text)
{
  std::map<std::string, std::string> sections;
  std::istringstream in(text);
  std::string line;
  std::string name;
  std::string body;
  bool inSection = false;
  auto flush = [&]()
  {
    if (inSection)
    {
      while (!body.empty() && (body.back() == '\n' || body.back() == ' '))
      {
        body.pop_back();
      }
      sections[name] = body;
    }
  };
  while (std::getline(in, line))
  {
    if (line.compare(0, 5, "//@@ ") == 0)
    {
      flush();
      name = line.substr(5);
      while (!name.empty() && (name.back() == ' ' || name.back() == '\r'))
      {
        name.pop_back();
      }
      body.clear();
      inSection = true;
    }
    else if (inSection)
    {
      body += line;
      body += '\n';
    }
  }
  flush();
  return sections;
}

/// What enters the shader; anything else is a uniform.
struct Features
{
  bool Spectral = false;
  bool Saliency = false;
  bool AmbientOnly = false;
  bool operator==(const Features& o) const
  {
    return this->Spectral == o.Spectral && this->Saliency == o.Saliency &&
      this->AmbientOnly == o.AmbientOnly;
  }
  bool operator!=(const Features& o) const { return !(*this == o); }
};

/// Identifies the data behind a texture: re-upload when any of it changed.
struct UploadKey
{
  std::vector<std::pair<const void*, vtkMTimeType>> Arrays;
  bool operator==(const UploadKey& o) const { return this->Arrays == o.Arrays; }
  bool operator!=(const UploadKey& o) const { return !(*this == o); }
};

/// 8-bit normalised texel of a value expected in [0, 1]; NaN gives nanValue.
inline unsigned char ToUnorm8(double value, unsigned char nanValue)
{
  if (std::isnan(value))
  {
    return nanValue;
  }
  return static_cast<unsigned char>(std::floor(std::min(1.0, std::max(0.0, value)) * 255.0 + 0.5));
}

/// Writes component `component` of `array` into every `stride`-th byte of `texels`.
void Interleave(vtkDataArray* array, int component, unsigned char nanValue, int stride, int offset,
  std::vector<unsigned char>& texels)
{
  const vtkIdType n = array->GetNumberOfTuples();
  const int numComps = array->GetNumberOfComponents();
  vtkFloatArray* floats = vtkFloatArray::SafeDownCast(array);
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      if (floats)
      {
        const float* values = floats->GetPointer(0);
        for (vtkIdType i = begin; i < end; ++i)
        {
          texels[i * stride + offset] = ToUnorm8(values[i * numComps + component], nanValue);
        }
      }
      else
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          texels[i * stride + offset] = ToUnorm8(array->GetComponent(i, component), nanValue);
        }
      }
    });
}

vtkDataArray* FindPointArray(vtkImageData* image, const std::string& name)
{
  return image ? image->GetPointData()->GetArray(name.c_str()) : nullptr;
}

/// vtkSmartVolumeMapper keeps its GPU mappers protected in VTK 9.1; a derived class may
/// name them, and member pointers read them from any instance without a cast.
struct SmartMapperAccess : public vtkSmartVolumeMapper
{
  static std::vector<vtkGPUVolumeRayCastMapper*> GetGPUMappers(vtkSmartVolumeMapper* smart)
  {
    std::vector<vtkGPUVolumeRayCastMapper*> mappers;
    for (auto member : { &SmartMapperAccess::GPUMapper, &SmartMapperAccess::GPULowResMapper })
    {
      if (vtkGPUVolumeRayCastMapper* mapper = smart->*member)
      {
        mappers.push_back(mapper);
      }
    }
    return mappers;
  }
};

/// The renderer drawing the volume now: the one among its consumers whose window is current.
vtkRenderer* FindRenderer(vtkVolume* volume)
{
  vtkRenderer* fallback = nullptr;
  for (int i = 0; i < volume->GetNumberOfConsumers(); ++i)
  {
    vtkRenderer* ren = vtkRenderer::SafeDownCast(volume->GetConsumer(i));
    if (!ren || !vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()))
    {
      continue;
    }
    if (ren->GetRenderWindow()->IsCurrent())
    {
      return ren;
    }
    fallback = fallback ? fallback : ren;
  }
  return fallback;
}
} // namespace

//------------------------------------------------------------------------------
class vtkObscuranceVolumeShading::vtkInternals
{
public:
  vtkInternals()
    : Sections(ParseSections(vtkObscuranceVolumeShadingFS))
  {
  }

  const std::string& Section(const std::string& name) const
  {
    static const std::string empty;
    auto it = this->Sections.find(name);
    return it == this->Sections.end() ? empty : it->second;
  }

  /// Section `name` with each "//OBSC::Feature" line replaced by that feature's section,
  /// or removed when the feature is off.
  std::string Fill(const std::string& name, const std::map<std::string, bool>& features) const
  {
    std::string text = this->Section(name);
    for (const auto& feature : features)
    {
      const std::string tag = "//OBSC::" + feature.first + "\n";
      const std::string value = feature.second ? this->Section(feature.first) + "\n" : "";
      for (std::size_t pos = text.find(tag); pos != std::string::npos; pos = text.find(tag, pos))
      {
        text.replace(pos, tag.size(), value);
        pos += value.size();
      }
    }
    return text;
  }

  std::map<std::string, std::string> Sections;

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

  // What is installed on which shader property.
  bool Installed = false;
  Features InstalledFeatures;
  vtkWeakPointer<vtkShaderProperty> InstalledProperty;
  std::vector<std::pair<std::string, bool>> InstalledReplacements; // original, replaceFirst
  std::vector<std::string> InstalledUniforms;

  // Textures (one render window at a time).
  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  vtkSmartPointer<vtkTextureObject> FieldTexture;    // R: obscurance, G: saliency (when on)
  vtkSmartPointer<vtkTextureObject> SpectralTexture; // RGB spectral obscurance
  UploadKey FieldKey;
  UploadKey SpectralKey;
  bool TexturesActive = false;

  bool Active = false;
  std::string RefusalReason;
  bool WarnedSpectral = false;
  bool WarnedSaliency = false;

  /// Adds the replacements and uniforms of `features` to `property`.
  void Install(vtkShaderProperty* property, const Features& features);
  /// Creates or refreshes the textures; false when OpenGL refused them.
  bool Upload(vtkOpenGLRenderWindow* window, vtkDataArray* obscurance, vtkDataArray* spectral,
    vtkDataArray* saliency, const int dims[3], int interpolation);
  void ReleaseTextures();
};

//------------------------------------------------------------------------------
vtkObscuranceVolumeShading::vtkObscuranceVolumeShading()
  : Internals(new vtkInternals)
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
  auto* internals = this->Internals;
  if (window && internals->Context && window != internals->Context.GetPointer())
  {
    return;
  }
  internals->ReleaseTextures();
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
    gpuMappers = SmartMapperAccess::GetGPUMappers(smart);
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
  if (this->Internals->Installed && this->Volume &&
    this->Internals->InstalledProperty != this->Volume->GetShaderProperty())
  {
    this->Uninstall();
  }
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::Uninstall()
{
  auto* internals = this->Internals;
  internals->Active = false;
  if (!internals->Installed)
  {
    return;
  }
  if (vtkShaderProperty* property = internals->InstalledProperty)
  {
    for (const auto& replacement : internals->InstalledReplacements)
    {
      property->ClearFragmentShaderReplacement(replacement.first, replacement.second);
    }
    for (const auto& uniform : internals->InstalledUniforms)
    {
      property->GetFragmentCustomUniforms()->RemoveUniform(uniform.c_str());
    }
  }
  internals->InstalledReplacements.clear();
  internals->InstalledUniforms.clear();
  internals->InstalledProperty = nullptr;
  internals->Installed = false;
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
void vtkObscuranceVolumeShading::vtkInternals::Install(
  vtkShaderProperty* property, const Features& features)
{
  vtkInternals* internals = this;

  // Replacements of VTK's computeLighting and of the custom-uniform declarations.  Pre
  // replacements (replaceFirst) act on the template, post ones on the generated shader.
  std::vector<std::tuple<std::string, bool, std::string, bool>> replacements;
  std::map<std::string, bool> placeholders = { { "Spectral", features.Spectral },
    { "SaliencyOpacity", features.Saliency }, { "AmbientOnlyDeclarations", features.AmbientOnly },
    { "AmbientOnlySetup", features.AmbientOnly }, { "ModulateAll", !features.AmbientOnly } };
  replacements.emplace_back(internals->Section("MatchLightingTag"), true,
    internals->Fill("Declarations", placeholders), false);
  replacements.emplace_back(internals->Section("MatchLightingSignature"), false,
    internals->Section("RenamedLightingSignature"), false);
  // Custom uniforms are declared as ints; a sampler is an int uniform in the API but must be
  // declared sampler3D in GLSL.
  replacements.emplace_back(internals->Section("MatchFieldSamplerDeclaration"), false,
    internals->Section("FieldSamplerDeclaration"), false);
  if (features.Spectral)
  {
    replacements.emplace_back(internals->Section("MatchSpectralSamplerDeclaration"), false,
      internals->Section("SpectralSamplerDeclaration"), false);
  }
  if (features.AmbientOnly)
  {
    replacements.emplace_back(
      internals->Section("MatchAmbientTerm"), false, internals->Section("AmbientTerm"), true);
    replacements.emplace_back(
      internals->Section("MatchUnlitColor"), false, internals->Section("UnlitColor"), true);
  }

  for (const auto& r : replacements)
  {
    property->AddFragmentShaderReplacement(
      std::get<0>(r), std::get<1>(r), std::get<2>(r), std::get<3>(r));
    internals->InstalledReplacements.emplace_back(std::get<0>(r), std::get<1>(r));
  }

  vtkUniforms* uniforms = property->GetFragmentCustomUniforms();
  auto addInt = [&](const char* name)
  {
    uniforms->SetUniformi(name, 0);
    internals->InstalledUniforms.emplace_back(name);
  };
  auto addFloat = [&](const char* name)
  {
    uniforms->SetUniformf(name, 0.f);
    internals->InstalledUniforms.emplace_back(name);
  };
  addInt(FieldTextureUniform);
  addInt(ModeUniform);
  addFloat(LowUniform);
  addFloat(HighUniform);
  if (features.Spectral)
  {
    addInt(SpectralTextureUniform);
  }
  if (features.Saliency)
  {
    addInt(SaliencyModeUniform);
    addFloat(SaliencyThresholdUniform);
    addFloat(SaliencyGainUniform);
  }

  internals->InstalledProperty = property;
  internals->InstalledFeatures = features;
  internals->Installed = true;
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::vtkInternals::ReleaseTextures()
{
  for (vtkTextureObject* texture : { this->FieldTexture.Get(), this->SpectralTexture.Get() })
  {
    if (texture && this->Context)
    {
      texture->ReleaseGraphicsResources(this->Context);
    }
  }
  this->FieldTexture = nullptr;
  this->SpectralTexture = nullptr;
  this->FieldKey = UploadKey();
  this->SpectralKey = UploadKey();
  this->TexturesActive = false;
  this->Context = nullptr;
}

//------------------------------------------------------------------------------
bool vtkObscuranceVolumeShading::vtkInternals::Upload(vtkOpenGLRenderWindow* window,
  vtkDataArray* obscurance, vtkDataArray* spectral, vtkDataArray* saliency, const int dims[3],
  int interpolation)
{
  vtkInternals* internals = this;
  if (internals->Context != window)
  {
    // Textures belong to one context; the old ones are freed in theirs.
    this->ReleaseTextures();
    internals->Context = window;
  }

  auto upload = [&](vtkSmartPointer<vtkTextureObject>& texture, UploadKey& key,
                  const UploadKey& wanted,
                  const std::vector<std::pair<vtkDataArray*, int>>& channels,
                  const std::vector<unsigned char>& nanValues) -> bool
  {
    if (texture && key == wanted)
    {
      return true;
    }
    const int numComps = static_cast<int>(channels.size());
    std::vector<unsigned char> texels(
      static_cast<std::size_t>(dims[0]) * dims[1] * dims[2] * numComps);
    for (int c = 0; c < numComps; ++c)
    {
      Interleave(channels[c].first, channels[c].second, nanValues[c], numComps, c, texels);
    }
    texture = vtkSmartPointer<vtkTextureObject>::New();
    texture->SetContext(window);
    texture->SetWrapS(vtkTextureObject::ClampToEdge);
    texture->SetWrapT(vtkTextureObject::ClampToEdge);
    texture->SetWrapR(vtkTextureObject::ClampToEdge);
    if (!texture->Create3DFromRaw(
          dims[0], dims[1], dims[2], numComps, VTK_UNSIGNED_CHAR, texels.data()))
    {
      texture = nullptr;
      key = UploadKey();
      return false;
    }
    key = wanted;
    return true;
  };

  UploadKey fieldKey;
  fieldKey.Arrays.emplace_back(obscurance, obscurance->GetMTime());
  std::vector<std::pair<vtkDataArray*, int>> fieldChannels = { { obscurance, 0 } };
  std::vector<unsigned char> fieldNaN = { 255 }; // as vtkImageObscurance: NaN voxels O = 1
  if (saliency)
  {
    fieldKey.Arrays.emplace_back(saliency, saliency->GetMTime());
    fieldChannels.emplace_back(saliency, 0);
    fieldNaN.push_back(0);
  }
  if (!upload(internals->FieldTexture, internals->FieldKey, fieldKey, fieldChannels, fieldNaN))
  {
    return false;
  }

  if (spectral)
  {
    UploadKey spectralKey;
    spectralKey.Arrays.emplace_back(spectral, spectral->GetMTime());
    if (!upload(internals->SpectralTexture, internals->SpectralKey, spectralKey,
          { { spectral, 0 }, { spectral, 1 }, { spectral, 2 } }, { 255, 255, 255 }))
    {
      return false;
    }
  }
  else
  {
    internals->SpectralTexture = nullptr;
    internals->SpectralKey = UploadKey();
  }

  const int filter = interpolation == VTK_NEAREST_INTERPOLATION ? vtkTextureObject::Nearest
                                                                : vtkTextureObject::Linear;
  for (vtkTextureObject* texture :
    { internals->FieldTexture.Get(), internals->SpectralTexture.Get() })
  {
    if (texture)
    {
      texture->SetMinificationFilter(filter);
      texture->SetMagnificationFilter(filter);
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::OnRenderStart(vtkObject* caller, unsigned long, void*)
{
  auto* internals = this->Internals;
  internals->Active = false;
  if (!this->Enabled || !this->Volume || !this->ObscuranceImage)
  {
    this->Uninstall();
    return;
  }

  auto* mapper = vtkOpenGLGPUVolumeRayCastMapper::SafeDownCast(caller);
  if (!mapper)
  {
    this->Refuse(std::string("the GPU mapper is a ") + caller->GetClassName() +
      ", not a vtkOpenGLGPUVolumeRayCastMapper (is vtk_module_autoinit missing for "
      "VTK::RenderingVolumeOpenGL2?)");
    return;
  }
  vtkRenderer* ren = FindRenderer(this->Volume);
  if (!ren)
  {
    // Not in a renderer we can see (e.g. inside an assembly): nothing to bind to.
    this->Refuse("the volume is not directly in a renderer of an OpenGL render window");
    return;
  }
  if (vtkMultiVolume::SafeDownCast(this->Volume) || mapper->GetInputCount() > 1)
  {
    this->Refuse("multi-volume rendering (vtkMultiVolume) is not supported");
    return;
  }

  // Load the volume texture now (the mapper would right after this event) so that its
  // dimensions and block layout are known before anything is drawn.
  if (!mapper->PreLoadData(ren, this->Volume))
  {
    this->Uninstall(); // the mapper reports its own problem
    return;
  }
  if (!vtkImageData::SafeDownCast(mapper->GetInput()))
  {
    this->Refuse(std::string("the mapper's input is a ") + mapper->GetInput()->GetClassName() +
      "; obscurance shading needs vtkImageData");
    return;
  }
  auto inputIt = mapper->AssembledInputs.find(0);
  if (inputIt == mapper->AssembledInputs.end() || !inputIt->second.Texture)
  {
    this->Uninstall();
    return;
  }
  vtkVolumeTexture* volumeTexture = inputIt->second.Texture;
  const auto& partitions = volumeTexture->GetPartitions();
  if (partitions[0] > 1 || partitions[1] > 1 || partitions[2] > 1)
  {
    // VTK 9.1 marks a texture split into blocks as uploaded only when its blocks are drawn,
    // so the render that follows would load it a second time before sorting its blocks,
    // which throws (vtkVolumeTexture::ClearBlocks).  The blocks are loaded when drawn anyway.
    volumeTexture->UploadTime.Modified();
    std::ostringstream why;
    why << "the mapper splits the volume into " << partitions[0] << " x " << partitions[1] << " x "
        << partitions[2]
        << " blocks (vtkOpenGLGPUVolumeRayCastMapper::SetPartitions); obscurance shading "
           "samples its textures at the block's texture coordinate and needs a single block";
    this->Refuse(why.str());
    return;
  }
  if (!volumeTexture->GetCurrentBlock())
  {
    this->Uninstall();
    return;
  }
  const auto& textureSize = volumeTexture->GetCurrentBlock()->TextureSize;

  // The arrays.
  int dims[3];
  this->ObscuranceImage->GetDimensions(dims);
  vtkDataArray* obscurance = FindPointArray(this->ObscuranceImage, this->ObscuranceArrayName);
  if (!obscurance || obscurance->GetNumberOfComponents() != 1)
  {
    this->Refuse(
      "ObscuranceImage has no one-component point array '" + this->ObscuranceArrayName + "'");
    return;
  }
  if (dims[0] != textureSize[0] || dims[1] != textureSize[1] || dims[2] != textureSize[2])
  {
    std::ostringstream why;
    why << "ObscuranceImage has dimensions " << dims[0] << " x " << dims[1] << " x " << dims[2]
        << " but the volume texture has " << textureSize[0] << " x " << textureSize[1] << " x "
        << textureSize[2]
        << (volumeTexture->IsCellData ? " (cell scalars; the obscurance must be point data "
                                        "of the volume's dimensions)"
                                      : "");
    this->Refuse(why.str());
    return;
  }
  vtkDataArray* spectral = FindPointArray(this->ObscuranceImage, this->SpectralObscuranceArrayName);
  if (spectral && spectral->GetNumberOfComponents() != 3)
  {
    this->Refuse(
      "the point array '" + this->SpectralObscuranceArrayName + "' must have three components");
    return;
  }
  vtkDataArray* saliency = nullptr;
  if (this->SaliencyOpacityMode != NoSaliency)
  {
    vtkImageData* saliencyImage = this->SaliencyImage ? this->SaliencyImage : this->ObscuranceImage;
    saliency = FindPointArray(saliencyImage, this->SaliencyArrayName);
    if (saliency)
    {
      int saliencyDims[3];
      saliencyImage->GetDimensions(saliencyDims);
      if (saliency->GetNumberOfComponents() != 1 || saliencyDims[0] != dims[0] ||
        saliencyDims[1] != dims[1] || saliencyDims[2] != dims[2])
      {
        this->Refuse("the saliency array '" + this->SaliencyArrayName +
          "' must have one component and the obscurance's dimensions");
        return;
      }
      internals->WarnedSaliency = false;
    }
    else if (!internals->WarnedSaliency)
    {
      vtkWarningMacro(<< "SaliencyOpacityMode is " << this->GetSaliencyOpacityModeAsString()
                      << " but there is no saliency array '" << this->SaliencyArrayName
                      << "': opacity is not changed");
      internals->WarnedSaliency = true;
    }
  }

  Features features;
  features.Spectral = spectral != nullptr;
  features.Saliency = saliency != nullptr;
  features.AmbientOnly = this->AmbientOnly;

  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!internals->Upload(window, obscurance, spectral, saliency, dims, this->InterpolationType))
  {
    this->Refuse("could not create the obscurance textures");
    return;
  }
  internals->RefusalReason.clear();

  if (!internals->Installed || internals->InstalledFeatures != features ||
    internals->InstalledProperty != this->Volume->GetShaderProperty())
  {
    this->Uninstall();
    internals->Install(this->Volume->GetShaderProperty(), features);
  }

  // Per-frame state: the mapper uploads custom uniforms on every draw, rebuild or not.
  int mode = this->Mode;
  if (mode == Spectral && !features.Spectral)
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
  if (features.Saliency)
  {
    uniforms->SetUniformi(SaliencyModeUniform, this->SaliencyOpacityMode);
    uniforms->SetUniformf(SaliencyThresholdUniform, static_cast<float>(this->SaliencyThreshold));
    uniforms->SetUniformf(SaliencyGainUniform, static_cast<float>(this->SaliencyGain));
  }

  // Bind the textures on units of their own for the whole render; the samplers get the
  // units through the custom uniforms.
  internals->FieldTexture->Activate();
  uniforms->SetUniformi(FieldTextureUniform, internals->FieldTexture->GetTextureUnit());
  if (features.Spectral)
  {
    internals->SpectralTexture->Activate();
    uniforms->SetUniformi(SpectralTextureUniform, internals->SpectralTexture->GetTextureUnit());
  }
  internals->TexturesActive = true;
  internals->Active = true;
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::OnRenderEnd(vtkObject*, unsigned long, void*)
{
  auto* internals = this->Internals;
  if (!internals->TexturesActive)
  {
    return;
  }
  for (vtkTextureObject* texture :
    { internals->FieldTexture.Get(), internals->SpectralTexture.Get() })
  {
    if (texture)
    {
      texture->Deactivate();
    }
  }
  internals->TexturesActive = false;
}

//------------------------------------------------------------------------------
void vtkObscuranceVolumeShading::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Volume: " << this->Volume << "\n";
  os << indent << "ObscuranceImage: " << this->ObscuranceImage << "\n";
  os << indent << "SaliencyImage: " << this->SaliencyImage << "\n";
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
