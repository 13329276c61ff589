// Gait extraction, paper Sec. 4, Eq. (9) to (11).
//
// Low-pass filter the squared world-frame acceleration (gravity removed) and the squared
// angular rate, then
//   Eq. (9)   C1 = a_f^2 > T_a         Eq. (10)  C2 = w_f^2 > T_w
//   Eq. (11)  moving = C1 || C2,  stance otherwise.
// The paper's thresholds are in raw MPU-6050 counts squared, divided by 100000: 400 and 22.
// Its full-scale ranges are not stated; footnav takes the configuration most STM32F103 +
// MPU-6050 code of the time starts with, +-2 g (16384 LSB/g) and +-2000 deg/s (16.4 LSB/(deg/s)):
//   T_a = 400e5 LSB^2 -> (6324.6 / 16384 g)^2 = (0.38602 g)^2 = (3.7856 m/s^2)^2 = 14.33 (m/s^2)^2
//   T_w = 22e5 LSB^2  -> (1483.24 / 16.4 deg/s)^2 = (90.44 deg/s)^2 = (1.5785 rad/s)^2 = 2.492 (rad/s)^2
// (The +-4 g / +-1000 deg/s reading, 57.3 and 0.623, detects the swing about 20 ms late on the
// simulated gait and loses ~2.5 cm of height per stair step; see docs/paper-method.md.)
// The removal of gravity is what makes "world frame" matter: |R a|^2 = |a|^2 otherwise.
// The filter (unspecified in the paper) is a first-order low-pass whose coefficient comes
// from the sample's own dt, so the detector behaves the same at any rate.
//
// Beyond the paper (each can be set to zero to get the pure rule): a stance must last
// min_stance_s before the swing is declared over, and a swing shorter than min_swing_s is
// not a step. Both only merge flickers; they never create a step.
#pragma once

#include <cstdint>

#include "footnav/core/math/vec3.hpp"

namespace footnav::core {

struct GaitDetectorSettings {
  real accel_threshold_mps2_sq = real(14.33);   ///< (m/s^2)^2, paper Eq. (9): 400 x 1e5 LSB^2 at +-2 g
  real gyro_threshold_rad_s_sq = real(2.492);   ///< (rad/s)^2, paper Eq. (10): 22 x 1e5 LSB^2 at +-2000 deg/s
  real lowpass_cutoff_hz = real(5.0);           ///< Hz, first-order low-pass of both squares
  real min_stance_s = real(0.0);                ///< s, stance must last this long to end a swing
  real min_swing_s = real(0.0);                 ///< s, shorter swings are merged into stance
};

struct GaitDiagnostics {
  real accel_sq_filtered = 0;  ///< a_f^2, (m/s^2)^2
  real gyro_sq_filtered = 0;   ///< w_f^2, (rad/s)^2
  bool c1 = false;             ///< Eq. (9)
  bool c2 = false;             ///< Eq. (10)
  bool c = false;              ///< Eq. (11), before the duration rules
};

class GaitDetector {
 public:
  explicit GaitDetector(const GaitDetectorSettings& settings = {}) : settings_(settings) {}

  void reset();
  /// accel_w: world-frame specific force (m/s^2, gravity included); gyro_b (rad/s).
  /// Returns true when the foot is in stance.
  bool update(const Vec3& accel_w, const Vec3& gyro_b, real dt_s);

  bool stance() const { return stance_; }
  const GaitDiagnostics& diagnostics() const { return diag_; }
  const GaitDetectorSettings& settings() const { return settings_; }
  /// Rising edges of C1, C2 and C (the paper's Table 1 counts them).
  uint32_t c1_segments() const { return c1_segments_; }
  uint32_t c2_segments() const { return c2_segments_; }
  uint32_t c_segments() const { return c_segments_; }

 private:
  GaitDetectorSettings settings_;
  GaitDiagnostics diag_;
  bool primed_ = false;
  bool stance_ = true;
  real candidate_s_ = 0;  ///< s the raw decision has disagreed with stance_
  real alpha_dt_s_ = -1;  ///< s: the interval alpha_ was computed for
  real alpha_ = 0;        ///< low-pass coefficient of that interval (dt repeats: no exp)
  uint32_t c1_segments_ = 0, c2_segments_ = 0, c_segments_ = 0;
};

}  // namespace footnav::core
