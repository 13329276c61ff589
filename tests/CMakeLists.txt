# Each folder adds its own test executables with footnav_add_test().
function(footnav_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "FOOTNAV_DATA=${FOOTNAV_DATA_DIR};FOOTNAV_BIN=$<TARGET_FILE:footnav>")
endfunction()

# The shared real recordings: FOOTNAV_DATA overrides the default ../shared/datasets.
if(DEFINED ENV{FOOTNAV_DATA})
  set(FOOTNAV_DATA_DIR "$ENV{FOOTNAV_DATA}")
else()
  get_filename_component(FOOTNAV_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/datasets" ABSOLUTE)
endif()

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(io)
add_subdirectory(eval)
add_subdirectory(cli)
