# Cross build for the paper's microcontroller, the STM32F103 (Cortex-M3, no FPU), with
# Debian's gcc-arm-none-eabi + newlib. Usage:
#   cmake -S firmware -B build-cortex-m3 --toolchain cmake/toolchains/arm-none-eabi.cmake
# or the "cortex-m3" preset (the core alone). The part has no FPU, so the core's scalar is
# float (FOOTNAV_REAL_FLOAT, see include/footnav/core/math/real.hpp) and floating point is done in
# software (-mfloat-abi=soft, the default for this -mcpu).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_OBJCOPY arm-none-eabi-objcopy CACHE FILEPATH "")
set(CMAKE_SIZE arm-none-eabi-size CACHE FILEPATH "")
# try_compile cannot link without start-up code and a linker script.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(FOOTNAV_CPU_FLAGS "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
# No exceptions, no RTTI, no unwind tables; each function and object in its own section so
# that the linker keeps only what the image uses (--gc-sections).
set(CMAKE_C_FLAGS_INIT "${FOOTNAV_CPU_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT
    "${FOOTNAV_CPU_FLAGS} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-unwind-tables -fno-asynchronous-unwind-tables -fno-threadsafe-statics -DFOOTNAV_REAL_FLOAT")
set(CMAKE_ASM_FLAGS_INIT "${FOOTNAV_CPU_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${FOOTNAV_CPU_FLAGS} -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
