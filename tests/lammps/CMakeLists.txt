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
  # --export-lammps refuses what pair_style microcontact cannot do: exit status 2, the option named.
  add_test(NAME lammps_biaxial_export_bad_option
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:biaxial> "-DARGS=--eq12;cancelled;--export-lammps;never"
                   -DSTATUS=2 "-DMESSAGE=option --export-lammps: pair_style microcontact has Eq. 12 as printed only"
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/never -P ${PROJECT_SOURCE_DIR}/tests/biaxial/expect_failure.cmake)
  set_tests_properties(lammps_biaxial_export_bad_option PROPERTIES LABELS lammps)
else()
  message(STATUS "tests/lammps: no examples/biaxial target, the lammps_biaxial tests left out")
endif()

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

