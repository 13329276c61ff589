#include "settings.hpp"

#include <cmath>
#include <set>
#include <vector>

namespace footnav::python {

namespace {

using core::CompassOutlierPolicy;
using core::ZeroVelocityStatistic;

/// The zero-velocity detector's fields, each name after `prefix` (shared by both methods).
template <class V>
void visit_detector(const std::string& prefix, core::ZeroVelocityDetectorSettings& d, V&& v) {
  v(prefix + "statistic", d.statistic);
  v(prefix + "window_s", d.window_s);
  v(prefix + "accel_noise_mps2", d.accel_noise_mps2);
  v(prefix + "gyro_noise_rad_s", d.gyro_noise_rad_s);
  v(prefix + "paper_accel_threshold_mps2_sq", d.paper_accel_threshold_mps2_sq);
  v(prefix + "paper_gyro_threshold_rad_s_sq", d.paper_gyro_threshold_rad_s_sq);
  v(prefix + "threshold", d.threshold);
  v(prefix + "adaptive", d.adaptive);
  v(prefix + "adaptive_fraction", d.adaptive_fraction);
  v(prefix + "peak_ratio", d.peak_ratio);
  v(prefix + "memory_s", d.memory_s);
  v(prefix + "threshold_min", d.threshold_min);
  v(prefix + "threshold_max", d.threshold_max);
  v(prefix + "hysteresis_ratio", d.hysteresis_ratio);
  v(prefix + "min_stance_s", d.min_stance_s);
  v(prefix + "min_swing_s", d.min_swing_s);
  v(prefix + "min_swing_peak_rate_rad_s", d.min_swing_peak_rate_rad_s);
}

/// The sample gate's fields, by their own names (shared by every method).
template <class V>
void visit_gate(core::SampleGateSettings& g, V&& v) {
  v("max_dt_s", g.max_dt_s);
  v("accel_limit_mps2", g.accel_limit_mps2);
  v("gyro_limit_rad_s", g.gyro_limit_rad_s);
  v("mag_limit_uT", g.mag_limit_uT);
  v("accel_full_scale_mps2", g.accel_full_scale_mps2);
  v("gyro_full_scale_rad_s", g.gyro_full_scale_rad_s);
}

/// Calls v(name, field) for every field of the paper's settings, in the header's order.
/// mag_calibration and use_magnetometer are TrackOptions' own (see apply_settings).
template <class V>
void visit(core::PaperTrackerSettings& s, V&& v) {
  v("ahrs_kp_rad_s", s.ahrs.kp_rad_s);
  v("ahrs_ki_rad_s2", s.ahrs.ki_rad_s2);
  v("ahrs_max_bias_rad_s", s.ahrs.max_bias_rad_s);
  v("ahrs_accel_norm_tolerance_mps2", s.ahrs.accel_norm_tolerance_mps2);
  v("heading_kp", s.heading.kp);
  v("heading_ki_per_s", s.heading.ki_per_s);
  v("heading_error_limit_rad", s.heading.error_limit_rad);
  v("heading_integral_limit_rad", s.heading.integral_limit_rad);
  v("heading_outlier_policy", s.heading.outlier_policy);
  v("heading_timed_fusion_period_s", s.heading.timed_fusion_period_s);
  v("gait_accel_threshold_mps2_sq", s.gait.accel_threshold_mps2_sq);
  v("gait_gyro_threshold_rad_s_sq", s.gait.gyro_threshold_rad_s_sq);
  v("gait_lowpass_cutoff_hz", s.gait.lowpass_cutoff_hz);
  v("gait_min_stance_s", s.gait.min_stance_s);
  v("gait_min_swing_s", s.gait.min_swing_s);
  v("adaptive_stance", s.adaptive_stance);
  visit_detector("stance_detector_", s.adaptive.detector, v);
  v("min_step_length_m", s.adaptive.min_step_length_m);
  v("adaptive_accel_norm_tolerance_mps2", s.adaptive_accel_norm_tolerance_mps2);
  v("swing_lead", s.adaptive.swing_lead);
  v("zupt_a", s.zupt.a);
  v("zupt_b", s.zupt.b);
  v("height_enabled", s.height.enabled);
  v("height_descent_rule", s.height.descent_rule);
  v("height_t1_mps", s.height.t1_mps);
  v("height_t2_mps", s.height.t2_mps);
  v("height_t3_mps", s.height.t3_mps);
  v("height_t4_mps", s.height.t4_mps);
  v("height_b_up", s.height.b_up);
  v("height_b_down", s.height.b_down);
  v("init_duration_s", s.init_duration_s);
  v("init_gyro_bias_from_stillness", s.init_gyro_bias_from_stillness);
  v("init_min_duration_s", s.init_min_duration_s);
  visit_gate(s.gate, v);
  v("relevel_after_s", s.relevel_after_s);
  v("mag_norm_tolerance", s.mag_norm_tolerance);
  v("mag_dip_tolerance_rad", s.mag_dip_tolerance_rad);
}

/// The same for the ESKF methods.
template <class V>
void visit(core::EskfTrackerSettings& s, V&& v) {
  v("filter_accel_noise_density", s.filter.accel_noise_density);
  v("filter_gyro_noise_density", s.filter.gyro_noise_density);
  v("filter_accel_bias_walk", s.filter.accel_bias_walk);
  v("filter_gyro_bias_walk", s.filter.gyro_bias_walk);
  v("filter_init_position_std_m", s.filter.init_position_std_m);
  v("filter_init_velocity_std_mps", s.filter.init_velocity_std_mps);
  v("filter_init_tilt_std_rad", s.filter.init_tilt_std_rad);
  v("filter_init_yaw_std_rad", s.filter.init_yaw_std_rad);
  v("filter_init_accel_bias_std_mps2", s.filter.init_accel_bias_std_mps2);
  v("filter_init_gyro_bias_std_rad_s", s.filter.init_gyro_bias_std_rad_s);
  visit_detector("detector_", s.detector, v);
  v("reference_dt_s", s.reference_dt_s);
  v("zupt_velocity_std_mps", s.zupt_velocity_std_mps);
  v("zupt_threshold_ratio", s.zupt_threshold_ratio);
  v("use_zaru", s.use_zaru);
  v("zaru_rate_std_rad_s", s.zaru_rate_std_rad_s);
  v("use_yaw_rate_update", s.use_yaw_rate_update);
  v("yaw_rate_std_rad_s", s.yaw_rate_std_rad_s);
  v("yaw_rate_gate", s.yaw_rate_gate);
  v("use_level_aid", s.use_level_aid);
  v("level_step_max_m", s.level_step_max_m);
  v("level_height_std_m", s.level_height_std_m);
  v("min_step_length_m", s.min_step_length_m);
  v("in_place_position_std_m", s.in_place_position_std_m);
  v("init_duration_s", s.init_duration_s);
  v("init_gyro_bias_from_stillness", s.init_gyro_bias_from_stillness);
  v("init_min_duration_s", s.init_min_duration_s);
  visit_gate(s.gate, v);
}

// Enum fields travel as the names the command line and the docs use.
const std::vector<std::pair<const char*, CompassOutlierPolicy>> kPolicies = {
    {"clamp", CompassOutlierPolicy::kClamp}, {"reject", CompassOutlierPolicy::kReject}};
const std::vector<std::pair<const char*, ZeroVelocityStatistic>> kStatistics = {
    {"shoe", ZeroVelocityStatistic::kShoe}, {"are", ZeroVelocityStatistic::kAre},
    {"mag", ZeroVelocityStatistic::kMag},   {"mv", ZeroVelocityStatistic::kMv},
    {"paper", ZeroVelocityStatistic::kPaper}};

template <class E>
std::string enum_name(const std::vector<std::pair<const char*, E>>& table, E e) {
  for (const auto& [name, value] : table)
    if (value == e) return name;
  return "?";
}

template <class E>
E enum_value(const std::vector<std::pair<const char*, E>>& table, const std::string& key,
             py::handle h) {
  std::string names;
  if (py::isinstance<py::str>(h)) {
    const std::string s = py::cast<std::string>(h);
    for (const auto& [name, value] : table)
      if (s == name) return value;
  }
  for (const auto& p : table) names += std::string(names.empty() ? "" : ", ") + "\"" + p.first + "\"";
  throw py::value_error("setting " + key + ": expected one of " + names + ", got " +
                        py::cast<std::string>(py::repr(h)));
}

/// Python's bool or numpy's (which also converts to float and must not pass for a number).
bool is_bool(py::handle h) {
  const std::string type = py::cast<std::string>(py::type::of(h).attr("__name__"));
  return py::isinstance<py::bool_>(h) || type == "bool_" || type == "bool";
}

/// A finite number from h, or a ValueError naming `what`.
double finite_number(py::handle h, const std::string& what) {
  if (is_bool(h) || !py::hasattr(h, "__float__"))
    throw py::value_error(what + ": expected a number, got " + py::cast<std::string>(py::repr(h)));
  const double v = py::cast<double>(py::reinterpret_borrow<py::object>(h).attr("__float__")());
  if (!std::isfinite(v))
    throw py::value_error(what + ": expected a finite number, got " + py::cast<std::string>(py::repr(h)));
  return v;
}

/// Reads a setting into its field, with the field's type deciding what is accepted.
struct Setter {
  const py::dict& kwargs;
  std::set<std::string>* used;

