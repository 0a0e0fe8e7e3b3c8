# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# ObscuranceCore: the computation, in C++17 with no VTK (and no other dependency), so that
# the VTK modules, the ParaView plugin and the pip package (pyproject.toml) build the same
# kernel.  Public headers in obscurance/, the kernel's private headers in Kernel/.
# Added by Filters/CMakeLists.txt (so that every build of the Filters module has it) and by
# the pip package's Python/CMakeLists.txt.
set(obscurance_core_sources
  Directions.cxx
  Obscurance.cxx
  Parallel.cxx
  PiecewiseFunction.cxx
  Phantoms.cxx
  Preview.cxx
  Saliency.cxx
  ViewpointSaliency.cxx)

add_library(ObscuranceCore STATIC ${obscurance_core_sources})
add_library(Obscurance::Core ALIAS ObscuranceCore)
# Linked into shared libraries and Python extensions.
set_target_properties(ObscuranceCore PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_STANDARD 17
  CXX_STANDARD_REQUIRED ON
  CXX_EXTENSIONS ON) # gnu++17, as the VTK modules compile (the same code as before the core)
target_include_directories(ObscuranceCore
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Kernel")
find_package(Threads REQUIRED)
target_link_libraries(ObscuranceCore PUBLIC Threads::Threads)
# The saliency kernel vectorises its square roots only when sqrt need not set errno (we
# never read errno).
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(Saliency.cxx PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
endif ()
