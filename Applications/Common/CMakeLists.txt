# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# What the programs share (the obscurance program, the viewer, the examples and the
# benchmarks), as vtk-dicom's DicomCli/ serves its programs: the project's one argument
# parser (CLI11, Debian libcli11-dev, header-only, kept out of the public header), the input
# flags and their reader, the built-in phantoms by name, the progress bar and the collector
# of VTK's messages.  A static library: the programs link it instead of compiling its
# sources each.
find_package(CLI11 CONFIG REQUIRED)
add_library(ObscuranceApplicationsCommon STATIC
  ObscuranceArgumentParser.cxx
  ObscuranceInputOptions.cxx
  ObscuranceInputOptionsRead.cxx
  ObscuranceMessageCollector.cxx
  ObscurancePhantomSource.cxx
  ObscuranceProgressBar.cxx)
target_include_directories(ObscuranceApplicationsCommon PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ObscuranceApplicationsCommon
  PUBLIC VTK::CommonCore
  PRIVATE CLI11::CLI11 Obscurance::Filters Obscurance::IOVolume VTK::CommonExecutionModel)
set_target_properties(ObscuranceApplicationsCommon PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON)
