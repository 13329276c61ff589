#include "footnav/sim/magnetic_field.hpp"

#include <cmath>

namespace footnav::sim {

core::Vec3 EarthField::field_w() const {
  // Dip below the horizon: the vertical component points down (-z) in the north hemisphere.
  return {0, core::real(total_uT * std::cos(inclination_rad)),
          core::real(-total_uT * std::sin(inclination_rad))};
}

core::Vec3 magnetic_field_w(const EarthField& earth, const std::vector<MagDisturbance>& local,
                            const core::Vec3& p_w) {
  core::Vec3 m = earth.field_w();
  for (const MagDisturbance& d : local) {
    const double r = (p_w - d.center_w).norm();
    if (r >= d.radius_m) continue;
    double weight = 1;
    if (r > d.core_radius_m && d.radius_m > d.core_radius_m) {
      const double u = (r - d.core_radius_m) / (d.radius_m - d.core_radius_m);
      weight = 0.5 * (1 + std::cos(core::kPi * u));  // raised cosine: no step in the field
    }
    m += d.field_w * core::real(weight);
  }
  return m;
}

}  // namespace footnav::sim
