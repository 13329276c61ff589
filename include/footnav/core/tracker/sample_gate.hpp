// The checks every sample passes before a tracker uses it (docs/errors.md): its time and its
// readings, with the same rules and the same counters for every method.
//
// Time: the sample's own clock, checked, never assumed. A NaN time holds the state; a clock
// that goes back restarts from that sample (the output clock is shifted so that it never goes
// back); an interval beyond max_dt_s is a gap, bridged with the last regular interval (the
// motion in the gap is unknown either way). Readings: NaN/Inf or beyond any sensor's range is
// a fault, not a measurement: the last usable readings stand in with dt = 0. A bad
// magnetometer reading only drops the magnetometer of that sample.
#pragma once

#include <cmath>
#include <cstdint>

#include "footnav/core/tracker/sample.hpp"
#include "footnav/core/tracker/tracker_output.hpp"

namespace footnav::core {

struct SampleGateSettings {
  real max_dt_s = real(0.1);           ///< s: a longer interval is a gap (counted, then bridged)
  real accel_limit_mps2 = real(1000);  ///< m/s^2 (~100 g), beyond any foot-mounted MEMS range
  real gyro_limit_rad_s = real(70);    ///< rad/s (~4000 deg/s), twice the common +-2000 deg/s range
  real mag_limit_uT = real(5000);      ///< uT, ~100 x the Earth's field (AK8963 range 4912 uT)
  /// Full-scale ranges for flagging saturation (a clipped sample is still used); 0 = unknown.
  real accel_full_scale_mps2 = 0;      ///< m/s^2
  /// rad/s: -1 the input's own (pipeline::take_stated_gyro_range), 0 unknown. The ESKF also
  /// takes its clipped readings as attitude noise (gyro_clip.hpp).
  real gyro_full_scale_rad_s = -1;
};

struct GatedSample {
  ImuSample sample;   ///< on the output clock; the last usable readings when !usable
  real dt_s = 0;      ///< s: the interval to integrate over, 0 when the sample is not integrated
  bool usable = false;  ///< the accelerometer and gyro readings are this sample's own
  bool first = false;   ///< the first sample with a time
};

class SampleGate {
 public:
  explicit SampleGate(const SampleGateSettings& settings = {}) : settings_(settings) {}
  void reset();
  /// Checks one sample, counting what is wrong with it in `faults`. Inline: it runs on every
  /// sample of every tracker, and a good sample takes one comparison per reading.
  GatedSample check(const ImuSample& in, TrackerFaults* faults) {
    GatedSample g;
    g.sample = in;
    g.first = !have_time_;
    g.usable = true;
    const double d = in.t_s - last_t_s_;
    if (have_time_ && d > 0 && d <= double(settings_.max_dt_s)) {
      g.dt_s = real(d);  // the regular case
      if (g.dt_s > 0) last_dt_s_ = g.dt_s;
    } else {
      check_time(&g, faults);
    }
    const real fa = settings_.accel_limit_mps2, fg = settings_.gyro_limit_rad_s;
    // |x| <= limit is false for NaN too: one comparison per axis finds every bad reading.
    if (g.usable && within(in.accel_b, fa) && within(in.gyro_b, fg)) {
      if (settings_.accel_full_scale_mps2 > 0 || settings_.gyro_full_scale_rad_s > 0) check_saturation(g.sample, faults);
      last_accel_b_ = in.accel_b;
      last_gyro_b_ = in.gyro_b;
    } else {
      hold_readings(&g, faults);
    }
    if (in.has_mag && !within(in.mag_b, settings_.mag_limit_uT)) drop_mag(&g, faults);
    have_time_ = true;
    last_t_s_ = g.sample.t_s;
    const double t_out = g.sample.t_s + time_offset_s_;
    g.sample.t_s = std::isfinite(t_out) && t_out >= last_out_t_s_ ? t_out : last_out_t_s_;
    last_out_t_s_ = g.sample.t_s;
    return g;
  }
  const SampleGateSettings& settings() const { return settings_; }

 private:
  static bool within(const Vec3& v, real limit) {
    return std::fabs(v.x) <= limit && std::fabs(v.y) <= limit && std::fabs(v.z) <= limit;
  }
  // The rare paths, out of line.
  void check_time(GatedSample* g, TrackerFaults* faults);
  void check_saturation(const ImuSample& s, TrackerFaults* faults) const;
  void hold_readings(GatedSample* g, TrackerFaults* faults);
  void drop_mag(GatedSample* g, TrackerFaults* faults) const;

  SampleGateSettings settings_;
  bool have_time_ = false;
  double last_t_s_ = 0;       ///< s: input clock of the last sample
  double time_offset_s_ = 0;  ///< s: added to the input clock so output time never goes back
  double last_out_t_s_ = 0;   ///< s: output clock of the last sample
  real last_dt_s_ = 0;        ///< s: the last regular interval, used to bridge a gap
  Vec3 last_accel_b_, last_gyro_b_;  ///< the last usable readings
};

}  // namespace footnav::core
