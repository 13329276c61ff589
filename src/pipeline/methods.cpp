#include "footnav/pipeline/methods.hpp"

#include <cmath>

#include "footnav/pipeline/settings_fields.hpp"
#include "footnav/pipeline/track.hpp"

namespace footnav::pipeline {

namespace {

core::PaperTrackerSettings paper_settings(const TrackOptions& o) {
  core::PaperTrackerSettings s = o.paper;
  s.use_magnetometer = o.use_magnetometer && s.use_magnetometer;
  if (o.mag_calibration) s.mag_calibration = *o.mag_calibration;
  return s;
}

/// A core tracker behind the host's face: the contract's calls, forwarded.
template <class Tracker>
class CoreMethod : public MethodTracker {
 public:
  template <class Settings>
  explicit CoreMethod(const Settings& s) : t_(s) {}
  core::TrackerOutput push(const core::ImuSample& s) override { return t_.push(s); }
  core::TrackerOutput finish() override { return t_.finish(); }
  const core::TrackerFaults& faults() const override { return t_.faults(); }
  const core::CommonDiagnostics& common_diagnostics() const override { return t_.diagnostics().common; }
  uint32_t steps() const override { return t_.steps(); }

 protected:
  Tracker t_;
};

/// The paper's chain adds its segment counts and its heading and gait diagnostics.
class PaperMethod final : public CoreMethod<core::PaperTracker> {
 public:
  using CoreMethod::CoreMethod;
  void add_to_summary(Summary* s) const override {
    s->c1_segments = t_.gait_detector().c1_segments();
    s->c2_segments = t_.gait_detector().c2_segments();
  }
  bool sample_diagnostics(const core::ImuSample& s, SampleDiagnostics* out) const override {
    const core::PaperTrackerDiagnostics& d = t_.diagnostics();
    out->gyro_heading_rad = float(d.gyro_heading_rad);
    out->compass_heading_rad = float(d.compass_heading_rad);
    out->fused_heading_rad = float(d.fused_heading_rad);
    out->accel_sq_filtered = float(d.gait.accel_sq_filtered);
    out->gyro_sq_filtered = float(d.gait.gyro_sq_filtered);
    out->stance_statistic = NAN;
    out->stance_threshold = NAN;
    out->has_compass = t_.settings().use_magnetometer && s.has_mag && d.common.initialised;
    out->kind = DiagnosticsKind::kPaper;
    return true;
  }
};

/// The rotation about world z (up) of q_now relative to q_start, plus the yaw of q_start: the
/// heading of a foot whatever way its sensor is mounted. The Z-Y-X yaw alone swings by 180 deg
/// wherever the sensor's x axis passes the vertical (a sensor on the heel, a steep toe-off);
/// the twist of the relative rotation is undefined only for a foot turned upside down.
double heading_since(const core::Quat& q_start, const core::Quat& q_now) {
  const core::Quat rel = q_now * q_start.conjugate();
  return double(q_start.yaw()) + 2 * std::atan2(double(rel.z), double(rel.w));
}

/// The ESKF adds its filter, for the smoother, and its heading and stance detector for plots.
/// It keeps no compass heading of its own per sample (the compass enters as one update per
/// trusted stance), so the compass series stays empty.
class EskfMethod final : public CoreMethod<core::EskfTracker> {
 public:
  using CoreMethod::CoreMethod;
  void set_stance_labels(std::shared_ptr<const std::vector<uint8_t>> labels) { labels_ = std::move(labels); }
  void add_to_summary(Summary* s) const override { s->clipped_rates = t_.diagnostics().clipped_rates; }
  core::TrackerOutput push(const core::ImuSample& s) override {
    const uint64_t k = t_.samples();
    core::TrackerOutput out = labels_ ? t_.push(s, k < labels_->size() && (*labels_)[k] != 0) : t_.push(s);
    if (!has_start_ && t_.diagnostics().common.initialised) {
      q_start_ = t_.filter().q_b_to_w();
      has_start_ = true;
    }
    return out;
  }
  const core::Eskf* filter() const override { return &t_.filter(); }
  core::EskfTracker* eskf_tracker() override { return &t_; }
  bool sample_diagnostics(const core::ImuSample&, SampleDiagnostics* out) const override {
    const core::ZeroVelocityDiagnostics& zv = t_.diagnostics().detector;
    out->gyro_heading_rad = NAN;
    out->compass_heading_rad = NAN;
    // Before the attitude is initialised there is no heading yet.
    out->fused_heading_rad = has_start_ ? float(heading_since(q_start_, t_.filter().q_b_to_w())) : NAN;
    out->accel_sq_filtered = NAN;
    out->gyro_sq_filtered = NAN;
    out->stance_statistic = float(zv.statistic);
    out->stance_threshold = float(zv.threshold);
    out->has_compass = false;
    out->kind = DiagnosticsKind::kEskf;
    return true;
  }

