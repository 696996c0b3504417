# Run time against error, and the stability sweeps (docs/performance.md, docs/stability.md).
# bench/tradeoffs/run.sh builds these in Release and regenerates every table and plot.
# The host measured is the two-disk one of examples/hosts/pair; the SVG line plots are examples/tools/plot's.
set(tradeoffs_includes ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/examples/hosts/pair
                       ${PROJECT_SOURCE_DIR}/examples/tools/plot)

foreach(program rolling_tradeoffs impact_tradeoffs)
  add_executable(${program} ${program}.cpp)
  target_include_directories(${program} PRIVATE ${tradeoffs_includes})
  target_link_libraries(${program} PRIVATE microcontact::microcontact microcontact_strict benchmark::benchmark)
endforeach()

add_executable(stability_sweep stability_sweep.cpp)
target_include_directories(stability_sweep PRIVATE ${tradeoffs_includes})
target_link_libraries(stability_sweep PRIVATE microcontact::microcontact microcontact_strict)
