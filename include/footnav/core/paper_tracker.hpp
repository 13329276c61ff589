// The whole method of Zheng & Peng (2016), Fig. 1, as one streaming tracker:
// magnetometer calibration and tilt compensation -> quaternion AHRS with stance-only
// accelerometer fusion -> heading fusion with the compass (real-time and timed) -> gait
// extraction -> velocity integration with the zero-velocity smoothing correction per step ->
// height compensation.
//
// push(sample) returns the pose of that sample at once; during a swing it is provisional
// (plain integration) and the StepEvent emitted when the foot is still again carries the
// correction that makes the step's samples final (latency: one step). Memory is fixed at
// construction; push() never allocates.
#pragma once

#include <cstdint>

#include "footnav/core/ahrs.hpp"
#include "footnav/core/gait_detector.hpp"
#include "footnav/core/heading_fusion.hpp"
#include "footnav/core/height_compensator.hpp"
#include "footnav/core/mag_calibration.hpp"
#include "footnav/core/sample.hpp"
#include "footnav/core/sample_gate.hpp"
#include "footnav/core/tracker_output.hpp"
#include "footnav/core/zero_velocity_detector.hpp"
#include "footnav/core/zupt_smoother.hpp"

namespace footnav::core {

struct PaperTrackerSettings {
  AhrsSettings ahrs;
  HeadingFusionSettings heading;
  GaitDetectorSettings gait;
  /// Beyond the paper (method "paper-adaptive"): stance from the adaptive-threshold SHOE
  /// detector of zero_velocity_detector.hpp instead of Eq. (9-11), whose fixed thresholds fail
  /// on running and crawling. The rest of the chain is the paper's. false: the pure paper.
  bool adaptive_stance = false;
  ZeroVelocityDetectorSettings stance_detector = adaptive_stance_detector();
  /// m, adaptive stance only: a swing that moves the foot less than this (horizontally, after
  /// Eq. 12) is no step: a shuffle or a fidget while standing. It still moves the foot.
  real min_step_length_m = real(0.1);
  /// m/s^2, adaptive stance only: the AHRS's accelerometer gate (ahrs.accel_norm_tolerance_mps2
  /// otherwise). The adaptive detector already asks for a quiet foot; the 1 m/s^2 gate on top
  /// refused most of a run's short stances (Vicon run ARMSE 0.137 m; 0.081 m with 3, the other
  /// recordings within 0.01).
  real adaptive_accel_norm_tolerance_mps2 = real(3.0);
  /// Adaptive stance only: a swing's integration starts half the detector's window
  /// (stance_detector.window_s / 2) before the sample that ends the stance. The window's
  /// statistic crosses the threshold once the motion fills part of the window, so the decision
  /// belongs to the window's centre; from the detecting sample on, the foot's first motion
  /// (heel-off) was lost and every stride came out short.
  bool swing_lead = true;

  /// The AHRS settings the tracker runs with (the adaptive gate applied).
  AhrsSettings effective_ahrs() const {
    AhrsSettings a = ahrs;
    if (adaptive_stance) a.accel_norm_tolerance_mps2 = adaptive_accel_norm_tolerance_mps2;
    return a;
  }
  /// The adaptive stance detector as the paper's chain uses it: no hysteresis. The chain's
  /// Eq. (12) integrates from the stance's end, so a stance held by hysteresis alone while the
  /// foot already rolls off loses the start of the swing (Vicon walk ARMSE 0.059 -> 0.053 m,
  /// xio-short 0.52 % -> 0.23 %); the duration and step-length rules keep the step count.
  static ZeroVelocityDetectorSettings adaptive_stance_detector() {
    ZeroVelocityDetectorSettings s;
    s.hysteresis_ratio = real(1);
    return s;
  }
  ZuptSmootherSettings zupt;
  HeightCompensatorSettings height;
  MagCalibration mag_calibration;      ///< Eq. (1, 2), identity when not calibrated
  bool use_magnetometer = true;        ///< false: heading from the gyro alone
  /// s of stillness averaged to initialise the attitude (start-up calibration).
  real init_duration_s = real(1.0);
  /// Start the gyro bias at the start-up stillness's mean rate. Off: a standing foot is not a
  /// still sensor (it settles, sways), and that mean taken as bias turned whole walks (the
  /// slow Vicon walk: ARMSE 0.46 m against 0.21 m from zero) and made every later rest look
  /// like motion (gaitmap's walk: 306 m). The AHRS's integral term estimates the bias in stance.
  bool init_gyro_bias_from_stillness = false;
  real init_min_duration_s = real(0.2);  ///< s: initialise with less if the walk starts sooner
  SampleGateSettings gate;             ///< time and reading checks
  /// s: the norm of the acceleration says "at rest" this long while the gait detector says
  /// "moving": the attitude is lost (after garbage), re-level it from gravity and end the swing.
  real relevel_after_s = real(1.0);
  /// Magnetic disturbance gate (beyond the paper): a compass sample whose field strength or
  /// dip departs from those seen at start-up by more than these is not fused. 0 disables.
  real mag_norm_tolerance = real(0.05);  ///< fraction of the start-up field strength
  real mag_dip_tolerance_rad = real(3.0 * 3.14159265358979323846 / 180);  ///< rad
};

struct PaperTrackerDiagnostics {
  CommonDiagnostics common;
  real gyro_heading_rad = 0;     ///< y of Eq. (7)
  real compass_heading_rad = 0;  ///< c of Eq. (7), when a magnetometer is used
  real fused_heading_rad = 0;    ///< h of Eq. (7)
  uint32_t timed_fusions = 0;
  uint32_t compass_disturbed = 0;  ///< compass samples refused by the disturbance gate
  GaitDiagnostics gait;
  HeadingFusionDiagnostics heading;
};

class PaperTracker {
 public:
  explicit PaperTracker(const PaperTrackerSettings& settings = {});

