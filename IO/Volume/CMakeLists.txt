# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Obscurance::IOVolume: vtkObscuranceVolumeReader, the one reader of the command-line
# program, the viewer and the examples (C++ and Python).  DICOM comes through vtk-dicom
# (VTK::DICOM, Debian libvtk-dicom-dev), a private dependency like the other readers.
vtk_module_add_module(Obscurance::IOVolume
  CLASSES vtkObscuranceVolumeReader
  PRIVATE_CLASSES vtkObscuranceDICOMSeries)
vtk_module_set_properties(Obscurance::IOVolume CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
