#include "footnav/core/tracker/sample_gate.hpp"

#include <cmath>

namespace footnav::core {

void SampleGate::reset() {
  have_time_ = false;
  last_t_s_ = time_offset_s_ = last_out_t_s_ = 0;
  last_dt_s_ = 0;
  last_accel_b_ = last_gyro_b_ = Vec3{};
}

void SampleGate::check_time(GatedSample* g, TrackerFaults* faults) {
  ImuSample& s = g->sample;
  g->dt_s = 0;
  if (!std::isfinite(s.t_s)) {
    ++faults->nonfinite_samples;
    g->usable = false;
    s.t_s = last_t_s_;
    return;
  }
  if (!have_time_) return;
  const double d = s.t_s - last_t_s_;
  if (d < 0) {
    // The clock went back (a reset or a glitch): restart from it rather than refusing every
    // later sample; the output clock is shifted so that it never goes back.
    ++faults->backward_timestamps;
    const double offset = time_offset_s_ + (last_t_s_ - s.t_s);
    if (std::isfinite(offset)) time_offset_s_ = offset;
  } else if (d == 0) {
    ++faults->repeated_timestamps;
  } else {
    // A gap: the samples in it are lost; integrate this one over a regular interval instead of
    // the whole gap (the foot's motion in the gap is unknown either way).
    ++faults->gaps;
    g->dt_s = last_dt_s_ > 0 ? last_dt_s_ : settings_.max_dt_s;
  }
}

void SampleGate::check_saturation(const ImuSample& s, TrackerFaults* faults) const {
  const real fa = settings_.accel_full_scale_mps2, fg = settings_.gyro_full_scale_rad_s;
  if ((fa > 0 && !within(s.accel_b, real(0.999) * fa)) || (fg > 0 && !within(s.gyro_b, real(0.999) * fg)))
    ++faults->saturated_samples;
}

void SampleGate::hold_readings(GatedSample* g, TrackerFaults* faults) {
  ImuSample& s = g->sample;
  if (g->usable) {  // a time fault was counted already
    if (!s.accel_b.is_finite() || !s.gyro_b.is_finite())
      ++faults->nonfinite_samples;
    else
      ++faults->out_of_range_samples;
  }
  g->usable = false;
  s.accel_b = last_accel_b_;
  s.gyro_b = last_gyro_b_;
  g->dt_s = 0;
}

void SampleGate::drop_mag(GatedSample* g, TrackerFaults* faults) const {
  if (!g->sample.mag_b.is_finite())
    ++faults->nonfinite_mag;
  else
    ++faults->out_of_range_mag;
  g->sample.has_mag = false;
}

}  // namespace footnav::core
