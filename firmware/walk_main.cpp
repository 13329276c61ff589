// The walk image: every sample of the embedded walk (generated at build time from the
// simulator) is decoded and pushed through the tracker; the step events, the final pose and
// the cost per sample go out over semihosting. tests/firmware compares them with the host.
// Gait analysis runs beside the ESKF only: its poses are final when it gives them. The paper
// method's swing poses are provisional until the swing ends (then corrected backwards); the
// host holds them until then, the device would need a second copy of each swing's poses, so
// strides measured beside it here would differ from the host's (walk_loop.hpp, WalkGait).
#include <cstdint>

#include "board.hpp"
#include "device_float_check.hpp"
#include "footnav/core/paper/paper_tracker.hpp"
#include "tracker_report.hpp"
#include "walk_table.inc"  // kWalkConfig, kWalk[], kWalkSamples (generated)
#if defined(FOOTNAV_FW_HAVE_ESKF)
#include "footnav/core/eskf/eskf_tracker.hpp"
#endif

namespace {
footnav::core::PaperTrackerSettings adaptive_settings() {
  footnav::core::PaperTrackerSettings s;
  s.adaptive_stance = true;  // method "paper-adaptive"
  return s;
}
footnav::core::PaperTracker paper;
footnav::core::PaperTracker paper_adaptive(adaptive_settings());
#if defined(FOOTNAV_FW_HAVE_ESKF)
// Each ESKF with the gyro's range of the configuration the walk is decoded with.
footnav::core::EskfTrackerSettings walk_settings() {
  footnav::core::EskfTrackerSettings s;
  s.gate.gyro_full_scale_rad_s = footnav::fw::gyro_range_rad_s(kWalkConfig);
  return s;
}
footnav::core::EskfTrackerSettings without_contact_settings() {
  footnav::core::EskfTrackerSettings s = walk_settings();
  s.use_rolling_contact = false;  // the ESKF before the contact updates became its default
  s.use_yaw_rate_update = false;
  return s;
}
footnav::core::EskfTrackerSettings device_settings() {
  footnav::core::EskfTrackerSettings s = walk_settings();
  // The default with the covariance propagated every third sample at 166.7 Hz (docs/eskf.md,
  // "Cost on the device": on the host no group of the manifest loses more than 3.5 %).
  s.filter.covariance_interval_s = footnav::core::real(0.018);
  return s;
}
footnav::core::EskfTracker eskf(walk_settings());
footnav::fw::WalkGait gait;
footnav::core::EskfTracker eskf_without_contact(without_contact_settings());
footnav::fw::WalkGait gait_without_contact;
footnav::core::EskfTracker eskf_device(device_settings());
footnav::fw::WalkGait gait_device;
#endif
}  // namespace

int main() {
  using namespace footnav::fw;
  cycle_counter_start();
  const uint32_t ipt = instructions_per_1024_ticks();
  Line().text("footnav-fw walk samples=").integer(kWalkSamples).text(" real_bytes=")
      .integer(sizeof(footnav::core::real)).text(" instr_per_1024_ticks=").integer(ipt).send();
  check_device_float(ipt);
  run_walk("paper", paper, kWalk, kWalkSamples, kWalkConfig, ipt);
  run_walk("paper-adaptive", paper_adaptive, kWalk, kWalkSamples, kWalkConfig, ipt);
#if defined(FOOTNAV_FW_HAVE_ESKF)
  run_walk("eskf", eskf, kWalk, kWalkSamples, kWalkConfig, ipt, &gait);
  run_walk("eskf-without-contact", eskf_without_contact, kWalk, kWalkSamples, kWalkConfig, ipt, &gait_without_contact);
  run_walk("eskf-device", eskf_device, kWalk, kWalkSamples, kWalkConfig, ipt, &gait_device);
#endif
  Line().text("stack_peak_bytes=").integer(stack_used_bytes()).send();
  Line().text("end").send();
  return 0;
}
