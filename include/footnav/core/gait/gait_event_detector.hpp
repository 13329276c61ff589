// Gait events per stride, streaming: terminal contact (toe off), initial contact (heel strike)
// and mid-stance, refined from the raw signals around the tracker's stance/swing transitions.
//
// The tracker's stance flag is smoothed by its detector's window and hysteresis: it says which
// swing a sample belongs to, not when the foot left or reached the ground (on the Xsens walks of
// the manifest the ESKF's swing starts ~0.16 s before the annotated toe off, with the heel's
// rise, and its stance ~0.2 s after the heel strike). Each event is taken from the signals of the
// flagged swing, held in a fixed ring buffer, once the stance has lasted ic_after_s:
// - The sagittal rate: the gyro projected on the principal axis of the swing's angular rate
//   (a foot swings about one axis, horizontal: the rate's component along the vertical of the
//   stance before, a turn, is left out of the axis), signed so that the heel-up pitch of push-off, the largest
//   excursion of the integrated rate in a walking swing, is negative. No mounting rotation is
//   needed.
// - Terminal contact: the peak of the acceleration norm between the push-off's rate extreme (the
//   most negative sagittal rate before the swing's peak: the foot pitching about the toe) and the
//   swing's rate peak. The toe's last push is the largest specific force of that interval; the
//   rate minimum alone comes tens of ms early on the Xsens annotations, the rate's zero crossing
//   tens of ms late.
// - Initial contact: the first downward zero crossing of the sagittal rate after the swing's
//   peak, linearly interpolated: the swing's rotation stops when the heel lands (the end of the
//   swing rotation as heel strike, cf. Salarian et al. 2004, IEEE TBME 51(8):1434; Mariani et al.
//   2010, J. Biomech. 43(15):2999). It precedes the impact peaks of the foot slap, which ring
//   through the sensor for several samples and scatter in time.
// - Mid-stance: the sample of the least angular rate of the stance before the swing (the foot
//   flat and still), the stride-start event of gaitmap's stride definition.
// Every event is causal: a stride is final ic_after_s after the flag's stance, a few tenths of a
// second after its initial contact. Without a crossing the flag's own stance time is used.
#pragma once

#include <cstdint>

#include "footnav/core/math/vec3.hpp"
#include "footnav/core/tracker/sample.hpp"

namespace footnav::core {

struct GaitEventSettings {
  real ic_after_s = real(0.15);  ///< s, the heel-strike search ends this long after the stance flag
};

/// One stride's events; sample indices count the calls of update() from 0.
struct GaitStride {
  uint32_t index = 0;       ///< 1-based stride number
  double t_ms_s = 0;        ///< s, mid-stance of the stance before the swing
  double t_tc_s = 0;        ///< s, terminal contact (toe off)
  double t_ic_s = 0;        ///< s, initial contact (heel strike)
  uint64_t ms_sample = 0;
  uint64_t tc_sample = 0;
  uint64_t ic_sample = 0;   ///< the sample at or just after t_ic_s
};

class GaitEventDetector {
 public:
  /// Samples held for the searches: 1.25 s at 204.8 Hz, a swing and the stance flag's delay
  /// (about 10 kB with double time stamps). A longer swing is searched from its held part.
  static constexpr uint32_t kCapacity = 256;

  explicit GaitEventDetector(const GaitEventSettings& settings = {}) : settings_(settings) {}

  void reset();
  /// Feeds one sample and the tracker's stance flag for it. Returns true when a stride became
  /// final at this sample (then stride() holds it). Non-finite samples only advance the index.
  bool update(const ImuSample& sample, bool stance);

  const GaitStride& stride() const { return stride_; }
  uint32_t strides() const { return strides_; }
  const GaitEventSettings& settings() const { return settings_; }

 private:
  struct Held {
    double t_s = 0;
    uint64_t sample = 0;
    real accel_norm = 0;
    Vec3 gyro_b;
  };
  enum class Phase : uint8_t { kStance, kSwing, kLanding };

  const Held& held(uint32_t age) const;  ///< age 0: the newest
  void find_events();
  Vec3 swing_axis(uint32_t oldest, uint32_t last) const;

  GaitEventSettings settings_;
  Held ring_[kCapacity];
  uint32_t head_ = 0;   ///< next slot to write
  uint32_t count_ = 0;  ///< slots filled
  uint64_t next_sample_ = 0;
  Phase phase_ = Phase::kStance;
  bool seen_stance_ = false;  ///< a stride needs a stance before its swing
  double t_swing_flag_s_ = 0;
  double t_stance_flag_s_ = 0;
  real quiet_rate_ = 0;       ///< least |gyro| of the current stance
  double t_quiet_s_ = 0;
  uint64_t quiet_sample_ = 0;
  Vec3 up_b_{0, 0, 1};        ///< the vertical in the body frame at mid-stance
  real swing_m_[6] = {};      ///< sum of g g^T over the swing (xx, xy, xz, yy, yz, zz)
  GaitStride pending_;
  GaitStride stride_;
  uint32_t strides_ = 0;
};

}  // namespace footnav::core
