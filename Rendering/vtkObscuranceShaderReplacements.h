// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkObscuranceShaderReplacements.h
 * @brief  Private: the shader replacements and custom uniforms of obscurance shading.
 *
 * Installs the GLSL of vtkObscuranceVolumeShadingFS.glsl on a vtkShaderProperty and takes
 * it off again.  Only the features of a scene enter the shader (no spectral code without
 * a spectral array, no saliency code with saliency off); the rest are uniforms.  Used by
 * vtkObscuranceVolumeShading, which ParaView's obscurance representation drives too.
 */
#ifndef vtkObscuranceShaderReplacements_h
#define vtkObscuranceShaderReplacements_h

#include "vtkWeakPointer.h" // for the installed property

#include <map>
#include <string>
#include <utility>
#include <vector>

class vtkShaderProperty;

namespace vtkObscuranceShading
{
/// Uniform names; they must match vtkObscuranceVolumeShadingFS.glsl.
extern const char* const FieldTextureUniform;
extern const char* const SpectralTextureUniform;
extern const char* const ModeUniform;
extern const char* const LowUniform;
extern const char* const HighUniform;
extern const char* const FieldScaleUniform; // volume to obscurance texture coordinates
extern const char* const FieldShiftUniform;
extern const char* const SaliencyModeUniform;
extern const char* const SaliencyThresholdUniform;
extern const char* const SaliencyGainUniform;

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

/// The replacements and uniforms installed on one shader property, and how to remove them.
class ShaderReplacements
{
public:
  ShaderReplacements();

  /// Adds the replacements and uniforms of `features` to `property` (removing any earlier ones).
  void Install(vtkShaderProperty* property, const Features& features);
  /// Removes everything Install added; the property is as before.
  void Uninstall();

  /// True when installed on `property` with `features`.
  bool IsInstalled(vtkShaderProperty* property, const Features& features) const;
  bool IsInstalled() const { return this->Installed; }
  vtkShaderProperty* GetProperty() const { return this->Property; }

private:
  /// Section `name` of the GLSL file, empty when there is none.
  const std::string& Section(const std::string& name) const;
  /// Section `name` with each "//OBSC::Feature" line replaced by that feature's section, or
  /// removed when the feature is off.
  std::string Fill(const std::string& name, const std::map<std::string, bool>& features) const;

  std::map<std::string, std::string> Sections;
  bool Installed = false;
  Features InstalledFeatures;
  vtkWeakPointer<vtkShaderProperty> Property;
  std::vector<std::pair<std::string, bool>> Replacements; // original text, replaceFirst
  std::vector<std::string> Uniforms;
};
} // namespace vtkObscuranceShading

#endif
// VTK-HeaderTest-Exclude: vtkObscuranceShaderReplacements.h
