#include "footnav/core/gait/gait_event_detector.hpp"

#include <cmath>

namespace footnav::core {

namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// rad, the least excursion of the swing's integrated sagittal rate that is a pitch (3 degrees;
/// a gyro bias of 0.02 rad/s drifts 0.02 rad over a second's swing).
constexpr double kMinPitchRad = 0.05;

int16_t clamped_mm(real m) {
  const real mm = m * real(1000);
  return mm >= real(32767) ? int16_t(32767) : mm <= real(-32767) ? int16_t(-32767) : int16_t(std::lround(mm));
}

}  // namespace

void GaitEventDetector::reset() { *this = GaitEventDetector(settings_); }

const GaitEventDetector::Held& GaitEventDetector::held(uint32_t age) const {
  return ring_[(head_ + kCapacity - 1 - age) % kCapacity];
}

uint64_t GaitEventDetector::sample_of(const Held& h) const {
  const uint64_t newest = next_sample_ - 1;
  return newest - uint32_t(uint32_t(newest) - h.sample_low);
}

void GaitEventDetector::start_stance_at(const ImuSample& s, uint64_t index, const Pose& pose) {
  quiet_rate_ = s.gyro_b.norm();
  t_quiet_s_ = s.t_s;
  quiet_sample_ = index;
  up_b_ = s.accel_b.normalized();
  p_quiet_w_ = pose.p_w;
  q_quiet_b_to_w_ = pose.q_b_to_w;
}

bool GaitEventDetector::update(const ImuSample& s, const Pose& pose) {
  const uint64_t index = next_sample_++;
  if (!std::isfinite(s.t_s) || !finite(s.accel_b) || !finite(s.gyro_b)) return false;
  const bool stance = pose.stance;
  if (search_.stage != Stage::kNone && count_ == kCapacity) {
    // The new sample takes the oldest slot: the search still reading it goes on first; when it
    // cannot (the lateral excursion reads the swing until the final sample), the whole search
    // runs at the final sample, on what is held then.
    const uint32_t going = stored_ - kCapacity;
    while (search_.regular && search_needs() == going && search_step()) {
    }
    if (search_needs() == going) search_.regular = false;
  }
  Held& h = ring_[head_];
  h = Held{s.t_s, uint32_t(index), s.accel_b.norm(), s.gyro_b};
  head_ = (head_ + 1) % kCapacity;
  if (count_ < kCapacity) ++count_;
  ++stored_;
  // The searches started at the flag's stance see what the final sample's would if the
  // samples after it are later (it is the newest sample at or before the flag's time).
  if (search_.stage != Stage::kNone && !(s.t_s > t_stance_flag_s_)) search_.regular = false;

  const real rate = s.gyro_b.norm();
  const double dt = s.t_s - t_last_s_;
  t_last_s_ = s.t_s;
  bool emitted = false;
  switch (phase_) {
    case Phase::kLanding:
      if (stance) {
        if (rate < quiet_rate_) start_stance_at(s, index, pose);  // the next stride's mid-stance
        if (s.t_s < t_stance_flag_s_ + double(settings_.ic_after_s)) break;
        emitted = finish_stride(index, pose);
        phase_ = Phase::kStance;
        break;
      }
      if (s.t_s - t_stance_flag_s_ < double(settings_.min_stance_s)) {  // a flicker: one swing
        phase_ = Phase::kSwing;
        search_.stage = Stage::kNone;  // the swing goes on: its axis is not known yet
        break;
      }
      // A stance shorter than ic_after_s (running, a quick turn): final as the foot leaves it.
      emitted = finish_stride(index, pose);
      [[fallthrough]];
    case Phase::kStance:
      if (stance) {
        if (!seen_stance_ || rate < quiet_rate_) start_stance_at(s, index, pose);
        seen_stance_ = true;
        break;
      }
      if (!seen_stance_) break;  // moving from the start: no stance to begin a stride from
      phase_ = Phase::kSwing;
      t_swing_flag_s_ = s.t_s;
      swing_flag_sample_ = index;
      swing_turn_rad_ = 0;
      for (real& m : swing_m_) m = 0;
      pending_ = GaitStride{};
      pending_.t_ms_s = t_quiet_s_;
      pending_.ms_sample = quiet_sample_;
      pending_.p_start_w = p_quiet_w_;
      pending_.heading_start_rad = q_quiet_b_to_w_.yaw();  // one atan2 a stride, not one a stiller sample
      max_z_m_ = pose.p_w.z;
      [[fallthrough]];
    case Phase::kSwing:
      if (!stance) {
        if (pose.p_w.z > max_z_m_) max_z_m_ = pose.p_w.z;
        const real turn_rate = s.gyro_b.dot(up_b_);
        if (dt > 0) swing_turn_rad_ += turn_rate * real(dt);
        const Vec3 g = s.gyro_b - up_b_ * turn_rate;  // the heading's turn left out
        swing_m_[0] += g.x * g.x;
        swing_m_[1] += g.x * g.y;
        swing_m_[2] += g.x * g.z;
        swing_m_[3] += g.y * g.y;
        swing_m_[4] += g.y * g.z;
        swing_m_[5] += g.z * g.z;
      }
      if (stance) {
        phase_ = Phase::kLanding;
        t_stance_flag_s_ = s.t_s;
        stance_flag_sample_ = index;
        start_stance_at(s, index, pose);
        if (settings_.spread_search) start_search();  // the swing is all held now
      }
      break;
  }
  const Vec3 d_w = pose.p_w - pending_.p_start_w;  // from this stride's start, known by now
  h.dx_mm = clamped_mm(d_w.x);
  h.dy_mm = clamped_mm(d_w.y);
  if (search_.stage != Stage::kNone && search_.regular)
    for (uint32_t k = 0; k < kWorkPerSample && search_step(); ++k) {
    }
  return emitted;
}

