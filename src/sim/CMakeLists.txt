# footnav::sim: the walk simulator (truth kinematics, MPU-6050/HMC5883L error model, scenarios).
add_library(footnav_sim STATIC
  magnetic_field.cpp
  profiles.cpp
  random.cpp
  scenarios.cpp
  sensor_model.cpp
  simulate.cpp
  simulate_pair.cpp
  tumble_motion.cpp
  walk_motion.cpp
)
add_library(footnav::sim ALIAS footnav_sim)
set_target_properties(footnav_sim PROPERTIES EXPORT_NAME sim OUTPUT_NAME footnav_sim)
target_link_libraries(footnav_sim PUBLIC footnav::core)
target_compile_options(footnav_sim PRIVATE -Wall -Wextra -Wpedantic)
install(TARGETS footnav_sim EXPORT footnavTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
