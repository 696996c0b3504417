# pair_style microcontact in LAMMPS (docs/lammps.md), CTest label "lammps". The packing comes from examples/hosts/lammps. The
# tests run `lmp` as examples/hosts/lammps says (MICROCONTACT_LAMMPS_ROUTE): the driver lmp_microcontact, or a LAMMPS's own
# lmp with the plugin loaded. The target lammps_tests builds what they need.
get_property(lmp GLOBAL PROPERTY microcontact_lmp)
get_property(lmp_target GLOBAL PROPERTY microcontact_lmp_target)
add_custom_target(lammps_tests DEPENDS ${lmp_target})

# The biaxial test in LAMMPS against examples/apps/biaxial (examples/hosts/lammps/in.biaxial.lmp).
if(TARGET biaxial)
  add_dependencies(lammps_tests biaxial)
  add_test(NAME lammps_biaxial_agreement
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/biaxial_agreement.sh ${lmp} $<TARGET_FILE:biaxial>
                   ${CMAKE_CURRENT_BINARY_DIR}/biaxial_agreement)
  set_tests_properties(lammps_biaxial_agreement PROPERTIES LABELS lammps PROCESSORS 2)
  add_test(NAME lammps_biaxial_restart
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/biaxial_restart.sh ${lmp} $<TARGET_FILE:biaxial>
                   ${CMAKE_CURRENT_BINARY_DIR}/biaxial_restart)
  set_tests_properties(lammps_biaxial_restart PROPERTIES LABELS lammps)
else()
  message(STATUS "tests/lammps: no examples/apps/biaxial target, the lammps_biaxial tests left out")
endif()

# Bad arguments and settings, each refused with its message (in.refused.lmp with refused/CASE.lmp): name, case,
# units, what the message must say.
foreach(refusal
        "units_lj;default;lj;requires units si .*not units lj"
        "wall_units_lj;wall;lj;fix microcontact/wall requires units si"
        "wall_kn_zero;wall_kn;si;fix microcontact/wall: invalid parameter 'kn' = 0: must be finite and > 0"
        "damping_alpha;damping_alpha;si;fix microcontact/damping: ALPHA: invalid parameter 'damping' = 1: must be in .0, 1[)]"
        "cutoff;cutoff;si;cutoff must be >= 0"
        "partners;partners;si;partners must be at least 1"
        "history_words;history_words;si;Expected integer parameter instead of 'abc'"
        "history_usage;history_usage;si;fix ID group microcontact/history WORDS PARTNERS"
        "unbonded_install;unbonded_install;si;bond install: the law of pair_style microcontact .* has no bonded part"
        "rnb_form;rnb_form;si;rnb 'bogus' is not a form of Eq. 12: printed[|]cancelled[|]held"
        "rnb_negative;rnb_negative;si;invalid parameter 'rnb' = -5: must be finite and >= 0"
        "rnb_twice;rnb_twice;si;keyword rnb is given twice"
        "rnb_variable_negative;rnb_variable_negative;si;rnb v_R_nb: invalid parameter 'rnb' = -1: must be finite and >= 0"
        "mu_negative;mu_negative;si;invalid parameter 'mu' = -0.1: must be finite and >= 0"
        "unread_zeta;unread_zeta;si;parameter 'zeta_n' is not read by the law .*damping=none [(]it is read by damping=viscous[)]"
        "unread_rtb;unread_rtb;si;parameter 'rtb' is not read by the law .*tangential=coulomb.* [(]it is read by tangential=bonded[|]softening[)]"
        "narrow_box;narrow;si;periodic box is 0.010* m wide in x, narrower than twice the reach of a listed pair"
        "compute_group;compute_group;si;compute microcontact: group one is not all"
        "pair_coeff_types;pair_coeff_types;si;pair_coeff for microcontact: pair_coeff [*] [*] [(]the law is set by pair_style[)]"
        "min_cg;min_cg;si;min_style cg needs a pair energy, which this style does not give")
  list(GET refusal 0 name)
  list(GET refusal 1 case)
  list(GET refusal 2 units)
  list(GET refusal 3 message)
  add_test(NAME lammps_refused_${name}
           COMMAND ${lmp} -in ${CMAKE_CURRENT_SOURCE_DIR}/in.refused.lmp -var case
                   ${CMAKE_CURRENT_SOURCE_DIR}/refused/${case}.lmp -var units ${units}
                   -var here ${CMAKE_CURRENT_SOURCE_DIR} -log none)
  set_tests_properties(lammps_refused_${name} PROPERTIES LABELS lammps PASS_REGULAR_EXPRESSION "${message}")
