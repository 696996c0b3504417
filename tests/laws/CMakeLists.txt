add_executable(microcontact_law_tests
  test_normal.cpp
  test_tangential.cpp
  test_rolling_plastic.cpp
  test_rolling_simplified.cpp
  test_softening.cpp
  test_rolling_nonlinear.cpp
  test_energy_equivalence.cpp
  test_energy.cpp
  test_damping.cpp
  test_bond_strength.cpp
  test_state.cpp
  test_validation.cpp
  test_precision.cpp
  test_kinematics.cpp
  test_time_step.cpp
  test_parts.cpp
  test_compositions.cpp
  test_parameters.cpp
  test_properties.cpp
)
target_link_libraries(microcontact_law_tests PRIVATE microcontact::microcontact microcontact_strict Catch2::Catch2WithMain)
target_compile_definitions(microcontact_law_tests PRIVATE MICROCONTACT_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
catch_discover_tests(microcontact_law_tests PROPERTIES FAIL_REGULAR_EXPRESSION "No tests ran")

# The -ffast-math pitfall (docs/laws/bond_strength.md): its own executable, since one program must
# not compile the same inline functions with different floating-point flags.
add_executable(microcontact_law_fast_math_tests test_fast_math.cpp)
set_source_files_properties(test_fast_math.cpp PROPERTIES COMPILE_OPTIONS -ffast-math)
target_link_libraries(microcontact_law_fast_math_tests
  PRIVATE microcontact::microcontact microcontact_strict Catch2::Catch2WithMain)
catch_discover_tests(microcontact_law_fast_math_tests PROPERTIES FAIL_REGULAR_EXPRESSION "No tests ran")

# The check mode (docs/using.md): MICROCONTACT_CHECK changes update(), so its own executable too.
add_executable(microcontact_law_check_tests test_check.cpp)
target_compile_definitions(microcontact_law_check_tests PRIVATE MICROCONTACT_CHECK)
target_link_libraries(microcontact_law_check_tests
  PRIVATE microcontact::microcontact microcontact_strict Catch2::Catch2WithMain)
catch_discover_tests(microcontact_law_check_tests PROPERTIES FAIL_REGULAR_EXPRESSION "No tests ran")

# The check mode under -ffast-math: the same cases must be caught (finiteness read from the bits), and the
# headers say at compile time that the rest of the laws' NaN handling is not reliable there (MICROCONTACT_CHECK_FAST_MATH accepts it).
add_executable(microcontact_law_check_fast_math_tests test_check.cpp)
target_compile_definitions(microcontact_law_check_fast_math_tests PRIVATE MICROCONTACT_CHECK MICROCONTACT_CHECK_FAST_MATH)
target_compile_options(microcontact_law_check_fast_math_tests PRIVATE -ffast-math)
target_link_libraries(microcontact_law_check_fast_math_tests
  PRIVATE microcontact::microcontact microcontact_strict Catch2::Catch2WithMain)
catch_discover_tests(microcontact_law_check_fast_math_tests TEST_PREFIX "fast-math: "
                     PROPERTIES FAIL_REGULAR_EXPRESSION "No tests ran")
add_test(NAME "Check mode: -ffast-math with MICROCONTACT_CHECK warns at compile time"
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -ffast-math -DMICROCONTACT_CHECK
                 -I${PROJECT_SOURCE_DIR}/include
                 "-isystem$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>,;-isystem>"
                 ${CMAKE_CURRENT_SOURCE_DIR}/strict_host.cpp
         COMMAND_EXPAND_LISTS)
set_tests_properties("Check mode: -ffast-math with MICROCONTACT_CHECK warns at compile time"
                     PROPERTIES PASS_REGULAR_EXPRESSION "MICROCONTACT_CHECK under -ffast-math")

# The contract's compile-time messages (docs/laws/parts.md): each build of contract_violation.cpp leaves one
# member out of a part and must stop with the message that names it; without any left out it compiles.
foreach(case "LIMIT;missing 'T limit\\(const Coupling<T>&\\) const'"
             "COMPLIANCE;normal part contract: missing 'T compliance\\(const State&, const Coupling<T>&\\) const'"
             "MIRROR;missing 'static void mirror\\(State&\\)'"
             "READS;missing 'static constexpr ParameterList reads'")
  list(GET case 0 member)
  list(GET case 1 message)
  string(TOLOWER "${member}" name)
  add_test(NAME "Parts: the contract names a missing ${name}"
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -DLEAVE_OUT_${member} -I${PROJECT_SOURCE_DIR}/include
                   ${CMAKE_CURRENT_SOURCE_DIR}/contract_violation.cpp)
  set_tests_properties("Parts: the contract names a missing ${name}" PROPERTIES PASS_REGULAR_EXPRESSION "${message}")
endforeach()
# parts.md gives the contract's signatures word for word (check_parts_page.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME "Parts: parts.md gives every signature of the contract"
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_parts_page.py
                 ${PROJECT_SOURCE_DIR}/include/microcontact/part_contract.hpp ${PROJECT_SOURCE_DIR}/docs/laws/parts.md)
