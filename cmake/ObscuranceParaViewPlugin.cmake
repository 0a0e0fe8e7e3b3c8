# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# The ParaView 5.11 plugin (ParaView/): built as a project of its own against ParaView's VTK
# 9.2, from the same module sources, and tested with pvbatch.  Binaries of the two VTKs never
# meet in one process: the plugin's build tree is separate, and its tests run pvbatch only.
#
# ParaView comes from a private prefix that scripts/setup.sh makes with
# scripts/paraview-prefix.sh (Debian's python3-paraview conflicts with VTK 9.1's packages).
# Without it the plugin's tests are registered as skipped, with the reason.
set(OBSCURANCE_PARAVIEW_PREFIX "${CMAKE_BINARY_DIR}/paraview-prefix"
  CACHE PATH "Private ParaView 5.11 prefix made by scripts/paraview-prefix.sh")
set(_paraview_dir
  "${OBSCURANCE_PARAVIEW_PREFIX}/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11")
set(_paraview_python "${OBSCURANCE_PARAVIEW_PREFIX}/python3-paraview/usr/lib/python3/dist-packages")
find_program(OBSCURANCE_PVBATCH pvbatch)

set(_paraview_missing "")
if (NOT EXISTS "${OBSCURANCE_PARAVIEW_PREFIX}/.complete")
  set(_paraview_missing "no ParaView prefix at ${OBSCURANCE_PARAVIEW_PREFIX} (scripts/setup.sh makes it when Debian's paraview-dev is installable)")
elseif (NOT OBSCURANCE_PVBATCH)
  set(_paraview_missing "pvbatch not found (Debian package paraview)")
endif ()
option(OBSCURANCE_PARAVIEW_PLUGIN "Build and test the ParaView 5.11 plugin" ON)
if (NOT OBSCURANCE_PARAVIEW_PLUGIN)
  set(_paraview_missing "OBSCURANCE_PARAVIEW_PLUGIN is OFF")
endif ()

if (_paraview_missing)
  message(STATUS "ParaView plugin not built: ${_paraview_missing}")
  if (BUILD_TESTING)
    add_test(NAME "paraview: plugin"
      COMMAND "${CMAKE_COMMAND}" -E env "REASON=${_paraview_missing}"
        /bin/sh -c "echo \"skipped: \$REASON\"; exit 125")
    set_tests_properties("paraview: plugin" PROPERTIES LABELS paraview SKIP_RETURN_CODE 125)
  endif ()
  return ()
endif ()

include(ExternalProject)
set(OBSCURANCE_PARAVIEW_BUILD_DIR "${CMAKE_BINARY_DIR}/paraview")
ExternalProject_Add(ObscuranceParaViewPlugin
  SOURCE_DIR "${CMAKE_SOURCE_DIR}/ParaView"
  BINARY_DIR "${OBSCURANCE_PARAVIEW_BUILD_DIR}"
  CMAKE_ARGS
    "-DParaView_DIR=${_paraview_dir}"
    "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}"
    "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}"
    "-DPython3_EXECUTABLE=${Python3_EXECUTABLE}"
  BUILD_COMMAND "${CMAKE_COMMAND}" --build "${OBSCURANCE_PARAVIEW_BUILD_DIR}" -j2
  INSTALL_COMMAND ""
  # The plugin's own build decides what is out of date (the module sources are shared).
  BUILD_ALWAYS ON
  USES_TERMINAL_BUILD ON)

if (NOT BUILD_TESTING)
  return ()
endif ()
set(_plugin "${OBSCURANCE_PARAVIEW_BUILD_DIR}/lib/paraview-5.11/plugins/Obscurance/Obscurance.so")
set(_references "${CMAKE_BINARY_DIR}/Testing/Temporary/paraview-references")
set(_screenshots "${CMAKE_BINARY_DIR}/Testing/Temporary/paraview")
# The library's results outside ParaView (VTK 9.1 build, Debian's python3).
add_test(NAME "paraview: references from the VTK 9.1 library"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/ParaView/Testing/make_references.py"
    "${_references}")
