# Runs the contact_path executable on the bundled paths and on bad input (docs/contact_path.md).
if(NOT TARGET contact_path)
  return()  # the tool is built with the examples (MICROCONTACT_BUILD_EXAMPLES)
endif()
add_executable(contact_path_tests test_contact_path.cpp)
target_link_libraries(contact_path_tests PRIVATE formats microcontact::microcontact microcontact_strict Catch2::Catch2WithMain)
target_compile_definitions(contact_path_tests PRIVATE
  CONTACT_PATH_EXE="$<TARGET_FILE:contact_path>"
  CONTACT_PATH_PATHS="${PROJECT_SOURCE_DIR}/examples/apps/contact_path/paths"
  CONTACT_PATH_DOC="${PROJECT_SOURCE_DIR}/docs/contact_path.md"
  CONTACT_PATH_GOLDEN="${CMAKE_CURRENT_SOURCE_DIR}/golden/spatial")
add_dependencies(contact_path_tests contact_path)
catch_discover_tests(contact_path_tests PROPERTIES FAIL_REGULAR_EXPRESSION "No tests ran" LABELS contact_path)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME contact_path.docs.help COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/check_help.py
                                            $<TARGET_FILE:contact_path> ${PROJECT_SOURCE_DIR}/docs/contact_path.md)
set_tests_properties(contact_path.docs.help PROPERTIES LABELS contact_path)
# The tool's own output for every 3D composition along its bundled 3D paths (golden/golden_spatial.py).
set(golden_spatial "golden: every 3D composition along every bundled 3D path within 1e-8 of tests/contact_path/golden/spatial")
add_test(NAME "${golden_spatial}"
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden_spatial.py check $<TARGET_FILE:contact_path>
                 ${PROJECT_SOURCE_DIR}/examples/apps/contact_path/paths ${CMAKE_CURRENT_SOURCE_DIR}/golden/spatial)
set_tests_properties("${golden_spatial}" PROPERTIES LABELS contact_path)
