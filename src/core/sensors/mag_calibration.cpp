#include "footnav/core/sensors/mag_calibration.hpp"

namespace footnav::core {

void MagCalibrator::reset() {
  min_ = max_ = Vec3{};
  samples_ = 0;
  fit_.reset();
}

void MagCalibrator::update(const Vec3& m) {
  if (!m.is_finite()) return;
  if (samples_ == 0) {
    min_ = max_ = m;
  } else {
    for (int j = 0; j < 3; ++j) {
      if (m[j] < min_[j]) min_[j] = m[j];
      if (m[j] > max_[j]) max_[j] = m[j];
    }
  }
  ++samples_;
  fit_.update(m);
}

bool MagCalibrator::ready() const {
  if (samples_ < 2) return false;
  for (int j = 0; j < 3; ++j)
    if ((max_[j] - min_[j]) / 2 < settings_.min_half_range_uT) return false;
  return true;
}

MagCalibration MagCalibrator::calibration(MagCalibrationModel model) const {
  MagCalibration cal;
  if (!ready()) return cal;
  if (model == MagCalibrationModel::kEllipsoid) {
    const EllipsoidFitResult fit = fit_.solve();
    if (!fit.ok) return cal;
    cal.offset_uT = -fit.centre_uT;
    cal.soft_iron = fit.correction;
    return cal;
  }
  Vec3 half_range;
  for (int j = 0; j < 3; ++j) {
    cal.offset_uT[j] = -(max_[j] + min_[j]) / 2;  // Eq. (1)
    half_range[j] = (max_[j] - min_[j]) / 2;
  }
  const real radius = (half_range.x + half_range.y + half_range.z) / 3;
  for (int j = 0; j < 3; ++j) cal.scale[j] = radius / half_range[j];  // Eq. (2), resolved
  return cal;
}

}  // namespace footnav::core