bool GaitEventDetector::finish_stride(uint64_t index, const Pose& pose) {
  finish_search(pose);
  search_.stage = Stage::kNone;
  const bool swing = pending_.t_ic_s - pending_.t_tc_s >= double(settings_.min_swing_s) &&
                     swing_peak_ >= settings_.min_swing_rate_radps;
  const bool turned = std::fabs(swing_turn_rad_) >= settings_.min_pivot_turn_rad;
  // A spin on the ball of the foot: it turned more about the vertical than it pitched, and its
  // heel was still up where the heel strike was found (a step lands toe up, on the heel).
  const bool spin = swing && turned && std::fabs(swing_turn_rad_) > swing_pitch_range_ &&
                    pending_.pitch_ic_rad < real(-kMinPitchRad);
  // No swing: a pivot if the foot turned, else a shuffle (no row).
  pending_.turn_pivot = spin || (!swing && turned);
  if (!swing && !pending_.turn_pivot) return false;
  if (pending_.turn_pivot) {  // no swing rotation to refine the flag's times from
    pending_.t_tc_s = t_swing_flag_s_;
    pending_.t_ic_s = t_stance_flag_s_;
    pending_.tc_sample = swing_flag_sample_;
    pending_.ic_sample = stance_flag_sample_;
    pending_.pitch_tc_rad = pending_.pitch_ic_rad = real(NAN);
  }
  pending_.index = ++strides_;
  pending_.final_sample = index;
  pending_.p_end_w = pose.p_w;
  pending_.heading_end_rad = pose.q_b_to_w.yaw();
  pending_.max_lift_m = max_z_m_ - pending_.p_start_w.z;
  stride_ = pending_;
  return true;
}

