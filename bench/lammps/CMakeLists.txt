# Side by side with LAMMPS (docs/performance.md): the shared packing and the comparison tool (lammps_packing),
# and the force-loop benchmark (lammps_pair_bench). bench/lammps/run.sh runs both codes.
# Standalone too: cmake -S bench/lammps -B <build> (adds the library from the repository root).
if(NOT TARGET microcontact::microcontact)
  cmake_minimum_required(VERSION 3.21)
  project(microcontact_lammps LANGUAGES CXX)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. microcontact)
endif()

find_package(benchmark 1.7 REQUIRED)

add_executable(lammps_packing packing_forces.cpp)
target_link_libraries(lammps_packing PRIVATE microcontact::microcontact microcontact_strict)

add_executable(lammps_pair_bench pair_bench.cpp)
target_link_libraries(lammps_pair_bench PRIVATE microcontact::microcontact microcontact_strict benchmark::benchmark)
