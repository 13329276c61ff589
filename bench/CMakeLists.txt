# footnav_bench: per-sample cost of the core, reader and writer rates, and the end-to-end
# `footnav track` of a one-hour walk (docs/performance.md). Built by `make bench`, never by
# `make test`: timings are not assertions.
find_package(benchmark REQUIRED)
add_executable(footnav_bench
  bench_core.cpp
  bench_io.cpp
  bench_track.cpp
  long_walk.cpp
)
target_link_libraries(footnav_bench PRIVATE footnav::core footnav::pipeline footnav::io footnav::sim
  benchmark::benchmark benchmark::benchmark_main)
target_compile_options(footnav_bench PRIVATE -Wall -Wextra)
# The shared real recordings (reader rates on real files): FOOTNAV_DATA overrides at run time.
get_filename_component(FOOTNAV_BENCH_DATA "${PROJECT_SOURCE_DIR}/../shared/datasets" ABSOLUTE)
target_compile_definitions(footnav_bench PRIVATE FOOTNAV_BIN_BUILT="$<TARGET_FILE:footnav>"
  FOOTNAV_DATA_DEFAULT="${FOOTNAV_BENCH_DATA}")
add_dependencies(footnav_bench footnav)
