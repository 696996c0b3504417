# A consumer project builds against microcontact after install (find_package) and as a
# source subtree (add_subdirectory), then runs and checks Eq. 1 (docs/using.md).
foreach(mode find_package add_subdirectory)
  add_test(NAME "install: consumer project through ${mode}"
           COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${mode} -DGENERATOR=${CMAKE_GENERATOR}
                   -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/consume.cmake)
  set_tests_properties("install: consumer project through ${mode}" PROPERTIES LABELS install TIMEOUT 300)
endforeach()
