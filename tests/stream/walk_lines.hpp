// A short simulated walk as the device would send it: raw counts lines, plus what the
// paper's tracker makes of those same lines offline (the reference for the live run).
#pragma once

#include <string>
#include <vector>

#include "footnav/core/math/conventions.hpp"
#include "footnav/core/paper/paper_tracker.hpp"
#include "footnav/io/raw_counts_csv.hpp"
#include "footnav/sim/simulate.hpp"

namespace footnav::test {

struct DeviceWalk {
  io::RawCountsConfig config;
  double rate_hz = 0;
  std::vector<std::string> lines;    ///< data lines, no '\n'
  std::vector<double> t_s;           ///< each line's time as decoded
  std::vector<core::StepEvent> steps;  ///< the offline tracker's steps
  std::vector<size_t> step_line;     ///< the line at which each step was emitted offline
  std::vector<bool> stance;          ///< each line's stance flag offline
};

/// ~13 s: 2 s standing (the simulator needs it), 4 strides east, a left turn of 2 strides, 1 stride, 1 s standing.
inline DeviceWalk make_device_walk(uint64_t seed = 3) {
  sim::WalkPlan plan;
  plan.stand(2.0).straight(4).turn(core::kPi / 2, 2).straight(1).stand(1.0);
  const auto sim = sim::simulate(plan, seed);
  DeviceWalk w;
  if (!sim.ok()) return w;
  w.rate_hz = sim.simulation.rate_hz;
  io::RawCountsParser parser(w.config);
  core::PaperTracker tracker;
  for (const auto& s : sim.simulation.samples) {
    w.lines.push_back(io::format_raw_counts_line(s, w.config));
    core::ImuSample d;
    parser.parse(w.lines.back(), &d, nullptr);
    w.t_s.push_back(d.t_s);
    const auto out = tracker.push(d);
    w.stance.push_back(out.pose.stance);
    if (out.step_ended) {
      w.steps.push_back(out.step);
      w.step_line.push_back(w.lines.size() - 1);
    }
  }
  return w;
}

}  // namespace footnav::test
