# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Obscurance::Rendering: obscurance shading for vtkGPUVolumeRayCastMapper through
# vtkShaderProperty replacements (no forked mapper).
set(classes
  vtkObscuranceTransferFunctionPresets
  vtkObscuranceTransferFunctionReader
  vtkObscuranceVolumeShading)

# The steps of a shaded frame, driven by vtkObscuranceVolumeShading (and through it by
# ParaView's obscurance representation): check the inputs, upload the textures, install the
# replacements.
set(private_classes
  vtkObscuranceShaderReplacements
  vtkObscuranceShadingInputs
  vtkObscuranceShadingTextures)

# The GLSL lives in .glsl files and is embedded at build time as C strings: shader code is
# never written inside C++ string literals and never appears in a public header.
set(shader_files
  vtkObscuranceVolumeShadingFS.glsl)

set(shader_sources)
set(shader_headers)
foreach (shader_file IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${shader_file}"
    HEADER_OUTPUT shader_header
    SOURCE_OUTPUT shader_source)
  list(APPEND shader_sources "${shader_source}")
  list(APPEND shader_headers "${shader_header}")
endforeach ()

vtk_module_add_module(Obscurance::Rendering
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes}
  SOURCES ${shader_sources}
  PRIVATE_HEADERS ${shader_headers})

# Our sources use C++17; VTK's public headers stay C++11-clean.
vtk_module_set_properties(Obscurance::Rendering CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
