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
# A user's 3D part (docs/laws/spatial.md): offered after the bundled parts of its slot, refused when named like one.
add_test(NAME "Spatial part lists: a user's twisting part named like a bundled one is refused, naming the slot"
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -DCLASH_BUNDLED -I${PROJECT_SOURCE_DIR}/include
                 "-isystem$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>,;-isystem>"
                 ${CMAKE_CURRENT_SOURCE_DIR}/user_part_names.cpp
         COMMAND_EXPAND_LISTS)
set_tests_properties("Spatial part lists: a user's twisting part named like a bundled one is refused, naming the slot"
                     PROPERTIES PASS_REGULAR_EXPRESSION "UserPartName<microcontact::spatial::Slot::twisting, user_part::MyTwisting>")
add_test(NAME "Spatial part lists: a user's twisting part with a new name is offered after the bundled ones"
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -Wall -Wextra -Werror -I${PROJECT_SOURCE_DIR}/include
                 "-isystem$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>,;-isystem>"
                 ${CMAKE_CURRENT_SOURCE_DIR}/user_part_names.cpp
         COMMAND_EXPAND_LISTS)