 private:
  core::Quat q_start_;
  bool has_start_ = false;
  std::shared_ptr<const std::vector<uint8_t>> labels_;  ///< the stance from outside, or null
};

std::unique_ptr<MethodTracker> make_paper(const TrackOptions& o) {
  return std::make_unique<PaperMethod>(paper_settings(o));
}
std::unique_ptr<MethodTracker> make_paper_adaptive(const TrackOptions& o) {
  core::PaperTrackerSettings s = paper_settings(o);
  s.adaptive_stance = true;
  return std::make_unique<PaperMethod>(s);
}
core::EskfTrackerSettings eskf_settings(const TrackOptions& o) {
  core::EskfTrackerSettings s = o.eskf;
  s.use_magnetometer = o.use_magnetometer && s.use_magnetometer;
  if (o.mag_calibration) {
    s.has_mag_calibration = true;
    s.mag_calibration = *o.mag_calibration;
  }
  return s;
}

std::unique_ptr<MethodTracker> make_eskf(const TrackOptions& o) {
  auto m = std::make_unique<EskfMethod>(eskf_settings(o));
  if (o.stance == StanceSource::kLabels) m->set_stance_labels(o.stance_labels);
  return m;
}

const std::vector<MethodInfo> kMethods = {
    {"eskf",
     "zero-velocity-aided error-state Kalman filter on the foot's rolling contact, the still foot's "
     "vertical rate as gyro bias, adaptive SHOE stance (causal)",
     SettingsKind::kEskf, false, make_eskf},
    {"eskf-smooth", "the ESKF, Rauch-Tung-Striebel smoothed over the whole recording (offline)",
     SettingsKind::kEskf, true, make_eskf},
    {"paper-adaptive", "the paper's chain with the adaptive stance detector instead of Eq. (9-11)",
     SettingsKind::kPaper, false, make_paper_adaptive},
    {"paper", "Zheng & Peng (2016) as published: AHRS, heading fusion, C1||C2 gait, Eq. (12, 13)",
     SettingsKind::kPaper, false, make_paper},
};

/// Names that were methods and are settings of `eskf` now: what replaced each.
const std::vector<std::pair<std::string_view, std::string_view>> kRetired = {
    {"eskf-contact", "is the default now: --method eskf (the rolling contact and the still foot's rate are on)"},
    {"eskf-compass", "is a setting now: --method eskf --set use_magnetometer=true"},
    {"eskf-shoe", "is a setting now: --method eskf --set detector_statistic=shoe"},
    {"eskf-are", "is a setting now: --method eskf --set detector_statistic=are"},
    {"eskf-mag", "is a setting now: --method eskf --set detector_statistic=mag"},
    {"eskf-mv", "is a setting now: --method eskf --set detector_statistic=mv"},
    {"eskf-paperzv", "is a setting now: --method eskf --set detector_statistic=paper"},
};

}  // namespace

const std::vector<MethodInfo>& methods() { return kMethods; }

std::vector<std::string> method_names(bool causal_only) {
  std::vector<std::string> names;
  for (const MethodInfo& m : kMethods)
    if (!causal_only || !m.offline) names.emplace_back(m.name);
  return names;
}

const MethodInfo* find_method(std::string_view name) {
  for (const MethodInfo& m : kMethods)
    if (m.name == name) return &m;
  return nullptr;
}

bool is_method(const std::string& name) { return find_method(name) != nullptr; }

const std::string& default_method() {
  static const std::string kDefault(kMethods.front().name);
  return kDefault;
}

std::string method_error(std::string_view name, bool causal_only) {
  const MethodInfo* m = find_method(name);
  if (m && (!causal_only || !m->offline)) return "";
  for (const auto& [old, now] : kRetired)
    if (old == name) return "method `" + std::string(name) + "` " + std::string(now);
  if (m) return "method `" + std::string(name) + "` needs the whole recording (expected " + method_list_text(true) + ")";
  return "unknown method `" + std::string(name) + "` (expected " + method_list_text(causal_only) + ")";
}

std::string apply_variant(const std::string& variant, TrackOptions* options) {
  size_t colon = variant.find(':');
  options->method = variant.substr(0, colon);
  if (std::string e = method_error(options->method); !e.empty()) return e;
  while (colon != std::string::npos) {
    const size_t from = colon + 1;
    colon = variant.find(':', from);
    const std::string set = variant.substr(from, colon == std::string::npos ? std::string::npos : colon - from);
    if (std::string e = set_assignment(set, options); !e.empty()) return variant + ": " + e;
  }
  return "";
}

const std::vector<std::string>& code_path_variants() {
  static const std::vector<std::string> kVariants = {
      "eskf:detector_statistic=are",   "eskf:detector_statistic=mag",
      "eskf:detector_statistic=mv",    "eskf:detector_statistic=paper",
      "eskf:detector_statistic=learned", "eskf:use_magnetometer=true",
      "eskf:use_rolling_contact=false:use_yaw_rate_update=false", "eskf:release_start_gyro_bias=true",
  };
  return kVariants;
}

std::string method_list_text(bool causal_only) {
  std::string text = "one of ";
  const std::vector<std::string> names = method_names(causal_only);
  for (size_t i = 0; i < names.size(); ++i) text += (i ? ", " : "") + names[i];
  return text;
}

}  // namespace footnav::pipeline
