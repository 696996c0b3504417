add_executable(microcontact_law_tests
  test_main.cpp
  test_normal.cpp
)
target_link_libraries(microcontact_law_tests PRIVATE microcontact::microcontact microcontact_strict Catch2::Catch2)
catch_discover_tests(microcontact_law_tests PROPERTIES FAIL_REGULAR_EXPRESSION "No tests ran")
