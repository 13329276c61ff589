# Bad input through the command line (one-line errors, exit status, no partial output) and
# the regression tests of what fuzzing found.
footnav_add_test(footnav_badinput_tests
  cli_bad_input_test.cpp
  fuzz_regressions_test.cpp
)
target_link_libraries(footnav_badinput_tests PRIVATE footnav::io footnav::core)
target_include_directories(footnav_badinput_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
target_compile_definitions(footnav_badinput_tests PRIVATE FOOTNAV_BADINPUT_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
