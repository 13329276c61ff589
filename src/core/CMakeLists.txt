# footnav::core: the portable estimator. Standard library only, no heap after construction,
# no exceptions, no RTTI, no I/O: the flags below make the compiler hold us to it.
add_library(footnav_core
  # the tracker contract
  tracker/sample_gate.cpp
  # sensors and their calibration
  sensors/ellipsoid_fit.cpp
  sensors/hmc5883l.cpp
  sensors/mag_calibration.cpp
  sensors/mpu6050.cpp
  sensors/tilt_compass.cpp
  sensors/walk_mag_calibration.cpp
  # stance detectors
  detectors/gait_detector.cpp
  detectors/sliding_range.cpp
  detectors/stance_model.cpp
  detectors/zero_velocity_detector.cpp
  # gait events
  gait/gait_event_detector.cpp
  gait/stride_parameters.cpp
  gait/gait_analyzer.cpp
  # the paper's chain
  paper/ahrs.cpp
  paper/heading_fusion.cpp
  paper/height_compensator.cpp
  paper/paper_stance.cpp
  paper/paper_tracker.cpp
  paper/zupt_smoother.cpp
  # the error-state Kalman filter
  eskf/eskf.cpp
  eskf/eskf_tracker.cpp
  eskf/rolling_pivot.cpp
  eskf/mag_heading.cpp
  eskf/dominant_directions.cpp
  # two feet
  pair/pair_frame.cpp
  pair/separation_constraint.cpp
)
add_library(footnav::core ALIAS footnav_core)
set_target_properties(footnav_core PROPERTIES EXPORT_NAME core OUTPUT_NAME footnav_core)
target_include_directories(footnav_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(footnav_core PUBLIC cxx_std_20)
target_compile_options(footnav_core PRIVATE -fno-exceptions -fno-rtti -Wall -Wextra -Wpedantic)
install(TARGETS footnav_core EXPORT footnavTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
