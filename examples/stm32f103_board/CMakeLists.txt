# The firmware loop as it runs on the paper's board (STM32F103C8 + MPU-6050 + HMC5883L):
# built for the target by firmware/CMakeLists.txt, not run (qemu has no model of the sensors).
footnav_image(board_example stm32f103c8.ld main.cpp stm32f103.cpp)
