# tests/biaxial: the grading and placement units, and the biaxial example end to end (quick mode).
add_executable(biaxial_unit_tests test_grading.cpp test_behaviour.cpp test_options.cpp)
target_include_directories(biaxial_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples/apps/biaxial ${PROJECT_SOURCE_DIR}/examples/tools/plot)
target_link_libraries(biaxial_unit_tests PRIVATE dem2d formats microcontact::microcontact microcontact_strict Catch2::Catch2WithMain)
target_compile_definitions(biaxial_unit_tests PRIVATE MICROCONTACT_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
catch_discover_tests(biaxial_unit_tests PROPERTIES FAIL_REGULAR_EXPRESSION "No tests ran")

if(TARGET biaxial)
  set(expect_failure ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(quick_out ${CMAKE_CURRENT_BINARY_DIR}/quick)
  # Runs the whole test on a small sample, then checks its files (check_outputs.py).
  add_test(NAME biaxial.quick.run COMMAND $<TARGET_FILE:biaxial> --quick
                                          --out ${quick_out})
  set_tests_properties(biaxial.quick.run PROPERTIES FIXTURES_SETUP biaxial_quick TIMEOUT 600)
  add_test(NAME biaxial.quick.outputs COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.py
                                              ${quick_out} 0.01 1e-3)
  set_tests_properties(biaxial.quick.outputs PROPERTIES FIXTURES_REQUIRED biaxial_quick)
  # The same between segmented side walls, each segment on its own servo (sigma_3, their mean, held after the peak).
  add_test(NAME biaxial.quick.segmented.run COMMAND $<TARGET_FILE:biaxial> --quick --side-walls segmented
                                                    --out ${quick_out}_segmented)
  set_tests_properties(biaxial.quick.segmented.run PROPERTIES FIXTURES_SETUP biaxial_quick_segmented TIMEOUT 600)
  add_test(NAME biaxial.quick.segmented.outputs COMMAND Python3::Interpreter
                                                        ${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.py
                                                        ${quick_out}_segmented 0.01 1e-3)
  set_tests_properties(biaxial.quick.segmented.outputs PROPERTIES FIXTURES_REQUIRED biaxial_quick_segmented)
  # A run stopped sooner has the same rows as the first part of a longer one (check_prefix.py).
  add_test(NAME biaxial.quick.shorter_run COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_prefix.py
                                                  $<TARGET_FILE:biaxial> ${quick_out} ${quick_out}_to2)
  set_tests_properties(biaxial.quick.shorter_run PROPERTIES FIXTURES_REQUIRED biaxial_quick)
  # Bad options: exit status 2 and a message that names the option.
  foreach(case "--rolling;sideways;--rolling" "--eta;-1;--eta" "--particles;12.5;--particles" "--frobnicate;;--frobnicate"
          "--dt-fraction;2;--dt-fraction" "--rnb;-3;--rnb" "--seed;-3;--seed" "--mu;abc;--mu"
          "--dt-fraction;0.5;--dt-fraction: 0.5 is beyond the largest fraction measured stable, 0.3 (add --force"
          "--prepare-dt-fraction;1;--prepare-dt-fraction: 1 is beyond" "--seed;99999999999999999999999;--seed"
          "--seed;+5;--seed" "--floaters;shrink;--floaters: 'shrink' must be one of delete|grow|keep"
          "--compaction-friction;-0.1;--compaction-friction"
          "--side-walls;membrane;--side-walls: 'membrane' must be one of rigid|segmented"
          "--side-segments;1;--side-segments: '1' must be an integer in [2, 40]"
          "--side-segments;41;--side-segments: '41' must be an integer in [2, 40]"
          "--side-segments;4.5;--side-segments: '4.5' must be an integer in [2, 40]" "--eta;1e308;option --eta (K_n = eta x K_s): invalid parameter 'kn' = inf")
    list(GET case 0 option)
    list(GET case 1 value)
    list(GET case 2 named)
    string(REGEX REPLACE "[^a-z0-9]" "" id "${option}${value}")
    add_test(NAME biaxial.bad_option.${id}
             COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:biaxial> "-DARGS=${option};${value}" -DSTATUS=2
                     -DMESSAGE=${named} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/never -P ${expect_failure})
  endforeach()
  # The prepared sample (floating disks treated by the rule, confinement converged) over seeds, mu, eta,
  # the floater rules and counts and a frictionless compaction.
  foreach(case "seed1;--seed;1" "seed2;--seed;2" "mu01;--mu;0.1" "mu05_seed3;--mu;0.5;--seed;3" "eta15;--eta;1.5"
          "grow;--floaters;grow" "keep;--floaters;keep"
          "compaction0;--compaction-friction;0")
    list(POP_FRONT case id)
    add_test(NAME biaxial.preparation.${id}
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_preparation.py $<TARGET_FILE:biaxial>
                     ${CMAKE_CURRENT_BINARY_DIR}/preparation_${id} --quick ${case})
    set_tests_properties(biaxial.preparation.${id} PROPERTIES TIMEOUT 300)
  endforeach()
  # A confinement that does not converge stops the run: exit 5, a message, nothing sheared.
  # (No damping and one window: the unbalanced-force ratio cannot fall below 1 % in it.)
  add_test(NAME biaxial.preparation.not_converged
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:biaxial> "-DARGS=--quick;--damping;0;--confinement-steps;2000"
                   -DSTATUS=5 "-DMESSAGE=biaxial: preparation failed, nothing sheared: the confinement did not converge in 2000 steps"
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/not_converged -P ${expect_failure})
  # Interruptions (interruptions.py): resumed runs equal one never stopped; the result set is complete or absent.
  foreach(mode resume result-set)
    add_test(NAME biaxial.interruptions.${mode}
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/interruptions.py ${mode} $<TARGET_FILE:biaxial>
                     ${CMAKE_CURRENT_BINARY_DIR}/interruptions_${mode})
    set_tests_properties(biaxial.interruptions.${mode} PROPERTIES TIMEOUT 300)
  endforeach()
  # The same between segmented side walls: the segments, their servos and their pictures continue bit for bit.
  add_test(NAME biaxial.interruptions.resume_segmented
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/interruptions.py resume $<TARGET_FILE:biaxial>
                   ${CMAKE_CURRENT_BINARY_DIR}/interruptions_resume_segmented --side-walls segmented)
  set_tests_properties(biaxial.interruptions.resume_segmented PROPERTIES TIMEOUT 300)
  # Bad command lines of several arguments, and options whose derived rate, step count or overlap
  # cannot give a result: exit 2, the options named, nothing left (ID|ARGS separated by commas|MESSAGE).
  foreach(case
      "inertial1e300|--quick,--particles,100,--inertial-number,1e-300|options --inertial-number, --strain-end and --confining (1e-300,"
      "strainend1e13|--quick,--particles,100,--strain-end,1e-13|option --strain-end: 1e-13 is too small a strain for this run"
      "confining1e300|--quick,--particles,100,--confining,1e300|options --confining and --eta (1e+300 MPa"
      "eta1e300|--quick,--particles,100,--eta,1e-300|the confinement needs overlaps of"
      "floatconfining1e30|--quick,--particles,100,--scalar,float,--confining,1e30|options --confining and --eta (1e+30 MPa"
      "seedtwice|--seed,1,--seed,2|option --seed is given twice: give each option once"
      "betawidth|--beta,1,--width,1e-4|options --width and --beta both set the contact width B: give one"
      "outoption|--out,--quick|option --out: '--quick' is not a folder's name (a folder whose name starts with '-' is written ./--quick)"
      "dtdigits|--dt-fraction,0.30000000000000004|option --dt-fraction: 0.30000000000000004 is beyond the largest fraction measured stable, 0.3 (add --force"
      "dtfraction1e9|--quick,--dt-fraction,1e-9|option --dt-fraction: 1e-09 makes the shearing take"
      "gfbonded|--gf_n,2|option --gf_n: G_f^n is not read by --bond bonded --rolling simplified (it is read by --bond softening)"
      "segmentsrigid|--side-segments,8|option --side-segments: the segments are read by --side-walls segmented only"
      "segmentsrigidnamed|--side-walls,rigid,--side-segments,8|option --side-segments: the segments are read by")
    string(REGEX MATCH "^([^|]*)\\|([^|]*)\\|(.*)$" matched "${case}")
    string(REPLACE "," ";" args "${CMAKE_MATCH_2}")
    add_test(NAME biaxial.bad_option.${CMAKE_MATCH_1}
             COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:biaxial> "-DARGS=${args}" -DSTATUS=2
                     "-DMESSAGE=${CMAKE_MATCH_3}" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/never -P ${expect_failure})
  endforeach()
  # A folder's name too long for the file system: refused naming --out, before the work.
  string(REPEAT "x" 250 long_name)
  add_test(NAME biaxial.bad_option.longout
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:biaxial> "-DARGS=--quick" -DSTATUS=2
                   "-DMESSAGE=option --out: the name 'xxxx" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${long_name}
                   -P ${expect_failure})
  # Lose nothing, report the truth (lose_nothing.py, docs/robustness.md): each case on a small sample.
  foreach(case float-rate export-inside-out foreign-summary symlink-out commit-kill partial-folders
          changed-parameters other-build mount-point)
    add_test(NAME biaxial.lose_nothing.${case}
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/lose_nothing.py ${case} $<TARGET_FILE:biaxial>
                     ${CMAKE_CURRENT_BINARY_DIR}/lose_nothing_${case})
    set_tests_properties(biaxial.lose_nothing.${case} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
  endforeach()
  # The result-set protocol (protocol.py, docs/robustness.md): each case on a small sample. The shim makes
  # the writes to one file fail with ENOSPC, as a full disk does.
  add_library(biaxial_fail_write MODULE fail_write.cpp)
  target_link_libraries(biaxial_fail_write PRIVATE ${CMAKE_DL_LIBS})
  foreach(case beside-folders failed-write export-path resume-file-type cross-fs signals kernel-lock kernel-paths
          closed-stderr interruption-strain)
    add_test(NAME biaxial.protocol.${case}
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/protocol.py ${case} $<TARGET_FILE:biaxial>
                     ${CMAKE_CURRENT_BINARY_DIR}/protocol_${case} $<TARGET_FILE:biaxial_fail_write>)
    set_tests_properties(biaxial.protocol.${case} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
  endforeach()
  # An unstable run (forced past the stable step) fails its own check: exit 3, its outputs kept.
  add_test(NAME biaxial.self_check.unstable
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:biaxial>
                   "-DARGS=--prepare-dt-fraction;0.2;--dt-fraction;1;--force;--particles;200;--strain-end;0.01"
                   -DSTATUS=3 "-DMESSAGE=biaxial: self-check failed: " -DKEPT=summary.json
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/unstable -P ${expect_failure})
  set_tests_properties(biaxial.self_check.unstable PROPERTIES TIMEOUT 300)
  # docs/biaxial.md's options are the program's --help (check_help.py).
  add_test(NAME biaxial.docs.help COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/check_help.py
                                          $<TARGET_FILE:biaxial> ${PROJECT_SOURCE_DIR}/docs/biaxial.md)
endif()

# The numbers of docs/biaxial.md and performance.md are filled from the committed default run (examples/tools/formats/fill_docs.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(fill_docs ${PROJECT_SOURCE_DIR}/examples/tools/formats/fill_docs.py)
foreach(page biaxial performance)
  add_test(NAME biaxial.docs.numbers.${page}
           COMMAND Python3::Interpreter ${fill_docs} --check ${PROJECT_SOURCE_DIR}/docs/img/biaxial/summary.json
                   ${PROJECT_SOURCE_DIR}/docs/${page}.md)
endforeach()
# The calibration's step (examples/studies/calibrate.py) on peaks with a known answer.
add_test(NAME biaxial.calibrate.step COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_calibrate.py)
# docs/softening_study.md and its figures are what examples/studies/softening.py writes from the committed runs
# (docs/img/softening/runs), and its measures on runs with a known answer.
add_test(NAME softening.study.page COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/examples/studies/softening.py
                                           --check ${PROJECT_SOURCE_DIR}/docs)
add_test(NAME softening.study.measures COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_softening_study.py)

# The options built with a user's own normal parts (MICROCONTACT_USER_PARTS): --bond offers the bonded one.
add_executable(biaxial_user_bond_tests user_bond/test_user_bond.cpp)
target_include_directories(biaxial_user_bond_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples/apps/biaxial)
target_compile_definitions(biaxial_user_bond_tests PRIVATE
                           MICROCONTACT_USER_PARTS="${CMAKE_CURRENT_SOURCE_DIR}/user_bond/user_parts.hpp")
target_link_libraries(biaxial_user_bond_tests PRIVATE dem2d formats microcontact::microcontact microcontact_strict
                                                      Catch2::Catch2WithMain)
catch_discover_tests(biaxial_user_bond_tests PROPERTIES FAIL_REGULAR_EXPRESSION "No tests ran")
# The program itself built with them: --help, a run of the user's bond reading its own parameter, summary.json.
if(TARGET biaxial)
  add_executable(biaxial_user_bond ${PROJECT_SOURCE_DIR}/examples/apps/biaxial/main.cpp)
  target_include_directories(biaxial_user_bond PRIVATE ${PROJECT_SOURCE_DIR}/examples/tools/plot)
  target_compile_definitions(biaxial_user_bond PRIVATE
                             MICROCONTACT_USER_PARTS="${CMAKE_CURRENT_SOURCE_DIR}/user_bond/user_parts.hpp")
  target_link_libraries(biaxial_user_bond PRIVATE biaxial_law_units dem2d formats microcontact::microcontact
                                                  microcontact_strict)
  add_test(NAME biaxial.user_bond.run
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_user_bond.py $<TARGET_FILE:biaxial_user_bond>
                   ${CMAKE_CURRENT_BINARY_DIR}/user_bond_run)
  set_tests_properties(biaxial.user_bond.run PROPERTIES TIMEOUT 300)
endif()

# docs/boundary_study.md and its figures are what examples/studies/boundary.py writes from the committed runs
# (docs/img/boundary/runs), and its measure of the lateral servo on runs with a known answer.
add_test(NAME boundary.study.page COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/examples/studies/boundary.py
                                          --check ${PROJECT_SOURCE_DIR}/docs)
add_test(NAME boundary.study.measures COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_boundary_study.py)
