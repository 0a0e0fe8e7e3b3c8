# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Brute-force references written from the definitions (obscurance, saliency, viewpoint
# saliency), shared by the unit tests and the benchmarks.
add_library(ObscuranceReference STATIC ObscuranceReference.cxx SaliencyReference.cxx)
target_include_directories(ObscuranceReference PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ObscuranceReference PUBLIC
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore)
set_target_properties(ObscuranceReference PROPERTIES CXX_STANDARD 17 POSITION_INDEPENDENT_CODE ON)
