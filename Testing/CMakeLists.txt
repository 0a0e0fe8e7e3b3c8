# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Tests: Catch2 unit tests (numerics against brute-force references), VTK regression-image
# tests (rendered under Xvfb), Python tests, and an install/consumer test.
find_package(Catch2 2 REQUIRED)
include(Catch)

set(unit_tests
  Cxx/TestObscuranceDirections.cxx
  Cxx/TestObscuranceLineSweep.cxx
  Cxx/TestImageObscurance.cxx
  Cxx/TestImageObscurancePreview.cxx
  Cxx/TestPhantomSources.cxx
  Cxx/TestImageSaliency.cxx
  Cxx/TestViewpointSaliency.cxx
  Cxx/TestImageSaliencyOpacity.cxx
  Cxx/TestTransferFunctionPresets.cxx
  Cxx/TestTransferFunctionReader.cxx
  Cxx/TestStreaming.cxx
  Cxx/TestSparseImageObscurance.cxx
  Cxx/TestPassInputArrays.cxx
  Cxx/TestViewpointCameras.cxx
  Cxx/TestTransferFunctionEdits.cxx
  Cxx/TestVisibleVoxelsOnly.cxx
  Cxx/TestVisibleSweep.cxx
  Cxx/TestCoreParallel.cxx
  Cxx/TestCorePiecewiseFunction.cxx
  Cxx/TestParaViewSettings.cxx
  Cxx/TestSharedSettings.cxx)
if (OBSCURANCE_USE_OPENVDB)
  list(APPEND unit_tests Cxx/TestObscuranceVDBIO.cxx)
  # Reads vtkSparseImageObscurance's .vdb back with OpenVDB itself.
  list(APPEND unit_tests Cxx/TestSparseObscuranceVDB.cxx)
endif ()
# Catch2's main comes prebuilt with Debian's catch2 (libCatch2WithMain.a): compiling it
# took minutes per executable on the 2-core machine.
add_executable(ObscuranceUnitTests ${unit_tests})
target_link_libraries(ObscuranceUnitTests PRIVATE
  Obscurance::Filters Obscurance::Rendering ObscuranceReference Catch2::Catch2WithMain
  VTK::CommonCore VTK::CommonDataModel VTK::ImagingCore VTK::IOXML)
if (OBSCURANCE_USE_OPENVDB)
  target_link_libraries(ObscuranceUnitTests PRIVATE OpenVDB::openvdb)
