# tests of footnav::sim
footnav_add_test(sim_tests
  kinematics_test.cpp
  pair_test.cpp
  random_test.cpp
  scenarios_test.cpp
  sensor_model_test.cpp
)
target_link_libraries(sim_tests PRIVATE footnav::sim)

# The subcommand, run as a program (FOOTNAV_BIN).
footnav_add_test(sim_cli_tests cli_simulate_test.cpp)