add_test(NAME "Parts: the contract accepts the complete parts"
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -Wall -Wextra -Werror -I${PROJECT_SOURCE_DIR}/include
                 ${CMAKE_CURRENT_SOURCE_DIR}/contract_violation.cpp)
# A name is a part's in its slot (docs/laws/parts.md): user_part/part_names.cpp gives a user's rolling parts a
# bundled part's name, or one name twice, and the build must stop with the message that says so.
add_test(NAME "Parts: a user's part named like a bundled part of its slot is refused, naming the slot and the part"
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -DCLASH_BUNDLED -I${PROJECT_SOURCE_DIR}/include
                 ${CMAKE_CURRENT_SOURCE_DIR}/user_part/part_names.cpp)
set(refused "UserPartName<microcontact::Slot::rolling, user_part::MyPlastic>")
set(rename "a user's part has the name of a bundled part of its slot, so no host could choose it: rename the part")
set_tests_properties("Parts: a user's part named like a bundled part of its slot is refused, naming the slot and the part"
                     PROPERTIES PASS_REGULAR_EXPRESSION "${refused}.*${rename}|${rename}.*${refused}")
add_test(NAME "Parts: two parts of one list sharing a name are refused"
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -DCLASH_USER -I${PROJECT_SOURCE_DIR}/include
                 ${CMAKE_CURRENT_SOURCE_DIR}/user_part/part_names.cpp)
set_tests_properties("Parts: two parts of one list sharing a name are refused" PROPERTIES PASS_REGULAR_EXPRESSION
                     "two parts of one list share a name, and a host could choose only the first: rename one")
add_test(NAME "Parts: a user's parts with new names are offered after the bundled ones"
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -Wall -Wextra -Werror -I${PROJECT_SOURCE_DIR}/include
                 ${CMAKE_CURRENT_SOURCE_DIR}/user_part/part_names.cpp)
# A program may include a user's parts header (MICROCONTACT_USER_PARTS) before the library or after it.
foreach(order "before;-DUSER_PARTS_FIRST" "after;")
  list(GET order 0 where)
  list(GET order 1 first)
  add_test(NAME "Parts: a user's parts header included ${where} the library compiles and is offered"
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -Wall -Wextra -Werror ${first}
                   "-DMICROCONTACT_USER_PARTS=\"${CMAKE_CURRENT_SOURCE_DIR}/user_part/user_parts.hpp\""
                   -I${PROJECT_SOURCE_DIR}/include
                   "-isystem$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>,;-isystem>"
                   ${CMAKE_CURRENT_SOURCE_DIR}/user_part/include_order.cpp
           COMMAND_EXPAND_LISTS)
endforeach()

# The headers under a strict host's warnings (strict_host.cpp); Eigen stays a system include, as in a host.
# Once as shipped and once in the check mode (MICROCONTACT_CHECK, docs/using.md).
foreach(mode "" "MICROCONTACT_CHECK")
  set(name "Headers: a host with -Wconversion -Wsign-conversion -Wshadow -Werror compiles them")
  if(mode)
    string(APPEND name ", with ${mode}")
  endif()
  add_test(NAME "${name}"
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -Wall -Wextra -Wpedantic -Wconversion
                   -Wsign-conversion -Wshadow -Wdouble-promotion -Werror "$<$<BOOL:${mode}>:-D${mode}>"
                   -I${PROJECT_SOURCE_DIR}/include
                   "-isystem$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>,;-isystem>"
                   ${CMAKE_CURRENT_SOURCE_DIR}/strict_host.cpp
           COMMAND_EXPAND_LISTS)
endforeach()
