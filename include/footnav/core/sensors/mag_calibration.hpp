// Magnetometer hard-iron offset and per-axis scale, paper Eq. (1) and (2).
//
// The sensor is turned through many orientations; each axis' minimum and maximum give
//   Eq. (1)  offset_j = -(max_j + min_j) / 2            (added to the raw reading)
//   Eq. (2)  scale_j  = r / ((max_j - min_j) / 2)         (resolved typo, see below)
// As printed, Eq. (2) divides the range by itself and is always 1. The paper says the
// corrected points should lie on a sphere, so each axis' half range is mapped onto one common
// radius r: the mean of the three half ranges. Keeping r in uT (rather than 1) keeps the
// calibrated field in physical units, which the field-strength disturbance checks need.
#pragma once

#include <cstdint>

#include "footnav/core/sensors/ellipsoid_fit.hpp"
#include "footnav/core/math/vec3.hpp"

namespace footnav::core {

/// mag_calibrated = soft_iron * ((mag_raw + offset_uT) * scale), the product per component.
/// The paper's model (Eq. 1, 2) leaves soft_iron at identity; the ellipsoid fit fills it.
struct MagCalibration {
  Vec3 offset_uT{0, 0, 0};  ///< uT, Eq. (1)
  Vec3 scale{1, 1, 1};      ///< dimensionless, Eq. (2) resolved
  Mat3 soft_iron = Mat3::identity();  ///< dimensionless, full correction (ellipsoid fit)

  Vec3 apply(const Vec3& mag_raw_uT) const {
    const Vec3 c = mag_raw_uT + offset_uT;
    return soft_iron * Vec3{c.x * scale.x, c.y * scale.y, c.z * scale.z};
  }
};

enum class MagCalibrationModel {
  kMinMax,     ///< paper Eq. (1, 2): per-axis offset and scale
  kEllipsoid,  ///< least-squares ellipsoid: offset and full soft-iron matrix (beyond the paper)
};

struct MagCalibratorSettings {
  real min_half_range_uT = 10;  ///< uT: an axis must swing this far either side to be trusted
};

/// Accumulates per-axis extremes from a calibration motion (allocation-free, streaming).
class MagCalibrator {
 public:
  explicit MagCalibrator(const MagCalibratorSettings& settings = {}) : settings_(settings) {}

  void reset();
  /// Non-finite readings are ignored.
  void update(const Vec3& mag_raw_uT);

  uint32_t samples() const { return samples_; }
  Vec3 minimum_uT() const { return min_; }
  Vec3 maximum_uT() const { return max_; }
  /// True when every axis has swung at least min_half_range_uT either side of its centre.
  bool ready() const;
  /// Eq. (1) and (2), or the ellipsoid fit; an identity calibration until ready() (or when
  /// the readings do not describe an ellipsoid).
  MagCalibration calibration(MagCalibrationModel model = MagCalibrationModel::kMinMax) const;

 private:
  MagCalibratorSettings settings_;
  Vec3 min_{0, 0, 0}, max_{0, 0, 0};
  uint32_t samples_ = 0;
  EllipsoidFit fit_;
};

}  // namespace footnav::core
