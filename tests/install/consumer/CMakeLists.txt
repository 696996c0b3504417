# A tiny project that uses microcontact the two ways docs/using.md describes:
#   installed:       cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix>
#   source subtree:  cmake -S . -B build -DMICROCONTACT_SOURCE_DIR=<microcontact source>
cmake_minimum_required(VERSION 3.21)
project(microcontact_consumer LANGUAGES CXX)

set(MICROCONTACT_SOURCE_DIR "" CACHE PATH "microcontact's source tree, to use it through add_subdirectory")
if(MICROCONTACT_SOURCE_DIR)
  # Not the top-level project there: its tests, benchmarks, examples and install rules stay off.
  add_subdirectory(${MICROCONTACT_SOURCE_DIR} microcontact)
else()
  find_package(microcontact 0.1 REQUIRED)
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE microcontact::microcontact)
