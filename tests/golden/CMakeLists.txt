# Golden responses of every composition along the bundled paths (golden.cpp says how to regenerate).
add_executable(microcontact_golden golden.cpp)
target_include_directories(microcontact_golden PRIVATE ${PROJECT_SOURCE_DIR}/tests/laws
                                                       ${PROJECT_SOURCE_DIR}/examples/contact_path)
target_compile_definitions(microcontact_golden PRIVATE CONTACT_PATHS="${PROJECT_SOURCE_DIR}/examples/contact_path/paths")
target_link_libraries(microcontact_golden PRIVATE microcontact::microcontact microcontact_strict)
add_test(NAME "golden: every composition along every bundled path within 4 ulp of tests/golden"
         COMMAND microcontact_golden check ${CMAKE_CURRENT_SOURCE_DIR})
