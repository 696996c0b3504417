# examples/apps/biaxial: the paper's biaxial test of section 2.4, end to end (docs/biaxial.md).
# The runs, one per law --bond and --rolling offer, in parallel units (law_unit.cpp, laws.hpp): every target that
# links biaxial_law_units compiles them with its own definitions (a user's bond: tests/biaxial).
microcontact_law_units(biaxial_law_units ${CMAKE_CURRENT_SOURCE_DIR}/law_unit.cpp)
target_include_directories(biaxial_law_units INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(biaxial main.cpp)
target_include_directories(biaxial PRIVATE ${PROJECT_SOURCE_DIR}/examples/tools/plot)  # svg.hpp, plot.hpp
target_link_libraries(biaxial PRIVATE biaxial_law_units dem2d formats microcontact::microcontact microcontact_strict)
