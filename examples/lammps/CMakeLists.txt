# LAMMPS as a host of the laws (docs/lammps.md): the driver lmp_microcontact, Debian's liblammps with our
# pair_style microcontact and its history fix added to the style maps. Needs examples/lammps/install-deps.sh.
find_package(LAMMPS REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)

# liblammps-dev's headers include <fmt/format.h>, which only LAMMPS's own source ships: with Debian's LAMMPS,
# fetch-fmt.sh takes it from the matching source package; with a LAMMPS of your own, name its src/ folder.
set(LAMMPS_FMT_DIR "" CACHE PATH "folder holding LAMMPS's bundled fmt/format.h (empty: fetch Debian's)")
set(lammps_fmt ${LAMMPS_FMT_DIR})
if(NOT lammps_fmt)
  set(lammps_fmt ${CMAKE_CURRENT_BINARY_DIR}/lammps-fmt)
  execute_process(COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fetch-fmt.sh ${lammps_fmt} RESULT_VARIABLE fetched)
  if(NOT fetched EQUAL 0)
    message(FATAL_ERROR "examples/lammps: no fmt headers for LAMMPS (examples/lammps/fetch-fmt.sh)")
  endif()
endif()

add_executable(lmp_microcontact lmp_microcontact.cpp pair_microcontact.cpp fix_microcontact_history.cpp
                                compute_microcontact.cpp fix_microcontact_wall.cpp fix_microcontact_damping.cpp)
target_include_directories(lmp_microcontact SYSTEM PRIVATE ${lammps_fmt})
target_link_libraries(lmp_microcontact PRIVATE microcontact::microcontact microcontact_strict LAMMPS::lammps)