Vec3 GaitEventDetector::swing_axis(uint32_t flat, uint32_t last, real* pitch_range) const {
  // Principal eigenvector of the swing's sum of g g^T (g without its component along the
  // stance's vertical, so that a turning step still gives its pitch axis) by power iteration, started from the
  // column of the largest diagonal term (never orthogonal to the dominant axis in practice).
  const real* m = swing_m_;
  auto mul = [m](const Vec3& v) {
    return Vec3{m[0] * v.x + m[1] * v.y + m[2] * v.z, m[1] * v.x + m[3] * v.y + m[4] * v.z,
                m[2] * v.x + m[4] * v.y + m[5] * v.z};
  };
  Vec3 v = m[0] >= m[3] && m[0] >= m[5] ? Vec3{m[0], m[1], m[2]}
           : m[3] >= m[5]               ? Vec3{m[1], m[3], m[4]}
                                        : Vec3{m[2], m[4], m[5]};
  for (int i = 0; i < 16; ++i) v = mul(v).normalized();
  v = v.normalized();
  // The sign: integrated from the foot flat at mid-stance (the flag's swing starts with the heel
  // already up), the pitch goes heel up before toe off and toe up at heel strike, in that order
  // (Perry, Gait Analysis, 1992). Make the earlier extreme the negative one: the swing's forward
  // rotation is then positive. Not the larger one: a step from standing lifts the heel little
  // (gait initiation), its toe-up pitch and the foot's slap after it are the larger excursions.
  double angle = 0, low = 0, high = 0;
  uint32_t low_age = flat, high_age = flat;
  for (uint32_t age = flat; age-- > last;) {
    const Held& h = held(age);
    angle += double(h.gyro_b.dot(v)) * (h.t_s - held(age + 1).t_s);
    if (angle < low) {
      low = angle;
      low_age = age;
    }
    if (angle > high) {
      high = angle;
      high_age = age;
    }
  }
  // A side under kMinPitchRad is no pitch (the gyro's drift over a swing): a step into standing
  // lands flat, its only excursion the heel-up one, which is then the larger.
  const bool both_sides = -low >= kMinPitchRad && high >= kMinPitchRad;
  const bool keep = both_sides ? low_age >= high_age : -low >= high;
  *pitch_range = real(high - low);
  return keep ? v : v * real(-1);
}

real GaitEventDetector::window_mean(uint32_t at, uint32_t end, const Vec3& axis, RateWindow& w) const {
  constexpr double half = double(kPeakWindowS) / 2;
  const double t = held_id(at).t_s;
  while (w.lead != end + 1 && held_id(w.lead).t_s - t <= half) {
    w.sum += held_id(w.lead).gyro_b.dot(axis);
    ++w.n;
    ++w.lead;
  }
  while (w.trail != at && t - held_id(w.trail).t_s > half) {
    w.sum -= held_id(w.trail).gyro_b.dot(axis);
    --w.n;
    ++w.trail;
  }
  return w.n > 0 ? w.sum / real(w.n) : real(0);
}

