# The reference 2D integrator: a header-only library of its own (docs/integrator.md).
add_library(dem2d INTERFACE)
target_include_directories(dem2d INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dem2d INTERFACE microcontact::microcontact)
