# CTest driver (cmake -P): builds and runs tests/install/consumer against microcontact, one of two ways.
#   MODE=find_package:     configure SOURCE_DIR afresh, install it to WORK_DIR/prefix, find_package from there
#   MODE=add_subdirectory: the consumer pulls SOURCE_DIR in with add_subdirectory
# Also: WORK_DIR (scratch, wiped first), GENERATOR, CXX_COMPILER.
cmake_minimum_required(VERSION 3.21)
foreach(var MODE SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "consume.cmake: -D${var}=... is required")
  endif()
endforeach()

# docs/using.md shows the consumer's main.cpp verbatim: keep the two the same.
file(READ "${CMAKE_CURRENT_LIST_DIR}/consumer/main.cpp" example)
file(READ "${SOURCE_DIR}/docs/using.md" page)
string(FIND "${page}" "```cpp\n${example}```" at)
if(at EQUAL -1)
  message(FATAL_ERROR "docs/using.md does not hold tests/install/consumer/main.cpp verbatim")
endif()

file(REMOVE_RECURSE "${WORK_DIR}")
set(consumer_args -G "${GENERATOR}" -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release)

function(run)
  message(STATUS "run: ${ARGV}")
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGV}")
  endif()
endfunction()

if(MODE STREQUAL "find_package")
  set(prefix "${WORK_DIR}/prefix")
  run(${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}/microcontact" ${consumer_args}
      -DMICROCONTACT_BUILD_TESTS=OFF -DMICROCONTACT_BUILD_BENCH=OFF -DMICROCONTACT_BUILD_EXAMPLES=OFF
      -DMICROCONTACT_INSTALL=ON)
  run(${CMAKE_COMMAND} --install "${WORK_DIR}/microcontact" --prefix "${prefix}")
  foreach(f include/microcontact/microcontact.hpp share/cmake/microcontact/microcontactConfig.cmake
            share/cmake/microcontact/microcontactConfigVersion.cmake)
    if(NOT EXISTS "${prefix}/${f}")
      message(FATAL_ERROR "not installed: ${prefix}/${f}")
    endif()
  endforeach()
  run(${CMAKE_COMMAND} -S "${CMAKE_CURRENT_LIST_DIR}/consumer" -B "${WORK_DIR}/consumer" ${consumer_args}
      -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
  # The package must come from the prefix just installed, not from anywhere else on the machine.
  file(STRINGS "${WORK_DIR}/consumer/CMakeCache.txt" found REGEX "^microcontact_DIR:")
  if(NOT found STREQUAL "microcontact_DIR:PATH=${prefix}/share/cmake/microcontact")
    message(FATAL_ERROR "find_package found another microcontact: ${found}")
  endif()
elseif(MODE STREQUAL "add_subdirectory")
  run(${CMAKE_COMMAND} -S "${CMAKE_CURRENT_LIST_DIR}/consumer" -B "${WORK_DIR}/consumer" ${consumer_args}
      -DMICROCONTACT_SOURCE_DIR=${SOURCE_DIR})
else()
  message(FATAL_ERROR "consume.cmake: unknown MODE '${MODE}'")
endif()

run(${CMAKE_COMMAND} --build "${WORK_DIR}/consumer")
run("${WORK_DIR}/consumer/consumer")
