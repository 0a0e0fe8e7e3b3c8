# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# The ParaView 5.11 plugin: the obscurance filters, sources and an "Obscurance Volume"
# representation, built from the same module sources as the VTK 9.1 library but against
# ParaView's own VTK (9.2).  A project of its own: binaries of one VTK must never be loaded
# into the other (both export the same un-namespaced symbols).
#
#   cmake -S ParaView -B build/paraview -DParaView_DIR=<prefix>/lib/<arch>/cmake/paraview-5.11
#
# scripts/setup.sh makes the prefix (Debian's paraview-dev plus python3-paraview unpacked
# beside VTK 9.1, see scripts/paraview-prefix.sh) and builds this from the main build.
cmake_minimum_required(VERSION 3.16)
# The version is written once, in pyproject.toml (the pip package's): every build reads it.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/../pyproject.toml" _obscurance_version REGEX "^version = " LIMIT_COUNT 1)
string(REGEX REPLACE "^version = \"([0-9.]+)\".*" "\\1" _obscurance_version "${_obscurance_version}")
project(ObscuranceParaViewPlugin VERSION ${_obscurance_version} LANGUAGES C CXX)

include(GNUInstallDirs)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(BUILD_SHARED_LIBS ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# Only the components the plugin needs: the full set would want Qt's development packages.
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager RemotingViews)

# The library's modules know nothing of OpenVDB here (the plugin reads images through
# ParaView's own readers).
set(OBSCURANCE_USE_OPENVDB OFF)

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  plugins
  ENABLE_BY_DEFAULT ON)

paraview_plugin_build(
  PLUGINS                   ${plugins}
  RUNTIME_DESTINATION       "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION       "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY      "paraview-5.11/plugins"
  DISABLE_XML_DOCUMENTATION ON)
