# tests/formats: the shared formats of examples/formats, against the formats' own definitions.
add_executable(formats_tests test_lammps_data.cpp test_number.cpp)
target_link_libraries(formats_tests PRIVATE formats microcontact_strict Catch2::Catch2WithMain)
catch_discover_tests(formats_tests PROPERTIES FAIL_REGULAR_EXPRESSION "No tests ran")
