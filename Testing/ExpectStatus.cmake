# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Runs a command and passes only when it exits with exactly the status STATUS and its output
# (stdout and stderr together) matches the regular expression EXPECTED: the documented
# status and a clear message, not a crash, a silent success or a failure of another kind.
#   cmake "-DCOMMAND=program|arg|..." -DSTATUS=2 "-DEXPECTED=regex" [-DTIMEOUT=s] \
#     -P ExpectStatus.cmake
# ("|" separates the program and its arguments: a -D value cannot hold a CMake list reliably.)
# The project's one such script: tests register it through obscurance_add_status_test
# (cmake/ObscuranceTesting.cmake).
foreach (_required IN ITEMS COMMAND STATUS EXPECTED)
  if (NOT DEFINED ${_required})
    message(FATAL_ERROR "ExpectStatus.cmake needs -D${_required}=...")
  endif ()
endforeach ()
if (NOT DEFINED TIMEOUT)
  set(TIMEOUT 60)
endif ()
string(REPLACE "|" ";" _command "${COMMAND}")
execute_process(COMMAND ${_command}
  RESULT_VARIABLE _status OUTPUT_VARIABLE _out ERROR_VARIABLE _err TIMEOUT ${TIMEOUT})
message("exit status: ${_status}\nstdout:\n${_out}\nstderr:\n${_err}")
# A crash or a timeout gives a text ("Segmentation fault", "Process terminated due to
# timeout"), never the expected number.
if (NOT "${_status}" STREQUAL "${STATUS}")
  message(FATAL_ERROR "expected exit status ${STATUS}, got '${_status}'")
endif ()
if (NOT "${_out}${_err}" MATCHES "${EXPECTED}")
  message(FATAL_ERROR "exit status ${_status} as expected, but the output lacks \"${EXPECTED}\"")
endif ()
message(STATUS "exit status ${_status} and the expected message")
