// Runs a tracker over raw records and reports each step, the final pose and the cost.
// Lines (integers and fixed point, no printf):
//   begin <name>
//   step <index> <t_end_s> <x_m> <y_m> <z_m> <heading_rad> <height_class>
//   final <t_s> <x_m> <y_m> <z_m> <yaw_rad> <steps>
//   cost <name> instr_per_sample=<mean> instr_max=<max> samples=<n>
#pragma once

#include <cstdint>

#include "board.hpp"
#include "walk_loop.hpp"
#include "walk_record.hpp"

namespace footnav::fw {

/// The "step" line of a step that became final.
inline void report_step(const core::StepEvent& e) {
  Line().text("step ").integer(e.index).text(" ").fixed(e.t_end_s, 6).text(" ")
      .fixed(e.p_end_w.x, 6).text(" ").fixed(e.p_end_w.y, 6).text(" ").fixed(e.p_end_w.z, 6)
      .text(" ").fixed(e.heading_rad, 6).text(" ").integer(e.height_class).send();
}

template <class Tracker>
void run_walk(const char* name, Tracker& tracker, const RawRecord* records, uint32_t n,
              const SensorConfig& config, uint32_t instr_per_1024_ticks) {
  Line().text("begin ").text(name).send();
  uint64_t ticks_total = 0;
  uint32_t ticks_max = 0;
  const core::Pose last = walk_loop(
      tracker, n,
      [&](uint32_t i) {
        const core::ImuSample s = decode_record(records[i], config);
        const uint32_t t0 = cycle_counter_now();
        const auto out = tracker.push(s);
        const uint32_t dt = ticks_between(t0, cycle_counter_now());
        ticks_total += dt;
        if (dt > ticks_max) ticks_max = dt;
        return out;
      },
      report_step);
  const core::Euler att = last.q_b_to_w.to_euler();
  Line().text("final ").fixed(last.t_s, 6).text(" ").fixed(last.p_w.x, 6).text(" ")
      .fixed(last.p_w.y, 6).text(" ").fixed(last.p_w.z, 6).text(" ").fixed(att.yaw, 6).text(" ")
      .integer(last.step).send();
  const uint64_t scale = instr_per_1024_ticks;
  Line().text("cost ").text(name).text(" instr_per_sample=")
      .integer(n ? int64_t(ticks_total * scale / 1024 / n) : 0).text(" instr_max=")
      .integer(int64_t(uint64_t(ticks_max) * scale / 1024)).text(" samples=").integer(n).send();
}

}  // namespace footnav::fw
