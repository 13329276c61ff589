# footnav::pipeline: whole-recording runs of the core trackers on the host.
add_library(footnav_pipeline
  clock_alignment.cpp
  methods.cpp
  rts_smoother.cpp
  settings_fields.cpp
  step_stride_join.cpp
  stream_track.cpp
  gait_summary.cpp
  summary_json.cpp
  track.cpp
  track_pair.cpp
)
add_library(footnav::pipeline ALIAS footnav_pipeline)
set_target_properties(footnav_pipeline PROPERTIES EXPORT_NAME pipeline)
target_link_libraries(footnav_pipeline PUBLIC footnav::core nlohmann_json::nlohmann_json)
target_compile_options(footnav_pipeline PRIVATE -Wall -Wextra)
install(TARGETS footnav_pipeline EXPORT footnavTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
