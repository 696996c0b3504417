find_package(Catch2 2 REQUIRED)
include(Catch)

# One executable for the whole suite; each file holds the tests of one law or concept.
add_executable(microcontact_tests
  test_main.cpp
  test_smoke.cpp
)
target_link_libraries(microcontact_tests PRIVATE microcontact::microcontact microcontact_strict Catch2::Catch2)
catch_discover_tests(microcontact_tests PROPERTIES FAIL_REGULAR_EXPRESSION "No tests ran")
