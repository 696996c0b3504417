# Runs EXE forced past the stable time step on a small sample and expects its self-check to fail:
# exit status 3, the message on stderr, and the outputs written (summary.json) in OUT.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${EXE} --dt-fraction 1 --force --particles 200 --strain-end 0.01 --out ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 3)
  message(FATAL_ERROR "expected exit status 3, got ${rc}: ${err}")
endif()
string(FIND "${err}" "biaxial: self-check failed: " at)
if(at EQUAL -1)
  message(FATAL_ERROR "no self-check message: ${err}")
endif()
if(NOT EXISTS ${OUT}/summary.json)
  message(FATAL_ERROR "the outputs of the failed run were not kept in ${OUT}")
endif()
