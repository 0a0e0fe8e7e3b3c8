# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
# Every program of the project answers its arguments alike (ObscuranceArgumentParser::
# ParseProgramArguments): --help prints "Usage" to stdout with status 0; an unknown option
# prints "PROGRAM: error: unknown option ..." and "Run 'PROGRAM --help' ..." to stderr with
# status 1, the obscurance program's status for a bad option.
#
#   cmake -DPROGRAMS=path|path|... -P CheckProgramArguments.cmake
string(REPLACE "|" ";" PROGRAMS "${PROGRAMS}")
set(_failures "")
foreach (_program IN LISTS PROGRAMS)
  get_filename_component(_name "${_program}" NAME_WE)
  execute_process(COMMAND "${_program}" --help
    RESULT_VARIABLE _status OUTPUT_VARIABLE _out ERROR_VARIABLE _err TIMEOUT 60)
  if (NOT _status STREQUAL "0" OR NOT _out MATCHES "Usage" OR NOT _err STREQUAL "")
    string(APPEND _failures "${_name} --help: status ${_status}, stdout '${_out}', stderr '${_err}'\n")
  endif ()
  execute_process(COMMAND "${_program}" --no-such-option
    RESULT_VARIABLE _status OUTPUT_VARIABLE _out ERROR_VARIABLE _err TIMEOUT 60)
  set(_expected "^${_name}: error: unknown option '--no-such-option' \\(see --help\\)\nRun '${_name} --help' for the options.\n$")
  if (NOT _status STREQUAL "1" OR NOT _err MATCHES "${_expected}" OR NOT _out STREQUAL "")
    string(APPEND _failures "${_name} --no-such-option: status ${_status}, stdout '${_out}', stderr '${_err}'\n")
  endif ()
  message(STATUS "${_name}: --help and a bad option checked")
endforeach ()
list(LENGTH PROGRAMS _count)
if (_failures)
  message(FATAL_ERROR "programs that answer differently:\n${_failures}")
endif ()
message(STATUS "all ${_count} programs answer --help (status 0) and a bad option (status 1) alike")
