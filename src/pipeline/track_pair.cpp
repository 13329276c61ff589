#include "footnav/pipeline/track_pair.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "footnav/pipeline/stream_track.hpp"

namespace footnav::pipeline {

namespace {

/// Keeps what one foot's StreamTracker emits, and passes its steps to the pair's frame.
class FootSink : public TrackSink {
 public:
  FootSink(TrackResult* result, core::Foot foot, core::PairFrame* frame, core::SeparationConstraint* constraint)
      : result_(result), foot_(foot), frame_(frame), constraint_(constraint) {}
  void pose(uint64_t, const core::Pose& p) override { result_->poses.push_back(p); }
  void step(const core::StepEvent& s) override {
    result_->steps.push_back(s);
    if (frame_->add_step(foot_, s.p_start_w, s.p_end_w)) became_ready = true;
    constraint_->add_step(foot_, s.p_start_w, s.p_end_w, s.heading_rad);
  }
  void stride(const core::MeasuredStride& s) override { result_->strides.push_back(s); }
  bool became_ready = false;

 private:
  TrackResult* result_;
  core::Foot foot_;
  core::PairFrame* frame_;
  core::SeparationConstraint* constraint_;
};

/// Puts the right foot's results into the pair's world.
void to_pair_world(const core::PairFrame& frame, TrackResult* r) {
  for (core::Pose& p : r->poses) {
    p.p_w = frame.right_to_left(p.p_w);
    p.v_w = frame.rotate(p.v_w);
    p.q_b_to_w = frame.right_to_left(p.q_b_to_w);
  }
  const core::real yaw = frame.yaw_right_to_left_rad();
  for (core::StepEvent& s : r->steps) {
    s.p_start_w = frame.right_to_left(s.p_start_w);
    s.p_end_w = frame.right_to_left(s.p_end_w);
    s.velocity_error_w = frame.rotate(s.velocity_error_w);
    s.heading_rad += yaw;
  }
  for (core::MeasuredStride& s : r->strides) {
    s.events.p_start_w = frame.right_to_left(s.events.p_start_w);
    s.events.p_end_w = frame.right_to_left(s.events.p_end_w);
    s.events.heading_start_rad += yaw;
    s.events.heading_end_rad += yaw;
  }
  const core::Vec3 last = r->poses.empty() ? core::Vec3{} : r->poses.back().p_w;
  r->summary.final_position_m = {double(last.x), double(last.y), double(last.z)};
}

/// The position of a track at time t, interpolated between its poses (held beyond its ends).
class TrackAt {
 public:
  explicit TrackAt(const std::vector<core::Pose>& poses) : poses_(poses) {}
  core::Vec3 operator()(double t) {
    if (poses_.empty()) return {};
    while (next_ < poses_.size() && poses_[next_].t_s <= t) ++next_;
    if (next_ == 0) return poses_.front().p_w;
    if (next_ == poses_.size()) return poses_.back().p_w;
    const core::Pose& a = poses_[next_ - 1];
    const core::Pose& b = poses_[next_];
    const double span = b.t_s - a.t_s;
    const core::real f = span > 0 ? core::real((t - a.t_s) / span) : 0;
    return a.p_w + (b.p_w - a.p_w) * f;
  }