endforeach()
# pair_style microcontact in dimension 3 (the 3D laws on spheres) and 2: a keyword or part of the other dimension is
# refused, as are the fixes of 2D only; the default 3D law runs. Name, case, dimension, what the message must say.
foreach(refusal
        "width_3d;width_3d;3;keyword width is of the 2D laws only, and this simulation is dimension 3"
        "softening_3d;softening_3d;3;normal softening is not offered in dimension 3: give one of linear[|]bonded"
        "twisting_2d;twisting_2d;2;keyword twisting is of the 3D laws only, and this simulation is dimension 2"
        "bond_radius_2d;bond_radius_2d;2;keyword bond_radius is of the 3D laws only, and this simulation is dimension 2"
        "unread_bond_radius_3d;unread_bond_radius_3d;3;parameter 'bond_radius' is not read by the law .*twisting=none"
        "wall_3d;wall_3d;3;fix microcontact/wall is for 2D disks [(]dimension 2[)], not dimension 3: .*fix wall/gran"
        "damping_3d;damping_3d;3;fix microcontact/damping is for 2D disks [(]dimension 2[)], not dimension 3: .*fix viscous"
        "none_3d;default;3;Loop time of")
  list(GET refusal 0 name)
  list(GET refusal 1 case)
  list(GET refusal 2 dimension)
  list(GET refusal 3 message)
  add_test(NAME lammps_refused_${name}
           COMMAND ${lmp} -in ${CMAKE_CURRENT_SOURCE_DIR}/in.refused.lmp -var case
                   ${CMAKE_CURRENT_SOURCE_DIR}/refused/${case}.lmp -var dimension ${dimension}
                   -var here ${CMAKE_CURRENT_SOURCE_DIR} -log none)
  set_tests_properties(lammps_refused_${name} PROPERTIES LABELS lammps PASS_REGULAR_EXPRESSION "${message}")
endforeach()
# minimize with fire runs (the refusal of cg is not of every min_style).
add_test(NAME lammps_refused_min_fire
         COMMAND ${lmp} -in ${CMAKE_CURRENT_SOURCE_DIR}/in.refused.lmp -var case
                 ${CMAKE_CURRENT_SOURCE_DIR}/refused/min_fire.lmp -var here ${CMAKE_CURRENT_SOURCE_DIR} -log none)
set_tests_properties(lammps_refused_min_fire PROPERTIES LABELS lammps PASS_REGULAR_EXPRESSION
                     "Stopping criterion = ")
# The histories are keyed by atom IDs: atom_modify id no is refused.
add_test(NAME lammps_refused_ids
         COMMAND ${lmp} -in ${CMAKE_CURRENT_SOURCE_DIR}/in.refused.lmp -var case
                 ${CMAKE_CURRENT_SOURCE_DIR}/refused/ids.lmp -var ids no -var here ${CMAKE_CURRENT_SOURCE_DIR} -log none)
set_tests_properties(lammps_refused_ids PROPERTIES LABELS lammps PASS_REGULAR_EXPRESSION
                     "pair_style microcontact requires atom IDs [(]not atom_modify id no[)]")
# The default law in units si runs: the refusals above are not of everything.
add_test(NAME lammps_refused_none
         COMMAND ${lmp} -in ${CMAKE_CURRENT_SOURCE_DIR}/in.refused.lmp -var case
                 ${CMAKE_CURRENT_SOURCE_DIR}/refused/default.lmp -log none)
set_tests_properties(lammps_refused_none PROPERTIES LABELS lammps PASS_REGULAR_EXPRESSION "Loop time of")

# Without cutoff the pair style's list is LAMMPS's size-based one (r_i + r_j plus the skin), with one the plain one.
add_test(NAME lammps_size_list COMMAND ${lmp} -in ${CMAKE_CURRENT_SOURCE_DIR}/in.size_list.lmp -var style " " -log none)
set_tests_properties(lammps_size_list PROPERTIES LABELS lammps PASS_REGULAR_EXPRESSION "Total # of neighbors = 0\n")
add_test(NAME lammps_size_list_cutoff
         COMMAND ${lmp} -in ${CMAKE_CURRENT_SOURCE_DIR}/in.size_list.lmp -var style "cutoff 5e-3" -log none)
set_tests_properties(lammps_size_list_cutoff PROPERTIES LABELS lammps PASS_REGULAR_EXPRESSION
                     "Total # of neighbors = 1\n")

# Ordinary workflows on a small bonded patch (workflows.sh): each gives the answer without it or is refused.
foreach(case "compress;2" "restart;1" "hybrid;1" "unfix;1" "evaporate;2" "multi;2" "pour;1" "data;2" "balance;2" "processes;2")
  list(GET case 0 name)
  list(GET case 1 processes)
  add_test(NAME lammps_workflow_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/workflows.sh ${lmp} ${CMAKE_CURRENT_BINARY_DIR}/workflow_${name} ${name})
  set_tests_properties(lammps_workflow_${name} PROPERTIES LABELS lammps PROCESSORS ${processes})
endforeach()

# With dashpots the energy budget closes to second order in the time step.
add_test(NAME lammps_dashpot_order
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dashpot_order.sh ${lmp} ${CMAKE_CURRENT_BINARY_DIR}/dashpot_order)
set_tests_properties(lammps_dashpot_order PROPERTIES LABELS lammps)

