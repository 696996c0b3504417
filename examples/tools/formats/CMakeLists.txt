# examples/tools/formats: the file and text formats that more than one example, test or benchmark writes or reads
# (docs/README.md, "Folders"); header-only, on the library alone.
add_library(formats INTERFACE)
target_include_directories(formats INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(formats INTERFACE cxx_std_17)
