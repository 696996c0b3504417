# Runs EXE with ARGS and expects exit status 2 and a message on stderr that contains NAMED.
list(FILTER ARGS EXCLUDE REGEX "^$")
execute_process(COMMAND ${EXE} ${ARGS} --out ${CMAKE_CURRENT_BINARY_DIR}/never RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "expected exit status 2 for '${ARGS}', got ${rc}: ${err}")
endif()
string(FIND "${err}" "${NAMED}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the message does not name ${NAMED}: ${err}")
endif()
if(EXISTS ${CMAKE_CURRENT_BINARY_DIR}/never)
  message(FATAL_ERROR "a rejected command line created its output directory")
endif()
