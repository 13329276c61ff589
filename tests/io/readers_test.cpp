// Each reader on a few lines written here in its layout (not copies of the real files).
#include <cmath>

#include "footnav/core/math/conventions.hpp"
#include "footnav/io/read_recording.hpp"
#include "test_util.hpp"

namespace footnav::io {
namespace {

using Readers = test::TempDir;
constexpr double g0 = core::kStandardGravity_mps2;
constexpr double d2r = core::kDegToRad;

Recording read_ok(const std::string& p, const std::string& expected_format, ReadOptions o = {}) {
  if (o.columns.empty()) {  // generic tables are not recognised, they are described
    auto f = detect_format(p);
    EXPECT_TRUE(f.ok()) << (f.ok() ? "" : f.error().to_string());
    if (f.ok()) EXPECT_EQ(f.value(), expected_format);
  }
  auto r = read_recording(p, o);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().to_string());
  if (!r.ok()) return {};
  EXPECT_EQ(r.value().format, expected_format);
  return std::move(r).value();
}

TEST_F(Readers, XioNgimu) {
  const auto p = write("ngimu.csv",
                       "Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),"
                       "Accelerometer X (g),Accelerometer Y (g),Accelerometer Z (g)\n"
                       "0,90,0,-45,0,0,1\n0.0025,0,0,0,0.5,0,1\n0.0025,0,0,0,0.5,0,1\n0.0100,0,0,0,0,0,1\n");
  const Recording r = read_ok(p, "xio-ngimu-csv");
  ASSERT_EQ(r.samples.size(), 4u);
  EXPECT_NEAR(r.samples[0].gyro_b.x, 90 * d2r, 1e-12);
  EXPECT_NEAR(r.samples[0].gyro_b.z, -45 * d2r, 1e-12);
  EXPECT_NEAR(r.samples[1].accel_b.x, 0.5 * g0, 1e-12);
  EXPECT_EQ(r.stats.repeated_timestamps, 1u);
  EXPECT_EQ(r.stats.gaps, 1u);
  EXPECT_FALSE(r.has_mag);
}

TEST_F(Readers, Ximu) {
  const auto p = write("ximu.csv",
                       "Packet number,Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),"
                       "Accelerometer X (g),Accelerometer Y (g),Accelerometer Z (g),"
                       "Magnetometer X (G),Magnetometer Y (G),Magnetometer Z (G)\n"
                       "1000,1,2,3,0,0,1,0.2,0,-0.4\n1003,1,2,3,0,0,1,0.2,0,-0.4\n1004,1,2,3,0,0,1,0.2,0,-0.4\n");
  const Recording r = read_ok(p, "ximu-csv");
  ASSERT_EQ(r.samples.size(), 3u);
  EXPECT_DOUBLE_EQ(r.samples[2].t_s, 2.0 / 256);  // row number, not packet number
  EXPECT_DOUBLE_EQ(r.nominal_rate_hz, 256);
  EXPECT_TRUE(r.has_mag);
  EXPECT_NEAR(r.samples[0].mag_b.x, 20, 1e-12);
  EXPECT_NEAR(r.samples[0].mag_b.z, -40, 1e-12);
}

TEST_F(Readers, MicrostrainScaled) {
  const auto p = write("sc.csv",
                       "Time,dev:scaledAccelX,dev:scaledAccelY,dev:scaledAccelZ,dev:scaledGyroX,"
                       "dev:scaledGyroY,dev:scaledGyroZ,dev:scaledMagX,dev:scaledMagY,dev:scaledMagZ,dev:roll\n"
                       "0,0,0,-1,0.01,0,0,0.1,0.2,0.3,0\n0.005,0,0,-1,0.01,0,0,0.1,0.2,0.3,0\n");
  const Recording r = read_ok(p, "microstrain-csv");
  ASSERT_EQ(r.samples.size(), 2u);
  EXPECT_NEAR(r.samples[0].accel_b.z, -g0, 1e-12);
  EXPECT_NEAR(r.samples[0].gyro_b.x, 0.01, 1e-15);
  EXPECT_NEAR(r.samples[0].mag_b.y, 20, 1e-12);
}

TEST_F(Readers, MicrostrainEstimatedWithValidFlags) {
  const auto p = write("ef.csv",
                       "Time,d:estCompensatedAccelX,d:estCompensatedAccelX:valid,d:estCompensatedAccelY,"
                       "d:estCompensatedAccelY:valid,d:estCompensatedAccelZ,d:estCompensatedAccelZ:valid,"
                       "d:estAngularRateX,d:estAngularRateX:valid,d:estAngularRateY,d:estAngularRateY:valid,"
                       "d:estAngularRateZ,d:estAngularRateZ:valid\n"
                       "0,0,1,0,1,9.8,1,0.1,1,0,1,0,1\n"
                       "0.004,0,1,0,1,9.8,0,0.1,1,0,1,0,1\n");
  const Recording r = read_ok(p, "microstrain-csv");
  ASSERT_EQ(r.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(r.samples[0].accel_b.z, 9.8);  // already m/s^2
  EXPECT_TRUE(std::isnan(r.samples[1].accel_b.z)) << "valid = 0 marks a fault";
  EXPECT_EQ(r.stats.nan_fields, 1u);
  EXPECT_FALSE(r.has_mag);
}

TEST_F(Readers, OpenshoeCrlfAndPlusNan) {
  const std::string row1 =
      "   0xcb   -0.01   +0.15   +0.98   -0.001   +0.002   +0.014      22658603    0x1377       1 "
      "1274439406.246974 1274439406.246974 1274439406.250974  250.000000   -0.12   -0.01   -0.46 \r\n";
  const std::string row2 =
      "   0xcb   -0.01   +0.15   +0.98   -0.001   +0.002   +0.014      22737323    0x1308       2 "
      "1274439406.250974 1274439406.261879 1274439406.265812  249.914604   +nan   +nan   +nan \r\n";
  const auto p = write("os.txt", "\r\nInertial data.\r\n\r\nHeader:      a_x [g]:  ...\r\n" + row1 + row2);
  const Recording r = read_ok(p, "openshoe-txt");
  ASSERT_EQ(r.samples.size(), 2u);
  EXPECT_NEAR(r.samples[0].accel_b.z, 0.98 * g0, 1e-12);
  EXPECT_NEAR(r.samples[0].gyro_b.z, 0.014, 1e-15);
  EXPECT_NEAR(r.samples[0].mag_b.x, -12, 1e-9);
  EXPECT_DOUBLE_EQ(r.samples[1].t_s, 1274439406.250974);
  EXPECT_TRUE(std::isnan(r.samples[1].mag_b.y));
  EXPECT_EQ(r.stats.nan_fields, 3u);
}

TEST_F(Readers, GaitmapSampleIndexAndSeconds) {
  const std::string head =
      "sensor,left_sensor,right_sensor,left_sensor,right_sensor,left_sensor,right_sensor,"
      "left_sensor,right_sensor,left_sensor,right_sensor,left_sensor,right_sensor\n"
      "axis,acc_x,acc_x,acc_y,acc_y,acc_z,acc_z,gyr_x,gyr_x,gyr_y,gyr_y,gyr_z,gyr_z\n";
  const std::string rows = "0,1,2,0,0,9.8,9.7,10,20,0,0,0,0\n1,1,2,0,0,9.8,9.7,10,20,0,0,0,0\n"
                           "2,1,2,0,0,9.8,9.7,10,20,0,0,0,0\n";
  const auto p = write("gm.csv", head + rows);
  ReadOptions right;
  right.sensor = "right_sensor";
  const Recording l = read_ok(p, "gaitmap-csv");
  const Recording r = read_ok(p, "gaitmap-csv", right);
  ASSERT_EQ(l.samples.size(), 3u);
  ASSERT_EQ(r.samples.size(), 3u);
  EXPECT_DOUBLE_EQ(l.samples[0].accel_b.x, 1);
  EXPECT_DOUBLE_EQ(r.samples[0].accel_b.x, 2);
  EXPECT_NEAR(r.samples[0].gyro_b.x, 20 * d2r, 1e-12);
  EXPECT_DOUBLE_EQ(l.samples[2].t_s, 2 / 204.8);

  // Stair layout: blank first header field, left then right, index in seconds.
  const auto q = write("stair.csv",
                       ",left_sensor,left_sensor,left_sensor,left_sensor,left_sensor,left_sensor\n"
                       ",acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z\n"
                       "0.0,0,0,9.8,0,0,0\n0.0048828125,0,0,9.8,0,0,0\n0.009765625,0,0,9.8,0,0,0\n");
  const Recording s = read_ok(q, "gaitmap-csv");
  ASSERT_EQ(s.samples.size(), 3u);
  EXPECT_DOUBLE_EQ(s.samples[2].t_s, 0.009765625);

  ReadOptions bad;
  bad.sensor = "middle_sensor";
  auto e = read_recording(p, bad);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("middle_sensor"), std::string::npos);
}

TEST_F(Readers, XsensCounterGaps) {
  const auto p = write("xs.txt",
                       "Acquisition frequency: 100 Hz\n"
                       "PacketCounter\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\tMag_X\tMag_Y\tMag_Z\n"
                       "0.0\t0\t0\t9.8\t0\t0\t0.1\t-0.6\t0\t-0.4\n"
                       "1.0\t0\t0\t9.8\t0\t0\t0.1\t-0.6\t0\t-0.4\n"
                       "4.0\t0\t0\t9.8\t0\t0\t0.1\t-0.6\t0\t-0.4\n");
  const Recording r = read_ok(p, "xsens-txt");
  ASSERT_EQ(r.samples.size(), 3u);
  EXPECT_DOUBLE_EQ(r.samples[2].t_s, 0.04);
  EXPECT_EQ(r.stats.gaps, 1u);
  EXPECT_DOUBLE_EQ(r.nominal_rate_hz, 100);
  EXPECT_TRUE(r.has_mag);
}

TEST_F(Readers, GenericCsvWithUnitsAndRate) {
  const auto p = write("gen.txt", "ax;ay;az;gx;gy;gz\n0;0;1;90;0;0\n0;0;1;0;0;0\n0;0;1;0;0;0\n");
  ReadOptions o;
  o.columns = "ax=0,ay=1,az=2,gx=3,gy=4,gz=5";
  o.accel_unit = "g";
  o.gyro_unit = "deg/s";
  o.rate_hz = 50;
  const Recording r = read_ok(p, "generic-csv", o);
  ASSERT_EQ(r.samples.size(), 3u);
  EXPECT_DOUBLE_EQ(r.samples[2].t_s, 2.0 / 50);
  EXPECT_NEAR(r.samples[0].accel_b.z, g0, 1e-12);
  EXPECT_NEAR(r.samples[0].gyro_b.x, core::kPi / 2, 1e-12);

  ReadOptions no_rate = o;
  no_rate.rate_hz = 0;
  EXPECT_FALSE(read_recording(p, no_rate).ok());
  ReadOptions bad_unit = o;
  bad_unit.gyro_unit = "rpm";
  EXPECT_FALSE(read_recording(p, bad_unit).ok());
}

// Bad input, the same for every text format: one error, or a cut-off last line dropped.
TEST_F(Readers, BadInputEveryFormat) {
  struct Layout {
    const char* format;
    std::string header;
    std::string row;  ///< a good row with time "T"
  };
  const std::vector<Layout> layouts = {
      {"xio-ngimu-csv",
       "Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),Accelerometer X (g),"
       "Accelerometer Y (g),Accelerometer Z (g)\n",
       "T,1,2,3,0,0,1"},
      {"microstrain-csv",
       "Time,d:scaledAccelX,d:scaledAccelY,d:scaledAccelZ,d:scaledGyroX,d:scaledGyroY,d:scaledGyroZ\n",
       "T,0,0,1,0,0,0"},
      {"xsens-txt", "Acquisition frequency: 100 Hz\nPacketCounter\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n",
       "T\t0\t0\t9.8\t0\t0\t0"},
      {"gaitmap-csv",
       ",left_sensor,left_sensor,left_sensor,left_sensor,left_sensor,left_sensor\n"
       ",acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z\n",
       "T,0,0,9.8,0,0,0"},
      {"footnav-csv",
       "t_s,accel_x_mps2,accel_y_mps2,accel_z_mps2,gyro_x_radps,gyro_y_radps,gyro_z_radps\n",
       "T,0,0,9.8,0,0,0"},
  };
  auto row = [](const std::string& r, const char* t) {
    std::string s = r;
    s.replace(s.find('T'), 1, t);
    return s + "\n";
  };
  for (const auto& L : layouts) {
    SCOPED_TRACE(L.format);
    ReadOptions o;
    o.format = L.format;
    const std::string base = std::string(L.format);
    const size_t data_line = size_t(std::count(L.header.begin(), L.header.end(), '\n')) + 1;
    // Header only.
    EXPECT_FALSE(read_recording(write(base + "_h", L.header), o).ok());
    // 0-byte file.
    auto empty = read_recording(write(base + "_0", ""), o);
    ASSERT_FALSE(empty.ok());
    EXPECT_NE(empty.error().message.find("empty"), std::string::npos) << empty.error().to_string();
    // Binary garbage.
    std::string junk(300, '\0');
    for (size_t i = 0; i < junk.size(); ++i) junk[i] = char((i * 73 + 11) & 0xff);
    EXPECT_FALSE(read_recording(write(base + "_bin", junk), o).ok());
    // Directory.
    EXPECT_FALSE(read_recording(dir_.string(), o).ok());
    // Missing field in the second data row.
    std::string cut_row = row(L.row, "0.02");
    cut_row = cut_row.substr(0, cut_row.find_last_of(",\t")) + "\n";
    auto miss = read_recording(write(base + "_m", L.header + row(L.row, "0.01") + cut_row), o);
    ASSERT_FALSE(miss.ok());
    EXPECT_EQ(miss.error().line, data_line + 1) << miss.error().to_string();
    // Non-numeric field.
    std::string word = row(L.row, "0.02");
    word.replace(word.size() - 2, 1, "x");
    auto nn = read_recording(write(base + "_n", L.header + row(L.row, "0.01") + word), o);
    ASSERT_FALSE(nn.ok());
    EXPECT_EQ(nn.error().line, data_line + 1);
    EXPECT_NE(nn.error().message.find("non-numeric"), std::string::npos) << nn.error().to_string();
    EXPECT_GT(nn.error().column, 0u);
    // Time going backwards (xsens: the counter).
    auto back = read_recording(write(base + "_b", L.header + row(L.row, "2") + row(L.row, "1")), o);
    ASSERT_FALSE(back.ok());
    EXPECT_EQ(back.error().line, data_line + 1);
    EXPECT_NE(back.error().message.find("backwards"), std::string::npos);
    // A last line cut off mid-write: kept rows, one warning naming the line.
    std::string partial = row(L.row, "3");
    partial = partial.substr(0, partial.size() / 2);
    auto cut = read_recording(write(base + "_c", L.header + row(L.row, "1") + row(L.row, "2") + partial), o);
    ASSERT_TRUE(cut.ok()) << cut.error().to_string();
    EXPECT_EQ(cut.value().samples.size(), 2u);
    EXPECT_EQ(cut.value().stats.dropped_lines, 1u);
    ASSERT_EQ(cut.value().stats.warnings.size(), 1u);
    EXPECT_NE(cut.value().stats.warnings[0].find(":" + std::to_string(data_line + 2) + ":"),
              std::string::npos)
        << cut.value().stats.warnings[0];
  }
}

TEST_F(Readers, MatFileProblems) {
  ReadOptions o;
  o.format = "pyshoe-mat";
  EXPECT_FALSE(read_recording(write("e.mat", ""), o).ok());
  auto r = read_recording(write("t.mat", "not a mat file at all"), o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("MATLAB"), std::string::npos);
}

TEST_F(Readers, UnknownFormatAndNames) {
  const auto names = format_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "xsens-txt"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "auto"), names.end());
  auto d = detect_format(write("u.csv", "a,b,c\n1,2,3\n"));
  EXPECT_FALSE(d.ok());
  ReadOptions o;
  o.format = "nope";
  auto r = read_recording(write("v.csv", "a\n"), o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("xio-ngimu-csv"), std::string::npos);
}

}  // namespace
}  // namespace footnav::io