  bool take(const std::string& name, py::handle* h) const {
    if (!kwargs.contains(py::str(name))) return false;
    *h = kwargs[py::str(name)];
    used->insert(name);
    return true;
  }
  void operator()(const std::string& name, core::real& field) const {
    py::handle h;
    if (!take(name, &h)) return;
    const double v = finite_number(h, "setting " + name);
    field = core::real(v);
  }
  void operator()(const std::string& name, bool& field) const {
    py::handle h;
    if (!take(name, &h)) return;
    // Python's bool or numpy's; 0 and 1 are numbers and say less than True and False.
    if (!is_bool(h))
      throw py::value_error("setting " + name + ": expected True or False, got " +
                            py::cast<std::string>(py::repr(h)));
    field = PyObject_IsTrue(h.ptr()) == 1;
  }
  void operator()(const std::string& name, CompassOutlierPolicy& field) const {
    py::handle h;
    if (take(name, &h)) field = enum_value(kPolicies, name, h);
  }
  void operator()(const std::string& name, ZeroVelocityStatistic& field) const {
    py::handle h;
    if (take(name, &h)) field = enum_value(kStatistics, name, h);
  }
};

/// Puts every field into a dict, for default_settings().
struct Getter {
  py::dict* out;
  void operator()(const std::string& name, core::real& f) const { (*out)[py::str(name)] = double(f); }
  void operator()(const std::string& name, bool& f) const { (*out)[py::str(name)] = f; }
  void operator()(const std::string& name, CompassOutlierPolicy& f) const { (*out)[py::str(name)] = enum_name(kPolicies, f); }
  void operator()(const std::string& name, ZeroVelocityStatistic& f) const { (*out)[py::str(name)] = enum_name(kStatistics, f); }
};

/// The 3-vector `key` of a calibration dict.
core::Vec3 vec3_of(const py::dict& d, const char* key) {
  const std::string what = std::string("mag_calibration[\"") + key + "\"]";
  const py::handle h = d[key];
  if (!py::hasattr(h, "__len__") || py::isinstance<py::str>(h))
    throw py::value_error(what + ": expected three numbers");
  const py::list l = py::list(py::reinterpret_borrow<py::object>(h));
  if (l.size() != 3) throw py::value_error(what + ": expected three numbers, got " + std::to_string(l.size()));
  core::Vec3 v;
  for (int i = 0; i < 3; ++i) {
    v[i] = finite_number(l[size_t(i)], what + "[" + std::to_string(i) + "]");
  }
  return v;
}

core::MagCalibration mag_calibration_of(py::handle h) {
  if (!py::isinstance<py::dict>(h))
    throw py::value_error("mag_calibration: expected a dict with \"offset_uT\" and \"scale\" "
                          "(as written by `footnav calibrate-mag`), got " +
                          py::cast<std::string>(py::repr(h)));
  const py::dict d = py::reinterpret_borrow<py::dict>(h);
  for (const auto& item : d) {
    const std::string k = py::cast<std::string>(py::str(item.first));
    if (k != "offset_uT" && k != "scale" && k != "soft_iron" && k != "formula")
      throw py::value_error("mag_calibration: unknown key \"" + k +
                            "\" (expected offset_uT, scale and optionally soft_iron)");
  }
  if (!d.contains("offset_uT") || !d.contains("scale"))
    throw py::value_error("mag_calibration: expected the keys \"offset_uT\" and \"scale\"");
  core::MagCalibration cal;
  cal.offset_uT = vec3_of(d, "offset_uT");
  cal.scale = vec3_of(d, "scale");
  if (d.contains("soft_iron")) {
    const py::handle m = d["soft_iron"];
    if (!py::hasattr(m, "__len__") || py::len(m) != 3) throw py::value_error("mag_calibration[\"soft_iron\"]: expected a 3 x 3 matrix");
    for (size_t i = 0; i < 3; ++i) {
      py::dict row;
      row["r"] = py::list(py::reinterpret_borrow<py::object>(m))[i];
      const core::Vec3 r = vec3_of(row, "r");
      for (int k = 0; k < 3; ++k) cal.soft_iron.m[i][k] = r[k];
    }
  }
  return cal;
}

bool is_eskf(const std::string& method) {
  const pipeline::MethodInfo* m = pipeline::find_method(method);
  return m != nullptr && m->settings == pipeline::SettingsKind::kEskf;
}

}  // namespace

void check_method(const std::string& method) {
  if (pipeline::is_method(method)) return;
  throw py::value_error("method: expected " + pipeline::method_list_text() + ", got \"" + method + "\"");
}

void apply_settings(const py::dict& kwargs, pipeline::TrackOptions* options) {
  check_method(options->method);
  std::set<std::string> used;
  const Setter setter{kwargs, &used};
  if (is_eskf(options->method))
    visit(options->eskf, setter);
  else
    visit(options->paper, setter);
  setter("use_magnetometer", options->use_magnetometer);
  setter("smooth", options->smooth);
  if (kwargs.contains("mag_calibration")) {
    used.insert("mag_calibration");
    const py::handle h = kwargs["mag_calibration"];
    if (h.is_none())
      options->mag_calibration.reset();
    else
      options->mag_calibration = mag_calibration_of(h);
  }
  for (const auto& item : kwargs) {
    const std::string k = py::cast<std::string>(py::str(item.first));
    if (used.count(k)) continue;
    throw py::value_error("unknown setting \"" + k + "\" for method \"" + options->method +
                          "\"; footnav.default_settings(\"" + options->method +
                          "\") lists the accepted names");
  }
}

py::dict default_settings(const std::string& method) {
  check_method(method);
  pipeline::TrackOptions options;
  py::dict out;
  const Getter getter{&out};
  if (is_eskf(method))
    visit(options.eskf, getter);
  else
    visit(options.paper, getter);
  out["use_magnetometer"] = options.use_magnetometer;
  out["smooth"] = options.smooth;
  out["mag_calibration"] = py::none();
  return out;
}

}  // namespace footnav::python
