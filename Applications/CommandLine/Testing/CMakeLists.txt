# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Tests of the `obscurance` program: the option parser (Catch2), runs of the program on small
# volumes in every input format written by make_test_volumes.py (outputs re-read and compared
# with the library's result by check_cli.py), every render mode, and the error messages for
# bad files and flags (the documented exit status, exactly, and the expected message:
# obscurance_add_status_test, cmake/ObscuranceTesting.cmake).
find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(TestCommandLineOptions TestCommandLineOptions.cxx)
target_link_libraries(TestCommandLineOptions PRIVATE ObscuranceCommandLineOptions Catch2::Catch2)
set_target_properties(TestCommandLineOptions PROPERTIES CXX_STANDARD 17)
catch_discover_tests(TestCommandLineOptions TEST_PREFIX "cli unit: " PROPERTIES LABELS cli)

set(_cli_data "${CMAKE_BINARY_DIR}/Testing/Temporary/cli-data")
set(_cli_work "${_cli_data}/work") # made by make_test_volumes.py
set(_cli_env "PYTHONPATH=${CMAKE_BINARY_DIR}/${OBSCURANCE_PYTHON_DESTINATION}")

obscurance_add_status_test(NAME "cli: --help" STATUS 0
  EXPECTED "Usage: obscurance .*--preset NAME.*--best-view.*Exit status: 0 on success, 1 on bad options, 2 on bad input, 3 on"
  COMMAND obscurance --help)
obscurance_add_status_test(NAME "cli: --version" STATUS 0
  EXPECTED "obscurance \\(VTK Obscurance\\) ${PROJECT_VERSION}" COMMAND obscurance --version)
set_tests_properties("cli: --help" "cli: --version" PROPERTIES LABELS cli)

