# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
vtk_module_add_module(Obscurance::ParaViewRepresentation
  CLASSES vtkObscuranceVolumeRepresentation)
vtk_module_set_properties(Obscurance::ParaViewRepresentation
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
