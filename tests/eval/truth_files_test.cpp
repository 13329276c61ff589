#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "data_dir.hpp"
#include "footnav/eval/truth_files.hpp"

namespace footnav::eval {
namespace {

std::filesystem::path temp_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("footnav_eval_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                     "_" + name);
  std::ofstream(path) << text;
  return path;
}

TEST(MocapCsv, PicksTheMarkerAndScales) {
  const auto path = temp_file("mocap.csv",
                              ",A,A,A,B,B,B\n,x,y,z,x,y,z\n"
                              "0,1,2,3,1000,2000,3000\n"
                              "1,1,2,3,1500,,3000\n"
                              "2,1,2,3,2000,2000,3000\n");
  const auto t = read_mocap_csv(path, "B", "mm", 100);
  ASSERT_TRUE(t.ok()) << t.error;
  ASSERT_EQ(t.value.size(), 3u);
  EXPECT_DOUBLE_EQ(t.value.t_s[2], 0.02);
  EXPECT_DOUBLE_EQ(t.value.p_w[0].x, 1.0);
  EXPECT_DOUBLE_EQ(t.value.p_w[2].z, 3.0);
  EXPECT_TRUE(std::isnan(t.value.p_w[1].y));  // an empty field is a gap, not zero
  EXPECT_FALSE(read_mocap_csv(path, "C", "mm", 100).ok());
  EXPECT_FALSE(read_mocap_csv(path, "B", "inch", 100).ok());
  std::filesystem::remove(path);
}

TEST(MocapCsv, MissingFileNamesIt) {
  const auto t = read_mocap_csv("/nonexistent/mocap.csv", "B", "mm", 100);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error.find("/nonexistent/mocap.csv"), std::string::npos);
}

TEST(TruthFiles, PyshoeReferenceFiguresAndLabels) {
  if (!testing::have_data()) GTEST_SKIP() << "FOOTNAV_DATA has no manifest.json: set FOOTNAV_DATA";
  const auto mat = testing::data_dir() / "pyshoe-vicon/2017-11-27-11-18-11.mat";
  // trial_error = 0.136 0.229 0.229 3.357 0.634: the best of the first four is SHOE's.
  const auto best = read_pyshoe_best_tuned_armse(mat);
  ASSERT_TRUE(best.ok()) << best.error;
  EXPECT_NEAR(best.value, 0.136, 0.0005);
  const auto labels = read_pyshoe_stance_labels(mat);
  ASSERT_TRUE(labels.ok()) << labels.error;
  const auto truth = read_pyshoe_truth(mat);
  ASSERT_EQ(labels.value.size(), truth.value.size());
  size_t stance = 0;
  for (uint8_t l : labels.value) stance += l;
  // A run: about half the time on the ground.
  EXPECT_GT(stance, labels.value.size() * 3 / 10);
  EXPECT_LT(stance, labels.value.size() * 7 / 10);
  // A file without the variables names what is missing.
  const auto none = read_pyshoe_stance_labels(testing::data_dir() / "microstrain-footprints/SensorConnectData_17.mat");
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error.find("trial_error"), std::string::npos) << none.error;
  const auto no_error = read_pyshoe_best_tuned_armse(testing::data_dir() / "microstrain-footprints/SensorConnectData_17.mat");
  ASSERT_TRUE(no_error.ok());
  EXPECT_TRUE(std::isnan(no_error.value));
}

TEST(TruthFiles, RealFilesRead) {
  if (!testing::have_data()) GTEST_SKIP() << "FOOTNAV_DATA has no manifest.json: set FOOTNAV_DATA";
  const auto dir = testing::data_dir();
  const auto vicon = read_pyshoe_truth(dir / "pyshoe-vicon/2017-11-22-11-22-03.mat");
  ASSERT_TRUE(vicon.ok()) << vicon.error;
  EXPECT_GT(vicon.value.size(), 1000u);
  EXPECT_NEAR(vicon.value.t_s[1] - vicon.value.t_s[0], 1.0 / 200, 1e-3);  // 200 Hz
  EXPECT_TRUE(vicon.value.p_w.back().is_finite());

  const auto fp = read_footprints_mat(dir / "microstrain-footprints/SensorConnectData_17.mat");
  ASSERT_TRUE(fp.ok()) << fp.error;
  EXPECT_EQ(fp.value.x_m.size(), 5u);
  EXPECT_EQ(fp.value.stride_numbers.front(), 0u);
  EXPECT_GT(fp.value.strides_true, 0u);

  const auto mocap = read_mocap_csv(dir / "gaitmap/mocap_sample.csv", "L_FCC", "mm", 100);
  ASSERT_TRUE(mocap.ok()) << mocap.error;
  EXPECT_GT(mocap.value.size(), 3000u);
  // A 2 x 20 m walk: the heel marker covers more than 10 m horizontally.
  double span = 0;
  for (const auto& p : mocap.value.p_w) {
    if (p.is_finite()) span = std::max(span, std::hypot(p.x - mocap.value.p_w[0].x, p.y - mocap.value.p_w[0].y));
  }
  EXPECT_GT(span, 10.0);

  // The capture is right-handed with z up: walking away from the start, the left heel is on the
  // left (counter-clockwise) of the right heel.
  const auto right = read_mocap_csv(dir / "gaitmap/mocap_sample.csv", "R_FCC", "mm", 100);
  ASSERT_TRUE(right.ok()) << right.error;
  std::size_t k = 0;
  const auto& l = mocap.value.p_w;
  while (k + 1 < l.size() && std::hypot(l[k].x - l[0].x, l[k].y - l[0].y) < 3.0) ++k;
  const core::Vec3 walk = l[k] - l[0], r_to_l = l[0] - right.value.p_w[0];
  EXPECT_GT(walk.x * r_to_l.y - walk.y * r_to_l.x, 0.0);

  const auto wrong = read_footprints_mat(dir / "pyshoe-vicon/2017-11-22-11-22-03.mat");
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.error.find("GCP_meters"), std::string::npos);
}

}  // namespace
}  // namespace footnav::eval
