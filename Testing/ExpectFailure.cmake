# Runs COMMAND (a ;-list) with ARGUMENTS (a ,-list) and passes when it exits with a non-zero
# status and its output matches the regular expression EXPECTED: a clear failure, not a crash
# without a message and not a silent success.
#   cmake -DCOMMAND=... -DARGUMENTS=... -DEXPECTED=... -P ExpectFailure.cmake
string(REPLACE "," ";" _arguments "${ARGUMENTS}")
execute_process(COMMAND ${COMMAND} ${_arguments}
  RESULT_VARIABLE _status OUTPUT_VARIABLE _output ERROR_VARIABLE _output
  TIMEOUT 50)
message("${_output}")
if (_status EQUAL 0)
  message(FATAL_ERROR "expected a failure, the command succeeded")
endif ()
if (NOT _output MATCHES "${EXPECTED}")
  message(FATAL_ERROR "exit status ${_status}, but the output lacks \"${EXPECTED}\"")
endif ()
message(STATUS "failed as expected (status ${_status})")
