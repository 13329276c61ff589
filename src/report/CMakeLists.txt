# footnav::report: SVG plots, HTML reports and the progress bar, on top of io/eval/pipeline.
set(FOOTNAV_REPORT_JS_FILE ${CMAKE_CURRENT_SOURCE_DIR}/report.js)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FOOTNAV_REPORT_JS_FILE})
file(READ ${FOOTNAV_REPORT_JS_FILE} FOOTNAV_REPORT_JS)
configure_file(report_script.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/report_script.cpp @ONLY)

add_library(footnav_report
  decimate.cpp
  floors.cpp
  gait_plots.cpp
  gait_section.cpp
  html_report.cpp
  manifest_report.cpp
  manifest_truth.cpp
  map_collector.cpp
  pair_plots.cpp
  pair_report.cpp
  plots.cpp
  progress_bar.cpp
  stride_display.cpp
  svg.cpp
  unwrap.cpp
  truth.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/report_script.cpp
)
add_library(footnav::report ALIAS footnav_report)
set_target_properties(footnav_report PROPERTIES EXPORT_NAME report OUTPUT_NAME footnav_report)
target_compile_options(footnav_report PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(footnav_report
  PUBLIC footnav::core footnav::io footnav::eval footnav::pipeline
  PRIVATE fmt::fmt)
install(TARGETS footnav_report EXPORT footnavTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
