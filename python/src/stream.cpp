#include "stream.hpp"

#include <cmath>
#include <optional>
#include <vector>

#include "arrays.hpp"
#include "footnav/core/eskf_tracker.hpp"
#include "footnav/core/paper_tracker.hpp"
#include "results.hpp"
#include "settings.hpp"

namespace footnav::python {

namespace {

/// The zero-velocity statistic an "eskf-<detector>" method names (pipeline::track's rule).
void apply_detector_variant(const std::string& method, core::EskfTrackerSettings* s) {
  using S = core::ZeroVelocityStatistic;
  if (method == "eskf-shoe") s->detector.statistic = S::kShoe;
  if (method == "eskf-are") s->detector.statistic = S::kAre;
  if (method == "eskf-mag") s->detector.statistic = S::kMag;
  if (method == "eskf-mv") s->detector.statistic = S::kMv;
  if (method == "eskf-paperzv") s->detector.statistic = S::kPaper;
}

double horizontal(const core::Vec3& d) { return std::hypot(double(d.x), double(d.y)); }

class Tracker {
 public:
  Tracker(const std::string& method, bool check_finite, bool keep_history, py::object on_step,
          const py::dict& settings)
      : check_finite_(check_finite), keep_history_(keep_history), on_step_(std::move(on_step)) {
    options_.method = method;
    apply_settings(settings, &options_);
    if (options_.smooth || method == "eskf-smooth")
      throw py::value_error("method \"" + method + "\"" + (options_.smooth ? " with smooth=True" : "") +
                            ": smoothing needs the whole recording; use footnav.track");
    if (!on_step_.is_none() && !PyCallable_Check(on_step_.ptr()))
      throw py::value_error("on_step: expected a callable taking one step record, or None");
    reset();
  }

  void reset() {
    if (options_.method.rfind("paper", 0) == 0) {
      core::PaperTrackerSettings s = options_.paper;
      if (options_.method == "paper-adaptive") s.adaptive_stance = true;  // as pipeline::track
      s.use_magnetometer = options_.use_magnetometer && s.use_magnetometer;
      if (options_.mag_calibration) s.mag_calibration = *options_.mag_calibration;
      paper_.emplace(s);
    } else {
      core::EskfTrackerSettings s = options_.eskf;
      apply_detector_variant(options_.method, &s);
      eskf_.emplace(s);
    }
    poses_.clear();
    dt_.clear();
    steps_.clear();
    last_ = {};
    last_final_ = true;
    pushed_ = 0;
  }

  /// Tracks the samples; returns the steps that ended among them.
  py::array push(py::handle t, py::handle accel, py::handle gyro, py::handle mag) {
    const std::vector<core::ImuSample> samples = samples_from_arrays(t, accel, gyro, mag, check_finite_, true);
    std::vector<core::StepEvent> ended;
    {
      py::gil_scoped_release release;
      for (const core::ImuSample& s : samples) push_one(s, &ended);
    }
    py::array out = steps_array(ended);
    if (!on_step_.is_none()) {
      for (py::ssize_t i = 0; i < out.shape(0); ++i) on_step_(out[py::int_(i)]);
    }
    return out;
  }

  PyTrackResult result() const {
    if (!keep_history_) throw py::value_error("result(): this Tracker was made with keep_history=False");
    pipeline::Summary s;
    s.samples = pushed_;
    if (!poses_.empty()) {
      s.duration_s = poses_.back().t_s - poses_.front().t_s;
      const core::Vec3 last = poses_.back().p_w;
      s.final_position_m = {double(last.x), double(last.y), double(last.z)};
      const core::Vec3 end = steps_.empty() ? core::Vec3{} : steps_.back().p_end_w;
      const core::Vec3 d = end - poses_.front().p_w;
      s.return_error_2d_m = horizontal(d);
      s.return_error_3d_m = std::sqrt(double(d.squared_norm()));
    }
    s.steps = uint32_t(steps_.size());
    for (const core::StepEvent& st : steps_) s.distance_2d_m += horizontal(st.p_end_w - st.p_start_w);
    if (paper_) {
      s.faults = paper_->faults();
      s.c1_segments = paper_->gait_detector().c1_segments();
      s.c2_segments = paper_->gait_detector().c2_segments();
    } else {
      const core::EskfTrackerFaults& f = eskf_->faults();
      s.faults.nonfinite_samples = f.nonfinite_samples;
      s.faults.repeated_timestamps = f.repeated_timestamps;
      s.faults.backward_timestamps = f.backward_timestamps;
      s.faults.gaps = f.gaps;
    }
    return make_result(options_.method, std::vector<core::Pose>(poses_), steps_, s);
  }

  py::dict pose() const {
    py::dict d;
    d["t_s"] = last_.t_s;
    d["position"] = py::make_tuple(double(last_.p_w.x), double(last_.p_w.y), double(last_.p_w.z));
    d["velocity"] = py::make_tuple(double(last_.v_w.x), double(last_.v_w.y), double(last_.v_w.z));
    d["quaternion"] = py::make_tuple(double(last_.q_b_to_w.w), double(last_.q_b_to_w.x),
                                     double(last_.q_b_to_w.y), double(last_.q_b_to_w.z));
    d["stance"] = last_.stance;
    d["step"] = last_.step;
    d["final"] = last_final_;
    return d;
  }

