#include "footnav/eval/stance.hpp"

#include <cmath>

namespace footnav::eval {

std::vector<core::Vec3> stance_positions(const std::vector<core::Pose>& poses,
                                         const std::vector<core::StepEvent>& steps) {
  std::vector<core::Vec3> out;
  out.reserve(steps.size() + 1);
  out.push_back(poses.empty() ? core::Vec3{} : poses.front().p_w);
  for (const core::StepEvent& s : steps) out.push_back(s.p_end_w);
  return out;
}

std::vector<core::Vec3> stance_positions(const std::vector<core::Pose>& poses) {
  std::vector<core::Vec3> out;
  if (poses.empty()) return out;
  out.push_back(poses.front().p_w);
  uint32_t reached = poses.front().step;
  for (const core::Pose& p : poses) {
    // A counter that jumps by more than one (steps ended on the same sample) repeats the pose.
    while (reached < p.step) {
      out.push_back(p.p_w);
      ++reached;
    }
  }
  return out;
}

double path_length_2d(const std::vector<core::StepEvent>& steps) {
  double sum = 0;
  for (const core::StepEvent& s : steps) {
    sum += std::hypot(s.p_end_w.x - s.p_start_w.x, s.p_end_w.y - s.p_start_w.y);
  }
  return sum;
}

double path_length_2d(const std::vector<core::Vec3>& stances) {
  double sum = 0;
  for (std::size_t k = 1; k < stances.size(); ++k) {
    sum += std::hypot(stances[k].x - stances[k - 1].x, stances[k].y - stances[k - 1].y);
  }
  return sum;
}

}  // namespace footnav::eval
