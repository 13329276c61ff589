#include "footnav/pipeline/summary_json.hpp"

namespace footnav::pipeline {

nlohmann::json faults_json(const core::TrackerFaults& faults) {
  nlohmann::json j = nlohmann::json::object();
  core::visit_faults(faults, [&j](const char* name, uint32_t n) { j[name] = n; });
  return j;
}

nlohmann::json summary_json(const Summary& s) {
  nlohmann::json j;
  j["method"] = s.method;
  j["smooth"] = s.smooth;
  j["samples"] = s.samples;
  j["duration_s"] = s.duration_s;
  j["steps"] = s.steps;
  j["distance_2d_m"] = s.distance_2d_m;
  j["final_position_m"] = {s.final_position_m[0], s.final_position_m[1], s.final_position_m[2]};
  j["return_error_2d_m"] = s.return_error_2d_m;
  j["return_error_3d_m"] = s.return_error_3d_m;
  j["faults"] = faults_json(s.faults);
  j["short_swings"] = s.short_swings;
  j["in_place_swings"] = s.in_place_swings;
  j["clipped_rates"] = s.clipped_rates;
  j["c1_segments"] = s.c1_segments;
  j["c2_segments"] = s.c2_segments;
  return j;
}

}  // namespace footnav::pipeline
