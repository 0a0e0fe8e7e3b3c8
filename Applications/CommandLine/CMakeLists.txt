# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# obscurance: the command-line renderer (read a volume, compute obscurance, spectral
# obscurance and saliency, write .vti, render PNGs).  The option parser, one file per group
# of options, is a library of its own so that the unit tests (and fuzzers) can call it
# without the program; the parser underneath and the input flags are the programs' common
# ones (Applications/Common).
add_library(ObscuranceCommandLineOptions STATIC
  ObscuranceCommandLineOptions.cxx
  ObscuranceCommandLineInputOptions.cxx
  ObscuranceCommandLineComputeOptions.cxx
  ObscuranceCommandLineRenderOptions.cxx
  ObscuranceCommandLineOutputOptions.cxx
  ObscuranceCommandLineHelp.cxx)
# The settings (valid counts, defaults, names) are the core's (Core/obscurance/).
target_link_libraries(ObscuranceCommandLineOptions PUBLIC ObscuranceApplicationsCommon
  ObscuranceCore)
target_include_directories(ObscuranceCommandLineOptions PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
set_target_properties(ObscuranceCommandLineOptions PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON)

# The run, one file per step (ObscuranceCommand.h), and main.cxx.
add_executable(obscurance main.cxx
  ObscuranceCommandLineRun.cxx
  ObscuranceCommandLineRead.cxx
  ObscuranceCommandLineTransferFunction.cxx
  ObscuranceCommandLineCompute.cxx
  ObscuranceCommandLineWrite.cxx
  ObscuranceCommandLineRender.cxx)
target_link_libraries(obscurance PRIVATE
  ObscuranceCommandLineOptions
  Obscurance::Filters Obscurance::Rendering Obscurance::IOVolume
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::ImagingCore
  VTK::IOImage VTK::IOXML
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
target_compile_definitions(obscurance PRIVATE "OBSCURANCE_VERSION=\"${PROJECT_VERSION}\"")
set_target_properties(obscurance PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
if (TARGET Obscurance::IO)
  # .vdb output through vtkObscuranceVDBWriter (input: vtkObscuranceVolumeReader).
  target_link_libraries(obscurance PRIVATE Obscurance::IO)
  target_compile_definitions(obscurance PRIVATE OBSCURANCE_CLI_HAS_VDB)
endif ()
# Without this the OpenGL overrides (vtkGPUVolumeRayCastMapper's included) are not registered.
vtk_module_autoinit(TARGETS obscurance
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
install(TARGETS obscurance RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
# Installed next to the libraries' folder: find them from bin/.
set_target_properties(obscurance PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
