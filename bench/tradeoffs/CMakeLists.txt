# Run time against error, and the stability sweeps (docs/performance.md, docs/stability.md).
# bench/tradeoffs/run.sh builds these in Release and regenerates every table and plot.
# The two-disk scenes come from tests/stability (pair_stepper.hpp, pair_scenes.hpp); the SVG line
# plots reuse examples/biaxial/plot.hpp.
set(tradeoffs_includes ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/stability
                       ${PROJECT_SOURCE_DIR}/examples/biaxial)

foreach(program rolling_tradeoffs impact_tradeoffs)
  add_executable(${program} ${program}.cpp)
  target_include_directories(${program} PRIVATE ${tradeoffs_includes})
  target_link_libraries(${program} PRIVATE microcontact::microcontact microcontact_strict benchmark::benchmark)
endforeach()

add_executable(stability_sweep stability_sweep.cpp)
target_include_directories(stability_sweep PRIVATE ${tradeoffs_includes})
target_link_libraries(stability_sweep PRIVATE microcontact::microcontact microcontact_strict)
