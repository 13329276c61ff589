// The walk: a plan -> footprints of the instrumented foot -> the sensor pose at any time.
//
// Per stride from footprint k (o_k, yaw_k) to k+1, over the movement time tau in [0, 1]:
//   R_f(tau) = Rz(yaw(tau)) Ry(-alpha(tau))      foot attitude, alpha toe-up positive
//   A(tau) = T_k - R_f toe_f                     foot origin if the toe stayed on T_k
//   B(tau) = H_k+1 - R_f heel_f                  foot origin if the heel were on H_k+1
//   o(tau) = A + sigma (B - A) + lift            sigma: 0 in heel-off, 1 in heel strike
// so the toe is exactly fixed during heel-off, the heel exactly fixed during heel strike, and
// every term is C3 because yaw, alpha, sigma and lift are smooth_step blends.
// Pitch is two asymmetric humps: heel up to toe_off_pitch just after toe-off, then toe up to
// heel_strike_pitch just before heel contact; neither extreme sits on a phase join, so the
// foot never stops between heel-off, swing and heel strike.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "motion.hpp"

namespace footnav::sim::detail {
namespace {

struct Footprint {
  double x = 0, y = 0, z = 0;  // m, foot origin on the ground (sole under the ankle)
  double yaw = 0;              // rad, unwrapped
};

struct Stride {
  double t0 = 0, duration = 0;  // s, movement
  int stairs = 0;               // +1 up, -1 down, 0 level
};

JQuat yaw_quat(const Jet& yaw) { return axis_angle(0, 0, 1, yaw); }

JVec3 constant(const core::Vec3& v) { return {Jet{v.x}, Jet{v.y}, Jet{v.z}}; }

JQuat constant(const core::Quat& q) { return {Jet{q.w}, Jet{q.x}, Jet{q.y}, Jet{q.z}}; }

class WalkMotion final : public Motion {
 public:
  WalkMotion(const WalkPlan& plan, std::vector<Footprint> fp, std::vector<Stride> st,
             double duration, std::vector<MagDisturbance> dist)
      : plan_(plan),
        fp_(std::move(fp)),
        st_(std::move(st)),
        duration_(duration),
        dist_(std::move(dist)) {}

  double duration_s() const override { return duration_; }
  std::vector<MagDisturbance> disturbances() const override { return dist_; }

  MotionState at(double t_s) const override {
    // The last stride that has started.
    const auto it = std::upper_bound(st_.begin(), st_.end(), t_s,
                                     [](double t, const Stride& s) { return t < s.t0; });
    const size_t started = size_t(it - st_.begin());
    if (started == 0) return still(0, 0);
    const size_t k = started - 1;
    const Stride& s = st_[k];
    if (t_s >= s.t0 + s.duration) return still(k + 1, uint32_t(k + 1));
    if (t_s <= s.t0) return still(k, uint32_t(k));  // the first instant is still at rest
    return moving(k, t_s);
  }

  std::vector<TruthStride> strides() const override {
    std::vector<TruthStride> out;
    for (size_t k = 0; k < st_.size(); ++k) {
      TruthStride ts;
      ts.index = uint32_t(k + 1);
      ts.t_start_s = st_[k].t0;
      ts.t_end_s = st_[k].t0 + st_[k].duration;
      const JVec3 a = still(k, 0).p_w, b = still(k + 1, 0).p_w;
      ts.p_start_w = {core::real(a.x.v), core::real(a.y.v), core::real(a.z.v)};
      ts.p_end_w = {core::real(b.x.v), core::real(b.y.v), core::real(b.z.v)};
      ts.height_change_m = b.z.v - a.z.v;
      const double half_riser = 0.5 * plan_.stairs.riser_m;
      ts.height_class =
          ts.height_change_m > half_riser ? 1 : (ts.height_change_m < -half_riser ? -1 : 0);
      out.push_back(ts);
    }
    return out;
  }

