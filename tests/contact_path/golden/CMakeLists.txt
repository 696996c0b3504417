# Golden responses of every composition along contact_path's bundled paths, read by contact_path's reader
# (golden.cpp says how to regenerate them and why 9 digits suffice).
add_executable(microcontact_golden golden.cpp)
target_include_directories(microcontact_golden PRIVATE ${PROJECT_SOURCE_DIR}/examples/apps/contact_path)
target_compile_definitions(microcontact_golden PRIVATE CONTACT_PATHS="${PROJECT_SOURCE_DIR}/examples/apps/contact_path/paths")
target_link_libraries(microcontact_golden PRIVATE formats microcontact::microcontact microcontact_strict)
add_test(NAME "golden: every composition along every bundled path within 1e-8 of tests/contact_path/golden"
         COMMAND microcontact_golden check ${CMAKE_CURRENT_SOURCE_DIR})
