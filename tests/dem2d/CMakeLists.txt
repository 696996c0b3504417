add_executable(dem2d_integrator_tests
  test_main.cpp
  test_impact.cpp
  test_wall.cpp
  test_segment.cpp
  test_bonded.cpp
  test_packing.cpp
  test_allocation.cpp
  test_checkpoint.cpp
  test_local_damping.cpp
  test_quoted_declarations.cpp
)
target_link_libraries(dem2d_integrator_tests PRIVATE dem2d formats microcontact::microcontact microcontact_strict Catch2::Catch2)
target_compile_definitions(dem2d_integrator_tests PRIVATE MICROCONTACT_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
catch_discover_tests(dem2d_integrator_tests PROPERTIES FAIL_REGULAR_EXPRESSION "No tests ran")