 private:
  MotionState still(size_t footprint, uint32_t done) const {
    const Footprint& f = fp_[footprint];
    const JQuat q_f = yaw_quat(Jet{f.yaw});
    MotionState m;
    m.p_w = JVec3{Jet{f.x}, Jet{f.y}, Jet{f.z}} + q_f.rotate(constant(plan_.foot.sensor_f));
    m.q_b_to_w = q_f * constant(plan_.foot.q_b_to_f);
    m.stance = true;
    m.strides_done = done;
    return m;
  }

  MotionState moving(size_t k, double t_s) const {
    const GaitSettings& g = plan_.gait;
    const Stride& s = st_[k];
    const Footprint& f0 = fp_[k];
    const Footprint& f1 = fp_[k + 1];
    const Jet tau = (Jet::variable(t_s) - Jet{s.t0}) * Jet{1.0 / s.duration};
    const double t_off = g.heel_off_fraction, t_on = 1.0 - g.heel_strike_fraction;
    const double swing = t_on - t_off;

    // Pitch: flat -> heel up (peak just after toe-off) -> toe up (peak just before heel
    // contact) -> flat; the two humps overlap in mid-swing.
    const double up_peak = 1.15 * t_off, down_peak = t_on - 0.2 * g.heel_strike_fraction;
    const double up_end = t_off + 0.6 * swing, down_start = t_off + 0.4 * swing;
    const Jet alpha = Jet{g.toe_off_pitch_rad} *
                          (smooth_step(tau, 0, up_peak) - smooth_step(tau, up_peak, up_end)) +
                      Jet{g.heel_strike_pitch_rad} * (smooth_step(tau, down_start, down_peak) -
                                                      smooth_step(tau, down_peak, 1));
    // Heading over the whole movement: part of it in the toe pivot of heel-off.
    const Jet yaw = Jet{f0.yaw} + Jet{f1.yaw - f0.yaw} * smooth_step(tau, 0, 1);
    const JQuat q_f = yaw_quat(yaw) * axis_angle(0, 1, 0, -alpha);

    // Horizontal and vertical progress: on stairs the vertical leads going up (lift over the
    // nosing first) and lags going down (clear the nosing of the tread left first).
    const Jet sigma_h = smooth_step(tau, t_off, t_on);
    Jet sigma_z = sigma_h;
    if (s.stairs > 0) sigma_z = smooth_step(tau, t_off, t_off + 0.7 * swing);
    if (s.stairs < 0) sigma_z = smooth_step(tau, t_off + 0.3 * swing, t_on);
    // Lift: 256 u^4 (1-u)^4 peaks at 1 in mid-swing and is C3 at both ends.
    Jet lift{0};
    if (tau.v > t_off && tau.v < t_on) {
      const Jet u = (tau - Jet{t_off}) * Jet{1.0 / swing};
      const Jet w = u * (Jet{1} - u);
      lift = Jet{256 * g.clearance_m} * w * w * w * w;
    }

    const FootGeometry& fg = plan_.foot;
    const JVec3 toe_f{Jet{fg.toe_x_m}, Jet{0}, Jet{0}}, heel_f{Jet{-fg.heel_x_m}, Jet{0}, Jet{0}};
    const JVec3 toe0 = JVec3{Jet{f0.x}, Jet{f0.y}, Jet{f0.z}} + yaw_quat(Jet{f0.yaw}).rotate(toe_f);
    const JVec3 heel1 =
        JVec3{Jet{f1.x}, Jet{f1.y}, Jet{f1.z}} + yaw_quat(Jet{f1.yaw}).rotate(heel_f);
    const JVec3 a = toe0 - q_f.rotate(toe_f);
    const JVec3 b = heel1 - q_f.rotate(heel_f);
    JVec3 o{a.x + sigma_h * (b.x - a.x), a.y + sigma_h * (b.y - a.y),
            a.z + sigma_z * (b.z - a.z) + lift};

    MotionState m;
    m.p_w = o + q_f.rotate(constant(fg.sensor_f));
    m.q_b_to_w = q_f * constant(fg.q_b_to_f);
    m.stance = false;
    m.strides_done = uint32_t(k);
    return m;
  }

