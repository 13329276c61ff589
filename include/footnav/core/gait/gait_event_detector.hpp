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
//   stance before, a turn, is left out of the axis), signed so that the heel-up pitch of push-off,
//   the integrated rate's first extreme (the toe-up pitch at heel strike comes after it), is
//   negative; of a swing with one extreme only (a step into standing lands flat), that one. No
//   mounting rotation is needed.
// - The swing's peak: the largest centred mean of the sagittal rate over kPeakWindowS (the
//   swing's rotation is slow, an impact's ringing is not); a swing whose peak is under
//   min_swing_rate_radps is none (a shuffle, the foot shifting while standing).
// - Terminal contact: the peak of the acceleration norm between the push-off's rate extreme (the
//   most negative sagittal rate before the swing's peak: the foot pitching about the toe) and the
//   end of that heel-up rotation (the rate's upward zero crossing). The toe's last push is the
//   largest specific force of that interval; the rate minimum alone comes tens of ms early on
//   the Xsens annotations, the zero crossing tens of ms late. Further on, the swing's own
//   deceleration can be larger than the push.
// - Initial contact: a downward zero crossing of the sagittal rate after the swing's peak,
//   linearly interpolated: the swing's rotation stops when the heel lands (the end of the
//   swing rotation as heel strike, cf. Salarian et al. 2004, IEEE TBME 51(8):1434; Mariani et al.
//   2010, J. Biomech. 43(15):2999). Of the crossings, the last before the impact (the largest
//   acceleration norm after the peak, the heel strike's transient: Whittle 1999, Gait Posture
//   10(3):264), else the first after it: in a turn or a step into standing the foot's rotation
//   slows to nothing before it lands and the rate wavers about zero, in straight walking the
//   first crossing is the one before the impact. The crossing precedes the impact peaks of the
//   foot slap, which ring through the sensor for several samples and scatter in time.
// - Mid-stance: the sample of the least angular rate of the stance before the swing (the foot
//   flat and still), the stride-start event of gaitmap's stride definition.
// - A flagged swing without a swing (shorter than min_swing_s or under min_swing_rate_radps)
//   that turned the foot by min_pivot_turn_rad about the stance's vertical is a turn's pivot: a
//   row with turn_pivot set, the flag's times as its events; without the turn, no row. So is a
//   spin on the ball of the foot: a swing that turned the foot by min_pivot_turn_rad, more than
//   the sagittal rotation's range (highest less lowest pitch from mid-stance), and whose heel is
//   still up (pitch under -kMinPitchRad, 3 deg) at the heel strike found. A step lands on its
//   heel, toe up (Perry 1992), a step turn's too; the spin turn's "ipsilateral pivot" turns the
//   foot in the transverse plane on its forefoot (Taylor, Dabnichki & Strike 2005, Hum. Mov.
//   Sci. 24(4):558; Hase & Stein 1999, J. Neurophysiol. 81(6):2914).
// Every event is causal: a stride is final ic_after_s after the flag's stance, a few tenths of a
// second after its initial contact. Without a crossing the flag's own stance time is used.
// The searches run while the stance waits for ic_after_s: from the sample the flag's stance
// starts (the swing's samples are all held then) each update() does at most kWorkPerSample
// steps of them, so the sample the stride becomes final at carries only what is left (the last
// samples' crossing search and the lateral excursion, which needs the final pose). With
// timestamps that increase the events are those of the whole search at the final sample; when
// the stance before the swing is longer than the held samples, the pitch is integrated from
// the oldest sample held at the flag's stance, not at the final sample (both in the still
// stance). Timestamps that repeat or go back in that wait: the whole search at the final sample.
//
// With the events, what the stride's parameters (stride_parameters.hpp) are made of: the
// tracker's poses at the mid-stance before and at the sample the stride became final (a stance
// sample after it), the sensor's highest point and farthest sideways point over the swing, and
// the foot's pitch at both contacts: the sagittal rate integrated from the mid-stance (the
// foot flat), so no mounting rotation is needed here either. The
// poses must be final ones (the pipeline's; the paper chain's swing poses are provisional).
#pragma once

#include <cstdint>

#include "footnav/core/math/vec3.hpp"
#include "footnav/core/tracker/sample.hpp"

#ifndef FOOTNAV_GAIT_HELD_SAMPLES
#define FOOTNAV_GAIT_HELD_SAMPLES 1024
#endif

