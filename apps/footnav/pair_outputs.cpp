#include "pair_outputs.hpp"

#include <cmath>

#include "footnav/io/atomic_file.hpp"
#include "footnav/report/pair_report.hpp"
#include "json_output.hpp"
#include "reader_options.hpp"

namespace footnav::app {

namespace {

void put_vec(io::AtomicFileWriter& w, const core::Vec3& v) {
  for (core::real c : {v.x, v.y, v.z}) {
    w.put(',');
    w.write_double(double(c));
  }
}

const char* foot_name(core::Foot f) { return f == core::Foot::kLeft ? "left" : "right"; }

nlohmann::json column_json(const report::StepColumnStats& c) {
  nlohmann::json j;
  j["n"] = c.n;
  if (c.n == 0) return j;
  j["mean"] = c.mean;
  j["sd"] = c.sd;
  return j;
}

}  // namespace

CLI::Option* add_pair_options(CLI::App* cmd, PairArgs* a, CLI::Option* recording, const std::string& left_help) {
  CLI::Option* left = cmd->add_option("--left", a->left_path, left_help)->excludes(recording);
  CLI::Option* right = cmd->add_option("--right", a->right_path, "Two feet: the right foot's recording")->excludes(recording);
  left->needs(right);
  right->needs(left);
  cmd->add_flag("--no-fuse", a->no_fuse, "Two feet: track each foot alone (only put into one frame)");
  cmd->add_option("--leg-length", a->leg_length_m, "Two feet: the walker's leg length, m (the step reach is 1.0 x it; "
                                                   "default: the step reach is learned from the strides)");
  cmd->add_option("--reach", a->reach_m, "Two feet: the largest distance of the feet along the walking direction, m (overrides --leg-length)");
  cmd->add_option("--initial-separation", a->initial_separation_m,
                  "Two feet: the sensors' distance side by side, m, left of right: at the start and the usual one (default 0.2)");
  cmd->add_option("--clock", a->clock,
                  "Two feet: common (the recordings share a clock), gait (the right's offset and drift found from "
                  "the gait) or auto (common for one file with both feet, else gait)")
      ->check(CLI::IsMember({"auto", "common", "gait"}));
  return left;
}

int track_pair_files(const PairArgs& a, const io::ReadOptions& read, pipeline::PairOptions options, TrackedPair* out) {
  options.fuse = !a.no_fuse;
  options.separation.leg_length_m = core::real(a.leg_length_m);
  options.separation.step_reach_m = core::real(a.reach_m);
  options.frame.initial_separation_m = core::real(a.initial_separation_m);
  options.separation.lateral_centre_m = core::real(a.initial_separation_m);
  options.estimate_clock = a.clock == "gait" || (a.clock == "auto" && !pipeline::same_recording(a.left_path, a.right_path));
  // A file with both feet (gaitmap) gives each foot its own sensor unless --sensor says.
  io::ReadOptions read_left = read, read_right = read;
  if (read.sensor.empty()) {
    read_left.sensor = "left_sensor";
    read_right.sensor = "right_sensor";
  }
  auto left = io::read_recording(a.left_path, read_left);
  if (!left.ok()) {
    print_error(left.error().to_string());
    return 1;
  }
  auto right = io::read_recording(a.right_path, read_right);
  if (!right.ok()) {
    print_error(right.error().to_string());
    return 1;
  }
  options.left_gyro_range_rad_s = left.value().gyro_range_rad_s;
  options.right_gyro_range_rad_s = right.value().gyro_range_rad_s;
  out->result = pipeline::track_pair(left.value().samples, right.value().samples, options);
  if (!out->result.error.empty()) {
    print_error(out->result.error);
    return 1;
  }
  out->left = std::move(left.value());
  out->right = std::move(right.value());
  return 0;
}

io::Status write_pair_trajectory_csv(const std::string& path, const pipeline::PairResult& r) {
  auto opened = io::AtomicFileWriter::open(path);
  if (!opened) return opened.error();
  io::AtomicFileWriter& w = opened.value();
  w.write("t_s,left_x_m,left_y_m,left_z_m,right_x_m,right_y_m,right_z_m,body_x_m,body_y_m,body_z_m,separation_m\n");
  for (size_t i = 0; i < r.left.poses.size(); ++i) {
    const core::Pose& l = r.left.poses[i];
    const core::Pose& b = r.body[i];
    w.write_double(l.t_s);
    put_vec(w, l.p_w);
    put_vec(w, (b.p_w * core::real(2)) - l.p_w);  // the right foot at this time
    put_vec(w, b.p_w);
    w.put(',');
    w.write_double(r.separation_m[i]);
    w.put('\n');
  }
  return w.commit();
}

io::Status write_pair_steps_csv(const std::string& path, const pipeline::PairResult& r) {
  auto opened = io::AtomicFileWriter::open(path);
  if (!opened) return opened.error();
  io::AtomicFileWriter& w = opened.value();
  w.write("foot,stride,t_ic_s,straight,step_length_m,stride_width_m,double_support_s\n");
  for (const pipeline::PairStep& s : r.steps) {
    w.write(foot_name(s.foot));
    w.put(',');
    w.write_uint(s.stride);
    w.put(',');
    w.write_double(s.t_ic_s);
    w.write(s.straight ? ",1" : ",0");
    for (double v : { s.step_length_m, s.stride_width_m, s.double_support_s}) {
      w.put(',');
      if (std::isfinite(v)) w.write_double(v);
    }
    w.put('\n');
  }
  return w.commit();
}

nlohmann::json pair_summary_json(const pipeline::PairResult& r) {
  nlohmann::json j;
  j["left"] = summary_json(r.left.summary, nullptr);
  j["right"] = summary_json(r.right.summary, nullptr);
  // The same figures as the report's pair table.
  const report::PairFigures f = report::pair_figures(r);
  nlohmann::json& p = j["pair"];
  nlohmann::json& c = p["clock"];
  c["estimated"] = f.clock_estimated;
  c["offset_s"] = f.clock_offset_s;
  c["drift"] = f.clock_drift;
  if (f.clock_estimated) {
    c["offset_std_s"] = f.clock_offset_std_s;
    c["drift_std"] = f.clock_drift_std;
    c["windows"] = f.clock_windows;
  }
  p["frame_ready"] = f.frame_ready;
  if (f.frame_ready) {
    p["frame_ready_t_s"] = f.frame_ready_t_s;
    p["yaw_right_to_left_deg"] = f.yaw_right_to_left_deg;
  }
  p["step_reach_m"] = f.step_reach_m;
  p["max_normalised_separation"] = f.max_normalised_separation;
  p["constraint_updates"] = f.constraint_updates;
  p["constraint_rejected"] = f.constraint_rejected;
  p["max_separation_m"] = f.max_separation_m;
  p["steps"] = f.steps;
  p["straight_steps"] = f.straight_steps;
  p["crossed_steps"] = f.crossed_steps;
  // Index 2: over the steps of both feet.
  p["step_length_m"] = column_json(f.step_length_m[2]);
  p["stride_width_m"] = column_json(f.stride_width_m[2]);
  p["double_support_s"] = column_json(f.double_support_s[2]);
  return j;
}

}  // namespace footnav::app
