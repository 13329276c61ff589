add_executable(footnav
  main.cpp
  cmd_bench.cpp
  cmd_calibrate_mag.cpp
  cmd_eval.cpp
  cmd_gait.cpp
  cmd_reproduce.cpp
  cmd_report.cpp
  cmd_simulate.cpp
  cmd_stream.cpp
  cmd_track.cpp
  json_output.cpp
  pair_outputs.cpp
  reader_options.cpp
  serial_port.cpp
  stream_decoder.cpp
)
target_link_libraries(footnav PRIVATE footnav::core footnav::pipeline footnav::io footnav::sim footnav::eval footnav::report
  CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
install(TARGETS footnav RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
