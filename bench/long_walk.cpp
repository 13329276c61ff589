#include "long_walk.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "footnav/io/footnav_csv.hpp"
#include "footnav/sim/scenarios.hpp"
#include "footnav/sim/simulate.hpp"

namespace footnav::bench {

namespace {


// One lap: 24 strides of 1.35 s and a 2 s stand, about 34.4 s.

struct TempFiles {
  std::map<double, std::string> paths;
  ~TempFiles() {
    for (auto& [d, p] : paths) std::filesystem::remove(p);
  }
};

}  // namespace

std::vector<core::ImuSample> long_walk(double duration_s, double rate_hz) {
  sim::SimulationResult r = sim::simulate(sim::rectangle_laps_plan(duration_s), 1, rate_hz);
  if (!r) return {};
  return std::move(r.simulation.samples);
}

const std::vector<core::ImuSample>& short_walk() {
  static const std::vector<core::ImuSample> walk = long_walk(120);
  return walk;
}

const std::string& walk_file(double duration_s) {
  static TempFiles files;
  auto it = files.paths.find(duration_s);
  if (it != files.paths.end()) return it->second;
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("footnav-bench-" + std::to_string(::getpid()) + "-" +
                             std::to_string(int(duration_s)) + "s.csv"))
                               .string();
  const bool ok = io::write_recording_csv(path, long_walk(duration_s), kRate_hz).ok();
  return files.paths[duration_s] = ok ? path : std::string();
}

std::string data_dir() {
  const char* env = std::getenv("FOOTNAV_DATA");
  const std::string d = (env != nullptr && *env) ? env : FOOTNAV_DATA_DEFAULT;
  return std::filesystem::is_directory(d) ? d : std::string();
}

}  // namespace footnav::bench
