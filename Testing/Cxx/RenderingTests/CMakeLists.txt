# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Obscurance-shading rendering tests (vtkObscuranceVolumeShading), VTK style: functions
# `int Test<Name>(int argc, char* argv[])` in one driver executable.  Tests with a baseline
# compare the window with Testing/Data/Baseline/<Name>.png (-V) through
# vtkRegressionTestImage and write the image and a difference image into the -T folder;
# the others check pixel buffers numerically.  They need an X display: run ctest under
# xvfb-run -a -s "-screen 0 1280x1024x24 -noreset".  Small volumes (<= 96^3) and windows.
if (POLICY CMP0110)
  cmake_policy(SET CMP0110 NEW) # test names like "render: TestX"
endif ()
set(obscurance_shading_image_tests
  TestObscuranceShadingCube
  TestObscuranceShadingLowHigh
  TestObscuranceShadingObscuranceOnly
  TestObscuranceShadingSaliency
  TestObscuranceShadingCropClip)
set(obscurance_shading_numeric_tests
  TestObscuranceShadingFrames
  TestObscuranceShadingIdentity
  TestObscuranceShadingCorner
  TestObscuranceShadingRefusal
  TestObscuranceShadingLowEqualsHigh
  TestObscuranceShadingConnection
  TestObscuranceShadingFactors
  TestObscuranceShadingSaliencyOpacity
  TestObscuranceShadingCoarse)
set(obscurance_shading_tests
  ${obscurance_shading_image_tests} ${obscurance_shading_numeric_tests})

set(obscurance_shading_test_output "${CMAKE_BINARY_DIR}/Testing/Temporary")
set(_vtk_build_TEST_OUTPUT_DIRECTORY "${obscurance_shading_test_output}")
include("${VTK_DIR}/vtkTestingRenderingDriver.cmake")
create_test_sourcelist(obscurance_shading_test_sources ObscuranceShadingTests.cxx
  ${obscurance_shading_tests}
  EXTRA_INCLUDE vtkTestingObjectFactory.h)
list(TRANSFORM obscurance_shading_tests APPEND ".cxx" OUTPUT_VARIABLE obscurance_shading_files)
add_executable(ObscuranceShadingTests
  "${CMAKE_CURRENT_BINARY_DIR}/ObscuranceShadingTests.cxx" ${obscurance_shading_files})
target_link_libraries(ObscuranceShadingTests PRIVATE
  Obscurance::Filters Obscurance::Rendering
  VTK::CommonCore VTK::CommonDataModel VTK::ImagingCore VTK::ImagingGeneral
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2
  VTK::InteractionStyle VTK::TestingRendering)
set_target_properties(ObscuranceShadingTests PROPERTIES CXX_STANDARD 17)
vtk_module_autoinit(TARGETS ObscuranceShadingTests
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)

foreach (name IN LISTS obscurance_shading_tests)
  set(_baseline)
  if (name IN_LIST obscurance_shading_image_tests)
    set(_baseline -V "${CMAKE_CURRENT_SOURCE_DIR}/../../Data/Baseline/${name}.png")
  endif ()
  add_test(NAME "render: ${name}"
    COMMAND ObscuranceShadingTests ${name} -T "${obscurance_shading_test_output}" ${_baseline})
  set_tests_properties("render: ${name}" PROPERTIES
    LABELS "rendering;obscurance-shading"
    TIMEOUT 300
    # As VTK's own tests: error messages and leaks fail a test; 125 skips it.
    FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;ERR\\|;instance(s)? still around"
    SKIP_RETURN_CODE 125)
endforeach ()

# The class is wrapped: it imports from the build tree with the system Python.
add_test(NAME "python: vtkObscuranceVolumeShading"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestObscuranceShadingPython.py")
set_tests_properties("python: vtkObscuranceVolumeShading" PROPERTIES
  LABELS "python;obscurance-shading"
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${OBSCURANCE_PYTHON_DESTINATION}")

# The rendering example: --help, and a small run that writes its PNGs into the -T folder.
add_test(NAME "example: ObscuranceRenderingExample --help"
  COMMAND ObscuranceRenderingExample --help)
add_test(NAME "example: ObscuranceRenderingExample"
  COMMAND ObscuranceRenderingExample --size 48 --width 128 --directions 12 --mode spectral
    --output "${obscurance_shading_test_output}/ObscuranceRenderingExample")
set_tests_properties("example: ObscuranceRenderingExample --help"
  "example: ObscuranceRenderingExample" PROPERTIES
  LABELS "example;obscurance-shading"
  TIMEOUT 120
  FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;ERR\\|")
