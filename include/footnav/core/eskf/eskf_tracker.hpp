// The zero-velocity-aided error-state Kalman filter as one streaming tracker (the field's
// standard since Foxlin 2005 and OpenShoe): start-up attitude from gravity in the first stance
// -> strapdown prediction (eskf.hpp) -> zero-velocity detection (zero_velocity_detector.hpp)
// -> on every stance sample a zero-velocity update (ZUPT) and a zero angular rate update
// (ZARU) -> at the first stance after a level step, a height pseudo-measurement (the paper's
// Eq. (13) height classes: a step whose height change is below level_step_max_m is level).
//
// Causal: push(sample) returns the filtered pose of that sample at once (tracker_output.hpp).
// A step is final at the last sample of the stance that ends it, where the zero-velocity
// updates have settled: it is emitted at the next swing's first sample, or by finish().
// Memory is fixed at construction; push() never allocates. docs/eskf.md gives the equations.
#pragma once

#include <cstdint>

#include "footnav/core/eskf/eskf.hpp"
#include "footnav/core/eskf/dominant_directions.hpp"
#include "footnav/core/eskf/mag_heading.hpp"
#include "footnav/core/eskf/rolling_pivot.hpp"
#include "footnav/core/sensors/gyro_clip.hpp"
#include "footnav/core/sensors/mag_calibration.hpp"
#include "footnav/core/sensors/walk_mag_calibration.hpp"
#include "footnav/core/tracker/sample.hpp"
#include "footnav/core/tracker/sample_gate.hpp"
#include "footnav/core/tracker/tracker_output.hpp"
#include "footnav/core/detectors/zero_velocity_detector.hpp"

