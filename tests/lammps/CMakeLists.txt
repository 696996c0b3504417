# pair_style microcontact in LAMMPS (docs/lammps.md), CTest label "lammps". The packing comes from bench/lammps.

# The biaxial test in LAMMPS against examples/biaxial (examples/lammps/in.biaxial.lmp).
if(TARGET biaxial)
  add_test(NAME lammps_biaxial_agreement
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/biaxial_agreement.sh $<TARGET_FILE:lmp_microcontact>
                   $<TARGET_FILE:biaxial> ${CMAKE_CURRENT_BINARY_DIR}/biaxial_agreement)
  set_tests_properties(lammps_biaxial_agreement PROPERTIES LABELS lammps PROCESSORS 2)
  add_test(NAME lammps_biaxial_restart
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/biaxial_restart.sh $<TARGET_FILE:lmp_microcontact>
                   $<TARGET_FILE:biaxial> ${CMAKE_CURRENT_BINARY_DIR}/biaxial_restart)
  set_tests_properties(lammps_biaxial_restart PROPERTIES LABELS lammps)
else()
  message(STATUS "tests/lammps: no examples/biaxial target, the lammps_biaxial tests left out")
endif()

# A strength the pair style does not know is refused, with the forms it knows.
add_test(NAME lammps_pair_bad_strength
         COMMAND lmp_microcontact -in ${CMAKE_CURRENT_SOURCE_DIR}/bad_strength.lmp -log none)
set_tests_properties(lammps_pair_bad_strength PROPERTIES LABELS lammps PASS_REGULAR_EXPRESSION
                     "strength eq12[|]eq12/cancelled[|]eq12/held v_strain, not eq12/bogus")

if(NOT TARGET lammps_packing)
  message(WARNING "tests/lammps needs bench/lammps (MICROCONTACT_BUILD_BENCH=ON): its tests are left out")
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# The tests on the packing of bench/lammps: each script's name, and the MPI processes it runs on.
foreach(case "granular_agreement;1" "mpi_equivalence;2" "restart_equivalence;2")
  list(GET case 0 name)
  list(GET case 1 processes)
  add_test(NAME lammps_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh $<TARGET_FILE:lmp_microcontact> $<TARGET_FILE:lammps_packing>
                   ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(lammps_${name} PROPERTIES LABELS lammps PROCESSORS ${processes})
endforeach()

add_executable(lammps_bonded_pair bonded_pair.cpp)
target_link_libraries(lammps_bonded_pair PRIVATE microcontact::microcontact microcontact_strict)
add_test(NAME lammps_bonded_pair
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bonded_pair.sh $<TARGET_FILE:lmp_microcontact>
                 $<TARGET_FILE:lammps_bonded_pair> ${CMAKE_CURRENT_BINARY_DIR}/bonded_pair)
set_tests_properties(lammps_bonded_pair PROPERTIES LABELS lammps)

