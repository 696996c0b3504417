add_executable(microcontact_law_tests
  test_normal.cpp
  test_tangential.cpp
  test_rolling_plastic.cpp
  test_rolling_simplified.cpp
  test_rolling_nonlinear.cpp
  test_energy_equivalence.cpp
  test_energy.cpp
  test_damping.cpp
  test_bond_strength.cpp
  test_state.cpp
  test_validation.cpp
  test_precision.cpp
  test_kinematics.cpp
  test_time_step.cpp
  test_parts.cpp
)
target_link_libraries(microcontact_law_tests PRIVATE microcontact::microcontact microcontact_strict Catch2::Catch2WithMain)
catch_discover_tests(microcontact_law_tests PROPERTIES FAIL_REGULAR_EXPRESSION "No tests ran")

# The -ffast-math pitfall (docs/laws/bond_strength.md): its own executable, since one program must
# not compile the same inline functions with different floating-point flags.
add_executable(microcontact_law_fast_math_tests test_fast_math.cpp)
set_source_files_properties(test_fast_math.cpp PROPERTIES COMPILE_OPTIONS -ffast-math)
target_link_libraries(microcontact_law_fast_math_tests
  PRIVATE microcontact::microcontact microcontact_strict Catch2::Catch2WithMain)
catch_discover_tests(microcontact_law_fast_math_tests PROPERTIES FAIL_REGULAR_EXPRESSION "No tests ran")
