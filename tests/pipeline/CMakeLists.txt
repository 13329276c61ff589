# tests of footnav::pipeline
footnav_add_test(footnav_pipeline_tests DATA
  clock_alignment_test.cpp
  track_pair_sim_test.cpp
  pair_steps_test.cpp
  stream_track_test.cpp
  rts_smoother_test.cpp
  contract_test.cpp
)
target_link_libraries(footnav_pipeline_tests PRIVATE footnav::pipeline footnav::sim footnav::eval)
target_include_directories(footnav_pipeline_tests PRIVATE ${PROJECT_SOURCE_DIR}/firmware)  # walk_loop.hpp
