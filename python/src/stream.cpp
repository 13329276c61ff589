#include "stream.hpp"

#include <memory>
#include <vector>

#include "arrays.hpp"
#include "gait.hpp"
#include "footnav/pipeline/methods.hpp"
#include "footnav/pipeline/stream_track.hpp"
#include "footnav/pipeline/swing_correction.hpp"
#include "results.hpp"
#include "settings.hpp"

namespace footnav::python {

namespace {

class Tracker {
 public:
  Tracker(const std::string& method, bool check_finite, bool keep_history, py::object on_step, bool gait,
          py::object on_stride, const py::dict& settings)
      : check_finite_(check_finite),
        keep_history_(keep_history),
        gait_(gait),
        on_step_(std::move(on_step)),
        on_stride_(std::move(on_stride)) {
    options_.method = method;
    apply_settings(settings, &options_);
    const pipeline::MethodInfo* info = pipeline::find_method(method);
    if (info->offline || options_.smooth)
      throw py::value_error("method \"" + method + "\"" + (options_.smooth ? " with smooth=True" : "") +
                            ": smoothing needs the whole recording; use footnav.track");
    if (!on_step_.is_none() && !PyCallable_Check(on_step_.ptr()))
      throw py::value_error("on_step: expected a callable taking one step record, or None");
    if (!on_stride_.is_none() && !gait_) throw py::value_error("on_stride needs gait=True");
    if (!on_stride_.is_none() && !PyCallable_Check(on_stride_.ptr()))
      throw py::value_error("on_stride: expected a callable taking one stride dict, or None");
    reset();
  }

  void reset() {
    tracker_ = pipeline::find_method(options_.method)->make(options_);
    poses_.clear();
    dt_.clear();
    steps_.clear();
    gait_stream_ = GaitStream(options_.gait_settings);
    strides_.clear();
    unread_strides_.clear();
    stride_count_ = 0;
    last_ = {};
    last_final_ = true;
    pushed_ = 0;
    finished_ = false;
  }

  /// Tracks the samples; returns the steps that became final among them.
  py::array push(py::handle t, py::handle accel, py::handle gyro, py::handle mag) {
    if (finished_) throw py::value_error("push(): finish() ended this Tracker's input; reset() starts again");
    const std::vector<core::ImuSample> samples = samples_from_arrays(t, accel, gyro, mag, check_finite_, true);
    std::vector<core::StepEvent> ended;
    std::vector<core::MeasuredStride> final_strides;
    {
      py::gil_scoped_release release;
      for (const core::ImuSample& s : samples) {
        const core::TrackerOutput out = tracker_->push(s);
        take(out, true, &ended);
        if (gait_) gait_stream_.take(s, out, &final_strides);
      }
    }
    report_strides(final_strides);
    return report(ended);
  }

  /// The end of the input: returns the last step if it waited for its stance to end.
  py::array finish() {
    std::vector<core::StepEvent> ended;
    std::vector<core::MeasuredStride> final_strides;
    if (!finished_) {
      take(tracker_->finish(), false, &ended);
      if (gait_) gait_stream_.finish(&final_strides);
    }
    finished_ = true;
    report_strides(final_strides);
    return report(ended);
  }

  PyTrackResult result() const {
    if (!keep_history_) throw py::value_error("result(): this Tracker was made with keep_history=False");
    pipeline::Summary s = pipeline::summarize(poses_, steps_, *tracker_, options_.method, false);
    s.samples = pushed_;
    return make_result(options_.method, std::vector<core::Pose>(poses_), steps_, s);
  }

  /// The strides that became final since the last call, as columns.
  py::dict pop_strides() {
    need_gait("pop_strides()");
    py::dict out = stride_columns(unread_strides_);
    unread_strides_.clear();
    return out;
  }

