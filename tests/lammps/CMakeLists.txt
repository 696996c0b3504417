# pair_style microcontact in LAMMPS (docs/lammps.md), CTest label "lammps". The packing comes from bench/lammps.
if(NOT TARGET lammps_packing)
  message(WARNING "tests/lammps needs bench/lammps (MICROCONTACT_BUILD_BENCH=ON): its tests are left out")
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_test(NAME lammps_granular_agreement
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/granular_agreement.sh $<TARGET_FILE:lmp_microcontact>
                 $<TARGET_FILE:lammps_packing> ${CMAKE_CURRENT_BINARY_DIR}/granular_agreement)
set_tests_properties(lammps_granular_agreement PROPERTIES LABELS lammps)

add_test(NAME lammps_mpi_equivalence
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_equivalence.sh $<TARGET_FILE:lmp_microcontact>
                 $<TARGET_FILE:lammps_packing> ${CMAKE_CURRENT_BINARY_DIR}/mpi_equivalence)
set_tests_properties(lammps_mpi_equivalence PROPERTIES LABELS lammps PROCESSORS 2)

add_test(NAME lammps_restart_equivalence
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restart_equivalence.sh $<TARGET_FILE:lmp_microcontact>
                 $<TARGET_FILE:lammps_packing> ${CMAKE_CURRENT_BINARY_DIR}/restart_equivalence)
set_tests_properties(lammps_restart_equivalence PROPERTIES LABELS lammps PROCESSORS 2)

add_executable(lammps_bonded_pair bonded_pair.cpp)
target_link_libraries(lammps_bonded_pair PRIVATE microcontact::microcontact microcontact_strict)
add_test(NAME lammps_bonded_pair
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bonded_pair.sh $<TARGET_FILE:lmp_microcontact>
                 $<TARGET_FILE:lammps_bonded_pair> ${CMAKE_CURRENT_BINARY_DIR}/bonded_pair)
set_tests_properties(lammps_bonded_pair PROPERTIES LABELS lammps)
