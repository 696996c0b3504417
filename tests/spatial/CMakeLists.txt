add_executable(microcontact_spatial_tests
  test_section.cpp
  test_tangential.cpp
  test_rolling.cpp
  test_twisting.cpp
  test_bond.cpp
  test_objectivity.cpp
  test_energy.cpp
  test_planar.cpp
  test_kinematics.cpp
  test_validation.cpp
  test_state.cpp
  test_time_step.cpp
  test_damping.cpp
  test_rolling_nonlinear.cpp
  test_part_list.cpp
)
target_link_libraries(microcontact_spatial_tests PRIVATE microcontact::microcontact microcontact_strict Catch2::Catch2WithMain)
catch_discover_tests(microcontact_spatial_tests PROPERTIES FAIL_REGULAR_EXPRESSION "No tests ran")
# The planar restriction compares with the 2D laws through their test driver.
target_include_directories(microcontact_spatial_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../laws)
