# The raw counts format and footnav stream (live, through a pseudo-terminal: links util).
footnav_add_test(footnav_stream_tests raw_counts_csv_test.cpp stream_pty_test.cpp stream_formats_test.cpp)
target_link_libraries(footnav_stream_tests PRIVATE footnav::io footnav::sim footnav::core
  nlohmann_json::nlohmann_json util)