endif ()
target_compile_definitions(ObscuranceUnitTests PRIVATE
  "OBSCURANCE_DATA_DIR=\"${OBSCURANCE_DATA_DIR}\""
  "OBSCURANCE_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
# The core's own tests (Cxx/TestCore*.cxx) and the line-sweep test read the core directly.
target_link_libraries(ObscuranceUnitTests PRIVATE ObscuranceCore glm::glm)
target_include_directories(ObscuranceUnitTests PRIVATE "${PROJECT_SOURCE_DIR}/Core/Kernel")
set_target_properties(ObscuranceUnitTests PROPERTIES CXX_STANDARD 17)
if (OBSCURANCE_USE_OPENVDB)
  # The VDB tests also write foreign files and inspect files with OpenVDB itself.
  target_link_libraries(ObscuranceUnitTests PRIVATE Obscurance::IO OpenVDB::openvdb)
endif ()
# A case that cannot run (no data folder, no address space) prints "SKIPPED: <reason>"
# (OBSCURANCE_SKIP, Cxx/ObscuranceTestSkip.h): ctest lists it as skipped, not passed.
# TIMEOUT: the damaged-file tests (TestObscuranceVDBIO) must end, whatever a file claims.
catch_discover_tests(ObscuranceUnitTests TEST_PREFIX "unit: " PROPERTIES TIMEOUT 900
  SKIP_REGULAR_EXPRESSION "${OBSCURANCE_SKIP_REGULAR_EXPRESSION}")

# Numerical stability on extreme cases and the index/allocation limits (docs/robustness.md).
add_executable(ObscuranceStabilityTests
  Cxx/TestStabilityObscurance.cxx Cxx/TestStabilitySaliency.cxx Cxx/TestStabilityLimits.cxx)
target_link_libraries(ObscuranceStabilityTests PRIVATE
  Obscurance::Filters ObscuranceReference Catch2::Catch2WithMain
  VTK::CommonCore VTK::CommonDataModel VTK::ImagingCore)
set_target_properties(ObscuranceStabilityTests PROPERTIES CXX_STANDARD 17)
catch_discover_tests(ObscuranceStabilityTests TEST_PREFIX "stability: "
  PROPERTIES LABELS stability SKIP_REGULAR_EXPRESSION "${OBSCURANCE_SKIP_REGULAR_EXPRESSION}")

# Fuzz targets: regression inputs through a plain driver, short libFuzzer runs with clang.
add_subdirectory(Fuzz)

# scripts/test.sh --sanitize passes -O0: the drivers only call the instrumented libraries
# (kept at -O1), and their template-heavy sources (Catch2; OpenVDB in the VDB tests)
# compile in half the time (docs/robustness.md, section 3).
set(OBSCURANCE_TEST_COMPILE_OPTIONS "" CACHE STRING
  "Extra compile options of the C++ test drivers (unit, stability, fuzz regressions)")
foreach (_driver IN ITEMS ObscuranceUnitTests ObscuranceStabilityTests ObscuranceFuzzRegressions)
  target_compile_options(${_driver} PRIVATE ${OBSCURANCE_TEST_COMPILE_OPTIONS})
endforeach ()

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

# --- Other compilers --------------------------------------------------------------------------
# Filters and the core must build with Clang as well as GCC, with the portable fallbacks of
# Core/Kernel/ObscurancePlatform.h, and without OpenVDB: its sources compiled syntax only (about a
# minute on the 2-core machine), skipped where no clang++ is installed (Debian: clang-14).
find_program(OBSCURANCE_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14
  DOC "Clang compiler for the 'build: Filters with clang' test")
if (OBSCURANCE_CLANGXX)
  file(GLOB _filters_sources "${PROJECT_SOURCE_DIR}/Filters/*.cxx" "${PROJECT_SOURCE_DIR}/Core/*.cxx")
  get_target_property(_vtk_includes VTK::CommonCore INTERFACE_INCLUDE_DIRECTORIES)
  # Lists travel to the script with '|' for ';' (add_test would split them into arguments).
  string(REPLACE ";" "|" _filters_sources "${_filters_sources}")
  string(REPLACE ";" "|" _vtk_includes "${_vtk_includes}")
  add_test(NAME "build: Filters with clang"
    COMMAND "${CMAKE_COMMAND}" "-DCOMPILER=${OBSCURANCE_CLANGXX}"
      "-DSOURCES=${_filters_sources}"
      "-DFALLBACK_SOURCES=${PROJECT_SOURCE_DIR}/Core/Obscurance.cxx"
      "-DINCLUDES=${PROJECT_SOURCE_DIR}/Filters|${CMAKE_BINARY_DIR}/Filters|${PROJECT_SOURCE_DIR}/Core|${PROJECT_SOURCE_DIR}/Core/Kernel"
      "-DSYSTEM_INCLUDES=${_vtk_includes}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckClang.cmake")
  set_tests_properties("build: Filters with clang" PROPERTIES LABELS clang TIMEOUT 600)
endif ()

# --- Examples --------------------------------------------------------------------------------
add_test(NAME "example: ObscuranceDemo --help" COMMAND ObscuranceDemo --help)
obscurance_add_status_test(NAME "example: ObscuranceDemo refuses 13 directions" STATUS 1
  EXPECTED "--directions: expected 12, 42, 162, 642 or 2562, got 13"
  COMMAND ObscuranceDemo --directions 13)
add_test(NAME "example: ObscuranceDemo"
  COMMAND ObscuranceDemo --size 128 --volume 32 --directions 12
    --output "${CMAKE_BINARY_DIR}/Testing/Temporary/ObscuranceDemo")
set_tests_properties("example: ObscuranceDemo" PROPERTIES
  # 300 s: about 100 s on a 2-core machine shared with other builds.
  LABELS rendering TIMEOUT 300 FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ")

# --- MPI (Examples/Cxx/ObscuranceMPI.cxx, built when MPI and VTK::ParallelMPI are found) -------
# Two ranks, a piece each, gathered on rank 0 and compared with a serial run; the written
# .pvti is read back and compared too.
if (TARGET ObscuranceMPI)
  set(_mpi_environment
    # Open MPI refuses root without these; oversubscribing lets 2 ranks share 1 core.
    OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    OMPI_MCA_rmaps_base_oversubscribe=1)
  set(_mpirun "${MPIEXEC_EXECUTABLE}" ${MPIEXEC_NUMPROC_FLAG} 2 ${MPIEXEC_PREFLAGS}
    $<TARGET_FILE:ObscuranceMPI> ${MPIEXEC_POSTFLAGS})
  set(_mpi_output "${CMAKE_BINARY_DIR}/Testing/Temporary/ObscuranceMPI")
  file(MAKE_DIRECTORY "${_mpi_output}")
  set(_mpi_tests "mpi: ObscuranceMPI --help")
  add_test(NAME "mpi: ObscuranceMPI --help" COMMAND ObscuranceMPI --help)
  add_test(NAME "mpi: 2 ranks, obscurance equals serial"
    COMMAND ${_mpirun} --size 40 --noise 20 --directions 12 --max-distance 6 --threads 1
      --check --output "${_mpi_output}/vessels.pvti")
  add_test(NAME "mpi: 2 ranks, obscurance and saliency equal serial"
    COMMAND ${_mpirun} --size 36 --directions 12 --max-distance 5 --saliency --threads 1
      --check --output "${_mpi_output}/vessels-saliency.pvti")
  list(APPEND _mpi_tests "mpi: 2 ranks, obscurance equals serial"
    "mpi: 2 ranks, obscurance and saliency equal serial")
  # Any format of the obscurance program, through the same reader and flags: the CLI's test
  # volumes (Applications/CommandLine/Testing/make_test_volumes.py).
  set(_mpi_cli_data "${CMAKE_BINARY_DIR}/Testing/Temporary/cli-data")
  add_test(NAME "mpi: 2 ranks, a MetaImage input equals serial"
    COMMAND ${_mpirun} --input "${_mpi_cli_data}/vol.mha" --directions 12 --max-distance 4
      --threads 1 --check)
  add_test(NAME "mpi: 2 ranks, a DICOM folder equals serial"
    COMMAND ${_mpirun} "${_mpi_cli_data}/dicom" --directions 12 --max-distance 4 --saliency
      --threads 1 --check)
  set_tests_properties("mpi: 2 ranks, a MetaImage input equals serial"
    "mpi: 2 ranks, a DICOM folder equals serial" PROPERTIES FIXTURES_REQUIRED cli_volumes)
  list(APPEND _mpi_tests "mpi: 2 ranks, a MetaImage input equals serial"
    "mpi: 2 ranks, a DICOM folder equals serial")
  set(_mpi_ct "${OBSCURANCE_DATA_DIR}/headsq_quarter_ct.vti")
  if (EXISTS "${_mpi_ct}")
    # A real CT (int16, anisotropic spacing), each rank reading only its extent and halo.
    add_test(NAME "mpi: 2 ranks, saliency of a real CT equals serial"
      COMMAND ${_mpirun} --input "${_mpi_ct}" --directions 12 --max-distance 12 --saliency
        --threads 1 --check)
    list(APPEND _mpi_tests "mpi: 2 ranks, saliency of a real CT equals serial")
  else ()
    obscurance_add_skipped_test(NAME "mpi: 2 ranks, saliency of a real CT equals serial"
      REASON "${_mpi_ct} not found at configure time (set OBSCURANCE_DATA_DIR)" LABELS mpi)
  endif ()
  # The Python twin (Debian's python3-vtk9 has vtkmodules.vtkParallelMPI; MPI from mpi4py).
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import mpi4py"
    RESULT_VARIABLE _no_mpi4py OUTPUT_QUIET ERROR_QUIET)
  if (_no_mpi4py)
    obscurance_add_skipped_test(NAME "mpi: 2 ranks, Python obscurance_mpi.py equals serial"
      REASON "mpi4py not found by ${Python3_EXECUTABLE} (Debian: python3-mpi4py)" LABELS mpi)
  else ()
  add_test(NAME "mpi: 2 ranks, Python obscurance_mpi.py equals serial"
    COMMAND "${MPIEXEC_EXECUTABLE}" ${MPIEXEC_NUMPROC_FLAG} 2 ${MPIEXEC_PREFLAGS}
      "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Examples/Python/obscurance_mpi.py"
      ${MPIEXEC_POSTFLAGS} --size 24 --noise 20 --directions 12 --max-distance 4 --saliency
      --check --output "${_mpi_output}/python.pvti")
  list(APPEND _mpi_tests "mpi: 2 ranks, Python obscurance_mpi.py equals serial")
  endif ()
  list(APPEND _mpi_environment
    "PYTHONPATH=${CMAKE_BINARY_DIR}/${OBSCURANCE_PYTHON_DESTINATION}" VTK_SMP_MAX_THREADS=1)
  set_tests_properties(${_mpi_tests} PROPERTIES
    LABELS mpi TIMEOUT 180 ENVIRONMENT "${_mpi_environment}"
    FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ")
  # Bad input: ObscuranceMPI's status 1 (EXIT_FAILURE) through mpirun and the message, on
  # every rank, within the timeout.
  foreach (_case IN ITEMS
      "bad arguments|--directions|--directions: missing value"
      "a missing input|--input,${_mpi_output}/missing.vti|the pipeline failed")
    string(REPLACE "|" ";" _case "${_case}")
    list(GET _case 0 _what)
    list(GET _case 1 _arguments)
    list(GET _case 2 _message)
    string(REPLACE "," ";" _arguments "${_arguments}")
    obscurance_add_status_test(NAME "mpi: ${_what} fail cleanly" STATUS 1 EXPECTED "${_message}"
      COMMAND ${_mpirun} ${_arguments})
    set_tests_properties("mpi: ${_what} fail cleanly" PROPERTIES
      LABELS mpi ENVIRONMENT "${_mpi_environment}")
  endforeach ()
else ()
  obscurance_add_skipped_test(NAME "mpi: ObscuranceMPI"
    REASON "not built: no MPI or VTK::ParallelMPI, or OBSCURANCE_BUILD_MPI=OFF" LABELS mpi)
endif ()

# --- Python ----------------------------------------------------------------------------------
# The package from the build tree, with the interpreter that can import Debian's vtkmodules.
add_test(NAME "python: TestPythonPackage"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPythonPackage.py"
    --version "${PROJECT_VERSION}" --readme "${CMAKE_SOURCE_DIR}/README.md")
set_tests_properties("python: TestPythonPackage" PROPERTIES
  LABELS python TIMEOUT 120
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${OBSCURANCE_PYTHON_DESTINATION}")

# --- The pip package (pyproject.toml) ------------------------------------------------------
# As a user gets it: a wheel built from the checkout, venvs with PyPI's vtk 9.3.1 and the
# newest 9.7.x (numpy, PyVista), the tests of both front ends there, and the pip package's
# results against this build's C++ modules (Testing/Pip/run.sh).  Skipped, with the reason,
# where the package registry cannot be reached.
set(_pip_environment "PYTHONPATH_VTK=${CMAKE_BINARY_DIR}/${OBSCURANCE_PYTHON_DESTINATION}")
if (IS_DIRECTORY "${OBSCURANCE_DATA_DIR}")
  list(APPEND _pip_environment "OBSCURANCE_DATA_DIR=${OBSCURANCE_DATA_DIR}")
endif ()
add_test(NAME "pip: wheel"
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/Pip/run.sh" wheel "${PROJECT_SOURCE_DIR}"
    "${CMAKE_BINARY_DIR}")
set_tests_properties("pip: wheel" PROPERTIES
  LABELS pip TIMEOUT 900 FIXTURES_SETUP obscurance_pip_wheel
  ENVIRONMENT "${_pip_environment}"
  SKIP_REGULAR_EXPRESSION "${OBSCURANCE_SKIP_REGULAR_EXPRESSION}")
foreach (_pip_vtk IN ITEMS "9.3.1|vtk==9.3.1" "9.7|vtk>=9.7,<9.8")
  string(REPLACE "|" ";" _pip_vtk "${_pip_vtk}")
  list(GET _pip_vtk 0 _pip_name)
  list(GET _pip_vtk 1 _pip_spec)
  add_test(NAME "pip: vtk ${_pip_name}"
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/Pip/run.sh" test "${PROJECT_SOURCE_DIR}"
      "${CMAKE_BINARY_DIR}" "vtk-${_pip_name}" "${_pip_spec}")
  set_tests_properties("pip: vtk ${_pip_name}" PROPERTIES
    LABELS pip TIMEOUT 900 FIXTURES_REQUIRED obscurance_pip_wheel
    ENVIRONMENT "${_pip_environment}"
    FAIL_REGULAR_EXPRESSION "FAILED"
    SKIP_REGULAR_EXPRESSION "${OBSCURANCE_SKIP_REGULAR_EXPRESSION}")
endforeach ()

# The one reader by extent: .vti and .pvti pieces, as the MPI ranks read them.
add_test(NAME "python: TestVolumeReaderExtents"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestVolumeReaderExtents.py"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/reader-extents")
set_tests_properties("python: TestVolumeReaderExtents" PROPERTIES
  LABELS python TIMEOUT 120 FAIL_REGULAR_EXPRESSION "FAIL: "
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${OBSCURANCE_PYTHON_DESTINATION}")

if (OBSCURANCE_USE_OPENVDB)
  add_test(NAME "python: TestObscuranceVDBIO"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestObscuranceVDBIO.py")
  set_tests_properties("python: TestObscuranceVDBIO" PROPERTIES
    LABELS "python;vdb" TIMEOUT 120
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${OBSCURANCE_PYTHON_DESTINATION}")
endif ()

# vtkSparseImageObscurance from Python.
add_test(NAME "python: TestSparseObscurance"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestSparseObscurance.py"
    --output-dir "${CMAKE_BINARY_DIR}/Testing/Temporary")
set_tests_properties("python: TestSparseObscurance" PROPERTIES
  LABELS python TIMEOUT 120
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${OBSCURANCE_PYTHON_DESTINATION}")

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
