# Google Benchmark suite (docs/performance.md). Timings mean something only in an optimised build:
# configure with -DCMAKE_BUILD_TYPE=Release (-O3 -DNDEBUG), no -march, and run bench/run_contact_bench.sh.
find_package(benchmark 1.7 REQUIRED)

if(NOT CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
  message(WARNING "microcontact_bench: CMAKE_BUILD_TYPE is '${CMAKE_BUILD_TYPE}'; build Release for timings")
endif()

add_executable(microcontact_bench bench_contact.cpp)
target_link_libraries(microcontact_bench PRIVATE microcontact::microcontact microcontact_strict benchmark::benchmark)

add_subdirectory(dem2d)      # the speed of a step of examples/hosts/dem2d (docs/integrator.md)
add_subdirectory(tradeoffs)  # run time against error and the stability sweeps: bench/tradeoffs/run.sh
