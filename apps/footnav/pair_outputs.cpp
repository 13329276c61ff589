#include "pair_outputs.hpp"

#include <cmath>

#include "footnav/io/atomic_file.hpp"
#include "json_output.hpp"

namespace footnav::app {

namespace {

void put_vec(io::AtomicFileWriter& w, const core::Vec3& v) {
  for (core::real c : {v.x, v.y, v.z}) {
    w.put(',');
    w.write_double(double(c));
  }
}

const char* foot_name(core::Foot f) { return f == core::Foot::kLeft ? "left" : "right"; }

/// Mean and SD of the finite values of one step column.
nlohmann::json column_stats(const std::vector<pipeline::PairStep>& steps, double pipeline::PairStep::*field) {
  double sum = 0, sq = 0;
  int n = 0;
  for (const pipeline::PairStep& s : steps) {
    const double v = s.*field;
    if (!std::isfinite(v)) continue;
    sum += v;
    sq += v * v;
    ++n;
  }
  nlohmann::json j;
  j["n"] = n;
  if (n == 0) return j;
  const double mean = sum / n;
  j["mean"] = mean;
  j["sd"] = n > 1 ? std::sqrt(std::max(0.0, (sq - n * mean * mean) / (n - 1))) : 0.0;
  return j;
}

}  // namespace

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
  nlohmann::json& p = j["pair"];
  nlohmann::json& c = p["clock"];
  c["estimated"] = r.clock_estimated;
  c["offset_s"] = r.clock.offset_s;
  c["drift"] = r.clock.drift;
  if (r.clock_estimated) {
    c["offset_std_s"] = r.clock.offset_std_s;
    c["drift_std"] = r.clock.drift_std;
    c["windows"] = r.clock.windows;
  }
  p["frame_ready"] = r.frame_ready;
  if (r.frame_ready) {
    p["frame_ready_t_s"] = r.frame_ready_t_s;
    p["yaw_right_to_left_deg"] = r.yaw_right_to_left_rad * 180 / M_PI;
  }
  p["step_reach_m"] = r.separation.step_reach_m;
  p["max_normalised_separation"] = r.separation.max_after;
  p["constraint_updates"] = r.separation.updates;
  p["constraint_rejected"] = r.separation.rejected;
  double max_sep = 0;
  for (double s : r.separation_m) max_sep = std::max(max_sep, s);
  p["max_separation_m"] = max_sep;
  p["steps"] = r.steps.size();
  int straight = 0, crossed = 0;
  for (const pipeline::PairStep& s : r.steps) {
    if (!s.straight) continue;
    ++straight;
    crossed += s.stride_width_m < 0;
  }
  p["straight_steps"] = straight;
  p["crossed_steps"] = crossed;
  p["step_length_m"] = column_stats(r.steps, &pipeline::PairStep::step_length_m);
  p["stride_width_m"] = column_stats(r.steps, &pipeline::PairStep::stride_width_m);
  p["double_support_s"] = column_stats(r.steps, &pipeline::PairStep::double_support_s);
  return j;
}

}  // namespace footnav::app
