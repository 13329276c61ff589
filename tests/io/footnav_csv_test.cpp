#include "footnav/io/footnav_csv.hpp"

#include <chrono>
#include <cmath>
#include <random>

#include "test_util.hpp"

namespace footnav::io {
namespace {

using FootnavCsv = test::TempDir;

constexpr const char* kHeader =
    "t_s,accel_x_mps2,accel_y_mps2,accel_z_mps2,gyro_x_radps,gyro_y_radps,gyro_z_radps";

std::vector<core::ImuSample> random_samples(size_t n, bool mag, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0, 3);
  std::vector<core::ImuSample> s(n);
  for (size_t i = 0; i < n; ++i) {
    s[i].t_s = double(i) / 400.0;
    s[i].accel_b = {g(rng), g(rng), 9.8 + g(rng)};
    s[i].gyro_b = {g(rng), g(rng), g(rng)};
    if (mag) {
      s[i].mag_b = {20 + g(rng), g(rng), -40 + g(rng)};
      s[i].has_mag = true;
    }
  }
  return s;
}

TEST_F(FootnavCsv, WriteThenReadIsExact) {
  for (bool mag : {false, true}) {
    const auto in = random_samples(500, mag, 11);
    const std::string p = path(mag ? "m.csv" : "n.csv");
    ASSERT_TRUE(write_recording_csv(p, in, 400).ok());
    auto r = read_footnav_csv(p);
    ASSERT_TRUE(r.ok()) << r.error().to_string();
    const Recording& rec = r.value();
    ASSERT_EQ(rec.samples.size(), in.size());
    EXPECT_EQ(rec.has_mag, mag);
    EXPECT_EQ(rec.format, "footnav-csv");
    EXPECT_DOUBLE_EQ(rec.nominal_rate_hz, 400);
    EXPECT_EQ(rec.stats.gaps, 0u);
    for (size_t i = 0; i < in.size(); ++i) {
      EXPECT_EQ(rec.samples[i].t_s, in[i].t_s);
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(rec.samples[i].accel_b[k], in[i].accel_b[k]);
        EXPECT_EQ(rec.samples[i].gyro_b[k], in[i].gyro_b[k]);
        if (mag) EXPECT_EQ(rec.samples[i].mag_b[k], in[i].mag_b[k]);
      }
    }
  }
}

TEST_F(FootnavCsv, ColumnsByNameCrlfCommentsAndNan) {
  const std::string p = write("a.csv",
                              "# made by hand\r\n"
                              "gyro_z_radps,t_s,accel_x_mps2,accel_y_mps2,accel_z_mps2,gyro_x_radps,"
                              "gyro_y_radps,extra\r\n"
                              "0.3,0.00,1,2,9.8,0.1,0.2,x\r\n"
                              "# a comment in the middle\r\n"
                              "0.3,0.01,nan,2,9.8,0.1,0.2,y\r\n"
                              "0.3,0.01,1,2,9.8,0.1,0.2,z\r\n"
                              "0.3,0.05,1,2,9.8,0.1,NaN,z\r\n");
  auto r = read_footnav_csv(p);
  ASSERT_TRUE(r.ok()) << r.error().to_string();
  const auto& rec = r.value();
  ASSERT_EQ(rec.samples.size(), 4u);
  EXPECT_FALSE(rec.has_mag);
  EXPECT_DOUBLE_EQ(rec.samples[0].gyro_b.z, 0.3);
  EXPECT_DOUBLE_EQ(rec.samples[1].t_s, 0.01);
  EXPECT_TRUE(std::isnan(rec.samples[1].accel_b.x));
  EXPECT_EQ(rec.stats.nan_fields, 2u);
  EXPECT_EQ(rec.stats.repeated_timestamps, 1u);
  EXPECT_DOUBLE_EQ(rec.nominal_rate_hz, 100);  // median of the positive steps 0.01, 0.04
  EXPECT_EQ(rec.stats.gaps, 1u);               // 0.04 s > 1.5 x 0.01 s
}

