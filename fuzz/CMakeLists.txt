# libFuzzer targets (FOOTNAV_FUZZ=ON, clang; see instrument.cmake): one per reader, one for
# format recognition ("auto") and one for the trackers (every method). `make fuzz` builds them with the
# 'fuzz' preset, writes the seed corpora (footnav_fuzz_seeds) and runs each for a set time.
set(FOOTNAV_FUZZ_FORMATS footnav-csv xio-ngimu-csv ximu-csv pyshoe-mat microstrain-csv
    openshoe-txt gaitmap-csv xsens-txt generic-csv auto)
set(FOOTNAV_FUZZ_TARGETS "")
foreach(format IN LISTS FOOTNAV_FUZZ_FORMATS)
  string(REPLACE "-" "_" name "${format}")
  add_executable(fuzz_read_${name} fuzz_reader.cpp)
  target_compile_definitions(fuzz_read_${name} PRIVATE FOOTNAV_FUZZ_FORMAT="${format}")
  target_link_libraries(fuzz_read_${name} PRIVATE footnav::io)
  target_link_options(fuzz_read_${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND FOOTNAV_FUZZ_TARGETS fuzz_read_${name})
endforeach()

add_executable(fuzz_tracker fuzz_tracker.cpp)
target_link_libraries(fuzz_tracker PRIVATE footnav::pipeline)
target_link_options(fuzz_tracker PRIVATE -fsanitize=fuzzer)
list(APPEND FOOTNAV_FUZZ_TARGETS fuzz_tracker)

add_executable(footnav_fuzz_seeds write_seeds.cpp)
target_link_libraries(footnav_fuzz_seeds PRIVATE footnav::pipeline PkgConfig::MATIO)

add_custom_target(fuzz_all DEPENDS ${FOOTNAV_FUZZ_TARGETS} footnav_fuzz_seeds)
