// The magnetometer calibration motion (paper Sec. 3.1, Eq. 1, 2 need each axis' min and max):
// the sensor held at one point and turned through many orientations, between two stands.
// Yaw makes three full turns while pitch swings +-75 deg (1.5 cycles) and roll through
// +-180 deg (2.5 cycles), so every body axis comes within 1% of +-B (checked on a grid of
// frequency choices); one minimum-jerk time warp starts and
// stops the motion smoothly.
#include "motion.hpp"

namespace footnav::sim::detail {
namespace {

class TumbleMotion final : public Motion {
 public:
  TumbleMotion(double stand_s, double turn_s) : stand_(stand_s), turn_(turn_s) {}

  double duration_s() const override { return 2 * stand_ + turn_; }

  MotionState at(double t_s) const override {
    const Jet w = smooth_step(Jet::variable(t_s), stand_, stand_ + turn_);
    const double two_pi = 2 * core::kPi;
    const Jet yaw = Jet{3 * two_pi} * w;
    const Jet pitch = Jet{75 * core::kDegToRad} * sin(Jet{1.5 * two_pi} * w);
    const Jet roll = Jet{core::kPi} * sin(Jet{2.5 * two_pi} * w);
    MotionState m;
    m.p_w = {Jet{0}, Jet{0}, Jet{0}};
    m.q_b_to_w = axis_angle(0, 0, 1, yaw) * axis_angle(0, 1, 0, pitch) * axis_angle(1, 0, 0, roll);
    m.stance = !(t_s > stand_ && t_s < stand_ + turn_);
    return m;
  }

 private:
  double stand_, turn_;
};

}  // namespace

std::unique_ptr<Motion> make_tumble(double stand_s, double turn_s) {
  return std::make_unique<TumbleMotion>(stand_s, turn_s);
}

}  // namespace footnav::sim::detail