add_test(NAME "cli: generate test volumes"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/make_test_volumes.py" "${_cli_data}")
set_tests_properties("cli: generate test volumes" PROPERTIES
  LABELS cli FIXTURES_SETUP cli_volumes ENVIRONMENT "${_cli_env}" TIMEOUT 60)

# Each input format, raw data, spectral obscurance and saliency: outputs against the library.
set(_cli_cases vti mha mhd nrrd raw raw-big-endian dicom spectral-saliency render)
if (TARGET Obscurance::IO)
  list(APPEND _cli_cases vdb)
endif ()
foreach (case IN LISTS _cli_cases)
  add_test(NAME "cli: ${case}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_cli.py"
      --exe "$<TARGET_FILE:obscurance>" --data "${_cli_data}" --work "${_cli_work}" ${case})
  set_tests_properties("cli: ${case}" PROPERTIES
    LABELS cli FIXTURES_REQUIRED cli_volumes ENVIRONMENT "${_cli_env}" TIMEOUT 180
    FAIL_REGULAR_EXPRESSION "FAIL: ")
endforeach ()
set_tests_properties("cli: render" PROPERTIES LABELS "cli;rendering" TIMEOUT 300)

# Bad files and flags: a clear message naming the file or flag, and the documented exit status
# (1 bad options, 2 bad input, 3 a failed computation, write or rendering), exactly.
function (obscurance_expect_failure name status expect)
  obscurance_add_status_test(NAME "cli error: ${name}" STATUS ${status} EXPECTED "${expect}"
    COMMAND obscurance ${ARGN})
  set_tests_properties("cli error: ${name}" PROPERTIES LABELS cli FIXTURES_REQUIRED cli_volumes)
endfunction ()
set(_out "${_cli_work}/error-out.vti")
obscurance_expect_failure("missing file" 2 "missing\\.vti: no such file"
  "${_cli_data}/missing.vti" --output "${_out}")
obscurance_expect_failure("truncated .vti" 2 "truncated\\.vti: cannot read it as VTK XML image"
  "${_cli_data}/truncated.vti" --output "${_out}")
obscurance_expect_failure("not a .vti" 2 "garbage\\.vti: not a VTK XML image"
  "${_cli_data}/garbage.vti" --output "${_out}")
obscurance_expect_failure("unknown extension" 2 "vol\\.xyz: unknown file type '\\.xyz'"
  "${_cli_data}/vol.xyz" --output "${_out}")
obscurance_expect_failure("wrong raw size" 2 "the raw file holds 11536 bytes, but --raw-dims 20,18,15"
  "${_cli_data}/vol-le16.raw" --raw-dims 20,18,15 --raw-type uint16 --raw-header-bytes 16
  --output "${_out}")
obscurance_expect_failure("empty DICOM folder" 2 "empty-dicom: cannot read it as DICOM"
  "${_cli_data}/empty-dicom" --output "${_out}")
obscurance_expect_failure("bad transfer-function file" 2 "bad\\.tf:3:13: expected a number, found 'seven'"
  "${_cli_data}/vol.vti" --tf "${_cli_data}/bad.tf" --output "${_out}")
obscurance_expect_failure("missing transfer-function file" 2 "--tf .*nothing\\.tf: cannot open"
  "${_cli_data}/vol.vti" --tf "${_cli_data}/nothing.tf" --output "${_out}")
if (TARGET Obscurance::IO)
  obscurance_expect_failure("not a .vdb" 2 "garbage\\.vdb: not an OpenVDB"
    "${_cli_data}/garbage.vdb" --output "${_out}")
else ()
  obscurance_expect_failure(".vdb without OpenVDB support" 2 "vol\\.vdb: \\.vdb files need OpenVDB support"
    "${_cli_data}/vol.vti" --output "${_cli_work}/vol.vdb")
endif ()
obscurance_expect_failure("missing array" 2 "no point array 'nope' \\(it has: density\\)"
  "${_cli_data}/vol.vti" --array nope --output "${_out}")
obscurance_expect_failure("missing component" 2 "--component 2: the array 'density' has 1 component"
  "${_cli_data}/vol.vti" --component 2 --output "${_out}")
obscurance_expect_failure("missing output folder" 2 "the folder .*no-such-folder does not exist"
  "${_cli_data}/vol.vti" --output "${_cli_work}/no-such-folder/out.vti")
obscurance_expect_failure("no obscurance to reuse" 2 "has no one-component point array 'Obscurance'"
  "${_cli_data}/vol.vti" --use-input-obscurance --output "${_out}")
obscurance_expect_failure("unknown flag" 1 "unknown option '--bogus'" "${_cli_data}/vol.vti" --bogus)
obscurance_expect_failure("missing value" 1 "--directions: missing value"
  "${_cli_data}/vol.vti" --output "${_out}" --directions)
obscurance_expect_failure("out of range" 1 "--directions: expected 12, 42, 162, 642 or 2562, got '7'"
  "${_cli_data}/vol.vti" --output "${_out}" --directions 7)
obscurance_expect_failure("NaN" 1 "--dmax: expected a finite number in \\(0, .*got 'nan'"
  "${_cli_data}/vol.vti" --output "${_out}" --dmax nan)
obscurance_expect_failure("nothing to do" 1 "nothing to do" "${_cli_data}/vol.vti")

# Status 3: the input is good, but the output cannot be written or rendered (no file can be
# created in /proc, even by root).
obscurance_expect_failure("output cannot be written" 3 "/proc/obscurance-test\\.vti: cannot write it"
  "${_cli_data}/vol.vti" --output /proc/obscurance-test.vti)
obscurance_add_status_test(NAME "cli error: rendering without a display" STATUS 3
  EXPECTED "--png: rendering needs an X display"
  COMMAND /usr/bin/env -u DISPLAY "$<TARGET_FILE:obscurance>" "${_cli_data}/vol.vti"
    --png "${_cli_work}/error.png")
set_tests_properties("cli error: rendering without a display" PROPERTIES
  LABELS cli FIXTURES_REQUIRED cli_volumes)

# Extreme but valid parameters run to the end (the values themselves are checked against the
# library in check_cli.py and in the filter's own tests).
obscurance_add_status_test(NAME "cli: extreme parameters" STATUS 0 EXPECTED "wrote .*extreme"
  COMMAND obscurance --phantom cube --phantom-size 8 --directions 2562 --dmax 1e-300
    --saliency --saliency-radius 1 --output "${_cli_work}/extreme-small.vti")
obscurance_add_status_test(NAME "cli: extreme parameters, large dmax" STATUS 0
  EXPECTED "wrote .*extreme"
  COMMAND obscurance --phantom spheres --phantom-size 8 --directions 12 --dmax 1e30
    --rho exponential --spectral --ambient 0,0,0 --density opacity
    --output "${_cli_work}/extreme-large.vti")
set_tests_properties("cli: extreme parameters" "cli: extreme parameters, large dmax" PROPERTIES
  LABELS cli FIXTURES_REQUIRED cli_volumes)

# DICOM: series of known geometry written with pydicom (independently of VTK and vtk-dicom,
# pydicom in its own virtual environment), read by the program and by the Python package;
# damaged and multi-series folders refused with status 2 and the slice or the series named.
# Without the package registry the series cannot be written: the tests skip, saying why.
set(_dicom_series "${CMAKE_BINARY_DIR}/Testing/Temporary/pydicom-series")
add_test(NAME "dicom: write pydicom series"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/pydicom_series.py"
    "${CMAKE_BINARY_DIR}/Testing/pydicom-venv" "${_dicom_series}")
set_tests_properties("dicom: write pydicom series" PROPERTIES
  LABELS "cli;dicom" FIXTURES_SETUP dicom_series TIMEOUT 300 SKIP_RETURN_CODE 77)
foreach (case IN ITEMS
    axial coronal oblique shuffled python viewer truncated garbage gap two-series)
  add_test(NAME "dicom: ${case}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_dicom.py"
      --exe "$<TARGET_FILE:obscurance>" --viewer "$<TARGET_FILE:ObscuranceViewer>"
      --series "${_dicom_series}" ${case})
  set_tests_properties("dicom: ${case}" PROPERTIES
    LABELS "cli;dicom" FIXTURES_REQUIRED dicom_series ENVIRONMENT "${_cli_env}" TIMEOUT 120
    SKIP_RETURN_CODE 77 FAIL_REGULAR_EXPRESSION "FAIL: ")
endforeach ()

# Wood-grain banding on a flat face, measured on the program's PNGs: above the threshold with
# --no-jittering (the measure sees the bands), below it with the default jittered rays
# (check_banding.py says why half a grey level; docs/banding.md has a run's numbers).
add_test(NAME "cli: banding with and without jittering"
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_banding.py"
    --exe "$<TARGET_FILE:obscurance>" --work "${_cli_work}/banding"
    --json "${_cli_work}/banding/banding.json")
set_tests_properties("cli: banding with and without jittering" PROPERTIES
  LABELS "cli;rendering" FIXTURES_REQUIRED cli_volumes ENVIRONMENT "${_cli_env}" TIMEOUT 180
  FAIL_REGULAR_EXPRESSION "FAIL: ")
