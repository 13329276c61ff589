// Every setting of the trackers by name: one list for the command line (`--set NAME=VALUE`) and
// Python's keywords (docs/python.md, "Settings").
//
// One scheme: a name is the C++ field name, and a field of a nested struct is the member name
// and the field name joined by "_": PaperTrackerSettings::gait.accel_threshold_mps2_sq is
// `gait_accel_threshold_mps2_sq`, EskfTrackerSettings::filter.gyro_noise_density is
// `filter_gyro_noise_density`. Which struct applies depends on the method (methods.hpp).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "footnav/pipeline/track.hpp"

namespace footnav::pipeline {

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
  v(prefix + "rhythm_gain", d.rhythm_gain);
  v(prefix + "rhythm_from", d.rhythm_from);
  v(prefix + "rhythm_to", d.rhythm_to);
  v(prefix + "rhythm_min_s", d.rhythm_min_s);
  v(prefix + "rhythm_max_stride_s", d.rhythm_max_stride_s);
}

/// The sample gate's fields, by their own names (shared by every method).
template <class V>
void visit_gate(core::SampleGateSettings& g, V&& v) {
  v("max_dt_s", g.max_dt_s);
  v("accel_limit_mps2", g.accel_limit_mps2);
  v("gyro_limit_rad_s", g.gyro_limit_rad_s);
  v("mag_limit_uT", g.mag_limit_uT);
  v("accel_full_scale_mps2", g.accel_full_scale_mps2);
  v("gyro_range_rad_s", g.gyro_full_scale_rad_s);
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

/// The same for the ESKF methods; its mag_calibration is TrackOptions' (see make_eskf), and
/// use_magnetometer is and-ed with TrackOptions' (the command line's --no-mag).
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
  v("filter_covariance_interval_s", s.filter.covariance_interval_s);
  v("filter_gyro_delay_s", s.filter.gyro_delay_s);
  visit_detector("detector_", s.detector, v);
  v("reference_dt_s", s.reference_dt_s);
  v("zupt_velocity_std_mps", s.zupt_velocity_std_mps);
  v("zupt_threshold_ratio", s.zupt_threshold_ratio);
  v("use_rolling_contact", s.use_rolling_contact);
  v("pivot_forget_s", s.pivot.forget_s);
  v("pivot_min_stance_s", s.pivot.min_stance_s);
  v("pivot_max_height_m", s.pivot.max_height_m);
  v("pivot_min_rate_rad_s", s.pivot.min_rate_rad_s);
  v("pivot_prior_height_m", s.pivot.prior_height_m);
  v("pivot_prior_s", s.pivot.prior_s);
  v("use_zaru", s.use_zaru);
  v("zaru_rate_std_rad_s", s.zaru_rate_std_rad_s);
  v("use_yaw_rate_update", s.use_yaw_rate_update);
  v("yaw_rate_std_rad_s", s.yaw_rate_std_rad_s);
  v("yaw_rate_gate", s.yaw_rate_gate);
  v("still_rate_max_rad_s", s.still_rate_max_rad_s);
  v("stance_update_interval_s", s.stance_update_interval_s);
  v("release_start_gyro_bias", s.release_start_gyro_bias);
  v("use_magnetometer", s.use_magnetometer);
  v("mag_heading_std_rad", s.mag.heading_std_rad);
  v("mag_min_stance_s", s.mag.min_stance_s);
  v("mag_max_strength_spread", s.mag.max_strength_spread);
  v("mag_max_dip_spread_rad", s.mag.max_dip_spread_rad);
  v("mag_strength_tolerance", s.mag.strength_tolerance);
  v("mag_dip_tolerance_rad", s.mag.dip_tolerance_rad);
  v("mag_reference_follow", s.mag.reference_follow);
  v("mag_gate_sigma", s.mag.gate_sigma);
  v("mag_calibrate_from_walk", s.mag_calibrate_from_walk);
  v("walk_mag_outlier_gate", s.walk_mag.outlier_gate);
  v("walk_mag_circle_prior_stances", s.walk_mag.circle_prior_stances);
  v("walk_mag_circle_prior_fraction", s.walk_mag.circle_prior_fraction);
  v("walk_mag_max_residual", s.walk_mag.max_residual);
  v("use_dominant_directions", s.use_dominant_directions);
  v("dominant_capture_rad", s.dominant.capture_rad);
  v("dominant_straight_rad", s.dominant.straight_rad);
  v("dominant_min_step_m", s.dominant.min_step_m);
  v("dominant_heading_std_rad", s.dominant.heading_std_rad);
  v("use_level_aid", s.use_level_aid);
  v("level_step_max_m", s.level_step_max_m);
  v("level_height_std_m", s.level_height_std_m);
  v("min_step_length_m", s.min_step_length_m);
  v("in_place_position_std_m", s.in_place_position_std_m);
  v("in_place_max_displacement_m", s.in_place_max_displacement_m);
  v("clipped_rate_std_rad_s", s.clipped_rate_std_rad_s);
  v("relevel_velocity_mps", s.relevel_velocity_mps);
  v("relevel_after_s", s.relevel_after_s);
  v("init_duration_s", s.init_duration_s);
  v("init_gyro_bias_from_stillness", s.init_gyro_bias_from_stillness);
  v("init_min_duration_s", s.init_min_duration_s);
  visit_gate(s.gate, v);
}

// Enum fields travel as the names the command line and the docs use.
inline const std::vector<std::pair<const char*, core::CompassOutlierPolicy>> kPolicies = {
    {"clamp", core::CompassOutlierPolicy::kClamp}, {"reject", core::CompassOutlierPolicy::kReject}};
inline const std::vector<std::pair<const char*, core::ZeroVelocityStatistic>> kStatistics = {
    {"shoe", core::ZeroVelocityStatistic::kShoe}, {"are", core::ZeroVelocityStatistic::kAre},
    {"mag", core::ZeroVelocityStatistic::kMag},   {"mv", core::ZeroVelocityStatistic::kMv},
    {"paper", core::ZeroVelocityStatistic::kPaper}, {"learned", core::ZeroVelocityStatistic::kLearned}};

/// Sets the field `name` of the settings `options->method` takes from `value` (a number, true or
/// false, or an enum's name). Returns an empty string, or what was wrong in one line.
std::string set_field(const std::string& name, const std::string& value, TrackOptions* options);
/// set_field of "NAME=VALUE" (`--set`'s form); the same result, or that the form is wrong.
std::string set_assignment(const std::string& name_value, TrackOptions* options);

/// Every setting of options.method as (name, value text), in the list's order.
std::vector<std::pair<std::string, std::string>> settings_text(TrackOptions options);

}  // namespace footnav::pipeline
