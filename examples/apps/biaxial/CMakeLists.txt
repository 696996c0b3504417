# examples/apps/biaxial: the paper's biaxial test of section 2.4, end to end (docs/biaxial.md).
add_executable(biaxial main.cpp)
target_include_directories(biaxial PRIVATE ${PROJECT_SOURCE_DIR}/examples/tools/plot)  # svg.hpp, plot.hpp
target_link_libraries(biaxial PRIVATE dem2d formats microcontact::microcontact microcontact_strict)
