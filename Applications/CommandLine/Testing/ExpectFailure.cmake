# Runs a command that must fail: a non-zero exit status and a message matching EXPECT.
#   cmake -DCOMMAND=prog|arg|... -DEXPECT=regex -P ExpectFailure.cmake
# ("|" separates the arguments, since a -D value cannot hold a CMake list reliably).
string(REPLACE "|" ";" command "${COMMAND}")
execute_process(COMMAND ${command} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("status: ${status}\nstdout: ${out}\nstderr: ${err}")
if (status EQUAL 0)
  message(FATAL_ERROR "the command succeeded; it should have failed")
endif ()
if (NOT "${err}${out}" MATCHES "${EXPECT}")
  message(FATAL_ERROR "the message does not match '${EXPECT}'")
endif ()
if ("${err}" MATCHES "Segmentation|Aborted|terminate called")
  message(FATAL_ERROR "the command crashed")
endif ()
