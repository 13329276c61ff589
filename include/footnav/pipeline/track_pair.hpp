// Two feet of one walker, tracked together: each foot's recording through its own tracker, the
// samples of both taken in the order of one clock, and after every sample the separation
// constraint (core/pair/separation_constraint.hpp) on the two filters where it binds. The
// right foot's results come out in the pair's world (core/pair/pair_frame.hpp), so both tracks,
// the body's and every step between the feet are in one frame. docs/two_feet.md.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "footnav/core/pair/pair_frame.hpp"
#include "footnav/core/pair/separation_constraint.hpp"
#include "footnav/pipeline/clock_alignment.hpp"
#include "footnav/pipeline/track.hpp"

namespace footnav::pipeline {

struct PairOptions {
  TrackOptions track;                  ///< each foot's method and settings (gait is always analysed)
  double left_gyro_range_rad_s = 0;    ///< rad/s, the range each foot's input states (take_stated_gyro_range)
  double right_gyro_range_rad_s = 0;
  bool fuse = true;                    ///< false: each foot alone, only put in the pair's world
  core::PairFrameSettings frame;
  core::SeparationSettings separation;
  /// The right recording's clock on the left's: the two share one (plus the alignment's fixed
  /// offset and drift below), or it is found from the gait (clock_alignment.hpp).
  bool estimate_clock = false;
  ClockAlignmentSettings clock_settings;
  ClockAlignment clock;                ///< used as given unless estimate_clock
};

/// The recordings' clock: one file with both feet shares one; two devices need aligning.
bool same_recording(const std::string& left_path, const std::string& right_path);

inline constexpr double kNoFigure = std::numeric_limits<double>::quiet_NaN();

/// One step of the walker: a foot's initial contact, measured against the other foot standing.
/// The walking direction is the mean of this stride's and the other foot's last one when the
/// walker goes straight (the two and this foot's stride before agree), else this stride's own.
struct PairStep {
  core::Foot foot = core::Foot::kLeft;  ///< the foot that landed
  uint32_t stride = 0;                  ///< that foot's stride number
  double t_ic_s = 0;                    ///< s, its initial contact (the left's clock)
  bool straight = false;                ///< this stride, its foot's one before and the other foot's last within 30 deg
  double step_length_m = kNoFigure;     ///< m, from the other foot to this one along the walking direction
  double stride_width_m = kNoFigure;    ///< m, the same across it: > 0 with each foot on its side, < 0 crossed
  double double_support_s = kNoFigure;  ///< s, from this contact to the other foot's toe off
};

struct PairResult {
  TrackResult left, right;              ///< both in the pair's world, the right on the left's clock
  std::vector<core::Pose> body;         ///< mid-foot, one per left sample (at the left's times)
  std::vector<double> separation_m;     ///< |p_left - p_right| at each left sample, m
  std::vector<PairStep> steps;          ///< every step of either foot, in time order
  bool frame_ready = false;             ///< the pair's world was found (else the right keeps its own)
  double frame_ready_t_s = kNoFigure;   ///< s, when
  double yaw_right_to_left_rad = 0;
  core::SeparationDiagnostics separation;
  ClockAlignment clock;                 ///< the right clock on the left's, as used
  bool clock_estimated = false;         ///< found from the gait (else given)
  std::string error;                    ///< empty on success
};

PairResult track_pair(const std::vector<core::ImuSample>& left, const std::vector<core::ImuSample>& right,
                      const PairOptions& options);

/// The steps between the feet from both feet's strides and final poses (in one world, one clock);
/// a turn pivot (GaitStride::turn_pivot) is no step, nor a neighbour's walking direction or toe off.
std::vector<PairStep> pair_steps(const TrackResult& left, const TrackResult& right);

}  // namespace footnav::pipeline
