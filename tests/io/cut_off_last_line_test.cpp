// A recording whose last line has no line end may have been cut inside a number: "0.1234"
// cut to "0.12" still parses, as a wrong value. Every text reader drops such a line, whether
// it parses or not, and says so in one warning naming the file and the line.
#include <string>

#include "footnav/io/read_recording.hpp"
#include "test_util.hpp"

namespace footnav::io {
namespace {

using CutOffLastLine = test::TempDir;

/// The file's samples and warnings, read as `format`; fails the test when reading fails.
Recording read_ok(const std::string& path, const std::string& format) {
  ReadOptions o;
  o.format = format;
  auto r = read_recording(path, o);
  EXPECT_TRUE(r.ok()) << r.error().to_string();
  return r.ok() ? r.value() : Recording{};
}

void expect_one_cut_warning(const Recording& rec, const std::string& path, size_t line) {
  EXPECT_EQ(rec.stats.dropped_lines, 1u);
  size_t cut_warnings = 0;
  for (const std::string& w : rec.stats.warnings) {
    if (w.find("no line end") == std::string::npos) continue;
    ++cut_warnings;
    EXPECT_EQ(w.rfind(path + ":" + std::to_string(line) + ":", 0), 0u) << w;
    EXPECT_NE(w.find("not tracked"), std::string::npos) << w;
  }
  EXPECT_EQ(cut_warnings, 1u);
}

TEST_F(CutOffLastLine, FootnavCsvCutInsideTheLastNumberIsDropped) {
  const std::string head =
      "t_s,accel_x_mps2,accel_y_mps2,accel_z_mps2,gyro_x_radps,gyro_y_radps,gyro_z_radps\n"
      "0,0.1,0.2,9.8,0.01,0.02,0.03\n"
      "0.01,0.1,0.2,9.8,0.01,0.02,0.03\n";
  // "0.0321" cut to "0.03": the row parses, but its last value is not what was measured.
  const std::string p = write("cut.csv", head + "0.02,0.1,0.2,9.8,0.01,0.02,0.03");
  const Recording rec = read_ok(p, "footnav-csv");
  EXPECT_EQ(rec.samples.size(), 2u);
  expect_one_cut_warning(rec, p, 4);

  // The same rows with a line end: all three kept, no warning.
  const std::string whole = write("whole.csv", head + "0.02,0.1,0.2,9.8,0.01,0.02,0.0321\n");
  const Recording all = read_ok(whole, "footnav-csv");
  EXPECT_EQ(all.samples.size(), 3u);
  EXPECT_EQ(all.stats.dropped_lines, 0u);
  EXPECT_TRUE(all.stats.warnings.empty());
}

TEST_F(CutOffLastLine, FootnavCsvCutInsideTheTimeIsDroppedNotAnError) {
  // Cut inside the first field: a short row, which inside the file would be an error.
  const std::string p = write("cut_t.csv",
                              "t_s,accel_x_mps2,accel_y_mps2,accel_z_mps2,gyro_x_radps,gyro_y_radps,gyro_z_radps\n"
                              "0,0.1,0.2,9.8,0.01,0.02,0.03\n"
                              "0.01,0.1,0.2,9.8,0.01,0.02,0.03\n"
                              "0.0");
  const Recording rec = read_ok(p, "footnav-csv");
  EXPECT_EQ(rec.samples.size(), 2u);
  expect_one_cut_warning(rec, p, 4);
}

TEST_F(CutOffLastLine, RawCountsCutInsideTheLastCountIsDropped) {
  // mag_z 312 cut to 31: a valid count, a wrong field.
  const std::string p = write("cut_raw.csv",
                              "# accel_fs_g=8 gyro_fs_dps=2000 mag_lsb_per_gauss=1090\n"
                              "t_us,accel_x,accel_y,accel_z,temp,gyro_x,gyro_y,gyro_z,mag_x,mag_y,mag_z\n"
                              "0,1,2,4096,-3920,3,4,5,100,-200,312\n"
                              "6000,1,2,4096,-3920,3,4,5,100,-200,312\n"
                              "12000,1,2,4096,-3920,3,4,5,100,-200,31");
  const Recording rec = read_ok(p, "raw-counts-csv");
  EXPECT_EQ(rec.samples.size(), 2u);
  expect_one_cut_warning(rec, p, 5);
}

TEST_F(CutOffLastLine, XioCsvCutInsideTheLastNumberIsDropped) {
  const std::string head =
      "Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),"
      "Accelerometer X (g),Accelerometer Y (g),Accelerometer Z (g)\n"
      "0,1,2,3,0.01,0.02,1.0\n"
      "0.01,1,2,3,0.01,0.02,1.0\n";
  const std::string p = write("cut_xio.csv", head + "0.02,1,2,3,0.01,0.02,1.");
  const Recording rec = read_ok(p, "xio-ngimu-csv");
  EXPECT_EQ(rec.samples.size(), 2u);
  expect_one_cut_warning(rec, p, 4);
}

TEST_F(CutOffLastLine, ALastCommentOrBlankWithoutLineEndIsNoWarning) {
  const std::string p = write("comment.csv",
                              "t_s,accel_x_mps2,accel_y_mps2,accel_z_mps2,gyro_x_radps,gyro_y_radps,gyro_z_radps\n"
                              "0,0.1,0.2,9.8,0.01,0.02,0.03\n"
                              "# end of log");
  const Recording rec = read_ok(p, "footnav-csv");
  EXPECT_EQ(rec.samples.size(), 1u);
  EXPECT_EQ(rec.stats.dropped_lines, 0u);
  EXPECT_TRUE(rec.stats.warnings.empty());
}

}  // namespace
}  // namespace footnav::io