TEST_F(FootnavCsv, BadInputGivesOneErrorWithPlace) {
  struct Case {
    const char* name;
    std::string content;
    size_t line;
    const char* words;
  };
  const std::string h = std::string(kHeader) + "\n";
  const std::vector<Case> cases = {
      {"empty", "", 0, "empty"},
      {"header_only", h, 1, "header only"},
      {"missing_header_column", "t_s,accel_x_mps2\n0,1\n", 1, "accel_y_mps2"},
      {"missing_field", h + "0,1,2,3,4,5,6\n0.1,1,2,3,4,5\n", 3, "missing"},
      {"non_numeric", h + "0,1,2,3,4,5,6\n0.1,1,2,abc,4,5,6\n", 3, "non-numeric"},
      {"backwards", h + "0.2,1,2,3,4,5,6\n0.1,1,2,3,4,5,6\n", 3, "backwards"},
      {"binary", std::string("\x7f" "ELF\0\0\x01\x02\x03", 9) + std::string(100, '\0'), 1, "binary"},
      {"partial_mag", h.substr(0, h.size() - 1) + ",mag_x_uT\n", 1, "magnetometer"},
      {"bad_gyro_range", "# made by hand\n# gyro_range_rad_s=-4\n" + h + "0,1,2,3,4,5,6\n", 2, "gyro_range_rad_s"},
      {"gyro_range_not_a_number", "# gyro_range_rad_s=fast\n" + h + "0,1,2,3,4,5,6\n", 1, "positive number"},
  };
  for (const auto& c : cases) {
    const std::string p = write(std::string(c.name) + ".csv", c.content);
    auto r = read_footnav_csv(p);
    ASSERT_FALSE(r.ok()) << c.name;
    EXPECT_EQ(r.error().file, p) << c.name;
    EXPECT_EQ(r.error().line, c.line) << c.name << ": " << r.error().to_string();
    EXPECT_NE(r.error().to_string().find(c.words), std::string::npos)
        << c.name << ": " << r.error().to_string();
  }
}

// The gyro's range as metadata: written, read back, and the readings at it counted as saturated.
TEST_F(FootnavCsv, TheGyroRangeIsMetadataThatReadsBack) {
  std::vector<core::ImuSample> in = random_samples(50, false, 7);
  in[10].gyro_b.y = 4.3655;  // at the range
  const std::string p = path("range.csv");
  ASSERT_TRUE(write_recording_csv(p, in, 400, 4.365588).ok());
  auto r = read_footnav_csv(p);
  ASSERT_TRUE(r.ok()) << r.error().to_string();
  EXPECT_DOUBLE_EQ(r.value().gyro_range_rad_s, 4.365588);
  EXPECT_GE(r.value().stats.saturated_samples, 1u);
  const std::string plain = path("plain.csv");
  ASSERT_TRUE(write_recording_csv(plain, in, 400).ok());
  auto q = read_footnav_csv(plain);
  ASSERT_TRUE(q.ok()) << q.error().to_string();
  EXPECT_EQ(q.value().gyro_range_rad_s, 0.0);
}

TEST_F(FootnavCsv, NonNumericFieldNamesColumn) {
  const std::string p = write("c.csv", std::string(kHeader) + "\n0,1,2,3,4,5,6\n0.1,1,2,3,4,x5,6\n");
  auto r = read_footnav_csv(p);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().column, 13u);  // after "0.1,1,2,3,4,"
  EXPECT_NE(r.error().message.find("gyro_y_radps"), std::string::npos) << r.error().to_string();
}

TEST_F(FootnavCsv, DirectoryAsInputIsAnError) {
  auto r = read_footnav_csv(dir_.string());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("folder"), std::string::npos);
}

TEST_F(FootnavCsv, CutOffLastLineIsDroppedWithOneWarning) {
  const std::string p =
      write("cut.csv", std::string(kHeader) + "\n0,1,2,3,4,5,6\n0.01,1,2,3,4,5,6\n0.02,1,2,3,4");
  auto r = read_footnav_csv(p);
  ASSERT_TRUE(r.ok()) << r.error().to_string();
  EXPECT_EQ(r.value().samples.size(), 2u);
  EXPECT_EQ(r.value().stats.dropped_lines, 1u);
  ASSERT_EQ(r.value().stats.warnings.size(), 1u);
  EXPECT_NE(r.value().stats.warnings[0].find(":4:"), std::string::npos)
      << r.value().stats.warnings[0];
}

TEST_F(FootnavCsv, LargeFileRoundTrips) {
  // Speed is measured by the benchmarks; here only that a large file reads back whole.
  const auto in = random_samples(200000, true, 5);
  const std::string p = path("big.csv");
  ASSERT_TRUE(write_recording_csv(p, in).ok());
  const Result<Recording> r = read_footnav_csv(p);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.value().samples.size(), in.size());
  EXPECT_EQ(r.value().samples.back().t_s, in.back().t_s);
}

}  // namespace
}  // namespace footnav::io
