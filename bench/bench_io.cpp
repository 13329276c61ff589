// Reader and writer rates: bytes_per_second is the file's size over the parse time (MB/s),
// items_per_second its samples per second. The project's own formats run on a simulated
// ten-minute walk at 400 Hz; the foreign formats on the shared real recordings when present.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "footnav/io/footnav_csv.hpp"
#include "footnav/io/read_recording.hpp"
#include "footnav/io/trajectory_csv.hpp"
#include "footnav/pipeline/track.hpp"
#include "long_walk.hpp"

namespace {

using namespace footnav;

constexpr double kFile_s = 600;  // s of walk in the project's own files

void read_file(benchmark::State& state, const std::string& path, const std::string& format) {
  if (path.empty() || !std::filesystem::exists(path)) {
    state.SkipWithError("recording not available (set FOOTNAV_DATA)");
    return;
  }
  io::ReadOptions options;
  options.format = format;
  size_t samples = 0;
  for (auto _ : state) {
    auto rec = io::read_recording(path, options);
    if (!rec.ok()) {
      state.SkipWithError(rec.error().to_string().c_str());
      return;
    }
    samples = rec.value().samples.size();
    benchmark::DoNotOptimize(rec);
  }
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(std::filesystem::file_size(path)));
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(samples));
}

void BM_ReadFootnavCsv(benchmark::State& state) {
  read_file(state, bench::walk_file(kFile_s), "footnav-csv");
}

void BM_ReadRealRecording(benchmark::State& state, const char* relative, const char* format) {
  const std::string dir = bench::data_dir();
  read_file(state, dir.empty() ? std::string() : dir + "/" + relative, format);
}

void BM_WriteFootnavCsv(benchmark::State& state) {
  const std::vector<core::ImuSample> walk = bench::long_walk(kFile_s);
  const auto path = std::filesystem::temp_directory_path() / "footnav-bench-write.csv";
  for (auto _ : state)
    if (!io::write_recording_csv(path.string(), walk, bench::kRate_hz).ok())
      state.SkipWithError("cannot write the temporary file");
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(std::filesystem::file_size(path)));
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(walk.size()));
  std::filesystem::remove(path);
}

void BM_WriteTrajectoryCsv(benchmark::State& state) {
  const pipeline::TrackResult result = pipeline::track(bench::long_walk(kFile_s), {});
  const auto path = std::filesystem::temp_directory_path() / "footnav-bench-trajectory.csv";
  for (auto _ : state)
    if (!io::write_trajectory_csv(path.string(), result.poses).ok())
      state.SkipWithError("cannot write the temporary file");
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(std::filesystem::file_size(path)));
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(result.poses.size()));
  std::filesystem::remove(path);
}

void BM_ReadTrajectoryCsv(benchmark::State& state) {
  const pipeline::TrackResult result = pipeline::track(bench::long_walk(kFile_s), {});
  const auto path = std::filesystem::temp_directory_path() / "footnav-bench-trajectory-read.csv";
  if (!io::write_trajectory_csv(path.string(), result.poses).ok()) {
    state.SkipWithError("cannot write the temporary file");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(io::read_trajectory_csv(path.string()));
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(std::filesystem::file_size(path)));
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(result.poses.size()));
  std::filesystem::remove(path);
}

BENCHMARK(BM_ReadFootnavCsv)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadRealRecording, xio_ngimu_csv, "xio-gait-tracking/long_walk.csv", "xio-ngimu-csv")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadRealRecording, openshoe_txt, "openshoe/Measurement_100521_44.txt", "auto")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadRealRecording, microstrain_csv,
                  "microstrain-footprints/SensorConnectData_17.csv", "microstrain-csv")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadRealRecording, gaitmap_csv, "gaitmap/imu_sample.csv", "auto")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadRealRecording, xsens_txt, "ipol-xsens/1-1_lf.txt", "xsens-txt")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadRealRecording, pyshoe_mat, "pyshoe-vicon/2018-02-09-11-16-53.mat", "pyshoe-mat")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteFootnavCsv)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteTrajectoryCsv)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadTrajectoryCsv)->Unit(benchmark::kMillisecond);

}  // namespace
