// stream_recording(): samples handed over in chunks while the file is scanned, the same
// samples and figures as read_recording(), and the same errors.
#include <string>
#include <vector>

#include "footnav/io/footnav_csv.hpp"
#include "footnav/io/read_recording.hpp"
#include "test_util.hpp"

namespace footnav::io {
namespace {

using StreamRecording = test::TempDir;

/// A footnav-csv walk at 100 Hz with a 2 s gap after row 9000 and repeats every 1000 rows.
std::string long_csv(size_t rows, size_t backwards_at = 0) {
  std::string s = "t_s,accel_x_mps2,accel_y_mps2,accel_z_mps2,gyro_x_radps,gyro_y_radps,gyro_z_radps\n";
  double t = 0;
  for (size_t i = 0; i < rows; ++i) {
    if (i > 0 && i % 1000 != 0) t += 0.01;  // every 1000th row repeats the time before it
    if (i == 9000) t += 2;
    const double shown = i == backwards_at && i > 0 ? t - 1 : t;
    s += std::to_string(shown) + "," + std::to_string(0.001 * double(i % 97)) + ",0,9.81,0.01,0,0\n";
  }
  return s;
}

TEST_F(StreamRecording, ChunksHoldTheSameSamplesAndFigures) {
  const std::string p = write("walk.csv", long_csv(20000));
  auto whole = read_recording(p);
  ASSERT_TRUE(whole.ok()) << whole.error().to_string();
  std::vector<core::ImuSample> got;
  size_t chunks = 0;
  auto streamed = stream_recording(p, {}, [&](const core::ImuSample* s, size_t n) {
    EXPECT_GE(n, 1u);
    EXPECT_LE(n, 4096u);
    got.insert(got.end(), s, s + n);
    ++chunks;
  });
  ASSERT_TRUE(streamed.ok()) << streamed.error().to_string();
  EXPECT_GE(chunks, 5u);  // 20000 samples: not handed over at the end in one piece
  const Recording& w = whole.value();
  const Recording& r = streamed.value();
  ASSERT_EQ(got.size(), w.samples.size());
  for (size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].t_s, w.samples[i].t_s) << i;
    ASSERT_EQ(got[i].accel_b.x, w.samples[i].accel_b.x) << i;
  }
  EXPECT_TRUE(r.samples.empty());
  EXPECT_EQ(r.format, "footnav-csv");
  EXPECT_NEAR(r.nominal_rate_hz, 100, 1e-6);
  EXPECT_EQ(r.nominal_rate_hz, w.nominal_rate_hz);
  EXPECT_EQ(r.stats.repeated_timestamps, 18u);  // rows 1000, 2000, ... but 9000 (the gap)
  EXPECT_EQ(r.stats.repeated_timestamps, w.stats.repeated_timestamps);
  EXPECT_EQ(r.stats.gaps, 1u);
  EXPECT_EQ(w.stats.gaps, 1u);
  EXPECT_NEAR(r.stats.max_dt_s, 2.0, 1e-9);
}

TEST_F(StreamRecording, AnErrorLateInTheFileIsTheSameError) {
  const std::string p = write("back.csv", long_csv(12000, 10000));
  auto whole = read_recording(p);
  ASSERT_FALSE(whole.ok());
  size_t delivered = 0;
  auto streamed = stream_recording(p, {}, [&](const core::ImuSample*, size_t n) { delivered += n; });
  ASSERT_FALSE(streamed.ok());
  EXPECT_EQ(streamed.error().to_string(), whole.error().to_string());
  EXPECT_EQ(streamed.error().line, 10002u);  // header + 10001st data row
  EXPECT_LE(delivered, 10000u);  // what came before is handed over; the caller drops it
}

TEST_F(StreamRecording, HeaderOnlyAndMissingFileAreErrors) {
  const std::string p = write("h.csv", "t_s,accel_x_mps2,accel_y_mps2,accel_z_mps2,gyro_x_radps,gyro_y_radps,gyro_z_radps\n");
  size_t calls = 0;
  auto fn = [&](const core::ImuSample*, size_t) { ++calls; };
  auto r = stream_recording(p, {}, fn);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().to_string().find("no data rows"), std::string::npos) << r.error().to_string();
  auto m = stream_recording(path("absent.csv"), {}, fn);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(calls, 0u);
}

}  // namespace
}  // namespace footnav::io