namespace footnav::core {

/// s: with stance_update_interval_s, every stance sample gets its updates for this long.
inline constexpr real kStanceEverySample_s = real(0.2);

/// How each default was chosen, with the figures: docs/eskf.md, "Settings".
struct EskfTrackerSettings {
  EskfSettings filter;
  ZeroVelocityDetectorSettings detector;
  real reference_dt_s = real(0.01);          ///< s: the update noises below are per sample at this interval
  real zupt_velocity_std_mps = real(0.015);  ///< m/s per sample at reference_dt_s (OpenShoe: 0.01)
  real zupt_threshold_ratio = real(0.65);    ///< ZUPT only where T < ratio * threshold: the quiet core of a stance
  bool use_rolling_contact = true;           ///< ZUPT on the contact the foot rolls about, not the sensor (rolling_pivot.hpp; docs/eskf.md)
  RollingPivotSettings pivot;                ///< how the sensor's height over that contact is found
  bool use_zaru = false;                     ///< zero angular rate update in stance (off: the foot rolls heel to toe)
  real zaru_rate_std_rad_s = real(0.02);     ///< rad/s per sample at reference_dt_s: stance micro-rotation
  bool use_yaw_rate_update = true;           ///< world-vertical rate = 0 on a still foot's stance samples (the still-rate gate below)
  real yaw_rate_std_rad_s = real(0.02);      ///< rad/s per sample at reference_dt_s
  real yaw_rate_gate = real(0.1);            ///< only where T < gate * threshold (mid-stance, no pivot)
  real still_rate_max_rad_s = real(0.02);    ///< ZARU and heading rate only where |gyro - bg| is below this (0: every stance sample; docs/eskf.md)
  /// s: the stance updates (zero velocity, ZARU, heading rate, level) on every sample of a
  /// stance's first kStanceEverySample_s (a run's short stances keep them all) and then once
  /// this long, each with the information of the samples since (variance scaled by
  /// reference_dt_s over the time since the last): 0 on every stance sample (docs/eskf.md,
  /// "Cost on the device").
  real stance_update_interval_s = 0;
  bool release_start_gyro_bias = false;      ///< at the first swing, the gyro bias's variance back to its initial one: a standing foot's bias is not a walking one's
  bool use_magnetometer = false;             ///< compass heading updates in steady, undisturbed stances (mag_heading.hpp)
  MagHeadingSettings mag;                    ///< when a stance's field is trusted
  bool has_mag_calibration = false;          ///< mag_calibration given; else calibrated from the walk
  bool mag_calibrate_from_walk = true;       ///< without a given calibration: false uses the readings as they are (maker-calibrated)
  MagCalibration mag_calibration;            ///< applied to every reading when has_mag_calibration
  WalkMagCalibrationSettings walk_mag;       ///< the calibration from the walk (walk_mag_calibration.hpp)
  bool use_dominant_directions = false;      ///< heading from straight steps along a building's axes (dominant_directions.hpp)
  DominantDirectionsSettings dominant;
  bool use_level_aid = true;                 ///< height pseudo-measurement after level steps (paper Eq. 13 in spirit)
  real level_step_max_m = real(0.1);         ///< m: |height change| of a level step (a stair is >= 0.15 m)
  real level_height_std_m = real(0.01);      ///< m per sample at reference_dt_s
  real min_step_length_m = real(0);          ///< m: a swing moving the foot less (horizontally) is not a step
  real in_place_position_std_m = real(0.01); ///< m: sigma of the zero-displacement update after a swing in place
  real in_place_max_displacement_m = real(0.2);  ///< m: a swing in place that integrated this far is a step after all (0: no limit)
  GyroClipSettings gyro_clip;                ///< readings at the gyro's range (gate.gyro_full_scale_rad_s) are clipped (gyro_clip.hpp)
  real clipped_rate_std_rad_s = real(3);     ///< rad/s: the rate a clipped reading missed, as attitude noise (docs/eskf.md)
  real relevel_velocity_mps = real(0.05);    ///< m/s: ZUPTs finding the foot faster than this ...
  real relevel_after_s = real(1.0);          ///< s: ... for this long of stance re-level the filter (attitude_resets)
  real init_duration_s = real(0.5);          ///< s of stillness averaged for the initial attitude
  bool init_gyro_bias_from_stillness = false;  ///< start the gyro bias at the start-up mean (off: a standing foot sways)
  real init_min_duration_s = real(0.1);      ///< s: initialise with less if the walk starts sooner
  SampleGateSettings gate;                   ///< time and reading checks
};

struct EskfTrackerDiagnostics {
  CommonDiagnostics common;
  uint32_t zupts = 0;         ///< zero-velocity updates applied
  uint32_t stance_without_zupt = 0;  ///< stance samples above zupt_threshold_ratio * threshold
  uint32_t level_aids = 0;    ///< height pseudo-measurements applied
  uint32_t yaw_rate_updates = 0;  ///< heading-rate updates applied
  uint32_t clipped_rates = 0; ///< gyro axis readings taken as clipped (gyro_clip.hpp)
  real pivot_height_m = 0;    ///< m: the sensor's height over the rolling contact, as estimated
  uint32_t mag_heading_updates = 0;  ///< compass heading updates applied
  uint32_t dominant_direction_updates = 0;  ///< heading updates from steps along a dominant direction
  bool mag_calibrated = false;       ///< a calibration is in use (given, or the walk's once good)
  WalkMagQuality walk_mag;           ///< the calibration from the walk, as last solved
  double walk_mag_ready_s = -1;      ///< s: when the walk's calibration passed its quality (-1: not yet)
  MagHeadingDiagnostics mag;
  ZeroVelocityDiagnostics detector;
};

class EskfTracker {
 public:
  explicit EskfTracker(const EskfTrackerSettings& settings = {});

  void reset();
  TrackerOutput push(const ImuSample& sample);
  /// push() with the stance given from outside in place of the detector's verdict (stored
  /// labels: what a perfect detector would give this filter). The detector still runs: its
  /// statistic gates the updates within a stance as in push().
  TrackerOutput push(const ImuSample& sample, bool stance);
  /// The end of the input: emits the last step, still waiting for its stance to end.
  TrackerOutput finish();

