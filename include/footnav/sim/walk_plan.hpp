// A walk as a list of segments: stand, straight strides, turns, stairs. The plan is turned
// into footprints of the instrumented foot and then into the pose at every sample.
#pragma once

#include <cstdint>
#include <vector>

#include "footnav/sim/gait.hpp"
#include "footnav/sim/magnetic_field.hpp"

namespace footnav::sim {

enum class SegmentKind { stand, straight, turn, stairs };

struct Segment {
  SegmentKind kind = SegmentKind::stand;
  double duration_s = 0;     ///< s, stand only
  uint32_t strides = 0;      ///< strides of the instrumented foot (straight, turn, stairs)
  double length_m = 0;       ///< m, straight: whole segment (0: strides x gait stride);
                             ///< turn: advance per stride
  double angle_rad = 0;      ///< rad, turn only: total heading change, + left (counter-clockwise)
  int stairs_direction = 0;  ///< stairs only: +1 up, -1 down
};

struct WalkPlan {
  GaitSettings gait;
  FootGeometry foot;
  StairSettings stairs;
  double initial_heading_rad = 0;  ///< rad, yaw of the foot's x axis from east, counter-clockwise
  /// Adjust the straight strides so that the sensor ends exactly where it started.
  bool return_to_start = false;
  std::vector<Segment> segments;
  /// Local disturbances of the magnetic field along this walk (the sensor model may add more).
  std::vector<MagDisturbance> mag_disturbances;

  WalkPlan& stand(double duration_s) {
    segments.push_back({SegmentKind::stand, duration_s, 0, 0, 0, 0});
    return *this;
  }
  /// strides level strides covering length_m in total (0: the gait's stride length each).
  WalkPlan& straight(uint32_t strides, double length_m = 0) {
    segments.push_back({SegmentKind::straight, 0, strides, length_m, 0, 0});
    return *this;
  }
  /// A heading change of angle_rad spread over strides strides advancing advance_m each.
  WalkPlan& turn(double angle_rad, uint32_t strides, double advance_m = 0.3) {
    segments.push_back({SegmentKind::turn, 0, strides, advance_m, angle_rad, 0});
    return *this;
  }
  /// strides strides of stairs, two risers and two goings each; direction +1 up, -1 down.
  WalkPlan& stairs_flight(uint32_t strides, int direction) {
    segments.push_back({SegmentKind::stairs, 0, strides, 0, 0, direction});
    return *this;
  }

  uint32_t stride_count() const {
    uint32_t n = 0;
    for (const Segment& s : segments) n += s.strides;
    return n;
  }
};

}  // namespace footnav::sim
