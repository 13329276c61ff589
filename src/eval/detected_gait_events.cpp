#include "footnav/eval/detected_gait_events.hpp"

#include <memory>

namespace footnav::eval {

std::vector<core::GaitStride> detect_gait_strides(const std::vector<core::ImuSample>& samples,
                                                  const std::vector<core::Pose>& poses,
                                                  const core::GaitEventSettings& settings) {
  std::vector<core::GaitStride> out;
  auto detector = std::make_unique<core::GaitEventDetector>(settings);  // its ring is a few kB
  const size_t n = std::min(samples.size(), poses.size());
  for (size_t i = 0; i < n; ++i)
    if (detector->update(samples[i], poses[i])) out.push_back(detector->stride());
  return out;
}

GaitEventTimes event_times(const std::vector<core::GaitStride>& strides) {
  GaitEventTimes t;
  for (const core::GaitStride& s : strides) {
    if (s.turn_pivot) continue;  // no stride: its times are the stance flag's
    t.ic_s.push_back(s.t_ic_s);
    t.tc_s.push_back(s.t_tc_s);
  }
  return t;
}

}  // namespace footnav::eval
