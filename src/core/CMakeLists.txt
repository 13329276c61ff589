# footnav::core: the portable estimator. Standard library only, no heap after construction,
# no exceptions, no RTTI, no I/O: the flags below make the compiler hold us to it.
add_library(footnav_core
  ahrs.cpp
  eskf.cpp
  eskf_tracker.cpp
  ellipsoid_fit.cpp
  gait_detector.cpp
  heading_fusion.cpp
  height_compensator.cpp
  hmc5883l.cpp
  mag_calibration.cpp
  mpu6050.cpp
  paper_stance.cpp
  paper_tracker.cpp
  sample_gate.cpp
  tilt_compass.cpp
  zero_velocity_detector.cpp
  zupt_smoother.cpp
)
add_library(footnav::core ALIAS footnav_core)
set_target_properties(footnav_core PROPERTIES EXPORT_NAME core OUTPUT_NAME footnav_core)
target_include_directories(footnav_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(footnav_core PUBLIC cxx_std_20)
target_compile_options(footnav_core PRIVATE -fno-exceptions -fno-rtti -Wall -Wextra -Wpedantic)
install(TARGETS footnav_core EXPORT footnavTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