# A bonded pair pulled out of the neighbour list's range breaks in tension, its energy booked.
add_test(NAME lammps_stretch COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stretch.sh ${lmp} ${CMAKE_CURRENT_BINARY_DIR}/stretch)
set_tests_properties(lammps_stretch PROPERTIES LABELS lammps)

# Dimension 3: a bonded pair of spheres pulled apart, bent and twisted breaks at the strengths of
# docs/laws/spatial.md, its energy budget closing (bonded_pair_3d.sh).
add_test(NAME lammps_bonded_pair_3d
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bonded_pair_3d.sh ${lmp} ${CMAKE_CURRENT_BINARY_DIR}/bonded_pair_3d)
set_tests_properties(lammps_bonded_pair_3d PROPERTIES LABELS lammps)

# Dimension 3: a small bonded packing of spheres on 2 processes and continued from a restart file gives the loads of
# one uninterrupted process within 1e-9 (packing_3d.sh).
add_test(NAME lammps_packing_3d
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packing_3d.sh ${lmp} ${CMAKE_CURRENT_BINARY_DIR}/packing_3d)
set_tests_properties(lammps_packing_3d PROPERTIES LABELS lammps PROCESSORS 2)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_dependencies(lammps_tests lammps_packing)

# The tests on the packing of examples/hosts/lammps (lammps_packing): each script's name, and the MPI processes it runs on.
foreach(case "granular_agreement;1" "mpi_equivalence;2" "restart_equivalence;2")
  list(GET case 0 name)
  list(GET case 1 processes)
  add_test(NAME lammps_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh ${lmp} $<TARGET_FILE:lammps_packing>
                   ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(lammps_${name} PROPERTIES LABELS lammps PROCESSORS ${processes})
endforeach()

add_executable(lammps_bonded_pair bonded_pair.cpp)
target_link_libraries(lammps_bonded_pair PRIVATE microcontact::microcontact microcontact_strict)
add_dependencies(lammps_tests lammps_bonded_pair)
add_test(NAME lammps_bonded_pair
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bonded_pair.sh ${lmp} $<TARGET_FILE:lammps_bonded_pair>
                 ${CMAKE_CURRENT_BINARY_DIR}/bonded_pair)
set_tests_properties(lammps_bonded_pair PROPERTIES LABELS lammps)

# Every shell command of the LAMMPS pages runs (docs_commands.py): the build commands configure a Release build
# without -Werror, the runs succeed; those of the plugin route only in the plugin route's build.
if(TARGET biaxial)
  set(lammps_src "")
  if(MICROCONTACT_LAMMPS_ROUTE STREQUAL "plugin")
    get_filename_component(lammps_src "${LAMMPS_DIR}/../../../.." ABSOLUTE)
  endif()
  add_test(NAME lammps_docs_commands
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs_commands.py ${lmp} $<TARGET_FILE:biaxial>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/docs_commands ${lammps_src})
  set_tests_properties(lammps_docs_commands PROPERTIES LABELS lammps PROCESSORS 2)
endif()

# A user's own part and its parameter (tests/laws/user_part: HertzNormal, K_h) reach the pair style with no edit of
# ours (docs/laws/parts.md): the driver built with MICROCONTACT_USER_PARTS runs its law and refuses K_h elsewhere.
find_package(LAMMPS REQUIRED)  # as examples/hosts/lammps found it (its imported target is that folder's)
get_property(driver_sources GLOBAL PROPERTY microcontact_lmp_sources)
get_property(driver_includes GLOBAL PROPERTY microcontact_lmp_includes)
add_executable(lmp_microcontact_user_part ${driver_sources})
target_include_directories(lmp_microcontact_user_part SYSTEM PRIVATE ${driver_includes})
target_compile_definitions(lmp_microcontact_user_part PRIVATE
                           MICROCONTACT_USER_PARTS="${PROJECT_SOURCE_DIR}/tests/laws/user_part/user_parts.hpp")
target_link_libraries(lmp_microcontact_user_part PRIVATE dem2d lammps_law_units microcontact::microcontact
                                                         microcontact_strict LAMMPS::lammps)
add_dependencies(lammps_tests lmp_microcontact_user_part)
foreach(case "hertz;pair_style microcontact normal hertz tangential coulomb rolling none kh 2e11;Loop time of"
        "hertz_linear;pair_style microcontact normal linear kh 2e11;parameter 'kh' is not read by the law normal=linear .*[(]it is read by normal=hertz[)]")
  list(GET case 0 name)
  list(GET case 1 command)
  list(GET case 2 message)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/user_part_${name}.lmp "${command}\npair_coeff * *\n")
  add_test(NAME lammps_user_part_${name}
           COMMAND $<TARGET_FILE:lmp_microcontact_user_part> -in ${CMAKE_CURRENT_SOURCE_DIR}/in.refused.lmp -var case
                   ${CMAKE_CURRENT_BINARY_DIR}/user_part_${name}.lmp -log none)
  set_tests_properties(lammps_user_part_${name} PROPERTIES LABELS lammps PASS_REGULAR_EXPRESSION "${message}")
endforeach()
