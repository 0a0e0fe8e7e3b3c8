# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# VTK Obscurance: obscurance-based volume rendering as external VTK modules.
#
# Two ways in:
#  * standalone (the usual one): `cmake -S . -B build`; the modules are described by
#    Filters/obscurance-filters.module and Rendering/vtk.module;
#  * dropped into VTK's Remote/ tree: VTK's module scan finds the top-level vtk.module
#    (the Filters module) and Rendering/vtk.module, and adds this directory for the former.
cmake_minimum_required(VERSION 3.16)
if (POLICY CMP0110)
  cmake_policy(SET CMP0110 NEW) # test names such as "render: TestX"
endif ()

if (DEFINED _vtk_build_module AND _vtk_build_module STREQUAL "Obscurance::Filters")
  # Inside VTK's own module build: this directory stands for the Filters module.
  add_subdirectory(Filters)
  return ()
endif ()

# The version is written once, in pyproject.toml (the pip package's): every build reads it.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/pyproject.toml" _obscurance_version REGEX "^version = " LIMIT_COUNT 1)
string(REGEX REPLACE "^version = \"([0-9.]+)\".*" "\\1" _obscurance_version "${_obscurance_version}")
project(VTKObscurance VERSION ${_obscurance_version} LANGUAGES C CXX)

include(GNUInstallDirs)
include(CTest)
include(cmake/ObscuranceTesting.cmake)

set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
# Wrapping needs shared libraries (a static build gives a warning and no Python module).
set(BUILD_SHARED_LIBS ON)
# Installed libraries find each other without ldconfig, whatever the prefix given to
# `cmake --install --prefix` (the Python modules get their own $ORIGIN path from VTK).
set(CMAKE_INSTALL_RPATH "$ORIGIN")
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# VTK first: OpenVDB's FindTBB defines only TBB::tbb, which breaks a later VTK lookup.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonSystem
  FiltersCore ImagingCore ImagingGeneral ImagingSources
  IOCore IOImage IOXML
  RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2
  InteractionStyle InteractionWidgets RenderingFreeType TestingRendering
  Python WrappingPythonCore)
# vtk-dicom (Debian libvtk-dicom-dev): DICOM series, sorted and placed in patient coordinates.
find_package(DICOM 0.8 REQUIRED)
# Debian's package names a wrapping hierarchy file that it does not ship. No public header of
# ours uses a vtk-dicom type (it is a private dependency), so an empty hierarchy is enough
# for wrapping Obscurance::IOVolume.
get_property(_obscurance_dicom_hierarchy TARGET VTK::DICOM PROPERTY INTERFACE_vtk_module_hierarchy)
if (_obscurance_dicom_hierarchy AND NOT EXISTS "${_obscurance_dicom_hierarchy}")
  file(WRITE "${CMAKE_BINARY_DIR}/vtkDICOM-hierarchy-empty.txt" "")
  set_property(TARGET VTK::DICOM
    PROPERTY INTERFACE_vtk_module_hierarchy "${CMAKE_BINARY_DIR}/vtkDICOM-hierarchy-empty.txt")
endif ()
find_package(glm CONFIG REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# OpenVDB: on when found, linked privately.
list(APPEND CMAKE_MODULE_PATH "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB")
find_package(OpenVDB QUIET)
option(OBSCURANCE_USE_OPENVDB "Build the OpenVDB sparse-storage support" ${OpenVDB_FOUND})
if (OBSCURANCE_USE_OPENVDB AND NOT OpenVDB_FOUND)
  message(FATAL_ERROR "OBSCURANCE_USE_OPENVDB is ON but OpenVDB was not found")
endif ()

# The top-level vtk.module (for VTK's Remote/ tree) and the standalone description of the
# same module must not drift apart.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/vtk.module" _obscurance_remote_module)
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/Filters/obscurance-filters.module" _obscurance_module)
if (NOT _obscurance_remote_module STREQUAL _obscurance_module)
  message(FATAL_ERROR "vtk.module and Filters/obscurance-filters.module differ")
endif ()

# Obscurance::IO (OpenVDB files) only when OpenVDB is used.
set(obscurance_module_files
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters/obscurance-filters.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/Rendering/vtk.module")
list(APPEND obscurance_module_files "${CMAKE_CURRENT_SOURCE_DIR}/IO/Volume/vtk.module")
set(obscurance_requested_modules Obscurance::Filters Obscurance::Rendering Obscurance::IOVolume)
if (OBSCURANCE_USE_OPENVDB)
  list(APPEND obscurance_module_files "${CMAKE_CURRENT_SOURCE_DIR}/IO/vtk.module")
  list(APPEND obscurance_requested_modules Obscurance::IO)
endif ()

vtk_module_scan(
  MODULE_FILES ${obscurance_module_files}
  REQUEST_MODULES ${obscurance_requested_modules}
  PROVIDES_MODULES obscurance_modules
  ENABLE_TESTS OFF)

vtk_module_build(
  MODULES             ${obscurance_modules}
  INSTALL_EXPORT      VTKObscurance
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/vtkobscurance"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/VTKObscurance"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/vtkobscurance"
  HIERARCHY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/vtk/hierarchy/VTKObscurance"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "1"
  ENABLE_WRAPPING     ON
  TEST_DIRECTORY_NAME "NONE")

# Python: the package `vtkobscurance`, installed where /usr/bin/python3 looks.
set(OBSCURANCE_PYTHON_DESTINATION
  "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where the vtkobscurance Python package is installed, relative to the prefix")
if (CMAKE_INSTALL_LIBDIR MATCHES "/")
  # Debian's multiarch libdir: the Python path is plain lib/.
  set(OBSCURANCE_PYTHON_DESTINATION
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "" FORCE)
endif ()
vtk_module_wrap_python(
  MODULES             ${obscurance_modules}
  TARGET              VTKObscurance::Python
  INSTALL_EXPORT      VTKObscurancePython
  PYTHON_PACKAGE      "vtkobscurance"
  MODULE_DESTINATION  "${OBSCURANCE_PYTHON_DESTINATION}"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/VTKObscurance"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  BUILD_STATIC        OFF)
add_subdirectory(Wrapping/Python)

# A CMake package so that other projects can find_package(VTKObscurance).
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/VTKObscuranceConfig.cmake.in
  "${CMAKE_BINARY_DIR}/VTKObscuranceConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/VTKObscurance")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/VTKObscuranceConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES LICENSE DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/vtkobscurance")
install(FILES
  "${CMAKE_BINARY_DIR}/VTKObscuranceConfig.cmake"
  "${CMAKE_BINARY_DIR}/VTKObscuranceConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/VTKObscurance")

# Real volumes make benchmarks and some tests meaningful; those tests skip with a message
# without them.
set(OBSCURANCE_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data"
  CACHE PATH "Folder with the real test volumes (optional)")

add_subdirectory(Testing/Reference)
# The programs: what they share (Applications/Common) before them.
add_subdirectory(Applications/Common)
add_subdirectory(Applications/CommandLine)
add_subdirectory(Applications/Viewer)
add_subdirectory(Examples)
add_subdirectory(Benchmarks)
if (BUILD_TESTING)
  add_subdirectory(Testing)
  add_subdirectory(Testing/Docs)
endif ()
include(cmake/ObscuranceParaViewPlugin.cmake)
