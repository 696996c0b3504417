# tests/formats: the shared formats of examples/tools/formats, against the formats' own definitions.
add_executable(formats_tests test_lammps_data.cpp test_number.cpp test_doc_quotes.cpp)
target_link_libraries(formats_tests PRIVATE formats microcontact_strict Catch2::Catch2WithMain)
catch_discover_tests(formats_tests PROPERTIES FAIL_REGULAR_EXPRESSION "No tests ran")

# The script that fills a document's numbers from a run's summary.json (docs/biaxial.md, docs/performance.md).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME formats.fill_docs COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_fill_docs.py
                                        ${PROJECT_SOURCE_DIR}/examples/tools/formats/fill_docs.py
                                        ${CMAKE_CURRENT_BINARY_DIR}/fill_docs)
