# libFuzzer over contact_path's CSV reader and the laws (MICROCONTACT_FUZZ, clang only; libFuzzer is in
# Debian 12's libclang-rt-14-dev). CTest runs it for 10 s from the bundled paths, with a fixed seed.
add_executable(fuzz_contact_path fuzz_contact_path.cpp)
target_include_directories(fuzz_contact_path PRIVATE ${PROJECT_SOURCE_DIR}/examples/apps/contact_path)
target_compile_options(fuzz_contact_path PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
target_link_options(fuzz_contact_path PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_contact_path PRIVATE formats microcontact::microcontact microcontact_strict)
set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus)  # new inputs go here; the bundled paths are only read
file(MAKE_DIRECTORY ${corpus})
add_test(NAME "fuzz: contact_path's reader and the laws, 10 s"
         COMMAND fuzz_contact_path -max_total_time=10 -seed=1 -max_len=4096 ${corpus}
                 ${PROJECT_SOURCE_DIR}/examples/apps/contact_path/paths)
set_tests_properties("fuzz: contact_path's reader and the laws, 10 s" PROPERTIES LABELS fuzz TIMEOUT 120)
