# bench/run_contact_bench.sh on the CSV of a partial run (two medians, as under --benchmark_filter):
# what did not run is n/a, never inf, nan or a target "met".
add_test(NAME "bench: the table of a partial run says n/a for what did not run"
         COMMAND ${CMAKE_COMMAND} -E env BENCH_CSV=${CMAKE_CURRENT_SOURCE_DIR}/partial_run.csv
                 bash ${PROJECT_SOURCE_DIR}/bench/run_contact_bench.sh ${CMAKE_BINARY_DIR})
set_tests_properties("bench: the table of a partial run says n/a for what did not run" PROPERTIES
  PASS_REGULAR_EXPRESSION "\\| `full`, double: <= 4 ns per contact \\| 3.00 ns \\| yes \\| n/a \\| n/a \\|\n\\| ledger, double: `full` / `full_noledger` <= 1.15 \\| 1.034 \\| yes \\| n/a \\| n/a \\|\n\\| ledger, float: `full` / `full_noledger` <= 1.15 \\| n/a \\| n/a \\| n/a \\| n/a \\|"
  FAIL_REGULAR_EXPRESSION "inf|nan")
