# Tests: Catch2 unit tests (numerics against brute-force references), VTK regression-image
# tests (rendered under Xvfb), Python tests, and an install/consumer test.
find_package(Catch2 2 REQUIRED)
include(Catch)

set(unit_tests
  Cxx/TestObscuranceDirections.cxx
  Cxx/TestImageObscurance.cxx
  Cxx/TestPhantomSources.cxx
  Cxx/TestImageSaliency.cxx
  Cxx/TestViewpointSaliency.cxx
  Cxx/TestImageSaliencyOpacity.cxx
  Cxx/TestTransferFunctionPresets.cxx
  Cxx/TestTransferFunctionReader.cxx)
if (OBSCURANCE_USE_OPENVDB)
  list(APPEND unit_tests Cxx/TestObscuranceVDBIO.cxx)
endif ()
add_executable(ObscuranceUnitTests Cxx/UnitTestMain.cxx ${unit_tests})
target_link_libraries(ObscuranceUnitTests PRIVATE
  Obscurance::Filters Obscurance::Rendering ObscuranceReference Catch2::Catch2
  VTK::CommonCore VTK::CommonDataModel VTK::ImagingCore VTK::IOXML)
target_compile_definitions(ObscuranceUnitTests PRIVATE
  "OBSCURANCE_DATA_DIR=\"${OBSCURANCE_DATA_DIR}\"")
set_target_properties(ObscuranceUnitTests PROPERTIES CXX_STANDARD 17)
if (OBSCURANCE_USE_OPENVDB)
  # The VDB tests also write foreign files and inspect files with OpenVDB itself.
  target_link_libraries(ObscuranceUnitTests PRIVATE Obscurance::IO OpenVDB::openvdb)
endif ()
catch_discover_tests(ObscuranceUnitTests TEST_PREFIX "unit: ")

# Numerical stability on extreme cases and the index/allocation limits (docs/robustness.md).
add_executable(ObscuranceStabilityTests Cxx/UnitTestMain.cxx
  Cxx/TestStabilityObscurance.cxx Cxx/TestStabilitySaliency.cxx Cxx/TestStabilityLimits.cxx)
target_link_libraries(ObscuranceStabilityTests PRIVATE
  Obscurance::Filters ObscuranceReference Catch2::Catch2
  VTK::CommonCore VTK::CommonDataModel VTK::ImagingCore)
set_target_properties(ObscuranceStabilityTests PROPERTIES CXX_STANDARD 17)
catch_discover_tests(ObscuranceStabilityTests TEST_PREFIX "stability: "
  PROPERTIES LABELS stability)

# Fuzz targets: regression inputs through a plain driver, short libFuzzer runs with clang.
add_subdirectory(Fuzz)

# --- VTK regression-image tests -------------------------------------------------------------
# `int Test<Name>(int argc, char* argv[])` functions in one driver executable, as in VTK: the
# test renders, then vtkRegressionTestImage compares the window with the baseline given by -V
# (Data/Baseline/<Name>.png, or <Name>_1.png ... for alternatives) and writes the image and
# a difference image into the -T folder.  They need an X display: scripts/test.sh runs ctest
# under Xvfb.  Keep them small (llvmpipe): volumes of 128^3 or less, 256x256 windows.
set(rendering_tests
  TestPlainVolumeRendering)
