# The learned stance statistic's training program (`make stance-model`, docs/stance_model.md).
add_executable(train_stance train_stance.cpp)
target_compile_options(train_stance PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(train_stance PRIVATE footnav::core footnav::io footnav::pipeline footnav::eval Eigen3::Eigen)

