# Numerical-stability stress tests (docs/stability.md). One executable; the long sweeps are the
# Catch tests tagged [long] and carry the CTest label "long" (CI runs `ctest -LE long`). One label each:
# catch_discover_tests passes PROPERTIES through unquoted, so a list "a;b" would not survive.
add_executable(microcontact_stability_tests
  test_main.cpp
  test_time_step.cpp
  test_impact.cpp
  test_drift.cpp
  test_extremes.cpp
  test_softening.cpp
  test_spatial.cpp
)
# The scenes under test are the two-body host of examples/hosts/pair (disks and spheres).
target_include_directories(microcontact_stability_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples/hosts/pair)
target_link_libraries(microcontact_stability_tests PRIVATE microcontact::microcontact dem2d microcontact_strict
                                                           Catch2::Catch2)
catch_discover_tests(microcontact_stability_tests TEST_SPEC "~[long]"
                     PROPERTIES FAIL_REGULAR_EXPRESSION "No tests ran" LABELS stability)
catch_discover_tests(microcontact_stability_tests TEST_SPEC "[long]"
                     PROPERTIES FAIL_REGULAR_EXPRESSION "No tests ran" LABELS long)