void GaitEventDetector::find_events(const Pose& pose_now) {
  swing_peak_ = swing_pitch_range_ = 0;
  pending_.t_tc_s = t_swing_flag_s_;
  pending_.t_ic_s = t_stance_flag_s_;
  // Ages count back from the newest sample: the swing runs from `oldest` down to `last`.
  uint32_t oldest = 0;
  while (oldest + 1 < count_ && held(oldest + 1).t_s >= t_swing_flag_s_) ++oldest;
  uint32_t last = 0;
  while (last < oldest && held(last).t_s > t_stance_flag_s_) ++last;
  pending_.tc_sample = sample_of(held(oldest));
  pending_.ic_sample = sample_of(held(last));
  uint32_t flat = oldest;  // mid-stance, or the oldest held sample if it is older
  while (flat + 1 < count_ && held(flat + 1).t_s >= pending_.t_ms_s) ++flat;
  const Vec3 axis = swing_axis(flat, last, &swing_pitch_range_);
  if (axis.squared_norm() == 0) return;
  auto rate = [this, &axis](uint32_t age) { return held(age).gyro_b.dot(axis); };
  // The swing's peak: of the rate's centred mean, in ids (as the spread search goes).
  const uint32_t newest = stored_ - 1;
  RateWindow window;
  window.trail = window.lead = newest - oldest;
  uint32_t peak = oldest;
  real peak_mean = window_mean(newest - oldest, newest - last, axis, window);
  for (uint32_t age = oldest; age-- > last;) {
    const real m = window_mean(newest - age, newest - last, axis, window);
    if (m > peak_mean) peak = age, peak_mean = m;
  }
  swing_peak_ = peak_mean;
  // Terminal contact: the push-off's rate minimum, then the acceleration peak up to the swing's peak.
  uint32_t push = oldest;
  for (uint32_t age = oldest; age-- > peak + 1;)
    if (rate(age) < rate(push)) push = age;
  // The toe leaves while the heel-up rotation lasts: up to the rate's upward zero crossing.
  uint32_t reversal = push;
  while (reversal > peak + 1 && rate(reversal) < 0) --reversal;
  uint32_t tc = push;
  for (uint32_t age = push; age-- > reversal;)
    if (held(age).accel_norm > held(tc).accel_norm) tc = age;
  pending_.t_tc_s = held(tc).t_s;
  pending_.tc_sample = sample_of(held(tc));
  // Initial contact: the last downward crossing after the peak that comes before the impact
  // (the largest acceleration norm after the peak), else the first after it.
  uint32_t ic = last;
  bool found = false, crossed = false;
  uint32_t cross = 0;
  real impact = -1;
  for (uint32_t age = peak; age-- > 0;) {
    if (rate(age + 1) >= 0 && rate(age) < 0) {
      crossed = true;
      cross = age;
      if (!found) found = true, ic = age;
    }
    if (held(age).accel_norm > impact) {
      impact = held(age).accel_norm;
      if (crossed) found = true, ic = cross;
    }
  }
  if (found) {
    const real r0 = rate(ic + 1), r1 = rate(ic);
    const Held& before = held(ic + 1);
    const Held& h = held(ic);
    const double f = double(r0 / (r0 - r1));
    pending_.t_ic_s = before.t_s + f * (h.t_s - before.t_s);
    pending_.ic_sample = sample_of(h);
  }
  measure_swing(flat, oldest, last, axis, tc, ic, pose_now);
}

void GaitEventDetector::measure_swing(uint32_t flat, uint32_t oldest, uint32_t last, const Vec3& axis, uint32_t tc, uint32_t ic,
                                      const Pose& pose_now) {
  // Pitch: the sagittal rate integrated from mid-stance, the foot flat (the stance flag lags
  // the heel's rise, so the rise is integrated too).
  double angle = 0;
  pending_.pitch_tc_rad = pending_.pitch_ic_rad = 0;
  for (uint32_t age = flat; age-- > 0;) {
    angle += double(held(age).gyro_b.dot(axis)) * (held(age).t_s - held(age + 1).t_s);
    if (age == tc) pending_.pitch_tc_rad = real(angle);
    if (age == ic) pending_.pitch_ic_rad = real(angle);
  }
  lateral_excursion(oldest, last, pose_now);
}

void GaitEventDetector::lateral_excursion(uint32_t oldest, uint32_t last, const Pose& pose_now) {
  // The farthest held swing position from the line through both stances.
  const Vec3 d_end = pose_now.p_w - pending_.p_start_w;
  const real ex = d_end.x, ey = d_end.y;
  const real len = std::sqrt(ex * ex + ey * ey);
  // The distance is |ex y - ey x| / len (or, on the spot, sqrt(x^2 + y^2)), in held mm: the
  // division, the square root and the mm's scale are monotonic, so they are taken once, of the
  // largest term (no division per held sample, the lateral excursion being the part of the
  // stride that must wait for the final pose).
  const bool along = len > real(0.01);
  real largest = 0;
  for (uint32_t age = oldest + 1; age-- > last;) {
    const real x = real(held(age).dx_mm), y = real(held(age).dy_mm);
    const real a = along ? std::fabs(ex * y - ey * x) : x * x + y * y;
    if (a > largest) largest = a;
  }
  // An infinite len (from an overflow) makes every distance 0 or NaN: none counts.
  const real mm = along ? (std::isfinite(len) ? largest / len : real(0)) : std::sqrt(largest);
  pending_.lateral_excursion_m = mm / real(1000);
}

