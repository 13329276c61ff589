#include "pair.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "arrays.hpp"
#include "gait.hpp"
#include "footnav/pipeline/track_pair.hpp"
#include "results.hpp"
#include "settings.hpp"

namespace footnav::python {

namespace {

/// What footnav.track_pair returns: both feet in the pair's world (the right on the left's
/// clock), the body between them and the steps of the walker.
struct PyPairResult {
  std::string method;
  bool fused = true;
  PyTrackResult left, right;
  py::dict body;          ///< t_s (N,) s, p_w (N, 3) m: mid-foot at the left's samples
  py::array separation_m; ///< (N,) m, |p_left - p_right| at the left's samples
  py::dict steps;         ///< {column: (K,) array} of pipeline::PairStep
  py::dict clock;
  py::dict frame;
  py::dict constraint;
};

double no_nan(double v) { return std::isfinite(v) ? v : NAN; }

py::dict body_dict(const std::vector<core::Pose>& body) {
  const py::ssize_t n = py::ssize_t(body.size());
  py::array_t<double> t{n};
  py::array_t<double> p({n, py::ssize_t(3)});
  double* tp = t.mutable_data();
  double* pp = p.mutable_data();
  for (const core::Pose& b : body) {
    *tp++ = b.t_s;
    *pp++ = double(b.p_w.x);
    *pp++ = double(b.p_w.y);
    *pp++ = double(b.p_w.z);
  }
  py::dict d;
  d["t_s"] = std::move(t);
  d["p_w"] = std::move(p);
  return d;
}

/// The columns of `footnav track --left --right --steps`.
py::dict steps_dict(const std::vector<pipeline::PairStep>& steps) {
  const py::ssize_t n = py::ssize_t(steps.size());
  py::list foot;
  py::array_t<int64_t> stride{n};
  py::array_t<double> t_ic{n}, length{n}, width{n}, support{n};
  py::array_t<bool> straight{n};
  for (py::ssize_t k = 0; k < n; ++k) {
    const pipeline::PairStep& s = steps[size_t(k)];
    foot.append(s.foot == core::Foot::kLeft ? "left" : "right");
    stride.mutable_data()[k] = int64_t(s.stride);
    t_ic.mutable_data()[k] = s.t_ic_s;
    straight.mutable_data()[k] = s.straight;
    length.mutable_data()[k] = no_nan(s.step_length_m);
    width.mutable_data()[k] = no_nan(s.stride_width_m);
    support.mutable_data()[k] = no_nan(s.double_support_s);
  }
  py::dict d;
  d["foot"] = py::module_::import("numpy").attr("array")(foot, py::arg("dtype") = "<U5");
  d["stride"] = std::move(stride);
  d["t_ic_s"] = std::move(t_ic);
  d["straight"] = std::move(straight);
  d["step_length_m"] = std::move(length);
  d["stride_width_m"] = std::move(width);
  d["double_support_s"] = std::move(support);
  return d;
}

PyTrackResult foot_result(const std::string& method, pipeline::TrackResult&& r) {
  PyTrackResult out = make_result(method, std::move(r.poses), r.steps, r.summary);
  out.strides = gait_dict(r.strides);
  return out;
}

void check_length(const char* name, const std::optional<double>& v) {
  if (v && !(std::isfinite(*v) && *v > 0))
    throw py::value_error(std::string(name) + ": expected a length > 0 m, or None");
}

PyPairResult track_pair(py::handle lt, py::handle la, py::handle lg, py::handle lm, py::handle rt, py::handle ra,
                        py::handle rg, py::handle rm, const std::string& method, bool check_finite, bool fuse,
                        const std::optional<double>& leg_length_m, const std::optional<double>& reach_m,
                        double initial_separation_m, bool estimate_clock, double left_gyro_range_rad_s,
                        double right_gyro_range_rad_s, const py::kwargs& settings) {
  check_method(method);
  pipeline::PairOptions options;
  options.track.method = method;
  apply_settings(settings, &options.track);
  options.fuse = fuse;
  check_length("leg_length_m", leg_length_m);
  check_length("reach_m", reach_m);
  if (!(std::isfinite(initial_separation_m) && initial_separation_m >= 0))
    throw py::value_error("initial_separation_m: expected a distance >= 0 m (the left sensor's left of the right)");
  options.separation.leg_length_m = core::real(leg_length_m.value_or(0));
  options.separation.step_reach_m = core::real(reach_m.value_or(0));
  options.frame.initial_separation_m = core::real(initial_separation_m);
  options.separation.lateral_centre_m = core::real(initial_separation_m);
  options.estimate_clock = estimate_clock;
  options.left_gyro_range_rad_s = left_gyro_range_rad_s;  // what each foot's file states (0: none)
  options.right_gyro_range_rad_s = right_gyro_range_rad_s;
  const std::vector<core::ImuSample> left = samples_from_arrays(lt, la, lg, lm, check_finite);
  const std::vector<core::ImuSample> right = samples_from_arrays(rt, ra, rg, rm, check_finite);
  pipeline::PairResult r;
  {
    py::gil_scoped_release release;
    r = pipeline::track_pair(left, right, options);
  }
  if (!r.error.empty()) throw py::value_error(r.error);

  PyPairResult out;
  out.method = method;
  out.fused = fuse;
  out.body = body_dict(r.body);
  out.separation_m = py::array_t<double>(py::ssize_t(r.separation_m.size()), r.separation_m.data());
  out.steps = steps_dict(r.steps);
  out.clock["estimated"] = r.clock_estimated;
  out.clock["offset_s"] = r.clock.offset_s;
  out.clock["drift"] = r.clock.drift;
  out.clock["reference_t_s"] = r.clock.reference_t_s;
  out.clock["offset_std_s"] = r.clock.offset_std_s;
  out.clock["drift_std"] = r.clock.drift_std;
  out.clock["windows"] = r.clock.windows;
  out.frame["ready"] = r.frame_ready;
  out.frame["ready_t_s"] = r.frame_ready ? r.frame_ready_t_s : NAN;
  out.frame["yaw_right_to_left_rad"] = r.yaw_right_to_left_rad;
  out.constraint["step_reach_m"] = double(r.separation.step_reach_m);
  out.constraint["updates"] = r.separation.updates;
  out.constraint["rejected"] = r.separation.rejected;
  out.constraint["max_before"] = double(r.separation.max_before);
  out.constraint["max_after"] = double(r.separation.max_after);
  out.left = foot_result(method, std::move(r.left));
  out.right = foot_result(method, std::move(r.right));
  return out;
}

}  // namespace

void register_pair(py::module_& m) {
  py::class_<PyPairResult>(m, "PairResult", R"doc(
Two feet of one walker tracked together, in one world (the pair's: the left foot's, the right
moved into it) and on the left's clock:
  left, right: footnav.TrackResult of each foot (poses, steps, summary; strides, the stride
  columns with "bouts" and "walk" as footnav.gait returns them);
  body: {"t_s": (N,) s, "p_w": (N, 3) m}, mid-foot at the left's samples;
  separation_m: (N,) m, the distance of the feet at the left's samples;
  steps: {column: (K,) array}, every step of either foot in time order: foot ("left"/"right"),
  stride (int64), t_ic_s (s), straight (bool), step_length_m, stride_width_m (m),
  double_support_s (s), NaN where a step has no value;
  clock: {"estimated", "offset_s", "drift", "reference_t_s", "offset_std_s", "drift_std",
  "windows"}: t_left = t_right + offset_s + drift (t_right - reference_t_s);
  frame: {"ready", "ready_t_s" (NaN when not found), "yaw_right_to_left_rad"};
  constraint: {"step_reach_m", "updates", "rejected", "max_before", "max_after"};
  method; fused.
)doc")
      .def_readonly("method", &PyPairResult::method)
      .def_readonly("fused", &PyPairResult::fused)
      .def_readonly("left", &PyPairResult::left)
      .def_readonly("right", &PyPairResult::right)
      .def_readonly("body", &PyPairResult::body)
      .def_readonly("separation_m", &PyPairResult::separation_m)
      .def_readonly("steps", &PyPairResult::steps)
      .def_readonly("clock", &PyPairResult::clock)
      .def_readonly("frame", &PyPairResult::frame)
      .def_readonly("constraint", &PyPairResult::constraint)
      .def("__repr__", [](const PyPairResult& r) {
        return "<footnav.PairResult method=" + r.method + (r.fused ? "" : " not fused") +
               " samples=" + std::to_string(r.left.t.shape(0)) + "+" + std::to_string(r.right.t.shape(0)) +
               " steps=" + std::to_string(py::len(r.steps["foot"])) + ">";
      });
  m.def("_track_pair", &track_pair, py::arg("left_t"), py::arg("left_accel"), py::arg("left_gyro"),
        py::arg("left_mag"), py::arg("right_t"), py::arg("right_accel"), py::arg("right_gyro"),
        py::arg("right_mag"), py::arg("method") = pipeline::default_method(), py::kw_only(),
        py::arg("check_finite") = true, py::arg("fuse") = true, py::arg("leg_length_m") = py::none(),
        py::arg("reach_m") = py::none(),
        py::arg("initial_separation_m") = double(core::PairFrameSettings{}.initial_separation_m),
        py::arg("estimate_clock") = false, py::arg("left_gyro_range_rad_s") = 0.0,
        py::arg("right_gyro_range_rad_s") = 0.0, R"doc(
footnav.track_pair on arrays: each foot's t, accel, gyro, mag as for footnav.track; the right's
clock aligned from the gait when estimate_clock, else taken as the left's; each foot's gyro
range as its file states it (rad/s, 0: none; the setting gyro_range_rad_s wins). Returns a
footnav.PairResult.
)doc");
  m.def("_same_recording", &pipeline::same_recording, py::arg("left_path"), py::arg("right_path"),
        "Whether the two paths are one file (whose feet then share one clock).");
}

}  // namespace footnav::python
