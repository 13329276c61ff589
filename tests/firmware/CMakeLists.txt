# The core on the Cortex-M3: the walk image runs under qemu and its output is compared with
# this host build's on the same raw samples. Needs gcc-arm-none-eabi and qemu-system-arm
# (scripts/install-deps.sh --cross); without them the comparison test skips.
set(fw_dir ${PROJECT_SOURCE_DIR}/firmware)
set(fw_table ${CMAKE_CURRENT_BINARY_DIR}/table/walk_table.inc)
# A short walk keeps the emulated run to seconds: the paper's experiment 1, 20 s, 11 steps.
set(FOOTNAV_FW_SCENARIO paper-1 CACHE STRING "Scenario of the firmware's embedded walk")
set(FOOTNAV_FW_DURATION_S 25 CACHE STRING "s of the scenario embedded in the firmware")

add_executable(footnav_fw_table ${fw_dir}/host/make_walk_table.cpp)
target_link_libraries(footnav_fw_table PRIVATE footnav::sim footnav::core)
add_custom_command(OUTPUT ${fw_table}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/table
  COMMAND footnav_fw_table --scenario ${FOOTNAV_FW_SCENARIO} --seed 7
          --duration-s ${FOOTNAV_FW_DURATION_S} --out ${fw_table}
  DEPENDS footnav_fw_table VERBATIM)
add_custom_target(footnav_fw_table_gen DEPENDS ${fw_table})

find_program(FOOTNAV_ARM_GXX arm-none-eabi-g++)
find_program(FOOTNAV_QEMU_ARM qemu-system-arm)
file(READ ${PROJECT_SOURCE_DIR}/src/core/CMakeLists.txt core_list)
string(REGEX MATCH "eskf[a-z_]*\\.cpp" eskf_src "${core_list}")

footnav_add_test(footnav_firmware_tests test_qemu_vs_host.cpp)
target_link_libraries(footnav_firmware_tests PRIVATE footnav::core)
target_include_directories(footnav_firmware_tests PRIVATE ${fw_dir} ${CMAKE_CURRENT_BINARY_DIR}/table)
add_dependencies(footnav_firmware_tests footnav_fw_table_gen)
set_source_files_properties(test_qemu_vs_host.cpp PROPERTIES OBJECT_DEPENDS ${fw_table})
if(eskf_src AND EXISTS ${PROJECT_SOURCE_DIR}/include/footnav/core/eskf/eskf_tracker.hpp)
  target_compile_definitions(footnav_firmware_tests PRIVATE FOOTNAV_FW_HAVE_ESKF)
endif()

if(FOOTNAV_ARM_GXX AND FOOTNAV_QEMU_ARM)
  include(ExternalProject)
  set(fw_bin ${CMAKE_CURRENT_BINARY_DIR}/cortex-m3)
  ExternalProject_Add(footnav_firmware
    SOURCE_DIR ${fw_dir}
    BINARY_DIR ${fw_bin}
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/toolchains/arm-none-eabi.cmake
               -DCMAKE_BUILD_TYPE=Release -DFOOTNAV_FW_TABLE=${fw_table}
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    DEPENDS footnav_fw_table_gen)
  add_dependencies(footnav_firmware_tests footnav_firmware)
  target_compile_definitions(footnav_firmware_tests PRIVATE
    FOOTNAV_FW_WALK_ELF="${fw_bin}/walk.elf" FOOTNAV_QEMU="${FOOTNAV_QEMU_ARM}")
endif()
