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

#include "footnav/core/paper/ahrs.hpp"
#include "footnav/core/detectors/gait_detector.hpp"
#include "footnav/core/paper/heading_fusion.hpp"
#include "footnav/core/paper/height_compensator.hpp"
#include "footnav/core/sensors/mag_calibration.hpp"
#include "footnav/core/paper/paper_stance.hpp"
#include "footnav/core/tracker/sample.hpp"
#include "footnav/core/tracker/sample_gate.hpp"
#include "footnav/core/tracker/tracker_output.hpp"
#include "footnav/core/detectors/zero_velocity_detector.hpp"
#include "footnav/core/paper/zupt_smoother.hpp"

namespace footnav::core {

struct PaperTrackerSettings {
  AhrsSettings ahrs;
  HeadingFusionSettings heading;
  GaitDetectorSettings gait;
  /// The stance component: false, the paper's Eq. (9-11) (GaitStance); true (method
  /// "paper-adaptive"), the adaptive-threshold detector (AdaptiveStance), whose settings follow.
  bool adaptive_stance = false;
  AdaptiveStanceSettings adaptive;
  /// m/s^2: the AHRS's accelerometer gate with the adaptive stance, which already asks for a
  /// quiet foot (ahrs.accel_norm_tolerance_mps2 otherwise; docs/paper-method.md).
  real adaptive_accel_norm_tolerance_mps2 = real(3.0);

  /// The AHRS settings the tracker runs with (the adaptive gate applied).
  AhrsSettings effective_ahrs() const {
    AhrsSettings a = ahrs;
    if (adaptive_stance) a.accel_norm_tolerance_mps2 = adaptive_accel_norm_tolerance_mps2;
    return a;
  }
  ZuptSmootherSettings zupt;
  HeightCompensatorSettings height;
  MagCalibration mag_calibration;      ///< Eq. (1, 2), identity when not calibrated
  bool use_magnetometer = true;        ///< false: heading from the gyro alone
  /// s of stillness averaged to initialise the attitude (start-up calibration).
  real init_duration_s = real(1.0);
  /// Start the gyro bias at the start-up stillness's mean rate. Off: a standing foot is not a
  /// still sensor (it settles, sways); the AHRS's integral term estimates the bias in stance
  /// (docs/paper-method.md).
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
  /// The Eq. (9-11) detector (its C1 / C2 segment counts; idle with the adaptive stance).
  const GaitDetector& gait_detector() const { return gait_stance_.detector(); }
  uint32_t steps() const { return steps_; }
  uint64_t samples() const { return samples_; }

 private:
  // The stages of push(), in order.
  void initialise(const GatedSample& g, TrackerOutput* out);
  void recover_attitude(const GatedSample& g);
  Quat fuse_attitude_and_heading(const GatedSample& g);
  bool detect_stance(const GatedSample& g, const Vec3& accel_w);
  void advance_step(const GatedSample& g, uint64_t index, bool stance, const Vec3& accel_motion_w, TrackerOutput* out);

  bool initialise_from_stillness(const ImuSample& s, real dt_s);
  Quat navigation_attitude() const;
  bool compass_disturbed(const Vec3& mag_cal, const Quat& q_b_to_w);
  /// Eq. (12-13) at the end of a swing: fills out->swing, and out->step when it is a step.
  void finish_step(double t_s, uint64_t index, const SwingVerdict& verdict, TrackerOutput* out);

  PaperTrackerSettings settings_;
  Ahrs ahrs_;
  HeadingFusion heading_;
  GaitStance gait_stance_;
  AdaptiveStance adaptive_stance_;
  PaperStance* stance_;  ///< the one of the two the settings chose
  ZuptSmoother zupt_;
  HeightCompensator height_;
  PaperTrackerDiagnostics diag_;
  TrackerFaults faults_;
  SampleGate gate_;

  // Start-up averaging before the first step.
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
  uint32_t steps_ = 0;
  Vec3 p_w_;               ///< m: position at the last stance (final)
  Vec3 step_start_w_;      ///< m: position when the current swing began
  double step_start_t_s_ = 0;
  uint64_t step_first_sample_ = 0;
  Pose last_pose_;
};

}  // namespace footnav::core
