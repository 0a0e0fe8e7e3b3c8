# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Obscurance::Filters: everything that computes (no OpenGL, usable on batch and MPI nodes).
set(classes
  vtkImageConcentricSpheresSource
  vtkImageCubePhantomSource
  vtkImageObscurance
  vtkImageObscurancePreview
  vtkImageSaliency
  vtkImageSaliencyOpacity
  vtkImageVesselTreeSource
  vtkSparseImageObscurance
  vtkViewpointSaliency)

set(private_classes
  vtkSparseObscuranceVDB)

# The filters' shared pieces (private, included by the filters' sources).  The dense
# obscurance is the core's (Core/, no VTK: vtkObscuranceCoreAdapters.h hands it the input);
# vtkSparseImageObscurance reuses the core kernel's line sweep and tables (Core/Kernel/).
set(private_headers
  vtkObscuranceCoreAdapters.h
  vtkObscuranceParameters.h
  vtkObscurancePassPointData.h
  vtkObscurancePieceRequest.h
  vtkPhantomSourceHelpers.h
  vtkSaliencyInputs.h
  vtkSparseObscuranceInternals.h
  vtkSparseObscuranceSweep.h)

# Installed with the public headers, not wrapped: the parameter and input declarations that
# two filters each share (macros; the wrappers see them expanded in the filters' headers).
set(nowrap_headers
  vtkObscuranceParameterMacros.h
  vtkSaliencyInputMacros.h)

vtk_module_add_module(Obscurance::Filters
  CLASSES ${classes}
  NOWRAP_HEADERS ${nowrap_headers}
  PRIVATE_CLASSES ${private_classes}
  PRIVATE_HEADERS ${private_headers})

# Our sources use C++17; VTK's public headers stay C++11-clean.
vtk_module_set_properties(Obscurance::Filters CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
# Nothing beyond VTK and the core: vtkSparseImageObscurance::WriteVDB's OpenVDB
# side is in Obscurance::IO, which registers it when loaded (vtkSparseObscuranceVDB.h).

# The core, built with every build of this module (the library, the ParaView plugin, VTK's
# Remote/ tree), linked in statically: nothing more to install.
if (NOT TARGET ObscuranceCore)
  add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/../Core" "${CMAKE_CURRENT_BINARY_DIR}/Core")
endif ()
vtk_module_link(Obscurance::Filters PRIVATE ObscuranceCore)
vtk_module_include(Obscurance::Filters PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Core/Kernel")
