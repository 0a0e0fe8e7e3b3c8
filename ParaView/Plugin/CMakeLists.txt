# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# One plugin: the library's two modules (built here against ParaView's VTK), the
# representation module, and the server-manager XML that puts them in ParaView's menus.
set(repository "${CMAKE_CURRENT_SOURCE_DIR}/../..")
paraview_add_plugin(Obscurance
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES
    Obscurance::Filters
    Obscurance::Rendering
    Obscurance::ParaViewRepresentation
  MODULE_FILES
    "${repository}/Filters/obscurance-filters.module"
    "${repository}/Rendering/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/../Representation/vtk.module"
  SERVER_MANAGER_XML
    ObscuranceFilters.xml
    ObscuranceSources.xml
    ObscuranceRepresentation.xml
  PYTHON_MODULES
    obscurance_paraview.py
  XML_DOCUMENTATION OFF)
