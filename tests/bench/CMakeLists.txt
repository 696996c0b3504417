# bench/run_contact_bench.sh on the CSV of a partial run (two medians, as under --benchmark_filter):
# what did not run is n/a, never inf, nan or a target "met".
add_test(NAME "bench: the table of a partial run says n/a for what did not run"
         COMMAND ${CMAKE_COMMAND} -E env BENCH_CSV=${CMAKE_CURRENT_SOURCE_DIR}/partial_run.csv
                 bash ${PROJECT_SOURCE_DIR}/bench/run_contact_bench.sh ${CMAKE_BINARY_DIR})
set_tests_properties("bench: the table of a partial run says n/a for what did not run" PROPERTIES
  PASS_REGULAR_EXPRESSION "\\| `full`, double: <= 4 ns per contact \\| 3.00 ns \\| yes \\| n/a \\| n/a \\|\n\\| ledger, double: `full` / `full_noledger` <= 1.15 \\| 1.034 \\| yes \\| n/a \\| n/a \\|\n\\| ledger, float: `full` / `full_noledger` <= 1.15 \\| n/a \\| n/a \\| n/a \\| n/a \\|"
  FAIL_REGULAR_EXPRESSION "inf|nan")

# docs/performance.md is what bench/performance_page.py writes from its prose and the benchmarks' files: no hand edit.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME performance.page COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/bench/performance_page.py --check)
# The targets' rows the contact benchmark writes for the page (BENCH_OUT), from the same partial run: what did not
# run is n/a and not met.
add_test(NAME "bench: the targets' rows of a partial run"
         COMMAND ${CMAKE_COMMAND} -E env BENCH_CSV=${CMAKE_CURRENT_SOURCE_DIR}/partial_run.csv
                 BENCH_OUT=${CMAKE_CURRENT_BINARY_DIR}/partial_run
                 bash -c "bash '${PROJECT_SOURCE_DIR}/bench/run_contact_bench.sh' '${CMAKE_BINARY_DIR}' >/dev/null && cat '${CMAKE_CURRENT_BINARY_DIR}/partial_run/contact_bench.targets.md'")
set_tests_properties("bench: the targets' rows of a partial run" PROPERTIES
  PASS_REGULAR_EXPRESSION "`BM_contact/full/double`, 1e5 shuffled contacts: <= 4 ns per contact \\| 3.00 ns \\(n/a ns grouped by bond\\) \\| yes"
  FAIL_REGULAR_EXPRESSION "inf|nan")
# The benchmarks' scripts reach into examples/ only for its shared folders, plot and formats (docs/README.md).
add_test(NAME bench.folders COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_folders.py ${PROJECT_SOURCE_DIR})
# The hand-written 3D floor gives the library law's responses on the whole 3D batch (checked by microcontact_bench
# before anything is timed; a filter that matches nothing times nothing).
if(MICROCONTACT_BUILD_BENCH)
  add_test(NAME "bench: the hand-written 3D floor gives the library law's responses"
           COMMAND microcontact_bench --benchmark_filter=^$)
endif()
