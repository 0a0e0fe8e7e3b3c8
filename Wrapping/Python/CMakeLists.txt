# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# vtk_module_wrap_python writes no __init__.py; ours imports vtkmodules first (so VTK's own
# classes are registered) and re-exports our classes.
configure_file(vtkobscurance/__init__.py.in
  "${CMAKE_BINARY_DIR}/${OBSCURANCE_PYTHON_DESTINATION}/vtkobscurance/__init__.py" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/${OBSCURANCE_PYTHON_DESTINATION}/vtkobscurance/__init__.py"
  DESTINATION "${OBSCURANCE_PYTHON_DESTINATION}/vtkobscurance")
