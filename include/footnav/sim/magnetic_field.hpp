// The magnetic field the sensor moves through: the Earth's field plus local disturbances.
#pragma once

#include <vector>

#include "footnav/core/math/conventions.hpp"
#include "footnav/core/math/vec3.hpp"

namespace footnav::sim {

/// The Earth's field, uniform over a walk. Defaults are Wuhan-like (about 50 uT, dip 45 deg).
struct EarthField {
  double total_uT = 50;                           ///< uT, field strength
  double inclination_rad = 45 * core::kDegToRad;  ///< rad, dip below the horizon (north hemisphere)
  /// The field in ENU: north is +y (magnetic north, no declination, see conventions.hpp).
  core::Vec3 field_w() const;
};

/// A region near iron (a stair rail, a radiator) that adds a field: full strength within
/// core_radius_m of center_w, fading smoothly (raised cosine) to zero at radius_m.
struct MagDisturbance {
  core::Vec3 center_w;           ///< m, ENU
  double core_radius_m = 0.5;    ///< m, full strength inside
  double radius_m = 1.5;         ///< m, no effect beyond
  core::Vec3 field_w{8, -5, 6};  ///< uT, ENU, added at full strength (5..20 uT is typical indoors)
};

/// Earth field plus all disturbances at p_w, in uT, ENU.
core::Vec3 magnetic_field_w(const EarthField& earth, const std::vector<MagDisturbance>& local,
                            const core::Vec3& p_w);

}  // namespace footnav::sim
