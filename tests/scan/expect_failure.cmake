# Runs COMMAND (a ;-list) and passes when it exits with STATUS (any non-zero one when STATUS is
# not given) and its output matches EXPECT.
separate_arguments(args UNIX_COMMAND "${COMMAND}")
execute_process(COMMAND ${args} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("exit status ${status}\n${out}${err}")
if(DEFINED STATUS AND NOT status STREQUAL STATUS)
  message(FATAL_ERROR "expected exit status ${STATUS}")
endif()
if(status EQUAL 0 AND NOT STATUS STREQUAL "0")
  message(FATAL_ERROR "expected a non-zero exit status")
endif()
if(NOT "${out}${err}" MATCHES "${EXPECT}")
  message(FATAL_ERROR "output does not match: ${EXPECT}")
endif()
