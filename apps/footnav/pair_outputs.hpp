// Two feet on the command line (`footnav track --left L --right R`, `footnav report --left L
// --right R`): their options, reading and tracking both recordings, and the files of track:
// both feet's tracks, the body's and the separation in one CSV; the steps between the feet in
// another; a summary of both.
#pragma once

#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "footnav/io/error.hpp"
#include "footnav/io/read_recording.hpp"
#include "footnav/pipeline/track_pair.hpp"

namespace footnav::app {

struct PairArgs {
  std::string left_path, right_path;
  bool no_fuse = false;
  double leg_length_m = 0;
  double reach_m = 0;
  double initial_separation_m = core::PairFrameSettings{}.initial_separation_m;
  std::string clock = "auto";  ///< auto, common or gait
};

/// --left, --right (each needing the other, both excluding `recording`), --no-fuse,
/// --leg-length, --reach, --initial-separation and --clock. Returns the --left option.
CLI::Option* add_pair_options(CLI::App* cmd, PairArgs* a, CLI::Option* recording, const std::string& left_help);

struct TrackedPair {
  io::Recording left, right;
  pipeline::PairResult result;
};

/// Reads both recordings (a file with both feet: each foot its own sensor unless --sensor
/// says) and tracks them together with `options.track` as given and the rest from `a`. On
/// failure prints the one-line error and returns the exit status (else 0).
int track_pair_files(const PairArgs& a, const io::ReadOptions& read, pipeline::PairOptions options, TrackedPair* out);

/// t_s, left x y z, right x y z, body x y z, separation_m: one row per left sample.
io::Status write_pair_trajectory_csv(const std::string& path, const pipeline::PairResult& r);
/// foot, stride, t_ic_s, straight, step_length_m, stride_width_m, double_support_s: one row per step.
io::Status write_pair_steps_csv(const std::string& path, const pipeline::PairResult& r);
/// Each foot's summary, the pair's frame and constraint, and the steps' means.
nlohmann::json pair_summary_json(const pipeline::PairResult& r);

}  // namespace footnav::app
