# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Test helpers shared by every folder's tests (included by the top-level CMakeLists.txt).
#
# obscurance_add_status_test(NAME <name> STATUS <n> EXPECTED <regex> [TIMEOUT <s>]
#                            COMMAND <program> <args>...)
#   A test that passes only when the program exits with exactly status <n> and its output
#   (stdout and stderr) matches <regex>; ctest's PASS_REGULAR_EXPRESSION alone would ignore
#   the status.  <program> may be a target name.  Runs Testing/ExpectStatus.cmake, which
#   ends the program after <s> seconds (default 60); ctest's TIMEOUT is 10 s more.
#
# obscurance_add_skipped_test(NAME <name> REASON <text> [LABELS <label>...])
#   Registers a test that cannot run in this configuration (no MPI, no mpi4py, no data
#   folder...): ctest lists it as skipped, and its output says why, instead of the test
#   silently missing from the suite.
set(OBSCURANCE_EXPECT_STATUS_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/../Testing/ExpectStatus.cmake")
# The line OBSCURANCE_SKIP (Testing/Cxx/ObscuranceTestSkip.h) and the skipped tests print.
set(OBSCURANCE_SKIP_REGULAR_EXPRESSION "SKIPPED: ")

function (obscurance_add_status_test)
  cmake_parse_arguments(PARSE_ARGV 0 _test "" "NAME;STATUS;EXPECTED;TIMEOUT" "COMMAND")
  if (NOT DEFINED _test_NAME OR NOT DEFINED _test_STATUS OR NOT DEFINED _test_EXPECTED
      OR NOT _test_COMMAND)
    message(FATAL_ERROR "obscurance_add_status_test: NAME, STATUS, EXPECTED and COMMAND needed")
  endif ()
  if (NOT DEFINED _test_TIMEOUT)
    set(_test_TIMEOUT 60)
  endif ()
  list(POP_FRONT _test_COMMAND _program)
  if (TARGET "${_program}")
    set(_program "$<TARGET_FILE:${_program}>")
  endif ()
  # "|" separates the arguments: a -D value cannot hold a CMake list reliably.
  list(JOIN _test_COMMAND "|" _arguments)
  if (_test_COMMAND)
    set(_program "${_program}|${_arguments}")
  endif ()
  add_test(NAME "${_test_NAME}"
    COMMAND "${CMAKE_COMMAND}" "-DCOMMAND=${_program}" "-DSTATUS=${_test_STATUS}"
      "-DEXPECTED=${_test_EXPECTED}" "-DTIMEOUT=${_test_TIMEOUT}"
      -P "${OBSCURANCE_EXPECT_STATUS_SCRIPT}")
  math(EXPR _ctest_timeout "${_test_TIMEOUT} + 10")
  set_tests_properties("${_test_NAME}" PROPERTIES TIMEOUT ${_ctest_timeout})
endfunction ()

function (obscurance_add_skipped_test)
  cmake_parse_arguments(PARSE_ARGV 0 _test "" "NAME;REASON" "LABELS")
  add_test(NAME "${_test_NAME}" COMMAND "${CMAKE_COMMAND}" -E echo "SKIPPED: ${_test_REASON}")
  set_tests_properties("${_test_NAME}" PROPERTIES
    SKIP_REGULAR_EXPRESSION "${OBSCURANCE_SKIP_REGULAR_EXPRESSION}")
  if (_test_LABELS)
    set_tests_properties("${_test_NAME}" PROPERTIES LABELS "${_test_LABELS}")
  endif ()
endfunction ()
