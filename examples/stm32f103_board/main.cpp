// The board loop of the paper's device: every 6 ms (the paper's fusion period) read the
// MPU-6050 and the HMC5883L over I2C, decode to SI units, push() into the tracker, and send
// each finished step over the UART as one line (the format `footnav stream` prints for a
// step). Built for the STM32F103C8 in CI; not run (qemu has no model of the sensors).
#include <cstdint>

#include "board.hpp"
#include "footnav/core/paper/paper_tracker.hpp"
#include "stm32f103.hpp"
#include "walk_record.hpp"

namespace {
constexpr uint8_t kMpuAddress = 0x68;  // AD0 low [RM 4.32]
constexpr uint8_t kHmcAddress = 0x1E;  // [DS, I2C]
constexpr uint32_t kPeriodMs = 6;      // paper: 6 ms per fusion step

// +-8 g, +-2000 deg/s, 1090 LSB/G (the simulator's defaults and the gait thresholds' basis).
constexpr footnav::fw::SensorConfig kConfig{0x10, 0x18, 0x20};

footnav::core::PaperTracker tracker;

void configure_sensors() {
  using namespace footnav::board;
  i2c1_write(kMpuAddress, 0x6B, 0x01);  // PWR_MGMT_1: awake, clock from the X gyro PLL
  i2c1_write(kMpuAddress, 0x1A, 0x03);  // CONFIG: DLPF 44 Hz, gyro output at 1 kHz
  i2c1_write(kMpuAddress, 0x19, 0x05);  // SMPLRT_DIV: 1 kHz / 6 = 166.7 Hz
  i2c1_write(kMpuAddress, footnav::core::mpu6050::kRegGyroConfig, kConfig.mpu_gyro_config);
  i2c1_write(kMpuAddress, footnav::core::mpu6050::kRegAccelConfig, kConfig.mpu_accel_config);
  i2c1_write(kHmcAddress, 0x00, 0x18);  // CRA: 75 Hz output, no averaging
  i2c1_write(kHmcAddress, footnav::core::hmc5883l::kRegConfigB, kConfig.hmc_config_b);
  i2c1_write(kHmcAddress, 0x02, 0x00);  // mode: continuous measurement
}
}  // namespace

int main() {
  using namespace footnav;
  board::clock_72mhz();
  board::systick_1khz();
  board::i2c1_init();
  board::usart1_init();
  configure_sensors();
  board::usart1_write("footnav board ready\n");

  uint32_t next_ms = board::millis();
  for (;;) {
    while (int32_t(board::millis() - next_ms) < 0) {
    }
    next_ms += kPeriodMs;
    fw::RawRecord r{};
    r.t_us = uint32_t(board::micros());  // wraps after 71 min; the tracker sees a gap once
    const bool imu_ok = board::i2c1_read(kMpuAddress, core::mpu6050::kRegAccelXoutH, r.mpu,
                                         core::mpu6050::kBurstBytes);
    if (!imu_ok) continue;  // no sample this period: the tracker bridges the gap by time
    if (!board::i2c1_read(kHmcAddress, core::hmc5883l::kRegDataXMsb, r.hmc,
                          core::hmc5883l::kDataBytes)) {
      r.hmc[0] = 0xF0;  // no field this time: mark as overflow (-4096), the tracker uses the gyro
      r.hmc[1] = 0x00;
    }
    const core::TrackerOutput out = tracker.push(fw::decode_record(r, kConfig));
    if (!out.step_ended) continue;
    const core::StepEvent& e = out.step;
    fw::Line line;
    line.text("{\"type\":\"step\",\"step\":").integer(e.index).text(",\"t_s\":").fixed(e.t_end_s, 3)
        .text(",\"x_m\":").fixed(e.p_end_w.x, 3).text(",\"y_m\":").fixed(e.p_end_w.y, 3)
        .text(",\"z_m\":").fixed(e.p_end_w.z, 3).text(",\"heading_rad\":").fixed(e.heading_rad, 4)
        .text(",\"height_class\":").integer(e.height_class).text("}");
    board::usart1_write(line.finish());
  }
}
