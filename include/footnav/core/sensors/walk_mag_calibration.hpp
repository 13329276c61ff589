// Magnetometer calibration for the heading, from the stances of an ordinary walk, without a
// dedicated rotation (beyond the paper, whose Eq. (1, 2) need one).
//
// In stance the foot stands flat, so levelling each reading by the filter's roll and pitch
// (paper Eq. 4, yaw left out) gives H_lev, the field in a level frame that turns with the foot.
// As the walk turns, the Earth's horizontal field turns on a circle in that frame, while hard
// and soft iron, fixed to the foot, stay put: the levelled readings lie on an ellipse. Its conic
//   a x^2 + b xy + c y^2 + d x + e y + f = 0,  a + c = 1   (x, y: H_lev's level components)
// (the trace normalisation holds wherever the ellipse lies: a hard iron as strong as the field
// puts the origin on it) is linear least squares in (a, b, d, e, f), accumulated online in fixed memory (5 x 5 normal
// equations), one row per stance (its mean reading: the stances weigh alike, however long).
// A stance off the current ellipse by more than outlier_gate (steady iron near the path: a
// radiator, a door) is left out once the fit stands on enough stances and headings. A weak prior towards a circle (a = c, b = 0, weighing as a few readings) keeps it
// determined while the walk has only gone along a rectangle's four sides (a = c = 1/2, b = 0). The fitted ellipse
// is mapped back onto a circle of its geometric-mean radius: centre p0, correction
// W = r (M / -F0)^(1/2), with M the conic's quadratic form and F0 its value at the centre. Quality: the headings walked
// (8 sectors of 45 deg), the readings, the RMS conic residual; used once all of them pass.
// The vertical component is left as levelled: the heading does not need it.
#pragma once

#include <cstdint>

#include "footnav/core/math/vec3.hpp"

namespace footnav::core {

struct WalkMagCalibrationSettings {
  uint32_t min_stances = 20;            ///< stances in the fit before it is used
  uint32_t min_sectors = 4;             ///< of 8 headings (45 deg each) stood in: a rectangle's four sides
  uint32_t min_sector_stances = 2;      ///< stances that make a heading sector covered
  real max_residual = real(0.05);       ///< RMS relative distance off the ellipse: beyond, the field was not one ellipse
  real outlier_gate = real(0.1);        ///< a stance this far off the ellipse (relative) is left out ...
  uint32_t gate_after_stances = 10;     ///< ... once the fit stands on this many stances and min_sectors headings
  real circle_prior_stances = real(2);  ///< stances the prior towards a circle weighs as, at least ...
  real circle_prior_fraction = real(0.02);  ///< ... or this fraction of the fit's stances
};

struct WalkMagQuality {
  uint32_t stances = 0;   ///< stances in the fit
  uint32_t outliers = 0;  ///< stances left out, off the ellipse
  uint32_t sectors = 0;   ///< of 8 headings covered
  real residual = 0;      ///< RMS relative distance of the fit's stances off the ellipse (NaN before a solution)
  bool ok = false;        ///< every figure above passes: the calibration may be used
};

/// The correction in the levelled frame: level = W (H_lev - centre) for x and y, z as it is.
struct LevelledMagCalibration {
  real centre_x = 0, centre_y = 0;      ///< in the readings' unit
  real w[2][2] = {{1, 0}, {0, 1}};      ///< dimensionless
  real radius = 0;                       ///< the horizontal field's strength after correction
  Vec3 apply(const Vec3& h_lev) const {
    const real x = h_lev.x - centre_x, y = h_lev.y - centre_y;
    return Vec3{w[0][0] * x + w[0][1] * y, w[1][0] * x + w[1][1] * y, h_lev.z};
  }
};

struct WalkMagSolution {
  bool solved = false;  ///< the conic is an ellipse
  LevelledMagCalibration calibration;
  WalkMagQuality quality;
};

class WalkMagCalibrator {
 public:
  explicit WalkMagCalibrator(const WalkMagCalibrationSettings& settings = {}) : settings_(settings) { reset(); }

  void reset();
  /// One quiet stance reading, levelled (H_lev), with the foot's heading as (cos, sin).
  /// Non-finite readings are ignored.
  void add(const Vec3& h_lev, real cos_yaw, real sin_yaw);
  /// The stance is over: its mean joins the fit (or is left out as an outlier), which is solved
  /// again (a 5 x 5 system). Returns the solution.
  const WalkMagSolution& end_stance();
  const WalkMagSolution& solution() const { return solution_; }
  /// This stance's readings so far: those add() took, until end_stance().
  uint32_t stance_readings() const { return stance_n_; }
  /// Their mean level part (x, y; z = 0), the row end_stance() fits; zero before the first.
  Vec3 stance_mean() const {
    return stance_n_ > 0 ? Vec3{sum_x_ / real(stance_n_), sum_y_ / real(stance_n_), 0} : Vec3{};
  }

 private:
  WalkMagSolution solve() const;

  WalkMagCalibrationSettings settings_;
  real scale_ = 0;  ///< 1 / |first stance's level part|: the conic in units of the field
  real ata_[5][5];
  real atb_[5];
  real btb_ = 0;
  uint32_t n_ = 0;
  uint32_t outliers_ = 0;
  uint32_t sector_stances_[8];
  // This stance.
  real sum_x_ = 0, sum_y_ = 0, sum_cos_ = 0, sum_sin_ = 0;
  uint32_t stance_n_ = 0;
  WalkMagSolution solution_;
};

}  // namespace footnav::core