 private:
  const std::vector<core::Pose>& poses_;
  size_t next_ = 0;  // the first pose after the last time asked (times are asked in order)
};

constexpr double kMinStrideM = 0.1;          ///< m: a shorter stride has no direction
constexpr double kStraightMinCos = 0.866;    ///< strides within 30 deg of each other: walking straight
constexpr double kMaxDoubleSupportS = 2.0;   ///< s: a longer double support is standing


}  // namespace

std::vector<PairStep> pair_steps(const TrackResult& left, const TrackResult& right) {
  std::vector<PairStep> out;
  // The strides of each foot, without the turn pivots (rows that are no stride: the foot turned
  // on the spot, its contacts the stance flag's): no step, and no walking direction or toe off.
  std::vector<const core::GaitStride*> strides[2];
  const TrackResult* feet[2] = {&left, &right};
  for (int k = 0; k < 2; ++k)
    for (const core::MeasuredStride& s : feet[k]->strides)
      if (!s.events.turn_pivot) strides[k].push_back(&s.events);
  for (int k = 0; k < 2; ++k) {
    const std::vector<const core::GaitStride*>& self = strides[k];
    const std::vector<const core::GaitStride*>& other = strides[1 - k];
    size_t previous = 0;  // the other foot's strides that landed before this contact
    TrackAt other_at(feet[1 - k]->poses);  // this foot's contacts come in time order
    for (size_t si = 0; si < self.size(); ++si) {
      const core::GaitStride& s = *self[si];
      PairStep p;
      p.foot = core::Foot(k);
      p.stride = s.index;
      p.t_ic_s = s.t_ic_s;
      while (previous < other.size() && other[previous]->t_ic_s < s.t_ic_s) ++previous;
      // The walking direction: this stride and the other foot's last one, when they agree.
      const core::Vec3 d = s.p_end_w - s.p_start_w;
      const double len = std::hypot(double(d.x), double(d.y));
      double ux = 0, uy = 0;
      if (len > kMinStrideM) {
        ux = d.x / len;
        uy = d.y / len;
      }
      if (len > kMinStrideM && previous > 0) {
        const core::GaitStride& o = *other[previous - 1];
        const core::Vec3 e = o.p_end_w - o.p_start_w;
        const double elen = std::hypot(double(e.x), double(e.y));
        if (elen > kMinStrideM) {
          const double ox = e.x / elen, oy = e.y / elen;
          p.straight = ux * ox + uy * oy >= kStraightMinCos && si > 0;
          if (p.straight) {
            // ... and this foot's stride before: the walker was not turning.
            const core::GaitStride& b = *self[si - 1];
            const core::Vec3 f = b.p_end_w - b.p_start_w;
            const double flen = std::hypot(double(f.x), double(f.y));
            p.straight = flen > kMinStrideM && (ux * f.x + uy * f.y) / flen >= kStraightMinCos &&
                         (ox * f.x + oy * f.y) / flen >= kStraightMinCos;
          }
          if (p.straight) {
            const double sx = ux + ox, sy = uy + oy, n = std::hypot(sx, sy);
            ux = sx / n;
            uy = sy / n;
          }
        }
      }
      // The other foot stands while this one lands: the vector between them, along the
      // walking direction and across it.
      if (len > kMinStrideM) {
        const core::Vec3 rel = s.p_end_w - other_at(s.t_ic_s);
        p.step_length_m = rel.x * ux + rel.y * uy;
        // Across, to the left: the left foot lands left of the right one.
        const double leftward = -rel.x * uy + rel.y * ux;
        p.stride_width_m = k == 0 ? leftward : -leftward;
      }
      // Double support: until the other foot's first toe off after this contact.
      for (size_t i = previous; i < other.size(); ++i) {
        const double dt = other[i]->t_tc_s - s.t_ic_s;
        if (dt <= 0) continue;
        if (dt < kMaxDoubleSupportS) p.double_support_s = dt;  // a longer wait is standing, not walking
        break;
      }
      out.push_back(p);
    }
  }
  std::sort(out.begin(), out.end(), [](const PairStep& a, const PairStep& b) { return a.t_ic_s < b.t_ic_s; });
  return out;
}

bool same_recording(const std::string& left_path, const std::string& right_path) {
  std::error_code ec;
  return left_path == right_path || std::filesystem::equivalent(left_path, right_path, ec);
}

PairResult track_pair(const std::vector<core::ImuSample>& left, const std::vector<core::ImuSample>& right,
                      const PairOptions& options) {
  PairResult result;
  TrackOptions foot = options.track;
  foot.gait = true;
  foot.progress = nullptr;
  core::PairFrame frame(options.frame);
  core::SeparationConstraint constraint(options.separation);
  FootSink left_sink(&result.left, core::Foot::kLeft, &frame, &constraint);
  FootSink right_sink(&result.right, core::Foot::kRight, &frame, &constraint);
  TrackOptions left_foot = foot, right_foot = foot;
  take_stated_gyro_range(options.left_gyro_range_rad_s, &left_foot);
  take_stated_gyro_range(options.right_gyro_range_rad_s, &right_foot);
  StreamTracker left_tracker(left_foot, &left_sink), right_tracker(right_foot, &right_sink);
  if (!left_tracker.error().empty()) {
    result.error = left_tracker.error();
    return result;
  }
  core::EskfTracker* left_eskf = left_tracker.eskf_tracker();
  core::EskfTracker* right_eskf = right_tracker.eskf_tracker();
  if (options.fuse && (left_eskf == nullptr || right_eskf == nullptr)) {
    result.error = "two feet are fused with a causal ESKF method, not `" + foot.method + "`" +
                   (foot.smooth ? " smoothed" : "") + " (or pass no fusion)";
    return result;
  }
  result.left.poses.reserve(left.size());
  result.right.poses.reserve(right.size());

  result.clock = options.clock;
  if (options.estimate_clock) {
    result.clock = estimate_clock_alignment(left, right, options.clock_settings);
    result.clock_estimated = true;
    if (!result.clock.error.empty()) {
      result.error = "the two feet's clocks could not be aligned from the gait: " + result.clock.error +
                     " (recordings on one clock need no aligning)";
      return result;
    }
  }
  const ClockAlignment& clock = result.clock;
  auto right_time = [&clock](double t) { return clock.to_left(t); };
  size_t i = 0, j = 0;
  while (i < left.size() || j < right.size()) {
    const bool take_left = j >= right.size() || (i < left.size() && left[i].t_s <= right_time(right[j].t_s));
    if (take_left) {
      left_tracker.push(left[i++]);
    } else {
      core::ImuSample s = right[j++];
      s.t_s = right_time(s.t_s);
      right_tracker.push(s);
    }
    if (left_sink.became_ready || right_sink.became_ready) {
      left_sink.became_ready = right_sink.became_ready = false;
      result.frame_ready_t_s = take_left ? left[i - 1].t_s : right_time(right[j - 1].t_s);
      if (options.fuse) {
        // The common frame is known as well as its turn and shift: half of each on each foot.
        const core::real yaw_var = frame.yaw_std_rad() * frame.yaw_std_rad() / 2;
        const core::real shift_var = frame.shift_std_m() * frame.shift_std_m() / 2;
        for (core::EskfTracker* t : {left_eskf, right_eskf}) {
          t->external_variance(core::kEskfTheta + 2, yaw_var);
          t->external_variance(core::kEskfP + 0, shift_var);
          t->external_variance(core::kEskfP + 1, shift_var);
        }
      }
    }
    if (options.fuse) constraint.apply(left_eskf, right_eskf, frame);
  }
  left_tracker.finish();
  right_tracker.finish();
  result.left.summary = left_tracker.summary();
  result.right.summary = right_tracker.summary();
  result.frame_ready = frame.ready();
  result.yaw_right_to_left_rad = frame.yaw_right_to_left_rad();
  result.separation = constraint.diagnostics();
  if (frame.ready()) to_pair_world(frame, &result.right);

  TrackAt right_at(result.right.poses);
  result.body.reserve(result.left.poses.size());
  result.separation_m.reserve(result.left.poses.size());
  for (const core::Pose& p : result.left.poses) {
    const core::Vec3 r = right_at(p.t_s);
    core::Pose b = p;
    b.p_w = (p.p_w + r) * core::real(0.5);
    result.body.push_back(b);
    result.separation_m.push_back(double((p.p_w - r).norm()));
  }
  result.steps = pair_steps(result.left, result.right);
  return result;
}

}  // namespace footnav::pipeline