set_tests_properties("paraview: references from the VTK 9.1 library" PROPERTIES
  LABELS paraview TIMEOUT 120 FIXTURES_SETUP paraview_references
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${OBSCURANCE_PYTHON_DESTINATION}")
foreach (_group IN ITEMS Filters Errors Rendering)
  add_test(NAME "paraview: ${_group}"
    COMMAND "${OBSCURANCE_PVBATCH}" --force-offscreen-rendering
      "${CMAKE_SOURCE_DIR}/ParaView/Testing/TestObscurancePlugin.py"
      --plugin "${_plugin}" --references "${_references}" --output "${_screenshots}"
      -k "${_group}.")
  set_tests_properties("paraview: ${_group}" PROPERTIES
    LABELS "paraview;rendering" TIMEOUT 300 FIXTURES_REQUIRED paraview_references
    ENVIRONMENT "PYTHONPATH=${_paraview_python}")
endforeach ()
# The example script of Examples/ParaView, in batch.
add_test(NAME "paraview: example obscurance_volume.py"
  COMMAND "${OBSCURANCE_PVBATCH}" --force-offscreen-rendering
    "${CMAKE_SOURCE_DIR}/Examples/ParaView/obscurance_volume.py"
    --plugin "${_plugin}" --size 48 --directions 12 --spectral --best-view
    --output "${_screenshots}/example.png")
set_tests_properties("paraview: example obscurance_volume.py" PROPERTIES
  LABELS "paraview;rendering" TIMEOUT 300 ENVIRONMENT "PYTHONPATH=${_paraview_python}")
# A count the filter does not list is refused with the filter's own list.
obscurance_add_status_test(NAME "paraview: example obscurance_volume.py bad directions"
  STATUS 1 EXPECTED "--directions must be one of 12, 42, 162, 642, 2562, not 13" TIMEOUT 120
  COMMAND "${OBSCURANCE_PVBATCH}" --force-offscreen-rendering
    "${CMAKE_SOURCE_DIR}/Examples/ParaView/obscurance_volume.py"
    --plugin "${_plugin}" --size 16 --directions 13 --output "${_screenshots}/refused.png")
set_tests_properties("paraview: example obscurance_volume.py bad directions" PROPERTIES
  LABELS paraview ENVIRONMENT "PYTHONPATH=${_paraview_python}")
# pvbatch under MPI (ParaView/Testing/TestObscuranceParallel.py): 2 ranks against a serial
# run, the written .pvti and the rendering.  A real CT when the data folder is there, else
# the plugin's Vessel Tree Phantom: the test runs either way.
if (NOT MPIEXEC_EXECUTABLE)
  find_program(MPIEXEC_EXECUTABLE NAMES mpiexec mpirun)
endif ()
if (MPIEXEC_EXECUTABLE)
  if (NOT MPIEXEC_NUMPROC_FLAG)
    set(MPIEXEC_NUMPROC_FLAG "-n")
  endif ()
  set(_parallel_input "")
  if (EXISTS "${OBSCURANCE_DATA_DIR}/lidc2_ct_chest.vti")
    set(_parallel_input --input "${OBSCURANCE_DATA_DIR}/lidc2_ct_chest.vti")
  endif ()
  add_test(NAME "paraview: in parallel (mpirun -np 2 pvbatch)"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/ParaView/Testing/TestObscuranceParallel.py"
      --pvbatch "${OBSCURANCE_PVBATCH}" --mpiexec "${MPIEXEC_EXECUTABLE}"
      "--numproc-flag=${MPIEXEC_NUMPROC_FLAG}" --ranks 2
      --plugin "${_plugin}" --output "${_screenshots}/parallel" --max-distance 16
      ${_parallel_input})
  set_tests_properties("paraview: in parallel (mpirun -np 2 pvbatch)" PROPERTIES
    LABELS "paraview;rendering;mpi" TIMEOUT 300
    # Open MPI refuses root without these; oversubscribing lets 2 ranks share 1 core.
    ENVIRONMENT "PYTHONPATH=${_paraview_python};OMPI_ALLOW_RUN_AS_ROOT=1;\
OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
else ()
  obscurance_add_skipped_test(NAME "paraview: in parallel (mpirun -np 2 pvbatch)"
    REASON "no mpiexec or mpirun found (Debian package openmpi-bin)" LABELS "paraview;mpi")
endif ()
