#include "footnav/io/trajectory_csv.hpp"

#include <chrono>
#include <cmath>

#include "footnav/core/math/conventions.hpp"
#include "footnav/io/truth_csv.hpp"
#include "test_util.hpp"

namespace footnav::io {
namespace {

using OutputCsv = test::TempDir;

std::vector<core::Pose> walk(size_t n) {
  std::vector<core::Pose> poses(n);
  for (size_t i = 0; i < n; ++i) {
    const double t = double(i) / 400.0;
    auto& p = poses[i];
    p.t_s = t;
    p.p_w = {std::cos(0.01 * t) * 30, std::sin(0.01 * t) * 30, 0.001 * t};
    p.v_w = {-0.3 * std::sin(0.01 * t), 0.3 * std::cos(0.01 * t), 0.001};
    p.q_b_to_w = core::Quat::from_euler({0.1 * std::sin(t), 0.2 * std::cos(t), core::wrap_angle(0.01 * t)});
    p.stance = (i / 200) % 2 == 0;
    p.step = uint32_t(i / 400);
  }
  return poses;
}

TEST_F(OutputCsv, TrajectoryRoundTripsToItsPrecision) {
  const auto in = walk(4000);
  const std::string p = path("traj.csv");
  ASSERT_TRUE(write_trajectory_csv(p, in).ok());
  auto r = read_trajectory_csv(p);
  ASSERT_TRUE(r.ok()) << r.error().to_string();
  ASSERT_EQ(r.value().size(), in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    const auto& a = in[i];
    const auto& b = r.value()[i];
    EXPECT_NEAR(a.t_s, b.t_s, 1e-9);
    EXPECT_NEAR((a.p_w - b.p_w).norm(), 0, 1e-6);
    EXPECT_NEAR((a.v_w - b.v_w).norm(), 0, 1e-6);
    // Same rotation: |dot| of unit quaternions ~ 1.
    const double dot = a.q_b_to_w.w * b.q_b_to_w.w + a.q_b_to_w.x * b.q_b_to_w.x +
                       a.q_b_to_w.y * b.q_b_to_w.y + a.q_b_to_w.z * b.q_b_to_w.z;
    EXPECT_NEAR(std::abs(dot), 1, 1e-9);
    EXPECT_EQ(a.stance, b.stance);
    EXPECT_EQ(a.step, b.step);
  }
}

TEST_F(OutputCsv, LongTrajectoryIsWrittenWhole) {
  // Speed is measured by the benchmarks; here only that a long output is complete.
  const auto in = walk(200000);
  const std::string p = path("long.csv");
  ASSERT_TRUE(write_trajectory_csv(p, in).ok());
  const auto back = read_trajectory_csv(p);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back.value().size(), in.size());
}

TEST_F(OutputCsv, StepsHaveHeaderAndDisplacement) {
  core::StepEvent e;
  e.index = 1;
  e.t_start_s = 1.0;
  e.t_end_s = 1.5;
  e.p_start_w = {1, 2, 3};
  e.p_end_w = {1.5, 2.25, 3.125};
  e.height_class = -1;
  e.heading_rad = 0.5;
  const std::string p = path("steps.csv");
  ASSERT_TRUE(write_steps_csv(p, {e}).ok());
  const std::string text = slurp(p);
  EXPECT_EQ(text,
            "index,t_start_s,t_end_s,dx_m,dy_m,dz_m,x_end_m,y_end_m,z_end_m,height_class,heading_rad\n"
            "1,1.000000000,1.500000000,0.500000,0.250000,0.125000,1.500000,2.250000,3.125000,-1,"
            "0.500000\n");
}

TEST_F(OutputCsv, TruthRoundTripsExactly) {
  std::vector<TruthRow> rows(300);
  for (size_t i = 0; i < rows.size(); ++i) {
    auto& r = rows[i];
    r.t_s = double(i) * 0.0025;
    r.p_w = {0.1 * double(i), std::sin(double(i)), 1.0 / 3.0};
    r.v_w = {1, 2, 3};
    r.q_b_to_w = core::Quat::from_euler({0.1, 0.2, 0.01 * double(i)});
    r.stance = i % 3 == 0;
    r.stride = uint32_t(i / 50);
  }
  const std::string p = path("truth.csv");
  ASSERT_TRUE(write_truth_csv(p, rows).ok());
  auto back = read_truth_csv(p);
  ASSERT_TRUE(back.ok()) << back.error().to_string();
  ASSERT_EQ(back.value().size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto& a = rows[i];
    const auto& b = back.value()[i];
    EXPECT_EQ(a.t_s, b.t_s);
    EXPECT_EQ(a.p_w.y, b.p_w.y);
    EXPECT_EQ(a.q_b_to_w.z, b.q_b_to_w.z);
    EXPECT_EQ(a.stance, b.stance);
    EXPECT_EQ(a.stride, b.stride);
  }
}

TEST_F(OutputCsv, TruthBadInput) {
  const std::string h = "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,qw,qx,qy,qz,stance,stride\n";
  EXPECT_FALSE(read_truth_csv(write("e.csv", "")).ok());
  EXPECT_FALSE(read_truth_csv(write("h.csv", h)).ok());
  auto r = read_truth_csv(write("b.csv", h + "1,0,0,0,0,0,0,1,0,0,0,1,0\n0.5,0,0,0,0,0,0,1,0,0,0,1,0\n"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().line, 3u);
  auto m = read_truth_csv(write("m.csv", "t_s,x_m\n0,1\n"));
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("y_m"), std::string::npos);
}

}  // namespace
}  // namespace footnav::io
