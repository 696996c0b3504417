# LAMMPS as a host of the laws (docs/lammps.md): the driver lmp_microcontact, Debian's liblammps with our
# pair_style microcontact and its history fix added to the style maps. Needs examples/lammps/install-deps.sh.
find_package(LAMMPS REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)

# liblammps-dev's headers include <fmt/format.h>, which only LAMMPS's own source ships.
set(lammps_fmt ${CMAKE_CURRENT_BINARY_DIR}/lammps-fmt)
execute_process(COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fetch-fmt.sh ${lammps_fmt} RESULT_VARIABLE fetched)
if(NOT fetched EQUAL 0)
  message(FATAL_ERROR "examples/lammps: no fmt headers for LAMMPS (examples/lammps/fetch-fmt.sh)")
endif()

add_executable(lmp_microcontact lmp_microcontact.cpp pair_microcontact.cpp fix_microcontact_history.cpp
                                compute_microcontact.cpp)
target_include_directories(lmp_microcontact SYSTEM PRIVATE ${lammps_fmt})
target_link_libraries(lmp_microcontact PRIVATE microcontact::microcontact microcontact_strict LAMMPS::lammps)