// The same searches as find_events() in stages, one held sample (or one power iteration) a
// step, the same sums in the same order; ids instead of ages since samples keep arriving.
void GaitEventDetector::start_search() {
  uint32_t oldest = 0;
  while (oldest + 1 < count_ && held(oldest + 1).t_s >= t_swing_flag_s_) ++oldest;
  uint32_t last = 0;
  while (last < oldest && held(last).t_s > t_stance_flag_s_) ++last;
  uint32_t flat = oldest;
  while (flat + 1 < count_ && held(flat + 1).t_s >= pending_.t_ms_s) ++flat;
  search_ = Search{};
  search_.stage = Stage::kAxis;
  const uint32_t newest = stored_ - 1;
  search_.flat = newest - flat;
  search_.oldest = newest - oldest;
  search_.last = newest - last;
  const real* m = swing_m_;  // the power iteration's start, as in swing_axis()
  search_.axis = m[0] >= m[3] && m[0] >= m[5] ? Vec3{m[0], m[1], m[2]}
                 : m[3] >= m[5]               ? Vec3{m[1], m[3], m[4]}
                                              : Vec3{m[2], m[4], m[5]};
}

uint32_t GaitEventDetector::search_needs() const {
  switch (search_.stage) {
    case Stage::kAxis: return search_.flat;
    case Stage::kSign: return search_.at;
    default: return search_.oldest;  // the pitch pass resumes there, the lateral excursion reads from there
  }
}

bool GaitEventDetector::search_step() {
  Search& q = search_;
  auto rate = [this, &q](uint32_t id) { return held_id(id).gyro_b.dot(q.axis); };
  switch (q.stage) {
    case Stage::kAxis: {
      if (q.iteration < 16) {
        const real* m = swing_m_;
        const Vec3& v = q.axis;
        q.axis = Vec3{m[0] * v.x + m[1] * v.y + m[2] * v.z, m[1] * v.x + m[3] * v.y + m[4] * v.z,
                      m[2] * v.x + m[4] * v.y + m[5] * v.z}
                     .normalized();
        ++q.iteration;
        return true;
      }
      q.axis = q.axis.normalized();
      q.at = q.low_at = q.high_at = q.flat;
      q.stage = Stage::kSign;
      return true;
    }
    case Stage::kSign: {
      if (q.at != q.last) {
        const uint32_t id = q.at + 1;
        const Held& h = held_id(id);
        q.angle += double(h.gyro_b.dot(q.axis)) * (h.t_s - held_id(q.at).t_s);
        if (q.angle < q.low) {
          q.low = q.angle;
          q.low_at = id;
        }
        if (q.angle > q.high) {
          q.high = q.angle;
          q.high_at = id;
        }
        if (id == q.oldest) q.angle_at_oldest = q.angle;
        q.at = id;
        return true;
      }
      // The sign as swing_axis() gives it: the earlier extreme is the heel-up one.
      const bool both_sides = -q.low >= kMinPitchRad && q.high >= kMinPitchRad;
      if (!(both_sides ? q.low_at <= q.high_at : -q.low >= q.high)) {
        q.axis = q.axis * real(-1);
        q.angle_at_oldest = -q.angle_at_oldest;  // the pitch about the signed axis
      }
      if (q.axis.squared_norm() == 0) {
        q.stage = Stage::kDone;
        return false;
      }
      q.measure = true;
      q.peak = q.at = q.oldest;
      q.window.trail = q.window.lead = q.oldest;
      q.peak_mean = window_mean(q.oldest, q.last, q.axis, q.window);
      q.stage = Stage::kPeak;
      return true;
    }
    case Stage::kPeak: {
      if (q.at != q.last) {
        const real m = window_mean(++q.at, q.last, q.axis, q.window);
        if (m > q.peak_mean) q.peak = q.at, q.peak_mean = m;
        return true;
      }
      q.push = q.at = q.oldest;
      q.push_rate = rate(q.push);
      q.stage = Stage::kPush;
      return true;
    }
    case Stage::kPush: {
      if (q.at + 1 < q.peak) {
        const real r = rate(++q.at);
        if (r < q.push_rate) q.push = q.at, q.push_rate = r;
        return true;
      }
      q.reversal = q.push;
      q.stage = Stage::kReversal;
      return true;
    }
    case Stage::kReversal: {
      if (q.reversal + 1 < q.peak && rate(q.reversal) < 0) {
        ++q.reversal;
        return true;
      }
      q.tc = q.at = q.push;
      q.stage = Stage::kToeOff;
      return true;
    }
    case Stage::kToeOff: {
      if (q.at != q.reversal) {
        ++q.at;
        if (held_id(q.at).accel_norm > held_id(q.tc).accel_norm) q.tc = q.at;
        return true;
      }
      q.at = q.peak;  // the crossing search: ids after the peak
      q.rate_at = rate(q.peak);
      q.ic = q.last;
      q.pitch_at = q.oldest;  // the pitch pass: from `oldest`, where the sign pass left it
      q.pitch = q.angle_at_oldest;
      if (q.oldest != q.flat) {  // the integration starts after `flat`: nothing to take there
        if (q.tc == q.oldest) q.tc_pitched = true, q.pitch_tc = q.pitch;
        if (q.last == q.oldest) q.pitch_at_last = q.pitch;
      }
      q.stage = Stage::kHeelStrike;
      return true;
    }
    case Stage::kHeelStrike: {
      // The pitch pass up to the crossing search, then both a sample at a time up to the newest:
      // the crossings after the peak and the impact (find_events() says which crossing is taken).
      const bool scan = q.pitch_at == q.at;
      if (scan && q.at == stored_ - 1) return false;  // waits for the next sample
      const uint32_t id = ++q.pitch_at;
      const Held& h = held_id(id);
      q.pitch += double(h.gyro_b.dot(q.axis)) * (h.t_s - held_id(id - 1).t_s);
      if (id == q.tc) q.tc_pitched = true, q.pitch_tc = q.pitch;
      if (id == q.last) q.pitch_at_last = q.pitch;
      if (!scan) return true;
      const real r0 = q.rate_at, r1 = rate(id);
      q.at = id;
      q.rate_at = r1;
      if (r0 >= 0 && r1 < 0) {
        q.crossed = true;
        q.cross = id;
        q.pitch_cross = q.pitch;
        if (!q.ic_found) q.ic_found = true, q.ic = id, q.pitch_ic = q.pitch;
      }
      if (h.accel_norm > q.impact) {
        q.impact = h.accel_norm;
        if (q.crossed) q.ic_found = true, q.ic = q.cross, q.pitch_ic = q.pitch_cross;
      }
      return true;
    }
    case Stage::kNone:
    case Stage::kDone: return false;
  }
  return false;
}

