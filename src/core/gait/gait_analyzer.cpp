#include "footnav/core/gait/gait_analyzer.hpp"

namespace footnav::core {

bool GaitAnalyzer::update(const ImuSample& sample, const Pose& pose) {
  if (!detector_.update(sample, pose)) return false;
  const GaitStride& s = detector_.stride();
  const bool same_bout = has_previous_ && s.t_tc_s - previous_.t_ic_s <= double(settings_.bout_pause_s);
  if (!same_bout) ++bout_;
  stride_.events = s;
  // A pivot's contacts are the stance flag's, not the swing's: no times from or to them.
  const bool timed = same_bout && !s.turn_pivot && !previous_.turn_pivot;
  stride_.parameters = stride_parameters(s, timed ? &previous_ : nullptr, bout_);
  previous_ = s;
  has_previous_ = true;
  return true;
}

}  // namespace footnav::core