namespace footnav::core {

struct GaitEventSettings {
  real ic_after_s = real(0.15);  ///< s, the heel-strike search ends this long after the stance flag
  /// s, a shorter stance between two swings is a flicker of the flag: one swing
  real min_stance_s = real(0.05);
  /// s, a shorter swing (toe off to heel strike) is a shuffle, no stride: a walking swing lasts
  /// some 0.35-0.45 s, a running one over 0.25 s (Novacheck, Gait Posture 7:77, 1998)
  real min_swing_s = real(0.15);
  /// rad/s, a swing whose sagittal rate peaks lower (its mean over kPeakWindowS) is none: 50 deg/s,
  /// the mid-swing peak threshold on the shank of Salarian et al. 2004 (IEEE TBME 51(8):1434), whose
  /// rate is below the foot's; a foot's walking swing peaks at several rad/s, lower in a turn or
  /// the last step, still over 1 rad/s
  real min_swing_rate_radps = real(0.87);
  /// rad, a flagged swing without a swing (min_swing_s, min_swing_rate_radps) that turns the foot
  /// more than this about the stance's vertical is a turn's pivot (GaitStride::turn_pivot), and
  /// so is a swing that turns it more than this and than it pitches, landing heel up (a spin):
  /// 20 deg, well above the sway of a standing foot; a U-turn's steps turn it by 45-90 deg each
  real min_pivot_turn_rad = real(0.35);
  /// The searches spread over the samples the stance waits for (kWorkPerSample a sample);
  /// false: all at the sample the stride becomes final (the same events, one costly sample)
  bool spread_search = true;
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
  uint64_t final_sample = 0;  ///< the sample at which the stride became final (in the stance after)
  Vec3 p_start_w;           ///< m, the foot at mid-stance before the swing
  Vec3 p_end_w;             ///< m, the foot at final_sample
  real heading_start_rad = 0;  ///< rad, the tracker's yaw at mid-stance before
  real heading_end_rad = 0;    ///< rad, the tracker's yaw at final_sample
  real max_lift_m = 0;      ///< m, the sensor's highest point of the swing above p_start_w
  real lateral_excursion_m = 0;  ///< m, the swing's farthest horizontal distance from the line p_start_w-p_end_w
  real pitch_tc_rad = 0;    ///< rad, the foot's rotation from flat at terminal contact (heel up: negative)
  real pitch_ic_rad = 0;    ///< rad, the same at initial contact (toe up: positive)
  /// The foot turned on the spot in a turn, without a swing or spinning on its forefoot: a row
  /// of the strides table that is no stride. Its events are the stance flag's (toe off: the
  /// flag's swing, heel strike: its stance), its pitches NaN.
  bool turn_pivot = false;
};

class GaitEventDetector {
 public:
  /// Samples held for the searches, 32 B each: the swing, the stance flag's delay and the heel's
  /// rise before it, some 1.2 s of walking. The host holds 1024 (2.5 s at 400 Hz); the device
  /// build 208 (6.5 kB, 1.25 s at the paper's 166.7 Hz), set by FOOTNAV_GAIT_HELD_SAMPLES. A longer swing is
  /// searched from its held part: its terminal contact comes late, its pitch from mid-swing.
  static constexpr uint32_t kCapacity = FOOTNAV_GAIT_HELD_SAMPLES;
  /// Steps of the searches done per sample while the stance waits (a step: one held sample
  /// visited, or one power iteration of the swing's axis).
  static constexpr uint32_t kWorkPerSample = 24;
  /// s, the swing's rate peak is that of its centred mean over this: a boxcar with its first null
  /// at 15 Hz, the band the foot's motion in walking stays within (Antonsson & Mann 1985,
  /// J. Biomech. 18(1):39), so that the ringing of an impact (a turn's pivot, a step into
  /// standing) is not taken for the swing's peak.
  static constexpr real kPeakWindowS = real(1.0 / 15.0);

  explicit GaitEventDetector(const GaitEventSettings& settings = {}) : settings_(settings) {}

  void reset();
  /// Feeds one sample and the tracker's final pose for it (its stance flag, position and
  /// attitude). Returns true when a stride became final at this sample (then stride() holds it).
  /// Non-finite samples only advance the index.
  bool update(const ImuSample& sample, const Pose& pose);

  const GaitStride& stride() const { return stride_; }
  uint32_t strides() const { return strides_; }
  const GaitEventSettings& settings() const { return settings_; }

 private:
  struct Held {
    double t_s = 0;
    uint32_t sample_low = 0;  ///< the sample index's low 32 bits (sample_of() restores it)
    real accel_norm = 0;
    Vec3 gyro_b;
    int16_t dx_mm = 0;        ///< horizontal position from the stride's start, clamped
    int16_t dy_mm = 0;
  };
  enum class Phase : uint8_t { kStance, kSwing, kLanding };