  void reset();
  TrackerOutput push(const ImuSample& sample);
  /// The end of the input: a swing that never ended keeps its provisional poses.
  TrackerOutput finish() const;

  const PaperTrackerSettings& settings() const { return settings_; }
  const PaperTrackerDiagnostics& diagnostics() const { return diag_; }
  const TrackerFaults& faults() const { return faults_; }
  const GaitDetector& gait_detector() const { return gait_; }
  uint32_t steps() const { return steps_; }
  uint64_t samples() const { return samples_; }

 private:
  bool initialise_from_stillness(const ImuSample& s, real dt_s);
  Quat navigation_attitude() const;
  bool compass_disturbed(const Vec3& mag_cal, const Quat& q_b_to_w);
  /// Eq. (12-13) at the end of a swing. too_brief: the swing was shorter than a step's; in_place:
  /// the detector saw no stepping rotation, so the correction also takes the displacement out.
  /// Fills out->swing, and out->step when the swing is a step.
  void finish_step(double t_s, uint64_t index, bool too_brief, bool in_place, TrackerOutput* out);
  /// Feeds the swing's lead (swing_lead) to the step integration just begun.
  void begin_swing_with_lead();
  bool in_stance() const { return settings_.adaptive_stance ? zv_.stance() : gait_.stance(); }

  PaperTrackerSettings settings_;
  Ahrs ahrs_;
  HeadingFusion heading_;
  GaitDetector gait_;
  ZeroVelocityDetector zv_;  ///< used instead of gait_ when adaptive_stance
  ZuptSmoother zupt_;
  HeightCompensator height_;
  PaperTrackerDiagnostics diag_;
  TrackerFaults faults_;
  SampleGate gate_;

  // Start-up averaging before the first step.
  GaitDetector init_detector_;
  Vec3 init_accel_sum_, init_gyro_sum_, init_mag_sum_;
  uint32_t init_count_ = 0, init_mag_count_ = 0;
  real init_still_s_ = 0;
  real init_elapsed_s_ = 0;
  real mag_ref_norm_uT_ = 0;   ///< field strength at start-up (calibrated)
  real mag_ref_dip_rad_ = 0;   ///< dip at start-up
  real mag_ref_dip_cos_ = 1, mag_ref_dip_sin_ = 0;  ///< of mag_ref_dip_rad_
  real mag_dip_tolerance_cos_ = 1;  ///< cos(settings_.mag_dip_tolerance_rad)
  bool mag_ref_valid_ = false;

  real norm_still_s_ = 0;   ///< s: at rest by the acceleration norm (attitude-free)
  uint64_t samples_ = 0;
  bool in_swing_ = false;
  // The last stance samples (motion acceleration, world frame, and dt): a swing's lead.
  static constexpr int kLeadCapacity = ZeroVelocityDetector::kCapacity / 2 + 1;
  Vec3 lead_accel_w_[kLeadCapacity];
  real lead_dt_[kLeadCapacity] = {};
  int lead_head_ = 0, lead_count_ = 0;
  uint32_t steps_ = 0;
  Vec3 p_w_;               ///< m: position at the last stance (final)
  Vec3 step_start_w_;      ///< m: position when the current swing began
  double step_start_t_s_ = 0;
  uint64_t step_first_sample_ = 0;
  Pose last_pose_;
};

}  // namespace footnav::core