  const EskfTrackerSettings& settings() const { return settings_; }
  const Eskf& filter() const { return filter_; }
  const EskfTrackerDiagnostics& diagnostics() const { return diag_; }
  /// The calibration found on the walk, in use once diagnostics().mag_calibrated.
  const LevelledMagCalibration& walk_calibration() const { return walk_cal_; }
  const TrackerFaults& faults() const { return faults_; }
  uint32_t steps() const { return steps_; }
  uint64_t samples() const { return samples_; }
  bool initialised() const { return diag_.common.initialised; }
  /// The foot stands (the zero-velocity detector's stance at the last sample).
  bool in_stance() const { return !in_swing_; }

  /// A scalar measurement from outside this foot's sensors (the other foot, for two feet's
  /// separation): Jacobian h, residual z - h(x), noise_var the innovation's variance beyond
  /// h P h^T. The next pose and step start from the corrected state. False when not applied.
  bool external_update(const EskfVector& h, real residual, real noise_var);
  /// An uncertainty from outside (the two feet's common frame): var added to state `index`.
  void external_variance(int index, real var) { filter_.add_variance(index, var); }

 private:
  TrackerOutput push_stance(const ImuSample& sample, const bool* given_stance);
  void initialise();
  /// A stance sample's updates; stance_begins: its first sample after a swing.
  void stance_updates(const ImuSample& s, const Vec3& w_w, real dt_s, bool stance_begins, bool first_stance_sample);
  /// A stance sample's reading: into the walk's calibration, then into the stance's field.
  void mag_sample(const ImuSample& s, real dt_s, bool quiet_stance);
  /// At the end of a stance (t_s): its compass verdict and, when trusted, the heading update.
  void mag_stance_end(double t_s);

  EskfTrackerSettings settings_;
  Eskf filter_;
  ZeroVelocityDetector detector_;
  RollingPivot pivot_;
  MagHeadingAid mag_aid_;
  DominantDirections dominant_;
  WalkMagCalibrator walk_mag_;
  LevelledMagCalibration walk_cal_;  ///< the walk's, in use once diag_.mag_calibrated
  Vec3 reference_h_lev_;             ///< the reference stances' mean levelled readings (walk_mag_'s stance means), summed
  uint32_t reference_h_lev_n_ = 0;
  EskfTrackerDiagnostics diag_;
  TrackerFaults faults_;
  SampleGate gate_;

  Vec3 init_accel_sum_, init_gyro_sum_;
  uint32_t init_count_ = 0;
  real init_still_s_ = 0;

  uint64_t samples_ = 0;
  bool in_swing_ = false;
  bool swung_ = false;  ///< a swing since initialise() (the standing start is over)
  uint32_t steps_ = 0;
  bool level_ref_valid_ = false;
  real level_ref_z_m_ = 0;   ///< m: height of the stance the current level reference belongs to
  bool level_active_ = false;  ///< the current stance follows a level step
  Vec3 step_start_w_;        ///< m: position at the last stance sample before the swing
  Vec3 swing_start_w_;       ///< m: position at the swing's first sample (the in-place hold)
  double step_start_t_s_ = 0;
  uint64_t step_first_sample_ = 0;
  real vz_max_ = 0, vz_min_ = 0;
  real inconsistent_s_ = 0;    ///< s of stance with the ZUPT finding the foot moving
  real stance_update_dt_s_ = 0;       ///< s of stance since the last stance updates
  real stance_s_ = 0;                 ///< s of the current stance (stance_updates()' samples)
  bool step_pending_ = false;  ///< a step waits for the end of its stance
  StepEvent pending_step_;
  Pose last_pose_;             ///< the pose of sample samples_ - 1
};

}  // namespace footnav::core
