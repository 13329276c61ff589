// The raw counts recording format: decoding against the datasheets' figures, metadata,
// the board clock's wrap, overflow and the errors a file can have.
#include "footnav/io/raw_counts_csv.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "footnav/core/math/conventions.hpp"
#include "footnav/io/read_recording.hpp"
#include "walk_lines.hpp"

namespace {

using footnav::io::RawCountsParser;
using footnav::io::RawLineKind;
namespace core = footnav::core;

class TempFile {
 public:
  explicit TempFile(const std::string& text) {
    static int n = 0;
    path_ = (std::filesystem::temp_directory_path() /
             ("footnav_raw_" + std::to_string(::getpid()) + "_" + std::to_string(n++) + ".csv"))
                .string();
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::filesystem::remove(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

TEST(RawCounts, DecodesTheDatasheetFigures) {
  RawCountsParser p;
  core::ImuSample s;
  const char* why = nullptr;
  // +-2 g: 16384 LSB/g [PS 6.2]; +-250 deg/s: 131 LSB/(deg/s) [PS 6.1]; 1370 LSB/G [DS Table 9].
  ASSERT_EQ(p.parse("# accel_fs_g=2 gyro_fs_dps=250 mag_lsb_per_gauss=1370", nullptr, &why),
            RawLineKind::metadata);
  ASSERT_EQ(p.parse("1000,16384,-8192,0,-12420,131,0,-1310,1370,-685,0", &s, &why), RawLineKind::sample)
      << why;
  EXPECT_NEAR(s.t_s, 1e-3, 1e-12);
  EXPECT_NEAR(s.accel_b.x, core::kStandardGravity_mps2, 1e-6);
  EXPECT_NEAR(s.accel_b.y, -0.5 * core::kStandardGravity_mps2, 1e-6);
  EXPECT_NEAR(s.gyro_b.x, 1.0 * core::kDegToRad, 1e-9);
  EXPECT_NEAR(s.gyro_b.z, -10.0 * core::kDegToRad, 1e-9);
  EXPECT_NEAR(s.mag_b.x, 100.0, 1e-9);  // 1 G = 100 uT
  EXPECT_NEAR(s.mag_b.y, -50.0, 1e-9);
  EXPECT_TRUE(s.has_mag);
  // +-16 g: 2048 LSB/g; +-2000 deg/s: 16.4 LSB/(deg/s); 230 LSB/G; as register values too.
  ASSERT_EQ(p.parse("# accel_config=0x18 gyro_config=0x18 hmc_config_b=0xE0", nullptr, &why),
            RawLineKind::metadata);
  ASSERT_EQ(p.parse("2000,2048,0,0,0,164,0,0,230,0,0", &s, &why), RawLineKind::sample);
  EXPECT_NEAR(s.accel_b.x, core::kStandardGravity_mps2, 1e-6);
  EXPECT_NEAR(s.gyro_b.x, 10.0 * core::kDegToRad, 1e-9);
  EXPECT_NEAR(s.mag_b.x, 100.0, 1e-9);
}

TEST(RawCounts, OverflowSaturationAndClockWrap) {
  RawCountsParser p;
  core::ImuSample s;
  ASSERT_EQ(p.parse("4294967000,0,0,4096,0,0,0,0,-4096,10,10", &s, nullptr), RawLineKind::sample);
  EXPECT_FALSE(s.has_mag) << "-4096 is the HMC5883L's overflow value";
  EXPECT_EQ(p.mag_overflows(), 1u);
  const double before = s.t_s;
  ASSERT_EQ(p.parse("200,32767,0,0,0,0,0,0,1,2,3", &s, nullptr), RawLineKind::sample);
  EXPECT_NEAR(s.t_s - before, 496e-6, 1e-9) << "the 32-bit microsecond clock wrapped";
  EXPECT_EQ(p.saturated_samples(), 1u);
  EXPECT_TRUE(s.has_mag);
}

TEST(RawCounts, RefusesWhatIsNotALine) {
  RawCountsParser p;
  core::ImuSample s;
  const char* why = nullptr;
  size_t col = 0;
  EXPECT_EQ(p.parse("1,2,3", &s, &why, &col), RawLineKind::bad);
  EXPECT_EQ(p.parse("1,2,3,4,5,6,7,x,9,10,11", &s, &why, &col), RawLineKind::bad);
  EXPECT_EQ(col, 15u);  // 1-based character where the field starts
  EXPECT_EQ(p.parse("1,40000,3,4,5,6,7,8,9,10,11", &s, &why, &col), RawLineKind::bad);
  EXPECT_EQ(col, 3u);
  EXPECT_EQ(p.parse("1,2,3,4,5,6,7,8,9,3000,11", &s, &why, &col), RawLineKind::bad);
  EXPECT_EQ(col, 19u) << "an HMC5883L count beyond 2047 is not a reading";
  EXPECT_EQ(p.parse("-5,2,3,4,5,6,7,8", &s, &why, &col), RawLineKind::bad);
  EXPECT_EQ(p.parse("# accel_fs_g=3", &s, &why), RawLineKind::bad);
  EXPECT_EQ(p.parse("t_us,accel_x,accel_y", &s, &why), RawLineKind::bad);
  // After the no-magnetometer header, 11 fields are wrong.
  ASSERT_EQ(p.parse(footnav::io::kRawCountsHeaderNoMag, &s, &why), RawLineKind::header);
  EXPECT_EQ(p.parse("1,2,3,4,5,6,7,8,9,10,11", &s, &why), RawLineKind::bad);
  EXPECT_EQ(p.parse("1,2,3,4,5,6,7,8", &s, &why), RawLineKind::sample);
  EXPECT_FALSE(s.has_mag);
}

TEST(RawCounts, FileRoundTripThroughReadRecording) {
  const auto walk = footnav::test::make_device_walk();
  ASSERT_FALSE(walk.lines.empty());
  std::string text = "# footnav raw counts csv/1\n" +
                     footnav::io::raw_counts_metadata_line(walk.config, walk.rate_hz) + "\n" +
                     std::string(footnav::io::kRawCountsHeader) + "\n";
  for (const auto& l : walk.lines) text += l + "\n";
  TempFile f(text);

  auto fmt = footnav::io::detect_format(f.path());
  ASSERT_TRUE(fmt.ok()) << fmt.error().to_string();
  EXPECT_EQ(fmt.value(), "raw-counts-csv");
  const auto names = footnav::io::format_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "raw-counts-csv"), names.end());

  auto rec = footnav::io::read_recording(f.path());
  ASSERT_TRUE(rec.ok()) << rec.error().to_string();
  const auto& r = rec.value();
  EXPECT_EQ(r.format, "raw-counts-csv");
  ASSERT_EQ(r.samples.size(), walk.lines.size());
  EXPECT_TRUE(r.has_mag);
  EXPECT_NEAR(r.nominal_rate_hz, walk.rate_hz, 1e-3);
  EXPECT_TRUE(r.stats.warnings.empty()) << r.stats.warnings.front();
  // Re-encoding the decoded samples gives the same counts: decode and encode are inverse.
  for (size_t i = 0; i < walk.lines.size(); i += 97)
    EXPECT_EQ(footnav::io::format_raw_counts_line(r.samples[i], walk.config), walk.lines[i]) << i;
}

TEST(RawCounts, FileErrorsNameLineAndColumn) {
  TempFile bad(std::string(footnav::io::kRawCountsHeader) +
               "\n0,1,2,3,4,5,6,7,8,9,10\n6000,1,2,3,4,5,oops,7,8,9,10\n");
  auto r = footnav::io::read_recording(bad.path());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().line, 3u);
  EXPECT_EQ(r.error().column, 16u);
  EXPECT_NE(r.error().to_string().find("integer"), std::string::npos);

