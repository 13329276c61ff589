# Unit tests of footnav::core: one file per module, plus the allocation check of push().
footnav_add_test(footnav_core_tests
  test_conventions.cpp
  test_mag_calibration.cpp
  test_tilt_compass.cpp
  test_ahrs.cpp
  test_heading_fusion.cpp
  test_gait_detector.cpp
  test_zupt_smoother.cpp
  test_height_compensator.cpp
  test_paper_tracker.cpp
  test_mpu6050.cpp
  test_hmc5883l.cpp
  test_pair.cpp
  test_device_float.cpp
)
target_link_libraries(footnav_core_tests PRIVATE footnav::core)

# Counts heap allocations with a replaced global operator new: its own executable.
footnav_add_test(footnav_core_alloc_tests test_no_allocation.cpp)
target_link_libraries(footnav_core_alloc_tests PRIVATE footnav::core)

# The error-state Kalman filter, the zero-velocity detectors and their tracker.
footnav_add_test(footnav_eskf_tests test_eskf.cpp test_compass.cpp)
target_link_libraries(footnav_eskf_tests PRIVATE footnav::core footnav::sim)

# Gait events per stride on simulated walks (the simulator's truth knows the contacts).
footnav_add_test(footnav_gait_event_tests test_gait_event_detector.cpp test_stride_parameters.cpp)
target_link_libraries(footnav_gait_event_tests PRIVATE footnav::core footnav::sim)