  /// Every stride so far with the bout and walk summaries, as footnav.gait gives them.
  py::dict gait() const {
    need_gait("gait()");
    if (!keep_history_) throw py::value_error("gait(): this Tracker was made with keep_history=False");
    return gait_dict(strides_);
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
  uint32_t steps() const { return tracker_->steps(); }
  uint32_t strides() const { return stride_count_; }

 private:
  void take(const core::TrackerOutput& out, bool pose, std::vector<core::StepEvent>* ended) {
    if (pose) {
      ++pushed_;
      last_ = out.pose;
      last_final_ = out.pose_final;
      if (keep_history_) {
        poses_.push_back(out.pose);
        dt_.push_back(out.dt_s);
      }
    }
    if (out.swing_ended && keep_history_) {
      pipeline::apply_swing_correction(out.swing, [this](uint64_t i, core::Pose** p, core::real* dt_s) {
        if (i >= poses_.size()) return false;
        *p = &poses_[size_t(i)];
        *dt_s = dt_[size_t(i)];
        return true;
      });
    }
    if (out.step_ended) {
      ended->push_back(out.step);
      if (keep_history_) steps_.push_back(out.step);
    }
  }

  void need_gait(const char* what) const {
    if (!gait_) throw py::value_error(std::string(what) + ": this Tracker was made with gait=False");
  }

  /// Keeps the strides for pop_strides() (and gait(), with the history) and calls on_stride.
  void report_strides(const std::vector<core::MeasuredStride>& ended) {
    stride_count_ += uint32_t(ended.size());
    if (keep_history_) strides_.insert(strides_.end(), ended.begin(), ended.end());
    unread_strides_.insert(unread_strides_.end(), ended.begin(), ended.end());
    if (!on_stride_.is_none()) {
      for (const core::MeasuredStride& s : ended) on_stride_(stride_row(s));
    }
  }

  py::array report(const std::vector<core::StepEvent>& ended) {
    py::array out = steps_array(ended);
    if (!on_step_.is_none()) {
      for (py::ssize_t i = 0; i < out.shape(0); ++i) on_step_(out[py::int_(i)]);
    }
    return out;
  }

  pipeline::TrackOptions options_;
  bool check_finite_;
  bool keep_history_;
  bool gait_;
  py::object on_step_;
  py::object on_stride_;
  std::unique_ptr<pipeline::MethodTracker> tracker_;
  std::vector<core::Pose> poses_;
  std::vector<core::real> dt_;
  std::vector<core::StepEvent> steps_;
  GaitStream gait_stream_;
  std::vector<core::MeasuredStride> strides_;         ///< every stride, with the history
  std::vector<core::MeasuredStride> unread_strides_;  ///< since the last pop_strides()
  uint32_t stride_count_ = 0;
  core::Pose last_;
  bool last_final_ = true;
  uint64_t pushed_ = 0;
  bool finished_ = false;
};

}  // namespace

void register_tracker(py::module_& m) {
  py::class_<Tracker>(m, "Tracker", R"doc(
Streaming tracker: push samples as they arrive, get the steps as they end and the strides as
they become final.

Tracker(method=footnav.DEFAULT_METHOD, *, check_finite=True, keep_history=True, on_step=None,
        gait=True, on_stride=None, **settings)

method: any causal method of footnav.methods(); smoothing is offline (footnav.track).
settings: as for footnav.track (footnav.default_settings(method) lists them).
on_step: called with each finished step record (a numpy record of footnav.STEP_DTYPE).
keep_history: keep every pose so that result() can return the whole trajectory, with the
paper's per-step corrections applied, as footnav.track would (and every stride for gait()).
gait: run the gait analysis of footnav.gait on the final poses; each stride is final a few
tenths of a second after its initial contact. pop_strides() returns the strides final since
its last call (the columns of footnav.gait); on_stride is called with each as a dict
{column: value}.

With the paper's methods a pose is provisional during a swing (plain integration) and final
once the foot is still again (pose()["final"]); result() holds the final poses. With an ESKF
method each pose is final at once. A step is reported once, final, by every method and as
footnav.track reports it: an ESKF step when its stance ends (the foot lifts again, or finish()
at the end of the input).
)doc")
      .def(py::init([](const std::string& method, bool check_finite, bool keep_history, py::object on_step,
                       bool gait, py::object on_stride, const py::kwargs& kw) {
             return Tracker(method, check_finite, keep_history, std::move(on_step), gait, std::move(on_stride), kw);
           }),
           py::arg("method") = pipeline::default_method(), py::kw_only(), py::arg("check_finite") = true,
           py::arg("keep_history") = true, py::arg("on_step") = py::none(), py::arg("gait") = true,
           py::arg("on_stride") = py::none())
      .def("push", &Tracker::push, py::arg("t"), py::arg("accel"), py::arg("gyro"), py::arg("mag") = py::none(),
           R"doc(
Tracks one sample (t scalar, accel/gyro/mag of shape (3,)) or a block (t (N,), (N, 3) each).
t in s, accel in m/s^2 (specific force, body frame), gyro in rad/s (body frame), mag in uT
(body frame) or None. Returns the steps that ended within these samples (a structured array
of footnav.STEP_DTYPE, usually empty) and calls on_step with each (and on_stride with each
stride that became final).
)doc")
      .def("finish", &Tracker::finish,
           "The end of the input: returns (and passes to on_step) the last step if it was still waiting "
           "for its stance to end, and makes the last poses final for the gait analysis. push() after it "
           "raises until reset().")
      .def("pop_strides", &Tracker::pop_strides,
           "The strides that became final since the last call: {column: (K,) array}, the columns of "
           "footnav.gait (stride, bout, t_ms_s, ..., pitch_tc_rad; SI units, NaN where a stride has no value).")
      .def("gait", &Tracker::gait,
           "Every stride so far with the bout and walk summaries, as footnav.gait returns them for the same "
           "samples (after finish()); needs keep_history=True.")
      .def("result", &Tracker::result, "Everything pushed so far as a footnav.TrackResult (final poses).")
      .def("pose", &Tracker::pose,
           "The last pose: t_s, position (m, ENU), velocity (m/s, ENU), quaternion (q_b_to_w, w x y z), "
           "stance, step, final (False while a paper step is provisional).")
      .def("reset", &Tracker::reset, "Starts again from nothing, with the same settings.")
      .def_property_readonly("method", &Tracker::method)
      .def_property_readonly("samples", &Tracker::samples, "Samples pushed so far.")
      .def_property_readonly("steps", &Tracker::steps, "Steps ended so far.")
      .def_property_readonly("strides", &Tracker::strides, "Strides final so far.");
}

}  // namespace footnav::python