  // A last line cut off mid-write is dropped with a warning; the rest is kept. No metadata:
  // the defaults are said.
  TempFile cut(std::string(footnav::io::kRawCountsHeaderNoMag) + "\n0,1,2,3,4,5,6,7\n6000,1,2,3,4,5,6,7\n12000,1,2");
  auto c = footnav::io::read_recording(cut.path());
  ASSERT_TRUE(c.ok()) << c.error().to_string();
  EXPECT_EQ(c.value().samples.size(), 2u);
  EXPECT_FALSE(c.value().has_mag);
  EXPECT_EQ(c.value().stats.dropped_lines, 1u);
  bool said_defaults = false;
  for (const auto& w : c.value().stats.warnings) said_defaults |= w.find("+-8 g") != std::string::npos;
  EXPECT_TRUE(said_defaults);
}

// The gyro's full scale is what its int16 counts hold: 32767 / (LSB per rad/s), from the
// metadata ahead of the first sample; without it the file states none (the decoding default
// is not a statement). A stream hands it over before its first chunk.
TEST(RawCounts, TheGyroRangeComesFromTheMetadataAheadOfTheSamples) {
  const std::string rows = "t_us,accel_x,accel_y,accel_z,temp,gyro_x,gyro_y,gyro_z\n"
                           "0,0,0,4096,0,0,0,0\n5000,0,0,4096,0,32767,0,0\n";
  const double fs250 = 32767.0 / 131.0 * double(core::kDegToRad);  // 4.3656 rad/s
  const double fs500 = 32767.0 / 65.5 * double(core::kDegToRad);   // 8.7312 rad/s
  TempFile named("# accel_fs_g=8 gyro_fs_dps=250\n" + rows);
  TempFile reg("# gyro_config=0x08\n" + rows);
  TempFile none(rows);
  auto a = footnav::io::read_recording(named.path());
  auto b = footnav::io::read_recording(reg.path());
  auto c = footnav::io::read_recording(none.path());
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_NEAR(a.value().gyro_range_rad_s, fs250, 1e-5);
  EXPECT_NEAR(b.value().gyro_range_rad_s, fs500, 1e-5);
  EXPECT_EQ(c.value().gyro_range_rad_s, 0.0);
  // The reading at +32767 counts is the range itself.
  EXPECT_NEAR(a.value().samples[1].gyro_b.x, fs250, 1e-5);

  double started = -1;
  size_t delivered_before_start = 0, delivered = 0;
  auto streamed = footnav::io::stream_recording(
      named.path(), {}, [&](const core::ImuSample*, size_t n) { delivered += n; },
      [&](const footnav::io::Recording& start) {
        started = start.gyro_range_rad_s;
        delivered_before_start = delivered;
        EXPECT_TRUE(start.samples.empty());
        EXPECT_EQ(start.format, "raw-counts-csv");
      });
  ASSERT_TRUE(streamed.ok()) << streamed.error().to_string();
  EXPECT_NEAR(started, fs250, 1e-5);
  EXPECT_EQ(delivered_before_start, 0u);
  EXPECT_EQ(delivered, 2u);
  EXPECT_NEAR(streamed.value().gyro_range_rad_s, fs250, 1e-5);

  // A range changed after the first sample: the first one stays, with a warning.
  TempFile changed("# gyro_fs_dps=250\n" + rows + "# gyro_fs_dps=2000\n10000,0,0,4096,0,0,0,0\n");
  auto d = footnav::io::read_recording(changed.path());
  ASSERT_TRUE(d.ok()) << d.error().to_string();
  EXPECT_NEAR(d.value().gyro_range_rad_s, fs250, 1e-5);
  bool told = false;
  for (const auto& w : d.value().stats.warnings) told |= w.find("range changes") != std::string::npos;
  EXPECT_TRUE(told);
}

}  // namespace