  /// The searches of one stride, in stages, on held samples named by id (the count of held
  /// samples before it, stored_ - 1 the newest).
  enum class Stage : uint8_t { kNone, kAxis, kSign, kPeak, kPush, kReversal, kToeOff, kHeelStrike, kDone };
  /// A centred window over held ids (the sum of the sagittal rate from `trail` to `lead` - 1).
  struct RateWindow {
    uint32_t trail = 0, lead = 0, n = 0;
    real sum = 0;
  };
  struct Search {
    Stage stage = Stage::kNone;
    bool measure = false;   ///< the axis is not zero: pitch and lateral excursion are measured
    bool regular = true;    ///< timestamps increased since the flag's stance
    uint32_t flat = 0, oldest = 0, last = 0;  ///< ids: mid-stance (or oldest held), swing start, flag's stance
    uint32_t at = 0;        ///< id the current stage is at
    int iteration = 0;      ///< power iterations done
    Vec3 axis;
    double angle = 0, low = 0, high = 0;  ///< the sign pass: rate about v integrated from flat
    uint32_t low_at = 0, high_at = 0;     ///< ... and the ids of its extremes (their order gives the sign)
    double angle_at_oldest = 0;           ///< ... up to `oldest` (the pitch pass resumes there)
    uint32_t peak = 0, push = 0, reversal = 0, tc = 0;
    RateWindow window;      ///< the peak pass: the rate's centred mean
    real peak_mean = 0;     ///< ... at the peak
    real push_rate = 0;
    real rate_at = 0;       ///< the heel-strike pass: the rate at `at`
    bool ic_found = false;
    uint32_t ic = 0;        ///< id of the heel-strike crossing (or `last`)
    bool crossed = false;   ///< a downward crossing seen after the peak ...
    uint32_t cross = 0;     ///< ... the latest, and the pitch there
    double pitch_cross = 0;
    real impact = -1;       ///< the largest acceleration norm after the peak so far
    uint32_t pitch_at = 0;  ///< the pitch pass: id integrated up to
    double pitch = 0;       ///< its angle there (signed axis)
    double pitch_tc = 0, pitch_ic = 0;
    bool tc_pitched = false;
    double pitch_at_last = 0;
  };

  const Held& held(uint32_t age) const;  ///< age 0: the newest
  const Held& held_id(uint32_t id) const { return held(stored_ - 1 - id); }
  bool is_held(uint32_t id) const { return stored_ - 1 - id < count_; }
  uint64_t sample_of(const Held& h) const;
  void find_events(const Pose& pose_now);
  void start_search();
  bool search_step();                    ///< one step; false when it waits for a newer sample or is done
  uint32_t search_needs() const;         ///< the oldest id the search still reads
  void finish_search(const Pose& pose_now);
  void lateral_excursion(uint32_t oldest_age, uint32_t last_age, const Pose& pose_now);
  void measure_swing(uint32_t flat, uint32_t oldest, uint32_t last, const Vec3& axis, uint32_t tc, uint32_t ic,
                     const Pose& pose_now);
  void start_stance_at(const ImuSample& s, uint64_t index, const Pose& pose);
  bool finish_stride(uint64_t index, const Pose& pose);  ///< true: a stride, in stride_
  Vec3 swing_axis(uint32_t flat, uint32_t last, real* pitch_range) const;  ///< pitch_range: of the sign pass
  /// The centred mean of the rate about `axis` over kPeakWindowS at id `at`, the ids up to `end`
  /// (`at` going forward, `w` started with trail = lead = the first id).
  real window_mean(uint32_t at, uint32_t end, const Vec3& axis, RateWindow& w) const;

  GaitEventSettings settings_;
  Held ring_[kCapacity];
  uint32_t head_ = 0;   ///< next slot to write
  uint32_t count_ = 0;  ///< slots filled
  uint32_t stored_ = 0; ///< samples stored in all (wraps; ids are differences of it)
  Search search_;
  uint64_t next_sample_ = 0;
  Phase phase_ = Phase::kStance;
  bool seen_stance_ = false;  ///< a stride needs a stance before its swing
  double t_swing_flag_s_ = 0;
  double t_stance_flag_s_ = 0;
  real quiet_rate_ = 0;       ///< least |gyro| of the current stance
  double t_quiet_s_ = 0;
  uint64_t quiet_sample_ = 0;
  Vec3 up_b_{0, 0, 1};        ///< the vertical in the body frame at mid-stance
  Vec3 p_quiet_w_;            ///< the pose at the quiet sample
  Quat q_quiet_b_to_w_;       ///< the attitude at the quiet sample
  real max_z_m_ = 0;          ///< highest position of the swing so far
  real swing_turn_rad_ = 0;   ///< rad, the swing's rotation about the stance's vertical so far
  double t_last_s_ = 0;       ///< s, the previous finite sample
  uint64_t swing_flag_sample_ = 0, stance_flag_sample_ = 0;
  real swing_m_[6] = {};      ///< sum of g g^T over the swing (xx, xy, xz, yy, yz, zz)
  real swing_peak_ = 0;       ///< rad/s, the pending swing's rate peak (its centred mean)
  real swing_pitch_range_ = 0;  ///< rad, its sagittal rotation from mid-stance: highest less lowest pitch
  GaitStride pending_;
  GaitStride stride_;
  uint32_t strides_ = 0;
};

}  // namespace footnav::core
