# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Obscurance::IO: OpenVDB files <-> vtkImageData.  Built only with OBSCURANCE_USE_OPENVDB;
# OpenVDB stays a private dependency (no OpenVDB type in a public header).
set(classes
  vtkObscuranceVDBReader
  vtkObscuranceVDBWriter)

# FileChecks/: the checks that keep damaged files away from OpenVDB 10's reader, private to
# this module, and the versions they were written for (vtkObscuranceVDBFormatScope.h).
set(private_classes
  FileChecks/vtkObscuranceVDBFileChecksum
  FileChecks/vtkObscuranceVDBFileLayout
  FileChecks/vtkObscuranceVDBTreeLayout)

# vtkObscuranceSparseVDBExport.cxx: vtkSparseImageObscurance::WriteVDB's OpenVDB writer,
# registered with Obscurance::Filters when this library loads (Filters has no OpenVDB).
vtk_module_add_module(Obscurance::IO
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes}
  SOURCES vtkObscuranceSparseVDBExport.cxx
  PRIVATE_HEADERS FileChecks/vtkObscuranceVDBByteCursor.h FileChecks/vtkObscuranceVDBFormatScope.h)

vtk_module_set_properties(Obscurance::IO CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
# The shared names (Core/obscurance/Settings.h, header only).
vtk_module_include(Obscurance::IO PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Core")
vtk_module_link(Obscurance::IO PRIVATE OpenVDB::openvdb)
# The tree walk inflates zip chunks and validates blosc chunks before OpenVDB reads them
# (vtkObscuranceVDBTreeLayout); OpenVDB's own config finds both when it uses them.
find_package(ZLIB REQUIRED)
vtk_module_link(Obscurance::IO PRIVATE ZLIB::ZLIB)
if (TARGET Blosc::blosc)
  vtk_module_link(Obscurance::IO PRIVATE Blosc::blosc)
  vtk_module_definitions(Obscurance::IO PRIVATE OBSCURANCE_HAS_BLOSC)
endif ()
