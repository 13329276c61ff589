// evaluate_truths on synthetic tracks: every truth kind gives its named metrics, once each.
#include <gtest/gtest.h>

#include <cmath>

#include "data_dir.hpp"
#include "footnav/eval/evaluate.hpp"
#include "footnav/eval/truth_files.hpp"

namespace footnav::eval {
namespace {

using core::Vec3;

void square_walk(std::vector<core::Pose>* poses, std::vector<core::StepEvent>* steps, double z_per_step) {
  const Vec3 corners[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 0}};
  for (int k = 0; k <= 4; ++k) {
    core::Pose p;
    p.t_s = k;
    p.step = uint32_t(k);
    p.p_w = corners[k] + Vec3{0, 0, z_per_step * k};
    poses->push_back(p);
    if (k > 0) {
      core::StepEvent s;
      s.index = uint32_t(k);
      s.p_start_w = (*poses)[std::size_t(k - 1)].p_w;
      s.p_end_w = p.p_w;
      steps->push_back(s);
    }
  }
}

double metric(const MetricList& m, const std::string& name) {
  for (const auto& kv : m) {
    if (kv.first == name) return kv.second;
  }
  ADD_FAILURE() << "no metric " << name;
  return NAN;
}

TEST(EvaluateTruths, ClosedLoopStridesHeight) {
  std::vector<core::Pose> poses;
  std::vector<core::StepEvent> steps;
  square_walk(&poses, &steps, 0.1);
  RecordingEntry r;
  r.id = "square";
  r.truth.push_back({.kind = "closed_loop"});
  r.truth.push_back({.kind = "strides", .count = 5});
  r.truth.push_back({.kind = "height_direction", .sign = 1});
  const auto m = evaluate_truths(r, poses, steps);
  ASSERT_TRUE(m.ok()) << m.error;
  EXPECT_EQ(m.value.size(), 4u + 2u + 2u);
  EXPECT_NEAR(metric(m.value, "return_error_2d_m"), 0.0, 1e-12);
  EXPECT_NEAR(metric(m.value, "return_error_3d_m"), 0.4, 1e-12);
  EXPECT_NEAR(metric(m.value, "path_length_m"), 4.0, 1e-12);
  EXPECT_EQ(metric(m.value, "strides_detected"), 4.0);
  EXPECT_EQ(metric(m.value, "strides_true"), 5.0);
  EXPECT_NEAR(metric(m.value, "height_change_m"), 0.4, 1e-12);
  EXPECT_EQ(metric(m.value, "height_direction_ok"), 1.0);
}

TEST(EvaluateTruths, MissingTruthFileIsAnError) {
  RecordingEntry r;
  r.id = "x";
  r.truth.push_back({.kind = "footprints", .path = "/nonexistent/fp.mat"});
  const auto m = evaluate_truths(r, {}, {});
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error.find("/nonexistent/fp.mat"), std::string::npos);
}

TEST(EvaluateTruths, PyshoeTruthAgainstItself) {
  if (!testing::have_data()) GTEST_SKIP() << "FOOTNAV_DATA has no manifest.json: set FOOTNAV_DATA";
  RecordingEntry r;
  r.id = "vicon";
  r.path = testing::data_dir() / "pyshoe-vicon/2017-11-22-11-22-03.mat";
  r.truth.push_back({.kind = "mocap", .source = "pyshoe-mat"});
  // Poses that are the Vicon path itself, turned and with their own clock origin: zero error.
  const auto gt = read_pyshoe_truth(r.path);
  ASSERT_TRUE(gt.ok()) << gt.error;
  std::vector<core::Pose> poses;
  for (std::size_t k = 0; k < gt.value.size(); ++k) {
    core::Pose p;
    p.t_s = 100.0 + gt.value.t_s[k] - gt.value.t_s[0];
    const Vec3 q = gt.value.p_w[k] - gt.value.p_w[0];
    p.p_w = {-q.y, q.x, q.z};
    poses.push_back(p);
  }
  const auto m = evaluate_truths(r, poses, {});
  ASSERT_TRUE(m.ok()) << m.error;
  EXPECT_LT(metric(m.value, "armse_2d_m"), 1e-6);
  EXPECT_LT(metric(m.value, "ate_3d_m"), 1e-6);
}

}  // namespace
}  // namespace footnav::eval
