// `footnav track` end to end on a simulated one-hour walk at 400 Hz: the built binary reads
// the footnav-csv file and writes the trajectory CSV, timed from start to exit (wall clock).
#include <benchmark/benchmark.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "long_walk.hpp"

extern char** environ;

namespace {

using namespace footnav;

std::string footnav_binary() {
  const char* env = std::getenv("FOOTNAV_BIN");
  return (env != nullptr && *env) ? env : FOOTNAV_BIN_BUILT;
}

/// Runs the binary with args; its exit status, or -1 if it could not start.
int run(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void BM_FootnavTrack1h(benchmark::State& state, const char* method) {
  const std::string& input = bench::walk_file(3600);
  if (input.empty()) {
    state.SkipWithError("cannot write the one-hour walk");
    return;
  }
  const auto output = std::filesystem::temp_directory_path() / "footnav-bench-track.csv";
  for (auto _ : state) {
    if (run({footnav_binary(), "track", input, "--method", method, "-o", output.string(), "-q"}) != 0) {
      state.SkipWithError("footnav track failed");
      break;
    }
  }
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(std::filesystem::file_size(input)));
  std::filesystem::remove(output);
}

BENCHMARK_CAPTURE(BM_FootnavTrack1h, paper, "paper")
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK_CAPTURE(BM_FootnavTrack1h, eskf, "eskf")
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

}  // namespace
