// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
//
//  vtkObscuranceVolumeShadingFS.glsl: the fragment-shader pieces that
//  vtkObscuranceVolumeShading installs in VTK 9.1's ray-cast shader
//  (raycasterfs.glsl) through vtkShaderProperty replacements.
//
//  The file is a set of named sections.  A line "//@@ Name" starts the section
//  Name, which runs to the next such line; trailing blank lines are dropped.
//  Sections called Match* are text of VTK 9.1's generated shader that is
//  searched for; the others are inserted.  Inside inserted sections, lines
//  "//OBSC::Feature" are placeholders that the C++ side fills with the
//  section of that feature, or with nothing when the feature is disabled, so
//  the code of a disabled feature never reaches the shader.
//
//  Names starting with obsc_ are uniforms (vtkShaderProperty custom uniforms,
//  uploaded on every frame by the mapper), g_obsc globals.
//
//=========================================================================

//@@ MatchFieldSamplerDeclaration
uniform int obsc_fieldTexture;
//@@ FieldSamplerDeclaration
uniform sampler3D obsc_fieldTexture;

//@@ MatchSpectralSamplerDeclaration
uniform int obsc_spectralTexture;
//@@ SpectralSamplerDeclaration
uniform sampler3D obsc_spectralTexture;

//@@ MatchLightingSignature
vec4 computeLighting(vec4 color, int component, float label)
//@@ RenamedLightingSignature
vec4 obsc_vtkComputeLighting(vec4 color, int component, float label)

//@@ MatchAmbientTerm
finalColor.xyz = in_ambient[component] *
//@@ AmbientTerm
finalColor.xyz = g_obscAmbient * in_ambient[component] *

//@@ MatchAmbientTerm94
finalColor.xyz = in_ambient[lightingComponent] *
//@@ AmbientTerm94
finalColor.xyz = g_obscAmbient * in_ambient[lightingComponent] *

//@@ MatchUnlitColor
finalColor = vec4(color.rgb, 0.0);
//@@ UnlitColor
finalColor = vec4(g_obscAmbient * color.rgb, 0.0);

//@@ MatchLightingTag
//VTK::ComputeLighting::Dec

//@@ Declarations
//-------------------------------------------------------------------------
// Obscurance shading (vtkObscuranceVolumeShading; Ruiz et al. 2008, 5.1).
//-------------------------------------------------------------------------
//OBSC::AmbientOnlyDeclarations

// Low/high (section 5.1): obscurances below low become 0 (black), above high
// 1 (unobscured); in between they keep their value.  low == high is a hard
// split.
float obscRemap(float o)
{
  return o < obsc_low ? 0.0 : (o > obsc_high ? 1.0 : o);
}

vec3 obscRemap(vec3 o)
{
  return vec3(obscRemap(o.r), obscRemap(o.g), obscRemap(o.b));
}

// VTK's own computeLighting (Blinn-Phong: ambient + kd N.L + ks (N.H)^n),
// renamed obsc_vtkComputeLighting, comes here; the one below wraps it.
//VTK::ComputeLighting::Dec

// It only runs for samples with a non-zero opacity, so empty space costs no
// obscurance fetch.
vec4 computeLighting(in vec4 color, in int component, in float label)
{
  // The volume is one block (checked on the CPU side).  The obscurance is on
  // the volume's grid (scale 1, shift 0) or on a coarser one that covers it (a
  // preview): the affine map takes the sample's texture coordinate to the
  // obscurance texture's, whose trilinear filtering does the upsampling.
  vec3 obscPos = g_dataPos * obsc_fieldScale + obsc_fieldShift;
  vec4 obscField = textureLod(obsc_fieldTexture, obscPos, 0.0);
  float obscurance = obscRemap(obscField.r);
  vec3 obscFactor = vec3(obscurance);
//OBSC::Spectral
//OBSC::AmbientOnlySetup
  vec4 lit = obsc_vtkComputeLighting(color, component, label);
  if (obsc_mode == 2)
  {
    // ObscuranceOnly (Fig. 5): the obscurance itself, grey and unlit.
    lit.rgb = vec3(obscurance);
  }
//OBSC::ModulateAll
//OBSC::SaliencyOpacity
  return lit;
}

//@@ Spectral
  if (obsc_mode == 1)
  {
    // Spectral: colour bleeding, one obscurance per colour channel.
    obscFactor = obscRemap(textureLod(obsc_spectralTexture, obscPos, 0.0).rgb);
  }

//@@ AmbientOnlyDeclarations
// Factor applied to VTK's ambient term only (AmbientOnly).
vec3 g_obscAmbient = vec3(1.0);

//@@ AmbientOnlySetup
  // AmbientOnly: the factor reaches VTK's ambient term (or the whole colour
  // when shading is off) through g_obscAmbient.
  g_obscAmbient = obscFactor;

//@@ ModulateAll
  else
  {
    // Modulate (eq. 5) and Spectral: the whole shaded colour times O.
    lit.rgb *= obscFactor;
  }

//@@ SaliencyOpacity
  // Saliency-driven opacity (section 5.2, Fig. 7): opacity x saliency, or
  // transparent below the threshold and opacity x gain above it.
  float obscSaliency = obscField.g;
  if (obsc_saliencyMode == 1)
  {
    lit.a *= obscSaliency;
  }
  else
  {
    lit.a = obscSaliency < obsc_saliencyThreshold ? 0.0 : min(1.0, lit.a * obsc_saliencyGain);
  }
