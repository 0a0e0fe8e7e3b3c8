# Examples: small standalone programs, each with --help.  Examples/Consumer/ is a separate
# project built against an installed tree by the install test (Testing/InstallTest.cmake).

# The demo that scripts/demo.sh runs.
add_executable(ObscuranceDemo Cxx/ObscuranceDemo.cxx)
target_link_libraries(ObscuranceDemo PRIVATE
  Obscurance::Filters Obscurance::Rendering
  VTK::CommonCore VTK::CommonDataModel VTK::ImagingCore VTK::IOImage
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
target_link_libraries(ObscuranceDemo PRIVATE VTK::IOXML VTK::ImagingCore)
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

# --- ObscuranceRenderingExample (Rendering/: vtkObscuranceVolumeShading) --------------------
# Plain vs obscurance-shaded GPU ray cast of a phantom or a .vti volume, written as PNGs.
add_executable(ObscuranceRenderingExample Cxx/ObscuranceRenderingExample.cxx)
target_link_libraries(ObscuranceRenderingExample PRIVATE
  Obscurance::Filters Obscurance::Rendering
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
    Obscurance::Filters
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML
    VTK::IOParallelXML VTK::ParallelCore VTK::ParallelMPI)
  set_target_properties(ObscuranceMPI PROPERTIES CXX_STANDARD 17)
endif ()
# --- end ObscuranceMPI ------------------------------------------------------------------------
