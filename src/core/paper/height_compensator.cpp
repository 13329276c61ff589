#include "footnav/core/paper/height_compensator.hpp"

namespace footnav::core {

int HeightCompensator::classify(real vz_end_error, real vz_max, real vz_min) const {
  const auto& s = settings_;
  const real f = vz_end_error;
  if ((f < s.t1_mps && vz_max > s.t2_mps) || vz_max > s.t3_mps) return 1;
  if (f < s.t1_mps && vz_max < s.t4_mps) return -1;
  if (s.descent_rule && vz_min < -s.t3_mps) return -1;
  return 0;
}

real HeightCompensator::vertical_gain(int height_class, real b_level) const {
  if (height_class > 0) return settings_.b_up;
  if (height_class < 0) return settings_.b_down;
  return b_level;
}

}  // namespace footnav::core