  const std::string& method() const { return options_.method; }
  uint64_t samples() const { return pushed_; }
  uint32_t steps() const { return paper_ ? paper_->steps() : eskf_->steps(); }

 private:
  void push_one(const core::ImuSample& s, std::vector<core::StepEvent>* ended) {
    ++pushed_;
    bool step_ended = false;
    core::StepEvent step;
    if (paper_) {
      const core::TrackerOutput out = paper_->push(s);
      last_ = out.pose;
      last_final_ = out.pose_final;
      if (keep_history_) {
        poses_.push_back(out.pose);
        dt_.push_back(out.dt_s);
      }
      step_ended = out.step_ended;
      step = out.step;
      if (out.swing_ended && keep_history_) {
        // The swing's provisional poses become final (as pipeline::track does).
        core::StepCorrector corrector;
        corrector.begin(out.correction);
        const size_t first = size_t(step.first_sample);
        for (size_t i = first; i < first + step.samples && i < poses_.size(); ++i) {
          core::Pose& p = poses_[i];
          core::Vec3 rel = p.p_w - step.p_start_w;
          corrector.apply(dt_[i], rel, p.v_w);
          p.p_w = step.p_start_w + rel;
        }
      }
    } else {
      const core::EskfTrackerOutput out = eskf_->push(s);
      last_ = out.pose;
      last_final_ = true;
      if (keep_history_) poses_.push_back(out.pose);
      step_ended = out.step_ended;
      step = out.step;
    }
    if (step_ended) {
      ended->push_back(step);
      if (keep_history_) steps_.push_back(step);
    }
  }

  pipeline::TrackOptions options_;
  bool check_finite_;
  bool keep_history_;
  py::object on_step_;
  std::optional<core::PaperTracker> paper_;
  std::optional<core::EskfTracker> eskf_;
  std::vector<core::Pose> poses_;
  std::vector<core::real> dt_;
  std::vector<core::StepEvent> steps_;
  core::Pose last_;
  bool last_final_ = true;
  uint64_t pushed_ = 0;
};

}  // namespace

void register_tracker(py::module_& m) {
  py::class_<Tracker>(m, "Tracker", R"doc(
Streaming tracker: push samples as they arrive, get the steps as they end.

Tracker(method="paper", *, check_finite=True, keep_history=True, on_step=None, **settings)

method: "paper" (Zheng & Peng 2016), "paper-adaptive", or a causal ESKF method ("eskf", "eskf-shoe", "eskf-are",
"eskf-mag", "eskf-mv", "eskf-paperzv"); smoothing is offline (footnav.track).
settings: as for footnav.track (footnav.default_settings(method) lists them).
on_step: called with each finished step record (a numpy record of footnav.STEP_DTYPE).
keep_history: keep every pose so that result() can return the whole trajectory, with the
paper's per-step corrections applied, as footnav.track would.

With method="paper" a pose is provisional during a swing (plain integration) and final once
the step has ended (pose()["final"]); result() holds the final poses. With an ESKF method each
pose is final at once; a step's p_end_w is the position at its first stance sample (the batch
call moves it to the end of that stance).
)doc")
      .def(py::init([](const std::string& method, bool check_finite, bool keep_history, py::object on_step,
                       const py::kwargs& kw) {
             return Tracker(method, check_finite, keep_history, std::move(on_step), kw);
           }),
           py::arg("method") = "paper", py::kw_only(), py::arg("check_finite") = true,
           py::arg("keep_history") = true, py::arg("on_step") = py::none())
      .def("push", &Tracker::push, py::arg("t"), py::arg("accel"), py::arg("gyro"), py::arg("mag") = py::none(),
           R"doc(
Tracks one sample (t scalar, accel/gyro/mag of shape (3,)) or a block (t (N,), (N, 3) each).
t in s, accel in m/s^2 (specific force, body frame), gyro in rad/s (body frame), mag in uT
(body frame) or None. Returns the steps that ended within these samples (a structured array
of footnav.STEP_DTYPE, usually empty) and calls on_step with each.
)doc")
      .def("result", &Tracker::result, "Everything pushed so far as a footnav.TrackResult (final poses).")
      .def("pose", &Tracker::pose,
           "The last pose: t_s, position (m, ENU), velocity (m/s, ENU), quaternion (q_b_to_w, w x y z), "
           "stance, step, final (False while a paper step is provisional).")
      .def("reset", &Tracker::reset, "Starts again from nothing, with the same settings.")
      .def_property_readonly("method", &Tracker::method)
      .def_property_readonly("samples", &Tracker::samples, "Samples pushed so far.")
      .def_property_readonly("steps", &Tracker::steps, "Steps ended so far.");
}

}  // namespace footnav::python