set(rendering_test_output "${CMAKE_BINARY_DIR}/Testing/Temporary")
set(_vtk_build_TEST_OUTPUT_DIRECTORY "${rendering_test_output}")
include("${VTK_DIR}/vtkTestingRenderingDriver.cmake")
# Without a display VTK aborts with "bad X server connection"; say what to do instead.
string(PREPEND CMAKE_TESTDRIVER_BEFORE_TESTMAIN "
    if (!getenv(\"DISPLAY\") || !*getenv(\"DISPLAY\"))
    {
      printf(\"ERROR: no X display (DISPLAY is unset); run the tests with scripts/test.sh \"
             \"or under xvfb-run.\\n\");
      return EXIT_FAILURE;
    }
")
# Bare names: create_test_sourcelist would name the function of Cxx/TestX.cxx Cxx_TestX.
create_test_sourcelist(rendering_test_sources ObscuranceRenderingTests.cxx ${rendering_tests}
  EXTRA_INCLUDE vtkTestingObjectFactory.h)
list(TRANSFORM rendering_tests REPLACE "(.+)" "Cxx/\\1.cxx" OUTPUT_VARIABLE rendering_test_files)
add_executable(ObscuranceRenderingTests
  "${CMAKE_CURRENT_BINARY_DIR}/ObscuranceRenderingTests.cxx" ${rendering_test_files})
target_link_libraries(ObscuranceRenderingTests PRIVATE
  Obscurance::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::ImagingCore VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2
  VTK::InteractionStyle VTK::TestingRendering)
vtk_module_autoinit(TARGETS ObscuranceRenderingTests
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
foreach (name IN LISTS rendering_tests)
  add_test(NAME "render: ${name}"
    COMMAND ObscuranceRenderingTests ${name}
      -T "${rendering_test_output}"
      -V "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline/${name}.png")
  set_tests_properties("render: ${name}" PROPERTIES
    LABELS rendering
    TIMEOUT 120
    # As VTK's own tests: error messages and leaks fail a test; 125 skips it.
    FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;ERR\\|;instance(s)? still around"
    SKIP_RETURN_CODE 125)
endforeach ()

# --- Examples --------------------------------------------------------------------------------
add_test(NAME "example: ObscuranceDemo --help" COMMAND ObscuranceDemo --help)
add_test(NAME "example: ObscuranceDemo"
  COMMAND ObscuranceDemo --size 128 --volume 32 --directions 12
    --output "${CMAKE_BINARY_DIR}/Testing/Temporary/ObscuranceDemo")
set_tests_properties("example: ObscuranceDemo" PROPERTIES
  LABELS rendering TIMEOUT 120 FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ")

# --- Python ----------------------------------------------------------------------------------
# The package from the build tree, with the interpreter that can import Debian's vtkmodules.
add_test(NAME "python: TestPythonPackage"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPythonPackage.py"
    --version "${PROJECT_VERSION}" --readme "${CMAKE_SOURCE_DIR}/README.md")
set_tests_properties("python: TestPythonPackage" PROPERTIES
  LABELS python TIMEOUT 120
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${OBSCURANCE_PYTHON_DESTINATION}")

if (OBSCURANCE_USE_OPENVDB)
  add_test(NAME "python: TestObscuranceVDBIO"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestObscuranceVDBIO.py")
  set_tests_properties("python: TestObscuranceVDBIO" PROPERTIES
    LABELS "python;vdb" TIMEOUT 120
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${OBSCURANCE_PYTHON_DESTINATION}")
endif ()

# --- Install ---------------------------------------------------------------------------------
# Installs the build into a temporary prefix, builds Examples/Consumer against it with
# find_package(VTKObscurance) and imports the installed Python package.
add_test(NAME "install: consumer project and Python package"
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
    "-DWORK_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary/install-test"
    "-DCONSUMER_DIR=${CMAKE_SOURCE_DIR}/Examples/Consumer"
    "-DREADME=${CMAKE_SOURCE_DIR}/README.md"
    "-DGENERATOR=${CMAKE_GENERATOR}"
    "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DPYTHON=${Python3_EXECUTABLE}"
    "-DPYTHON_DESTINATION=${OBSCURANCE_PYTHON_DESTINATION}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/InstallTest.cmake")
set_tests_properties("install: consumer project and Python package" PROPERTIES
  LABELS install TIMEOUT 300)

# --- Obscurance shading (Rendering/) ---------------------------------------------------------
add_subdirectory(Cxx/RenderingTests)