void GaitEventDetector::finish_search(const Pose& pose_now) {
  if (search_.stage == Stage::kNone || !search_.regular) {
    find_events(pose_now);
    return;
  }
  while (search_step()) {
  }
  const Search& q = search_;
  pending_.t_tc_s = t_swing_flag_s_;
  pending_.t_ic_s = t_stance_flag_s_;
  pending_.tc_sample = sample_of(held_id(q.oldest));
  pending_.ic_sample = sample_of(held_id(q.last));
  swing_peak_ = 0;
  swing_pitch_range_ = real(q.high - q.low);
  if (!q.measure) return;
  swing_peak_ = q.peak_mean;
  pending_.t_tc_s = held_id(q.tc).t_s;
  pending_.tc_sample = sample_of(held_id(q.tc));
  if (q.ic_found) {
    const Held& before = held_id(q.ic - 1);
    const Held& h = held_id(q.ic);
    const real r0 = before.gyro_b.dot(q.axis), r1 = h.gyro_b.dot(q.axis);
    const double f = double(r0 / (r0 - r1));
    pending_.t_ic_s = before.t_s + f * (h.t_s - before.t_s);
    pending_.ic_sample = sample_of(h);
  }
  pending_.pitch_tc_rad = q.tc_pitched ? real(q.pitch_tc) : real(0);
  pending_.pitch_ic_rad = q.ic_found ? real(q.pitch_ic) : real(q.pitch_at_last);
  const uint32_t newest = stored_ - 1;
  lateral_excursion(newest - q.oldest, newest - q.last, pose_now);
}

}  // namespace footnav::core
