# Runs EXE without damping and with one confinement window: the unbalanced-force ratio cannot fall
# below 1 % in it. Expects exit status 5, the message on stderr, and no stress-strain table in OUT.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${EXE} --quick --damping 0 --confinement-steps 2000 --out ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 5)
  message(FATAL_ERROR "expected exit status 5, got ${rc}: ${err}")
endif()
string(FIND "${err}" "biaxial: preparation failed, nothing sheared: the confinement did not converge in 2000 steps" at)
if(at EQUAL -1)
  message(FATAL_ERROR "no preparation message: ${err}")
endif()
if(EXISTS ${OUT}/stress_strain.csv)
  message(FATAL_ERROR "a run that failed its preparation wrote ${OUT}/stress_strain.csv")
endif()