  WalkPlan plan_;
  std::vector<Footprint> fp_;
  std::vector<Stride> st_;
  double duration_;
  std::vector<MagDisturbance> dist_;
};

struct Step {
  double dx = 0, dy = 0, dz = 0, dyaw = 0;
  bool straight = false;
  int stairs = 0;
};

std::string check_plan(const WalkPlan& p) {
  const GaitSettings& g = p.gait;
  if (!(g.period_s > 0.2 && g.period_s < 10)) return "gait.period_s must be in (0.2, 10) s";
  if (!(g.stance_fraction > 0 && g.stance_fraction < 0.9))
    return "gait.stance_fraction must be in (0, 0.9)";
  if (!(g.heel_off_fraction > 0 && g.heel_strike_fraction > 0 &&
        g.heel_off_fraction + g.heel_strike_fraction < 0.8))
    return "gait.heel_off_fraction and heel_strike_fraction must be > 0 and sum below 0.8";
  if (!(g.stride_length_m >= 0 && g.stride_length_m < 3))
    return "gait.stride_length_m must be in [0, 3) m";
  if (!(g.clearance_m >= 0 && g.clearance_m < 0.5)) return "gait.clearance_m must be in [0, 0.5) m";
  if (!(p.stairs.riser_m > 0 && p.stairs.riser_m < 0.3 && p.stairs.going_m > 0.1 &&
        p.stairs.going_m < 0.6))
    return "stairs.riser_m must be in (0, 0.3) m and stairs.going_m in (0.1, 0.6) m";
  if (p.segments.empty() || p.segments.front().kind != SegmentKind::stand ||
      !(p.segments.front().duration_s >= 2))
    return "the plan must start with a stand of at least 2 s (the tracker initialises there)";
  for (size_t i = 0; i < p.segments.size(); ++i) {
    const Segment& s = p.segments[i];
    const std::string where = "segment " + std::to_string(i + 1) + ": ";
    if (s.kind == SegmentKind::stand && !(s.duration_s >= 0 && s.duration_s < 1e5))
      return where + "stand duration_s must be in [0, 1e5) s";
    if (s.kind != SegmentKind::stand && s.strides == 0) return where + "expected strides > 0";
    if (s.kind == SegmentKind::stairs && s.stairs_direction != 1 && s.stairs_direction != -1)
      return where + "stairs_direction must be +1 (up) or -1 (down)";
    if (!std::isfinite(s.length_m) || !std::isfinite(s.angle_rad) || s.length_m < 0)
      return where + "length_m must be finite and >= 0, angle_rad finite";
  }
  return {};
}

std::string seconds(double t_s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", t_s);
  return buf;
}

// Two feet alternate with a double support between every two strides, which needs the
// movement shorter than half a period, and the left's extra strides need room in the stands.
std::string check_pair(const WalkPlan& p) {
  const GaitSettings& g = p.gait;
  if (!(g.stance_fraction > 0.5))
    return "gait.stance_fraction must be above 0.5 (both feet on the ground between strides)";
  const double move = (1 - g.stance_fraction) * g.period_s;
  if (!(p.segments.front().duration_s > 0.5 * g.period_s))
    return "the first stand must last more than half a gait period (" +
           seconds(0.5 * g.period_s) + " s): the left foot starts then";
  bool walked = false, stood = false;
  double stand_s = 0;  // since the last walking segment
  for (size_t i = 0; i < p.segments.size(); ++i) {
    const Segment& s = p.segments[i];
    if (s.kind == SegmentKind::stand) {
      stood = true;
      stand_s += s.duration_s;
      continue;
    }
    if (walked && stood && stand_s < move)
      return "segment " + std::to_string(i) + ": the stands between two walks must last at least " +
             seconds(move) + " s (one movement of the foot)";
    walked = true;
    stood = false;
    stand_s = 0;
  }
  return {};
}

// The footprint moved sideways by d to its left (negative: to its right).
Footprint sideways(const Footprint& f, double d) {
  Footprint o = f;
  o.x -= d * std::sin(f.yaw);
  o.y += d * std::cos(f.yaw);
  return o;
}

Footprint midpoint(const Footprint& a, const Footprint& b) {
  return {0.5 * (a.x + b.x), 0.5 * (a.y + b.y), 0.5 * (a.z + b.z), 0.5 * (a.yaw + b.yaw)};
}

// The path's footprints and strides -> one foot's, in the frame of the right sensor at t = 0.
// The right foot steps on the path shifted right; the left on the midpoints shifted left,
// half a period earlier, with an extra half stride at the end of every walk between stands,
// so both feet stand side by side at every stand.
void split_feet(const WalkPlan& plan, const WalkFeet& feet, const std::vector<bool>& ends_run,
                std::vector<Footprint>& fp, std::vector<Stride>& st,
                std::vector<MagDisturbance>& dist) {
  const double half = 0.5 * feet.stride_width_m;
  // The right sensor starts where the single foot's would, so the world moves by this.
  const Footprint r0 = sideways(fp.front(), -half);
  const double dx = fp.front().x - r0.x, dy = fp.front().y - r0.y;
  for (MagDisturbance& d : dist) {
    d.center_w.x += core::real(dx);
    d.center_w.y += core::real(dy);
  }
  auto place = [&](Footprint f) {
    f.x += dx;
    f.y += dy;
    return f;
  };
  std::vector<Footprint> out;
  if (feet.foot == WalkFoot::right) {
    for (const Footprint& f : fp) out.push_back(place(sideways(f, -half)));
    fp = std::move(out);
    return;
  }
  const double half_period = 0.5 * plan.gait.period_s;
  const double half_riser = 0.5 * plan.stairs.riser_m;
  auto stairs_class = [&](const Footprint& a, const Footprint& b) {
    const double dz = b.z - a.z;
    return dz > half_riser ? 1 : (dz < -half_riser ? -1 : 0);
  };
  std::vector<Stride> left;
  out.push_back(place(sideways(fp.front(), half)));
  for (size_t k = 0; k < st.size(); ++k) {
    out.push_back(place(sideways(midpoint(fp[k], fp[k + 1]), half)));
    left.push_back({st[k].t0 - half_period, st[k].duration,
                    stairs_class(out[out.size() - 2], out.back())});
    if (ends_run[k]) {
      out.push_back(place(sideways(fp[k + 1], half)));
      left.push_back({st[k].t0 + half_period, st[k].duration,
                      stairs_class(out[out.size() - 2], out.back())});
    }
  }
  fp = std::move(out);
  st = std::move(left);
}

}  // namespace

std::unique_ptr<Motion> make_walk(const WalkPlan& plan, std::string* error,
                                  const WalkFeet& feet) {
  if (std::string e = check_plan(plan); !e.empty()) {
    *error = "walk plan: " + e;
    return nullptr;
  }
  // 1. The strides as displacements of the foot origin, heading by heading.
  std::vector<Step> steps;
  double h = plan.initial_heading_rad;
  for (const Segment& s : plan.segments) {
    for (uint32_t i = 0; i < s.strides; ++i) {
      Step st;
      if (s.kind == SegmentKind::straight) {
        const double len = s.length_m > 0 ? s.length_m / s.strides : plan.gait.stride_length_m;
        st.dx = len * std::cos(h);
        st.dy = len * std::sin(h);
        st.straight = true;
      } else if (s.kind == SegmentKind::turn) {
        st.dyaw = s.angle_rad / s.strides;
        st.dx = s.length_m * std::cos(h + st.dyaw / 2);
        st.dy = s.length_m * std::sin(h + st.dyaw / 2);
        h += st.dyaw;
      } else if (s.kind == SegmentKind::stairs) {
        const double len = 2 * plan.stairs.going_m;
        st.dx = len * std::cos(h);
        st.dy = len * std::sin(h);
        st.dz = 2 * plan.stairs.riser_m * s.stairs_direction;
        st.stairs = s.stairs_direction;
      }
      steps.push_back(st);
    }
  }
  // 2. Footprints, the first placed so that the sensor starts at the origin.
  const core::Vec3& r = plan.foot.sensor_f;
  auto lay_out = [&](std::vector<Footprint>& fp) {
    fp.clear();
    Footprint f;
    f.yaw = plan.initial_heading_rad;
    f.x = -(std::cos(f.yaw) * r.x - std::sin(f.yaw) * r.y);
    f.y = -(std::sin(f.yaw) * r.x + std::cos(f.yaw) * r.y);
    f.z = -r.z;
    fp.push_back(f);
    for (const Step& st : steps) {
      f.x += st.dx;
      f.y += st.dy;
      f.z += st.dz;
      f.yaw += st.dyaw;
      fp.push_back(f);
    }
  };
  std::vector<Footprint> fp;
  lay_out(fp);
  if (plan.return_to_start && !steps.empty()) {
    // The sensor returns to the origin when the last foot origin is o_end below; spread the
    // miss over the straight strides (a few cm each for the paper's walks).
    const Footprint& e = fp.back();
    const double want_x = -(std::cos(e.yaw) * r.x - std::sin(e.yaw) * r.y);
    const double want_y = -(std::sin(e.yaw) * r.x + std::cos(e.yaw) * r.y);
    const double miss_z = e.z + r.z;
    if (std::abs(miss_z) > 1e-9) {
      *error = "walk plan: return_to_start, but the plan ends " + std::to_string(miss_z) +
               " m above its start; expected as many stairs down as up";
      return nullptr;
    }
    const size_t n =
        size_t(std::count_if(steps.begin(), steps.end(), [](const Step& s) { return s.straight; }));
    if (n == 0) {
      *error = "walk plan: return_to_start needs at least one straight stride to adjust";
      return nullptr;
    }
    const double cx = (want_x - e.x) / double(n), cy = (want_y - e.y) / double(n);
    for (Step& st : steps)
      if (st.straight) {
        st.dx += cx;
        st.dy += cy;
      }
    lay_out(fp);
  }
  // 3. Timing: a stride is a movement followed by a still stance.
  std::vector<Stride> st;
  std::vector<bool> ends_run;  // the stride is the last before a stand (or the end)
  const double move = (1 - plan.gait.stance_fraction) * plan.gait.period_s;
  double t = 0;
  size_t k = 0;
  std::vector<MagDisturbance> dist = plan.mag_disturbances;
  for (const Segment& s : plan.segments) {
    if (s.kind == SegmentKind::stand) {
      if (!ends_run.empty()) ends_run.back() = true;
      t += s.duration_s;
      continue;
    }
    if (s.kind == SegmentKind::stairs && plan.stairs.rail_field_uT > 0) {
      // A rail beside the middle of the flight, 0.6 m to the right of the walking line.
      const Footprint& mid = fp[k + s.strides / 2];
      MagDisturbance d;
      d.center_w = {core::real(mid.x + 0.6 * std::sin(mid.yaw)),
                    core::real(mid.y - 0.6 * std::cos(mid.yaw)), core::real(mid.z + 0.8)};
      d.core_radius_m = 1.0;
      d.radius_m = 2.5;
      const double m = plan.stairs.rail_field_uT;
      d.field_w = {core::real(0.6 * m), core::real(-0.48 * m), core::real(0.64 * m)};
      dist.push_back(d);
    }
    for (uint32_t i = 0; i < s.strides; ++i, ++k) {
      st.push_back({t, move, steps[k].stairs});
      ends_run.push_back(false);
      t += plan.gait.period_s;
    }
  }
  if (!ends_run.empty()) ends_run.back() = true;
  if (feet.foot != WalkFoot::single) {
    if (std::string e = check_pair(plan); !e.empty()) {
      *error = "walk plan for two feet: " + e;
      return nullptr;
    }
    split_feet(plan, feet, ends_run, fp, st, dist);
  }
  return std::make_unique<WalkMotion>(plan, std::move(fp), std::move(st), t, std::move(dist));
}

}  // namespace footnav::sim::detail
