// The compass as a heading measurement of the ESKF, where the field can be trusted (beyond the
// paper, whose Eq. (7, 8) fuse the compass in the AHRS with fixed limits).
//
// Indoors the field is bent by steel, rails and electronics, but where it is bent it is rarely
// steady: a foot standing still in a disturbed area sees its strength and dip change as it
// rolls, and they differ from the building's. So each stance is judged whole (Afzal, Renaudin
// & Lachapelle 2011, the quasi-static field):
//   - steady: the strength and the dip of the world-frame field vary less than a bound over
//     the stance's quiet samples (the dip as a direction in the vertical plane: its mean is
//     atan2 of the summed sin and cos, its SD sqrt(-2 ln R), R their mean resultant length;
//     the arithmetic mean and SD of the dips to third and fourth order in the spread, with one
//     atan2 per stance instead of one per sample);
//   - undisturbed: its mean strength and dip are those of the reference learned on the walk.
// The reference is the mean of the first few steady stances. Its strength and
// dip follow every steady stance slowly (another floor), its heading never does: the heading
// is what is measured. The update: z = psi_ref, h(x) = the horizontal angle of the mean field,
// with the Jacobian of that angle for a world-frame attitude error (docs/eskf.md, "Compass").
#pragma once

#include <cstdint>

#include "footnav/core/math/vec3.hpp"

namespace footnav::core {

struct MagHeadingSettings {
  real heading_std_rad = real(0.05);          ///< rad: one stance's compass heading
  real min_stance_s = real(0.1);              ///< s of quiet stance samples for a verdict
  real max_strength_spread = real(0.02);      ///< SD of the strength over the stance, over its mean
  real max_dip_spread_rad = real(0.02);       ///< rad: SD of the dip over the stance
  real strength_tolerance = real(0.05);       ///< |strength - reference| over the reference
  real dip_tolerance_rad = real(0.05);        ///< rad: |dip - reference dip|
  uint32_t reference_stances = 5;             ///< the first steady stances, averaged, make the reference
  real reference_follow = real(0.05);         ///< weight of each steady stance on the reference's strength and dip
  real gate_sigma = real(3);                  ///< innovation beyond this many SD: refused
};

enum class MagStance : uint8_t {
  kNone,       ///< too few samples
  kUnsteady,   ///< the field changed over the stance
  kDisturbed,  ///< steady, but not the reference's strength or dip
  kLearning,   ///< steady, taken into the reference
  kHeading,    ///< a heading measurement
};

struct MagHeadingMeasurement {
  MagStance verdict = MagStance::kNone;
  Vec3 field_w;              ///< the stance's mean field, world frame (for the Jacobian)
  real heading_rad = 0;      ///< its horizontal angle, atan2(y, x)
  real reference_rad = 0;    ///< psi_ref
};

struct MagHeadingDiagnostics {
  bool reference_set = false;
  real reference_strength = 0;   ///< in the readings' unit
  real reference_dip_rad = 0;
  real reference_heading_rad = 0;
  uint32_t unsteady = 0, disturbed = 0, learning = 0, headings = 0;
};

class MagHeadingAid {
 public:
  explicit MagHeadingAid(const MagHeadingSettings& settings = {}) : settings_(settings) { reset(); }

  void reset();
  void begin_stance();
  /// One quiet stance sample: the calibrated field rotated to the world frame.
  void add(const Vec3& field_w, real dt_s);
  /// The stance's verdict, and its measurement when it is one.
  MagHeadingMeasurement end_stance();
  /// The calibration changed: the reference heading turns with it by delta_rad.
  void shift_reference(real delta_rad);
  const MagHeadingDiagnostics& diagnostics() const { return diag_; }
  const MagHeadingSettings& settings() const { return settings_; }

 private:
  MagHeadingSettings settings_;
  MagHeadingDiagnostics diag_;
  // This stance.
  Vec3 sum_w_;
  real sum_strength_ = 0, sum_strength_sq_ = 0, stance_s_ = 0;
  real sum_dip_cos_ = 0, sum_dip_sin_ = 0;  ///< cos and sin of each sample's dip: |f_h| / |f|, -f_z / |f|
  uint32_t n_ = 0;
  // The reference being learned.
  uint32_t candidate_count_ = 0;
  real candidate_strength_ = 0, candidate_dip_ = 0, candidate_heading_ = 0;
};

}  // namespace footnav::core
