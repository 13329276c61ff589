// The size images: the same loop with and without a tracker, so that the difference of the
// two is the tracker alone (its code, the soft-float and libm routines it pulls in, its
// state). FOOTNAV_FW_TRACKER selects: 0 none (baseline), 1 paper method, 2 eskf, 3 eskf with
// the gait analysis beside it on its poses (minus image 2: the gait analyzer alone). Run under
// qemu, each prints its stack high-water mark. Inputs are volatile so nothing folds away.
#include <cstdint>

#include "board.hpp"
#include "walk_record.hpp"
#if FOOTNAV_FW_TRACKER == 1
#include "footnav/core/paper/paper_tracker.hpp"
#elif FOOTNAV_FW_TRACKER == 2 || FOOTNAV_FW_TRACKER == 3
#include "footnav/core/eskf/eskf_tracker.hpp"
#endif
#if FOOTNAV_FW_TRACKER == 3
#include "footnav/core/gait/gait_analyzer.hpp"
#endif

namespace {
volatile uint8_t g_mpu[footnav::core::mpu6050::kBurstBytes] = {0, 0, 0, 0, 0x10, 0, 0, 0,
                                                               0, 0, 0, 0, 0, 0};
volatile uint8_t g_hmc[footnav::core::hmc5883l::kDataBytes] = {0, 200, 0xFF, 0x10, 0, 0};
volatile float g_sink;
#if FOOTNAV_FW_TRACKER == 1
footnav::core::PaperTracker tracker;
#elif FOOTNAV_FW_TRACKER == 2 || FOOTNAV_FW_TRACKER == 3
footnav::core::EskfTracker tracker;
#endif
#if FOOTNAV_FW_TRACKER == 3
footnav::core::GaitAnalyzer gait;
#endif
}  // namespace

int main() {
  using namespace footnav::fw;
  const SensorConfig config{0x10, 0x18, 0x20};  // +-8 g, +-2000 deg/s, 1090 LSB/G
  RawRecord r{};
  for (uint32_t i = 0; i < 1000; ++i) {
    r.t_us = i * 6000u;
    for (int k = 0; k < footnav::core::mpu6050::kBurstBytes; ++k) r.mpu[k] = g_mpu[k];
    for (int k = 0; k < footnav::core::hmc5883l::kDataBytes; ++k) r.hmc[k] = g_hmc[k];
    if (i >= 300 && i < 400) r.mpu[8] = 0x20;  // a 0.6 s rotation about x: one swing
    const footnav::core::ImuSample s = decode_record(r, config);
#if FOOTNAV_FW_TRACKER
    const auto out = tracker.push(s);
    g_sink = out.pose.p_w.x + float(out.step_ended);
#if FOOTNAV_FW_TRACKER == 3
    if (gait.update(s, out.pose)) g_sink = gait.stride().parameters.stride_length_m;
#endif
#else
    g_sink = s.accel_b.x + s.gyro_b.x + s.mag_b.x;
#endif
  }
  Line().text("stack_peak_bytes=").integer(stack_used_bytes()).send();
  return 0;
}
