cmake_minimum_required(VERSION 3.21)
project(microcontact VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only DEM contact laws: bonded contact with rolling resistance (An et al. 2018)")

# A build without a build type is an optimised one: with none, CMake compiles without -O (the LAMMPS plugin ran
# about 90 times slower so).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release when none is given)" FORCE)
endif()

include(GNUInstallDirs)  # before target_include_directories: the install include path depends on it

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(microcontact INTERFACE)
add_library(microcontact::microcontact ALIAS microcontact)
target_compile_features(microcontact INTERFACE cxx_std_17)
target_include_directories(microcontact INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(microcontact INTERFACE Eigen3::Eigen)

option(MICROCONTACT_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(MICROCONTACT_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(MICROCONTACT_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(MICROCONTACT_INSTALL "Generate the install target" ${PROJECT_IS_TOP_LEVEL})
option(MICROCONTACT_BUILD_LAMMPS "Build the LAMMPS host (examples/hosts/lammps, tests/lammps; needs Debian's liblammps-dev)" OFF)
option(MICROCONTACT_SANITIZE "Build our own targets with AddressSanitizer and UBSan" OFF)
option(MICROCONTACT_FUZZ "Build the libFuzzer target tests/contact_path/fuzz (clang)" OFF)
set(MICROCONTACT_USER_PARTS "" CACHE FILEPATH
    "A header of your own parts (it specialises microcontact::UserParts) that every host offers (docs/laws/parts.md)")
if(MICROCONTACT_USER_PARTS)  # on the library itself: every target of the build sees the same part lists
  target_compile_definitions(microcontact INTERFACE MICROCONTACT_USER_PARTS="${MICROCONTACT_USER_PARTS}")
endif()
option(MICROCONTACT_WERROR "Our own targets fail on any warning (-Werror): the project's CI, tests/run.sh" OFF)

# Warnings (and sanitizers) for our own targets only, never on the public target. -Werror only where asked: a user's
# compiler must not fail the build on a warning it has and ours had not.
add_library(microcontact_strict INTERFACE)
target_compile_options(microcontact_strict INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${MICROCONTACT_WERROR}>:-Werror>)
if(MICROCONTACT_SANITIZE)
  target_compile_options(microcontact_strict INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all
                                                       -fno-omit-frame-pointer)
  target_link_options(microcontact_strict INTERFACE -fsanitize=address,undefined)
endif()

# A host that compiles one loop or run per composition of the offered parts (the LAMMPS pair style, the biaxial test)
# splits them into MICROCONTACT_LAW_UNITS translation units, which build in parallel: microcontact_law_units(NAME
# SOURCE) makes an INTERFACE target NAME whose consumers compile SOURCE once per unit, with MICROCONTACT_LAW_UNIT the
# unit (0 to units - 1) and MICROCONTACT_LAW_UNITS the count; each consumer compiles them with its own definitions (a
# user's parts). SOURCE instantiates the compositions of its unit (microcontact/compositions.hpp).
# One unit per core by default (at most 8): each unit parses the headers again (about 12 s of g++ for the LAMMPS
# host), so more units than cores cost time without adding parallelism.
cmake_host_system_information(RESULT microcontact_cores QUERY NUMBER_OF_LOGICAL_CORES)
if(microcontact_cores GREATER 8)
  set(microcontact_cores 8)
elseif(NOT microcontact_cores GREATER 0)
  set(microcontact_cores 1)
endif()
set(MICROCONTACT_LAW_UNITS ${microcontact_cores} CACHE STRING "translation units a host's compositions are compiled in")
if(NOT MICROCONTACT_LAW_UNITS MATCHES "^[1-9][0-9]*$")
  message(FATAL_ERROR "MICROCONTACT_LAW_UNITS=${MICROCONTACT_LAW_UNITS}: a whole number >= 1")
endif()
function(microcontact_law_units name source)
  add_library(${name} INTERFACE)
  math(EXPR last "${MICROCONTACT_LAW_UNITS} - 1")
  foreach(unit RANGE ${last})
    set(unit_source ${CMAKE_CURRENT_BINARY_DIR}/${name}_${unit}.cpp)
    file(CONFIGURE OUTPUT ${unit_source} CONTENT "#define MICROCONTACT_LAW_UNIT ${unit}\n#include \"${source}\"\n")
    target_sources(${name} INTERFACE ${unit_source})
  endforeach()
  target_compile_definitions(${name} INTERFACE MICROCONTACT_LAW_UNITS=${MICROCONTACT_LAW_UNITS})
endfunction()

# The reference integrator dem2d (examples/hosts/dem2d) is one target, `dem2d`: the examples, the
# integrator and stability tests, the benchmarks and the LAMMPS host (its damping's declaration) use it, so it is
# there when any of them is.
if(MICROCONTACT_BUILD_EXAMPLES OR MICROCONTACT_BUILD_TESTS OR MICROCONTACT_BUILD_BENCH OR MICROCONTACT_BUILD_LAMMPS)
  add_subdirectory(examples/hosts/dem2d)
endif()
# The formats more than one example, test or benchmark writes or reads (examples/tools/formats): one target, `formats`.
if(MICROCONTACT_BUILD_EXAMPLES OR MICROCONTACT_BUILD_TESTS OR MICROCONTACT_BUILD_BENCH OR MICROCONTACT_BUILD_LAMMPS)
  add_subdirectory(examples/tools/formats)
endif()
if(MICROCONTACT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(MICROCONTACT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MICROCONTACT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# The LAMMPS host (docs/lammps.md), with the packing of its tests and benchmark (bench/lammps/run.sh).
if(MICROCONTACT_BUILD_LAMMPS)
  add_subdirectory(examples/hosts/lammps)
  if(MICROCONTACT_BUILD_TESTS)
    add_subdirectory(tests/lammps)
  endif()
endif()

if(MICROCONTACT_INSTALL)
  include(CMakePackageConfigHelpers)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS microcontact EXPORT microcontactTargets)
  install(EXPORT microcontactTargets NAMESPACE microcontact::
          DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/microcontact)
  # The package's config file: Eigen first, then the exported target.
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/microcontactConfig.cmake.in [=[
@PACKAGE_INIT@

include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.4 NO_MODULE)
include("${CMAKE_CURRENT_LIST_DIR}/microcontactTargets.cmake")
check_required_components(microcontact)
]=])
  configure_package_config_file(${CMAKE_CURRENT_BINARY_DIR}/microcontactConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/microcontactConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/microcontact)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/microcontactConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/microcontactConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/microcontactConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/microcontact)
endif()
