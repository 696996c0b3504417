# LAMMPS as a host of the laws (docs/lammps.md): the plugin microcontactplugin.so, for a LAMMPS with its PLUGIN
# package (build-lammps.sh builds one from Debian's source package), and the driver lmp_microcontact, a LAMMPS
# library (Debian's liblammps) with the styles added to the style maps. Needs examples/hosts/lammps/install-deps.sh.
# MICROCONTACT_LAMMPS_ROUTE says which of the two the tests of tests/lammps run.
set(MICROCONTACT_LAMMPS_ROUTE driver CACHE STRING "the LAMMPS the lammps tests run: driver (lmp_microcontact) or \
plugin (that LAMMPS's own lmp, microcontactplugin.so loaded)")
set_property(CACHE MICROCONTACT_LAMMPS_ROUTE PROPERTY STRINGS driver plugin)
find_package(LAMMPS REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)

# liblammps-dev's headers include <fmt/format.h>, and the pair style needs neigh_request.h, which only LAMMPS's own
# source ships: with Debian's LAMMPS, fetch-headers.sh takes them from the matching source package; with a LAMMPS of
# your own, name its src/ folder.
set(LAMMPS_FMT_DIR "" CACHE PATH "folder holding LAMMPS's bundled fmt/format.h and neigh_request.h (empty: fetch \
Debian's)")
set(lammps_fmt ${LAMMPS_FMT_DIR})
if(NOT lammps_fmt)
  set(lammps_fmt ${CMAKE_CURRENT_BINARY_DIR}/lammps-fmt)
  execute_process(COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fetch-headers.sh ${lammps_fmt} RESULT_VARIABLE fetched)
  if(NOT fetched EQUAL 0)
    message(FATAL_ERROR "examples/hosts/lammps: no fmt headers and neigh_request.h for LAMMPS (examples/hosts/lammps/fetch-headers.sh)")
  endif()
endif()

# The pair style's loops, one per composition of the offered parts, in parallel units (law_unit.cpp): every target
# that links lammps_law_units compiles them with its own definitions (a user's parts: tests/lammps).
microcontact_law_units(lammps_law_units ${CMAKE_CURRENT_SOURCE_DIR}/law_unit.cpp)

# The styles (styles.h), in the driver and, where LAMMPS has the PLUGIN package, in a plugin.
set(styles pair_microcontact.cpp fix_microcontact_history.cpp compute_microcontact.cpp fix_microcontact_wall.cpp
           fix_microcontact_damping.cpp)
add_executable(lmp_microcontact lmp_microcontact.cpp ${styles})
target_include_directories(lmp_microcontact SYSTEM PRIVATE ${lammps_fmt})
target_link_libraries(lmp_microcontact PRIVATE dem2d lammps_law_units microcontact::microcontact microcontact_strict
                                               LAMMPS::lammps)
# The driver's sources and headers, for a driver built with a user's parts (tests/lammps).
list(TRANSFORM styles PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE driver_sources)
set_property(GLOBAL PROPERTY microcontact_lmp_sources ${CMAKE_CURRENT_SOURCE_DIR}/lmp_microcontact.cpp ${driver_sources})
set_property(GLOBAL PROPERTY microcontact_lmp_includes ${lammps_fmt})

# The packing of the LAMMPS tests and benchmark, and the library's own force loop on it (packing.hpp): a program of
# the library and examples/tools/formats (its data file).
add_executable(lammps_packing packing.cpp)
target_link_libraries(lammps_packing PRIVATE formats microcontact::microcontact microcontact_strict)

# The plugin needs lammpsplugin.h, which a LAMMPS built with -D PKG_PLUGIN=on installs beside its other headers
# (or name its src/ folder). Debian's LAMMPS has no PLUGIN package: then only the driver is built.
get_target_property(lammps_includes LAMMPS::lammps INTERFACE_INCLUDE_DIRECTORIES)
set(LAMMPS_PLUGIN_DIR "" CACHE PATH "folder holding LAMMPS's lammpsplugin.h (empty: LAMMPS's include folders)")
unset(lammps_plugin_header CACHE)  # searched again at each configure, as LAMMPS_PLUGIN_DIR may change
find_path(lammps_plugin_header lammpsplugin.h PATHS ${LAMMPS_PLUGIN_DIR} ${lammps_includes} NO_DEFAULT_PATH)
if(lammps_plugin_header)
  add_library(microcontactplugin MODULE microcontact_plugin.cpp ${styles})
  set_target_properties(microcontactplugin PROPERTIES PREFIX "")
  target_include_directories(microcontactplugin SYSTEM PRIVATE ${lammps_fmt} ${lammps_plugin_header})
  target_link_libraries(microcontactplugin PRIVATE dem2d lammps_law_units microcontact::microcontact microcontact_strict
                                                   LAMMPS::lammps)
  message(STATUS "examples/hosts/lammps: the plugin microcontactplugin.so (lammpsplugin.h in ${lammps_plugin_header})")
else()
  message(STATUS "examples/hosts/lammps: no lammpsplugin.h in ${lammps_includes} (LAMMPS without its PLUGIN package): "
                 "no plugin, only the driver lmp_microcontact (set LAMMPS_PLUGIN_DIR to a LAMMPS src/ folder)")
endif()

# What the tests run as lmp: the driver, or lmp-microcontact-plugin, which runs that LAMMPS's own lmp (LAMMPS_BINARY,
# by default the bin/lmp of its install prefix) on its liblammps with the plugin loaded before the input.
if(MICROCONTACT_LAMMPS_ROUTE STREQUAL "plugin")
  if(NOT TARGET microcontactplugin)
    message(FATAL_ERROR "examples/hosts/lammps: MICROCONTACT_LAMMPS_ROUTE=plugin needs a LAMMPS with its PLUGIN package")
  endif()
  set(LAMMPS_BINARY "" CACHE FILEPATH "the lmp of the LAMMPS found (empty: <its install prefix>/bin/lmp)")
  set(lammps_binary ${LAMMPS_BINARY})
  if(NOT lammps_binary)
    get_filename_component(lammps_prefix "${LAMMPS_DIR}/../../.." ABSOLUTE)
    set(lammps_binary ${lammps_prefix}/bin/lmp)
  endif()
  if(NOT EXISTS ${lammps_binary})
    message(FATAL_ERROR "examples/hosts/lammps: no lmp at ${lammps_binary} (set LAMMPS_BINARY)")
  endif()
  configure_file(lmp-microcontact-plugin.in lmp-microcontact-plugin.configured @ONLY)
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/lmp-microcontact-plugin
       INPUT ${CMAKE_CURRENT_BINARY_DIR}/lmp-microcontact-plugin.configured
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  set_property(GLOBAL PROPERTY microcontact_lmp ${CMAKE_CURRENT_BINARY_DIR}/lmp-microcontact-plugin)
  set_property(GLOBAL PROPERTY microcontact_lmp_target microcontactplugin)
  message(STATUS "examples/hosts/lammps: the lammps tests run ${lammps_binary} with the plugin")
else()
  set_property(GLOBAL PROPERTY microcontact_lmp $<TARGET_FILE:lmp_microcontact>)
  set_property(GLOBAL PROPERTY microcontact_lmp_target lmp_microcontact)
endif()
