# contact_path built with a user's own part (MICROCONTACT_USER_PARTS), and its tests: the part and its
# parameter reach the host's options, --help and refusals (docs/laws/parts.md, "How to write a new part").
if(NOT TARGET contact_path)
  return()
endif()
add_executable(contact_path_user_part ${PROJECT_SOURCE_DIR}/examples/apps/contact_path/main.cpp)
target_link_libraries(contact_path_user_part PRIVATE formats microcontact::microcontact microcontact_strict)
target_compile_definitions(contact_path_user_part PRIVATE
                           MICROCONTACT_USER_PARTS="${CMAKE_CURRENT_SOURCE_DIR}/user_parts.hpp")
add_test(NAME microcontact_user_part
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:contact_path_user_part>
                 -DPATHS=${PROJECT_SOURCE_DIR}/examples/apps/contact_path/paths -P ${CMAKE_CURRENT_SOURCE_DIR}/check.cmake)
set_tests_properties(microcontact_user_part PROPERTIES LABELS laws)
