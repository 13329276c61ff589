#include "footnav/core/tracker/sample_gate.hpp"

#include <cmath>

namespace footnav::core {

namespace {

bool beyond(const Vec3& v, real limit) {
  return std::fabs(v.x) > limit || std::fabs(v.y) > limit || std::fabs(v.z) > limit;
}

}  // namespace

void SampleGate::reset() {
  have_time_ = false;
  last_t_s_ = time_offset_s_ = last_out_t_s_ = 0;
  last_dt_s_ = 0;
  last_accel_b_ = last_gyro_b_ = Vec3{};
}

GatedSample SampleGate::check(const ImuSample& in, TrackerFaults* faults) {
  GatedSample g;
  g.sample = in;
  ImuSample& s = g.sample;
  g.usable = true;
  g.first = !have_time_;
  if (!std::isfinite(s.t_s)) {
    ++faults->nonfinite_samples;
    g.usable = false;
    s.t_s = last_t_s_;
  } else if (have_time_) {
    const double d = s.t_s - last_t_s_;
    if (d < 0) {
      ++faults->backward_timestamps;
      const double offset = time_offset_s_ + (last_t_s_ - s.t_s);
      if (std::isfinite(offset)) time_offset_s_ = offset;
    } else if (d == 0) {
      ++faults->repeated_timestamps;
    } else if (!(d <= double(settings_.max_dt_s))) {
      ++faults->gaps;
      g.dt_s = last_dt_s_ > 0 ? last_dt_s_ : settings_.max_dt_s;
    } else {
      g.dt_s = real(d);
      if (g.dt_s > 0) last_dt_s_ = g.dt_s;
    }
  }
  if (g.usable && (!s.accel_b.is_finite() || !s.gyro_b.is_finite())) {
    ++faults->nonfinite_samples;
    g.usable = false;
  } else if (g.usable && (beyond(s.accel_b, settings_.accel_limit_mps2) || beyond(s.gyro_b, settings_.gyro_limit_rad_s))) {
    ++faults->out_of_range_samples;
    g.usable = false;
  }
  if (g.usable) {
    const real fa = settings_.accel_full_scale_mps2, fg = settings_.gyro_full_scale_rad_s;
    if ((fa > 0 && beyond(s.accel_b, real(0.999) * fa)) || (fg > 0 && beyond(s.gyro_b, real(0.999) * fg)))
      ++faults->saturated_samples;
    last_accel_b_ = s.accel_b;
    last_gyro_b_ = s.gyro_b;
  } else {
    s.accel_b = last_accel_b_;
    s.gyro_b = last_gyro_b_;
    g.dt_s = 0;
  }
  if (s.has_mag && !s.mag_b.is_finite()) {
    ++faults->nonfinite_mag;
    s.has_mag = false;
  } else if (s.has_mag && beyond(s.mag_b, settings_.mag_limit_uT)) {
    ++faults->out_of_range_mag;
    s.has_mag = false;
  }
  have_time_ = true;
  last_t_s_ = s.t_s;
  const double t_out = s.t_s + time_offset_s_;
  s.t_s = std::isfinite(t_out) && t_out >= last_out_t_s_ ? t_out : last_out_t_s_;
  last_out_t_s_ = s.t_s;
  return g;
}

}  // namespace footnav::core
