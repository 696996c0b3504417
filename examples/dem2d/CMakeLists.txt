# The reference 2D integrator: a header-only library of its own (docs/integrator.md).
add_library(dem2d INTERFACE)
target_include_directories(dem2d INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dem2d INTERFACE microcontact::microcontact)

# Speed of a step (docs/integrator.md): built with the benchmarks.
if(MICROCONTACT_BUILD_BENCH)
  find_package(benchmark 1.7 REQUIRED)
  add_executable(dem2d_bench bench/bench_world.cpp)
  target_link_libraries(dem2d_bench PRIVATE dem2d microcontact_strict benchmark::benchmark)
endif()
