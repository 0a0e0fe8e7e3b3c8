# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# The pip package (pyproject.toml at the repository root, scikit-build-core): the core and
# its nanobind bindings, vtkobscurance._core, with the Python package around them.  No VTK
# is needed to build it: the package's VTK side is Python, on the user's pip `vtk`.
cmake_minimum_required(VERSION 3.16...3.28)
project(vtkobscurance_pip LANGUAGES CXX)

if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(nanobind CONFIG REQUIRED)

add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/../Core" "${CMAKE_CURRENT_BINARY_DIR}/Core")

nanobind_add_module(_core NB_STATIC
  src/CoreModule.cxx src/Conversions.cxx src/BindPhantoms.cxx src/BindSaliency.cxx)
target_link_libraries(_core PRIVATE ObscuranceCore)
set_target_properties(_core PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)

install(TARGETS _core LIBRARY DESTINATION vtkobscurance)
# The shading's GLSL: the one copy in the repository, as package data.
install(FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Rendering/vtkObscuranceVolumeShadingFS.glsl"
  DESTINATION vtkobscurance)
