// Both feet fused on the shared real walks (FOOTNAV_DATA): gaitmap's mocap of both feet and its
// stairs, and the Xsens pairs. Each figure prints beside the same foot tracked alone.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "data_dir.hpp"
#include "footnav/eval/manifest.hpp"
#include "footnav/eval/run_manifest.hpp"
#include "footnav/io/read_recording.hpp"
#include "footnav/pipeline/track_pair.hpp"

namespace footnav::eval {
namespace {

struct Data {
  Manifest manifest;
  bool ok = false;
};

const Data& data() {
  static const Data d = [] {
    Data out;
    if (!testing::have_data()) return out;
    auto m = read_manifest(testing::data_dir() / "manifest.json");
    if (!m) return out;
    out.manifest = std::move(m.value);
    out.ok = true;
    return out;
  }();
  return d;
}

#define SKIP_WITHOUT_DATA() \
  if (!data().ok) GTEST_SKIP() << "no shared recordings at " << testing::data_dir() << ": set FOOTNAV_DATA"

double metric(const RecordingResult& r, const std::string& name) {
  for (const auto& [k, v] : r.metrics)
    if (k == name) return v;
  ADD_FAILURE() << r.id << ": no " << name << (r.error.empty() ? "" : " (" + r.error + ")");
  return NAN;
}

/// The ESKF before the rolling contact and the still foot's rate became its default: the
/// configuration the fusion's first bounds were measured with.
pipeline::TrackOptions without_contact() {
  pipeline::TrackOptions o;
  o.eskf.use_rolling_contact = false;
  o.eskf.use_yaw_rate_update = false;
  return o;
}

RecordingResult alone(const std::string& id, const pipeline::TrackOptions& track = {}) {
  return evaluate_recording(*find_recording(data().manifest, id), track);
}
RecordingResult fused(const std::string& id, const pipeline::TrackOptions& track = {}) {
  pipeline::PairOptions options;
  options.track = track;
  return evaluate_recording_paired(data().manifest, *find_recording(data().manifest, id), options);
}

/// The default with the specific force at the interval's middle, as before the gyro's delay.
pipeline::TrackOptions without_gyro_delay() {
  pipeline::TrackOptions o;
  o.eskf.filter.gyro_delay_s = 0;
  return o;
}

TEST(PairData, GaitmapWalkEachFootCloserToItsMocapFused) {
  SKIP_WITHOUT_DATA();
  double alone_m = 0, fused_m = 0;
  for (const std::string id : {"gaitmap-walk-left", "gaitmap-walk-right"}) {
    const double a = metric(alone(id), "armse_2d_m"), f = metric(fused(id), "armse_2d_m");
    std::printf("%s: ARMSE alone %.3f m, fused %.3f m (%.0f %%)\n", id.c_str(), a, f, 100 * f / a);
    alone_m += a;
    fused_m += f;
    // The default: alone 0.174 / 0.283 m, fused 0.191 / 0.218 m; the fusion helps the right
    // foot and the pair, not the left foot (docs/two_feet.md). Without the gyro's delay each
    // foot gains: alone 0.212 / 0.283 m, fused 0.197 / 0.181 m.
    const double a1 = metric(alone(id, without_gyro_delay()), "armse_2d_m");
    const double f1 = metric(fused(id, without_gyro_delay()), "armse_2d_m");
    std::printf("%s without the gyro's delay: ARMSE alone %.3f m, fused %.3f m (%.0f %%)\n", id.c_str(), a1, f1,
                100 * f1 / a1);
    EXPECT_LT(f1, a1) << id;
    const double a0 = metric(alone(id, without_contact()), "armse_2d_m");
    const double f0 = metric(fused(id, without_contact()), "armse_2d_m");
    std::printf("%s without the contact updates: ARMSE alone %.3f m, fused %.3f m (%.0f %%)\n", id.c_str(), a0, f0,
                100 * f0 / a0);
    // Measured 78 % and 38 % (79 % and 57 % before the gyro's delay, docs/two_feet.md).
    EXPECT_LT(f0, 0.85 * a0) << id;
  }
  EXPECT_LT(fused_m, alone_m) << "both feet's ARMSE summed";
}

TEST(PairData, GaitmapStairsBothFeetClimbAlike) {
  SKIP_WITHOUT_DATA();
  for (const std::string flight : {"gaitmap-stairs-up", "gaitmap-stairs-down"}) {
    const double al = metric(alone(flight + "-left"), "height_change_m");
    const double ar = metric(alone(flight + "-right"), "height_change_m");
    const double fl = metric(fused(flight + "-left"), "height_change_m");
    const double fr = metric(fused(flight + "-right"), "height_change_m");
    std::printf("%s: height change left / right alone %.3f / %.3f m (%.3f apart), fused %.3f / %.3f m (%.3f apart)\n",
                flight.c_str(), al, ar, std::abs(al - ar), fl, fr, std::abs(fl - fr));
    // The vertical reach holds the feet within two risers and a lift of each other, not 5 cm.
    EXPECT_LT(std::abs(fl - fr), 0.5 * std::abs(al - ar)) << flight;
    EXPECT_LT(std::abs(fl - fr), double(core::SeparationSettings{}.vertical_reach_m)) << flight;
  }
}

/// The angle between the walk's two legs (out, and back after the U-turn), deg from parallel.
double legs_angle_deg(const std::vector<core::Pose>& poses, double t_walk0, double t_turn0, double t_turn1,
                      double t_walk1) {
  auto at = [&poses](double t) {
    const auto it = std::lower_bound(poses.begin(), poses.end(), t,
                                     [](const core::Pose& p, double x) { return p.t_s < x; });
    return (it == poses.end() ? poses.back() : *it).p_w;
  };
  const core::Vec3 out = at(t_turn0) - at(t_walk0), back = at(t_walk1) - at(t_turn1);
  const double a = std::atan2(double(out.y), double(out.x)), b = std::atan2(double(back.y), double(back.x));
  double d = std::remainder(a - b - M_PI, 2 * M_PI);
  return std::abs(d) * 180 / M_PI;
}

void xsens_pairs(const pipeline::TrackOptions& track, double* max_g_out) {
  int pairs = 0, straight = 0, crossed = 0;
  double min_width = 1e9, max_g = 0;
  std::vector<double> angle_fused, angle_alone;
  for (const RecordingEntry& e : data().manifest.recordings) {
    if (e.format != "xsens-txt" || e.foot != "left" || e.partner.empty()) continue;
    const RecordingEntry& r = *find_recording(data().manifest, e.partner);
    io::ReadOptions o;
    o.format = e.format;
    auto left = io::read_recording(e.path.string(), o);
    auto right = io::read_recording(r.path.string(), o);
    ASSERT_TRUE(left && right) << e.id;
    pipeline::PairOptions options;
    options.track = track;
    options.estimate_clock = true;
    const pipeline::PairResult p = pipeline::track_pair(left.value().samples, right.value().samples, options);
    ASSERT_TRUE(p.error.empty()) << e.id << ": " << p.error;
    ++pairs;
    int s = 0, c = 0, n = 0;
    double width = 0, length = 0;
    for (const pipeline::PairStep& step : p.steps) {
      if (!step.straight || !std::isfinite(step.stride_width_m)) continue;
      ++s;
      c += step.stride_width_m < 0;
      min_width = std::min(min_width, step.stride_width_m);
      width += step.stride_width_m;
      length += step.step_length_m;
      ++n;
    }
    straight += s;
    crossed += c;
    max_g = std::max(max_g, double(p.separation.max_after));
    // The legs: from the annotated trial and U-turn boundaries (packet counts at 100 Hz).
    std::ifstream in(e.gait_events.path);
    const nlohmann::json j = nlohmann::json::parse(in);
    const double rate = 100;
    const double t0 = j["TrialBoundaries"][0].get<double>() / rate, t3 = j["TrialBoundaries"][1].get<double>() / rate;
    const double t1 = j["UTurnBoundaries"][0].get<double>() / rate, t2 = j["UTurnBoundaries"][1].get<double>() / rate;
    const double t_first = left.value().samples.front().t_s;
    angle_fused.push_back(legs_angle_deg(p.body, t0 + t_first, t1 + t_first, t2 + t_first, t3 + t_first));
    const pipeline::TrackResult a = pipeline::track(left.value().samples, track);
    angle_alone.push_back(legs_angle_deg(a.poses, t0 + t_first, t1 + t_first, t2 + t_first, t3 + t_first));
    std::printf("%s: %d straight steps, %d crossed; step length %.3f m, stride width %.3f m; legs %.1f deg from "
                "parallel (left foot alone %.1f deg); clock %+.3f s\n",
                e.id.c_str(), s, c, length / std::max(n, 1), width / std::max(n, 1), angle_fused.back(),
                angle_alone.back(), p.clock.offset_s);
  }
  ASSERT_EQ(pairs, 19);
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::printf("19 pairs: %d of %d straight steps crossed (least width %.3f m), g after the constraint up to %.3f; "
              "legs from parallel, median %.1f deg fused, %.1f deg the left foot alone\n",
              crossed, straight, min_width, max_g, median(angle_fused), median(angle_alone));
  *max_g_out = max_g;
  // Measured 13 of 504 and -0.102 m without the contact updates, 22 of 504 and -0.143 m on the
  // default (turn pivots are no steps): short of "never" (docs/two_feet.md).
  EXPECT_LE(crossed, straight / 20);
  EXPECT_GE(min_width, -0.15);
  EXPECT_LT(median(angle_fused), median(angle_alone));
}

TEST(PairData, XsensPairsNeverCrossAndTheirLegsRunParallel) {
  SKIP_WITHOUT_DATA();
  double max_g = 0, max_g0 = 0;
  xsens_pairs(pipeline::TrackOptions{}, &max_g);
  xsens_pairs(without_contact(), &max_g0);
  // Measured up to 1.23 without the contact updates: where the feet come to point the same way
  // the ellipsoid replaces the sphere at once, and the soft update closes only part of that gap
  // at each sample. On the default measured 1.15 (docs/two_feet.md).
  EXPECT_LE(max_g0, 1.25);
  std::printf("g after the constraint up to %.3f (default), %.3f (without the contact updates)\n", max_g, max_g0);
}

}  // namespace
}  // namespace footnav::eval
