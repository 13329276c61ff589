// A tracked walk made up for the report tests (no tracker involved): strides of 1.2 m every
// second (0.4 s swing, 0.6 s stance) around a 20 m square, with an optional flight of stairs
// of `stair_strides` strides rising 0.35 m each after the first side, and diagnostics that
// look like a foot's (high filtered squares in swing); add_synthetic_strides gives it strides.
#pragma once

#include <cmath>

#include "footnav/core/gait/gait_analyzer.hpp"
#include "footnav/pipeline/track.hpp"

namespace footnav::test {

inline pipeline::TrackResult synthetic_walk(double duration_s, double rate_hz, int stair_strides = 0) {
  pipeline::TrackResult r;
  const double stride_m = 1.2, side_m = 20;
  const int strides_per_side = int(side_m / stride_m);
  core::Vec3 p{0, 0, 0};
  double heading = 0;
  int stride = 0, on_side = 0;
  const size_t n = size_t(duration_s * rate_hz);
  core::Vec3 start = p;
  uint64_t first = 0;
  for (size_t i = 0; i < n; ++i) {
    const double t = double(i) / rate_hz;
    const double phase = std::fmod(t, 1.0);
    const bool stance = phase >= 0.4;
    const int k = int(t);  // stride number in progress
    if (k > stride && stance) {
      // The swing of stride k-1 just ended.
      ++stride;
      core::StepEvent st;
      st.index = uint32_t(stride);
      st.t_start_s = double(k - 1);
      st.t_end_s = double(k - 1) + 0.4;
      st.first_sample = first;
      st.samples = uint32_t(0.4 * rate_hz);
      st.p_start_w = start;
      st.p_end_w = p;
      st.heading_rad = core::real(heading);
      r.steps.push_back(st);
      if (++on_side == strides_per_side) on_side = 0, heading += 3.14159265358979 / 2;
    }
    if (!stance) {
      if (phase < 1.0 / rate_hz) start = p, first = i;
      const double v = stride_m / (0.4 * rate_hz);
      p.x += core::real(v * std::cos(heading));
      p.y += core::real(v * std::sin(heading));
      if (stair_strides > 0 && stride >= strides_per_side && stride < strides_per_side + stair_strides)
        p.z += core::real(0.35 / (0.4 * rate_hz));
    }
    core::Pose pose;
    pose.t_s = t;
    pose.p_w = p;
    pose.stance = stance;
    pose.step = uint32_t(stride);
    r.poses.push_back(pose);
    pipeline::SampleDiagnostics d;
    d.gyro_heading_rad = float(heading + 0.01 * std::sin(t));
    d.fused_heading_rad = float(heading);
    d.compass_heading_rad = float(heading + 0.05 * std::sin(7 * t));
    d.has_compass = true;
    d.accel_sq_filtered = float(stance ? 0.5 : 200 + 100 * std::sin(20 * t));
    d.gyro_sq_filtered = float(stance ? 0.01 : 8);
    r.diagnostics.push_back(d);
  }
  r.summary.samples = n;
  r.summary.duration_s = n ? r.poses.back().t_s : 0;
  r.summary.steps = uint32_t(r.steps.size());
  return r;
}

/// The strides of synthetic_walk's steps, made up to match it (no gait analyzer involved):
/// toe off where a step starts, heel strike 0.4 s later, 1 s strides of 0.6 s stance, a stride
/// length of 1.2 m +- 4 cm and a max lift of 12 cm. `bouts` bouts of equal length; the first
/// stride of each has no stride time, stance time, shares, cadence or speed (NaN), as measured.
inline void add_synthetic_strides(pipeline::TrackResult* r, uint32_t bouts = 1) {
  const size_t n = r->steps.size();
  for (size_t i = 0; i < n; ++i) {
    const core::StepEvent& st = r->steps[i];
    core::MeasuredStride m;
    m.events.index = uint32_t(i + 1);
    m.events.t_tc_s = st.t_start_s;
    m.events.t_ic_s = st.t_start_s + 0.4;
    m.events.t_ms_s = st.t_start_s - 0.3;
    m.events.p_start_w = st.p_start_w;
    m.events.p_end_w = st.p_end_w;
    core::StrideParameters& p = m.parameters;
    p.bout = uint32_t(1 + i * bouts / n);
    const bool first = i == 0 || r->strides.back().parameters.bout != p.bout;
    const core::real none = NAN;
    p.stride_time_s = first ? none : core::real(1.0);
    p.stance_time_s = first ? none : core::real(0.6);
    p.swing_time_s = core::real(0.4);
    p.stance_share = first ? none : core::real(0.6);
    p.swing_share = first ? none : core::real(0.4);
    p.cadence_steps_per_min = first ? none : core::real(120);
    p.stride_length_m = core::real(1.2 + 0.04 * std::sin(double(i)));
    p.gait_speed_mps = first ? none : p.stride_length_m;
    p.height_change_m = st.p_end_w.z - st.p_start_w.z;
    p.max_lift_m = core::real(0.12);
    p.lateral_excursion_m = core::real(0.03);
    p.turning_angle_rad = 0;
    p.pitch_ic_rad = core::real(0.35);
    p.pitch_tc_rad = core::real(-0.9);
    r->strides.push_back(m);
  }
}

}  // namespace footnav::test
