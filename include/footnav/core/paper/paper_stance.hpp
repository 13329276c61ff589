// The stance decision of the paper's chain, as a component: the paper's gait extraction
// (Eq. 9-11, C1 || C2 on the world-frame acceleration) or the adaptive-threshold detector of
// zero_velocity_detector.hpp (method "paper-adaptive"). The tracker asks it the same questions
// whichever it is: is the foot still at start-up, is it in stance now, was the swing that just
// ended a step, and which stance samples belong to the swing that begins (its lead).
#pragma once

#include <cstdint>

#include "footnav/core/detectors/gait_detector.hpp"
#include "footnav/core/math/vec3.hpp"
#include "footnav/core/detectors/zero_velocity_detector.hpp"
#include "footnav/core/paper/zupt_smoother.hpp"

namespace footnav::core {

/// What the detector saw of the swing that ended at this sample.
struct SwingVerdict {
  bool too_brief = false;  ///< shorter than a step's swing: no step (it still moves the foot)
  bool in_place = false;   ///< no stepping rotation: the foot is held where it was
};

class PaperStance {
 public:
  virtual void reset() = 0;
  /// Is the foot still, by a test that needs no attitude? Before the attitude is known it gates
  /// the start-up average; afterwards, for detectors that need the attitude, it watches for
  /// the attitude's loss.
  virtual bool still_without_attitude(const Vec3& accel_b, const Vec3& gyro_b, real dt_s) = 0;
  /// The attitude was (re)set: a statistic built on the old one starts again.
  virtual void restart() = 0;
  /// Stance at this sample. accel_w: specific force in the world frame; gyro_b: bias removed.
  virtual bool update(const Vec3& accel_b, const Vec3& accel_w, const Vec3& gyro_b, real dt_s) = 0;
  virtual bool stance() const = 0;
  virtual SwingVerdict swing_verdict() const = 0;
  /// m: a swing moving the foot less (horizontally) is no step; 0: every swing is one.
  virtual real min_step_length_m() const = 0;
  /// The statistic needs the attitude, so a lost attitude shows as "moving" at rest and can be
  /// recovered (attitude-free statistics have no such tell).
  virtual bool needs_attitude() const = 0;
  /// A stance sample (motion acceleration in the world frame), kept if it may lead a swing.
  virtual void stance_sample(const Vec3& accel_motion_w, real dt_s) = 0;
  /// At a swing's start: feeds its lead to the step integration (none: nothing) and marks it.
  virtual void begin_swing(ZuptSmoother* zupt) = 0;

 protected:
  // Never deleted through the interface: the tracker owns both by value (no heap, and a
  // trivial destructor keeps static trackers free of exit-time registration on the device).
  ~PaperStance() = default;
};

/// Zheng & Peng Eq. (9-11): fixed thresholds, the paper's duration rules.
class GaitStance final : public PaperStance {
 public:
  explicit GaitStance(const GaitDetectorSettings& settings) : gait_(settings), startup_(settings) {}
  void reset() override;
  bool still_without_attitude(const Vec3& accel_b, const Vec3& gyro_b, real dt_s) override;
  bool update(const Vec3& accel_b, const Vec3& accel_w, const Vec3& gyro_b, real dt_s) override;
  void restart() override { gait_.reset(); }
  bool stance() const override { return gait_.stance(); }
  SwingVerdict swing_verdict() const override { return {}; }
  real min_step_length_m() const override { return 0; }
  bool needs_attitude() const override { return true; }
  void stance_sample(const Vec3&, real) override {}
  void begin_swing(ZuptSmoother* zupt) override { zupt->mark_lead(); }
  const GaitDetector& detector() const { return gait_; }

 private:
  GaitDetector gait_;
  GaitDetector startup_;  ///< (|a| - g)^2 stands in for the world-frame term: attitude-free
};

struct AdaptiveStanceSettings {
  ZeroVelocityDetectorSettings detector = paper_chain_detector();  ///< docs/paper-method.md
  real min_step_length_m = real(0.1);  ///< m: a shorter swing is a shuffle or a fidget, no step
  /// A swing's integration starts half the detector's window before the sample that ends the
  /// stance: the window's statistic crosses the threshold once the motion fills part of it.
  bool swing_lead = true;

  /// Eq. (12) integrates from the stance's end: a stance held by hysteresis alone while the
  /// foot already rolls off would lose the start of the swing. The gait's rhythm, measured with
  /// the ESKF only, stays off here.
  static ZeroVelocityDetectorSettings paper_chain_detector() {
    ZeroVelocityDetectorSettings s;
    s.hysteresis_ratio = real(1);
    s.rhythm_gain = real(1);
    return s;
  }
};

/// The adaptive-threshold detector (method "paper-adaptive"), with the swing's lead.
class AdaptiveStance final : public PaperStance {
 public:
  explicit AdaptiveStance(const AdaptiveStanceSettings& settings)
      : zv_(settings.detector),
        min_step_length_m_(settings.min_step_length_m),
        lead_s_(settings.swing_lead ? settings.detector.window_s / 2 : 0) {}
  void reset() override;
  bool still_without_attitude(const Vec3& accel_b, const Vec3& gyro_b, real dt_s) override {
    return zv_.update(accel_b, gyro_b, dt_s);  // warm from the first sample
  }
  void restart() override {}  // attitude-free
  bool update(const Vec3& accel_b, const Vec3& accel_w, const Vec3& gyro_b, real dt_s) override;
  bool stance() const override { return zv_.stance(); }
  SwingVerdict swing_verdict() const override {
    return {zv_.diagnostics().short_swing, zv_.diagnostics().in_place_swing};
  }
  real min_step_length_m() const override { return min_step_length_m_; }
  bool needs_attitude() const override { return false; }
  void stance_sample(const Vec3& accel_motion_w, real dt_s) override;
  void begin_swing(ZuptSmoother* zupt) override;
  const ZeroVelocityDetector& detector() const { return zv_; }

 private:
  static constexpr int kLeadCapacity = ZeroVelocityDetector::kCapacity / 2 + 1;
  ZeroVelocityDetector zv_;
  real min_step_length_m_;
  real lead_s_;  ///< s: half the detector's window, 0 without the lead
  // The last stance samples (motion acceleration, world frame, and dt): a swing's lead.
  Vec3 lead_accel_w_[kLeadCapacity];
  real lead_dt_[kLeadCapacity] = {};
  int lead_head_ = 0, lead_count_ = 0;
};

}  // namespace footnav::core
