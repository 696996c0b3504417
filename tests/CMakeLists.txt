find_package(Catch2 2 REQUIRED)
include(Catch)

# One folder per concern; each builds its own test executable.
add_subdirectory(laws)          # the contact laws, Eqs. 1-12, energy identities
add_subdirectory(spatial)       # the 3D laws on spheres: disc sections, rolling and twisting, objectivity
add_subdirectory(formats)       # the formats examples/tools/formats shares: LAMMPS data files, numbers as text
add_subdirectory(contact_path)  # the command-line tool: interface and bad input
add_subdirectory(laws/user_part)  # a user's own part and its parameter, offered by contact_path
add_subdirectory(install)       # find_package and add_subdirectory from a consumer project
add_subdirectory(dem2d)         # the reference 2D integrator examples/hosts/dem2d: closed-form answers
add_subdirectory(biaxial)       # the biaxial example end to end (quick mode)
add_subdirectory(pair)          # two-disk scenes of examples/hosts/pair: numerical stability (long sweeps: label "long")
add_subdirectory(contact_path/golden)  # stored responses of every composition along the bundled paths
add_subdirectory(build_options) # each build option works on its own
add_subdirectory(bench)         # the benchmark scripts' tables
if(MICROCONTACT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MICROCONTACT_FUZZ needs clang++ (-fsanitize=fuzzer), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_subdirectory(contact_path/fuzz)  # libFuzzer over contact_path's reader and the laws (clang)
endif()
