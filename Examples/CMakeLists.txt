# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Examples: small standalone programs, each with --help, for a user to copy; those that read
# arguments link ObscuranceApplicationsCommon (Applications/Common: the project's one parser
# and the input flags).  Examples/Consumer/ is a separate project built against an installed
# tree by the install test (Testing/InstallTest.cmake).  The interactive viewer is in
# Applications/Viewer.

# The demo that scripts/demo.sh runs.
add_executable(ObscuranceDemo Cxx/ObscuranceDemo.cxx)
target_link_libraries(ObscuranceDemo PRIVATE
  Obscurance::Filters Obscurance::Rendering Obscurance::IOVolume
  VTK::CommonCore VTK::CommonDataModel VTK::ImagingCore VTK::IOImage
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
target_link_libraries(ObscuranceDemo PRIVATE VTK::IOXML VTK::ImagingCore
  ObscuranceApplicationsCommon) # ObscuranceArgumentParser, the project's one parser
target_compile_definitions(ObscuranceDemo PRIVATE "OBSCURANCE_DATA_DIR=\"${OBSCURANCE_DATA_DIR}\"")
# Without this the OpenGL overrides (vtkGPUVolumeRayCastMapper's included) are not registered.
vtk_module_autoinit(TARGETS ObscuranceDemo
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)

# Colour-coded saliency map (vtkImageSaliency, vtkViewpointSaliency), run by the tests at a
# small size; like every rendering test it needs the display that scripts/test.sh provides.
if (BUILD_TESTING)
  set(_saliency_example "${CMAKE_CURRENT_SOURCE_DIR}/Python/saliency_map.py")
  set(_saliency_pythonpath "PYTHONPATH=${CMAKE_BINARY_DIR}/${OBSCURANCE_PYTHON_DESTINATION}")
  add_test(NAME "example: saliency_map.py --help"
    COMMAND "${Python3_EXECUTABLE}" "${_saliency_example}" --help)
  add_test(NAME "example: saliency_map.py"
    COMMAND "${Python3_EXECUTABLE}" "${_saliency_example}" --size 48 --directions 12
      --viewpoints 12 --width 256 -o "${CMAKE_CURRENT_BINARY_DIR}/saliency_map.png")
  set_tests_properties("example: saliency_map.py --help" "example: saliency_map.py" PROPERTIES
    ENVIRONMENT "${_saliency_pythonpath}" TIMEOUT 120)
endif ()

# --- Python figure examples (Examples/Python/*.py) -------------------------------------------
# One script per figure of the paper; Testing/Python/TestFigureExamples.py runs each at a small
# size and checks what its PNGs show.
if (BUILD_TESTING)
  set(_figure_examples
    plain_vs_obscurance distance_functions fig5_dmax_directions fig1_low_high
    spectral_obscurance saliency_views)
  set(_figure_pythonpath "PYTHONPATH=${CMAKE_BINARY_DIR}/${OBSCURANCE_PYTHON_DESTINATION}")
  foreach (_example IN LISTS _figure_examples)
    obscurance_add_status_test(NAME "example: ${_example}.py --help" STATUS 0
      EXPECTED "usage: ${_example}.py"
      COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/${_example}.py" --help)
    set_tests_properties("example: ${_example}.py --help" PROPERTIES
      LABELS python ENVIRONMENT "${_figure_pythonpath}")
    add_test(NAME "example: ${_example}.py"
      COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Testing/Python/TestFigureExamples.py"
        --examples "${CMAKE_CURRENT_SOURCE_DIR}/Python"
        --output "${CMAKE_BINARY_DIR}/Testing/Temporary/figure-examples" ${_example})
    set_tests_properties("example: ${_example}.py" PROPERTIES
      LABELS "python;rendering" ENVIRONMENT "${_figure_pythonpath}" TIMEOUT 180)
  endforeach ()
  # Bad arguments are refused with a message and argparse's status 2, before any computation.
  obscurance_add_status_test(NAME "example: plain_vs_obscurance.py bad directions" STATUS 2
    EXPECTED "13 is not one of 12, 42, 162, 642, 2562"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/plain_vs_obscurance.py"
      --directions 13)
  obscurance_add_status_test(NAME "example: fig1_low_high.py bad setting" STATUS 2
    EXPECTED "need 0 <= LOW <= HIGH <= 1"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/fig1_low_high.py"
      --settings 0.8:0.2)
  obscurance_add_status_test(NAME "example: distance_functions.py missing input" STATUS 2
    EXPECTED "no such file"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/distance_functions.py"
      --input "${CMAKE_CURRENT_BINARY_DIR}/no-such-volume.vti")
  set_tests_properties("example: plain_vs_obscurance.py bad directions"
    "example: fig1_low_high.py bad setting" "example: distance_functions.py missing input"
    PROPERTIES LABELS python ENVIRONMENT "${_figure_pythonpath}")
endif ()

# --- ObscuranceRenderingExample (Rendering/: vtkObscuranceVolumeShading) --------------------
# Plain vs obscurance-shaded GPU ray cast of a phantom or a .vti volume, written as PNGs.
add_executable(ObscuranceRenderingExample Cxx/ObscuranceRenderingExample.cxx)
target_link_libraries(ObscuranceRenderingExample PRIVATE
  Obscurance::Filters Obscurance::Rendering Obscurance::IOVolume VTK::CommonExecutionModel
  ObscuranceApplicationsCommon # the project's one parser and the input flags
  VTK::CommonCore VTK::CommonDataModel VTK::ImagingCore VTK::IOImage VTK::IOXML
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
set_target_properties(ObscuranceRenderingExample PROPERTIES CXX_STANDARD 17)
vtk_module_autoinit(TARGETS ObscuranceRenderingExample
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
# --- end ObscuranceRenderingExample -----------------------------------------------------------

# --- ObscuranceMPI: a piece per MPI rank through VTK's distributed pipeline ----------------
# Optional: built when VTK has its MPI modules (Debian's does) and MPI is found.
find_package(MPI QUIET COMPONENTS C)
find_package(VTK QUIET COMPONENTS ParallelCore ParallelMPI IOParallelXML)
if (MPI_C_FOUND AND TARGET VTK::ParallelMPI AND TARGET VTK::IOParallelXML)
  set(_obscurance_mpi_default ON)
else ()
  set(_obscurance_mpi_default OFF)
endif ()
option(OBSCURANCE_BUILD_MPI "Build the MPI example ObscuranceMPI (and its mpirun test)"
  ${_obscurance_mpi_default})
if (OBSCURANCE_BUILD_MPI)
  if (NOT _obscurance_mpi_default)
    message(FATAL_ERROR "OBSCURANCE_BUILD_MPI is ON but MPI or VTK::ParallelMPI was not found")
  endif ()
  add_executable(ObscuranceMPI Cxx/ObscuranceMPI.cxx)
  target_link_libraries(ObscuranceMPI PRIVATE
    Obscurance::Filters Obscurance::IOVolume ObscuranceApplicationsCommon
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML
    VTK::IOParallelXML VTK::ParallelCore VTK::ParallelMPI)
  set_target_properties(ObscuranceMPI PROPERTIES CXX_STANDARD 17)
endif ()
# --- end ObscuranceMPI ------------------------------------------------------------------------

# --- ObscuranceApiTour: the snippets of docs/api-cxx.md, compiled and run --------------------
add_executable(ObscuranceApiTour Cxx/ObscuranceApiTour.cxx)
target_link_libraries(ObscuranceApiTour PRIVATE
  Obscurance::Filters Obscurance::Rendering
  ObscuranceApplicationsCommon # ObscuranceArgumentParser, the project's one parser
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS ObscuranceApiTour
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
if (BUILD_TESTING)
  obscurance_add_status_test(NAME "docs: api-cxx.md snippets run" STATUS 0
    EXPECTED "all checks passed" TIMEOUT 120 COMMAND ObscuranceApiTour)
  add_test(NAME "docs: api-cxx.md shows ObscuranceApiTour.cxx"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Testing/Python/TestDocSnippets.py"
      --cpp "${CMAKE_SOURCE_DIR}/docs/api-cxx.md"
      "${CMAKE_CURRENT_SOURCE_DIR}/Cxx/ObscuranceApiTour.cxx")
  add_test(NAME "docs: api-python.md snippets run"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Testing/Python/TestDocSnippets.py"
      --python "${CMAKE_SOURCE_DIR}/docs/api-python.md")
  set_tests_properties("docs: api-python.md snippets run" PROPERTIES
    LABELS "docs;python;rendering" TIMEOUT 120
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${OBSCURANCE_PYTHON_DESTINATION}")
  set_tests_properties("docs: api-cxx.md snippets run" PROPERTIES
    LABELS "docs;rendering")
  set_tests_properties("docs: api-cxx.md shows ObscuranceApiTour.cxx" PROPERTIES
    LABELS docs TIMEOUT 30)
endif ()
