// The files of `footnav track --left L --right R`: both feet's tracks, the body's and the
// separation in one CSV; the steps between the feet in another; a summary of both.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "footnav/io/error.hpp"
#include "footnav/pipeline/track_pair.hpp"

namespace footnav::app {

/// t_s, left x y z, right x y z, body x y z, separation_m: one row per left sample.
io::Status write_pair_trajectory_csv(const std::string& path, const pipeline::PairResult& r);
/// foot, stride, t_ic_s, straight, step_length_m, stride_width_m, double_support_s: one row per step.
io::Status write_pair_steps_csv(const std::string& path, const pipeline::PairResult& r);
/// Each foot's summary, the pair's frame and constraint, and the steps' means.
nlohmann::json pair_summary_json(const pipeline::PairResult& r);

}  // namespace footnav::app
