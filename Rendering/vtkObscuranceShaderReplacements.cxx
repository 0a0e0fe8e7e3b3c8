// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkObscuranceShaderReplacements.h"

#include "vtkObscuranceVolumeShadingFS.h" // generated from vtkObscuranceVolumeShadingFS.glsl

#include "vtkShaderProperty.h"
#include "vtkUniforms.h"

#include <sstream>
#include <tuple>

namespace vtkObscuranceShading
{
const char* const FieldTextureUniform = "obsc_fieldTexture";
const char* const SpectralTextureUniform = "obsc_spectralTexture";
const char* const ModeUniform = "obsc_mode";
const char* const LowUniform = "obsc_low";
const char* const HighUniform = "obsc_high";
const char* const FieldScaleUniform = "obsc_fieldScale";
const char* const FieldShiftUniform = "obsc_fieldShift";
const char* const SaliencyModeUniform = "obsc_saliencyMode";
const char* const SaliencyThresholdUniform = "obsc_saliencyThreshold";
const char* const SaliencyGainUniform = "obsc_saliencyGain";

namespace
{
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
} // namespace

//------------------------------------------------------------------------------
ShaderReplacements::ShaderReplacements()
  : Sections(ParseSections(vtkObscuranceVolumeShadingFS))
{
}

//------------------------------------------------------------------------------
const std::string& ShaderReplacements::Section(const std::string& name) const
{
  static const std::string empty;
  auto it = this->Sections.find(name);
  return it == this->Sections.end() ? empty : it->second;
}

//------------------------------------------------------------------------------
std::string ShaderReplacements::Fill(
  const std::string& name, const std::map<std::string, bool>& features) const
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

//------------------------------------------------------------------------------
bool ShaderReplacements::IsInstalled(vtkShaderProperty* property, const Features& features) const
{
  return this->Installed && this->Property == property && this->InstalledFeatures == features;
}

//------------------------------------------------------------------------------
void ShaderReplacements::Install(vtkShaderProperty* property, const Features& features)
{
  this->Uninstall();

  // Replacements of VTK's computeLighting and of the custom-uniform declarations.  Pre
  // replacements (replaceFirst) act on the template, post ones on the generated shader.
  std::vector<std::tuple<std::string, bool, std::string, bool>> replacements;
  const std::map<std::string, bool> placeholders = { { "Spectral", features.Spectral },
    { "SaliencyOpacity", features.Saliency }, { "AmbientOnlyDeclarations", features.AmbientOnly },
    { "AmbientOnlySetup", features.AmbientOnly }, { "ModulateAll", !features.AmbientOnly } };
  replacements.emplace_back(
    this->Section("MatchLightingTag"), true, this->Fill("Declarations", placeholders), false);
  replacements.emplace_back(this->Section("MatchLightingSignature"), false,
    this->Section("RenamedLightingSignature"), false);
  // Custom uniforms are declared as ints; a sampler is an int uniform in the API but must be
  // declared sampler3D in GLSL.
  replacements.emplace_back(this->Section("MatchFieldSamplerDeclaration"), false,
    this->Section("FieldSamplerDeclaration"), false);
  if (features.Spectral)
  {
    replacements.emplace_back(this->Section("MatchSpectralSamplerDeclaration"), false,
      this->Section("SpectralSamplerDeclaration"), false);
  }
  if (features.AmbientOnly)
  {
    // VTK renamed in_ambient[component] to in_ambient[lightingComponent] (master 2023-10-10,
    // released in 9.4): both are installed, and only the one this VTK generates matches.
    replacements.emplace_back(
      this->Section("MatchAmbientTerm"), false, this->Section("AmbientTerm"), true);
    replacements.emplace_back(
      this->Section("MatchAmbientTerm94"), false, this->Section("AmbientTerm94"), true);
    replacements.emplace_back(
      this->Section("MatchUnlitColor"), false, this->Section("UnlitColor"), true);
  }
  for (const auto& r : replacements)
  {
    property->AddFragmentShaderReplacement(
      std::get<0>(r), std::get<1>(r), std::get<2>(r), std::get<3>(r));
    this->Replacements.emplace_back(std::get<0>(r), std::get<1>(r));
  }

  vtkUniforms* uniforms = property->GetFragmentCustomUniforms();
  auto addInt = [&](const char* name)
  {
    uniforms->SetUniformi(name, 0);
    this->Uniforms.emplace_back(name);
  };
  auto addFloat = [&](const char* name)
  {
    uniforms->SetUniformf(name, 0.f);
    this->Uniforms.emplace_back(name);
  };
  auto addVector = [&](const char* name, float value)
  {
    const float v[3] = { value, value, value };
    uniforms->SetUniform3f(name, v);
    this->Uniforms.emplace_back(name);
  };
  addInt(FieldTextureUniform);
  addVector(FieldScaleUniform, 1.f);
  addVector(FieldShiftUniform, 0.f);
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

  this->Property = property;
  this->InstalledFeatures = features;
  this->Installed = true;
}

//------------------------------------------------------------------------------
void ShaderReplacements::Uninstall()
{
  if (!this->Installed)
  {
    return;
  }
  if (vtkShaderProperty* property = this->Property)
  {
    for (const auto& replacement : this->Replacements)
    {
      property->ClearFragmentShaderReplacement(replacement.first, replacement.second);
    }
    for (const auto& uniform : this->Uniforms)
    {
      property->GetFragmentCustomUniforms()->RemoveUniform(uniform.c_str());
    }
  }
  this->Replacements.clear();
  this->Uniforms.clear();
  this->Property = nullptr;
  this->Installed = false;
}
} // namespace vtkObscuranceShading
