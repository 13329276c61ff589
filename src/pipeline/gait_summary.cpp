#include "footnav/pipeline/gait_summary.hpp"

#include <cmath>
#include <map>

namespace footnav::pipeline {

namespace {

BoutSummary summarize(uint32_t bout, const std::vector<const core::MeasuredStride*>& strides) {
  BoutSummary b;
  b.bout = bout;
  for (const core::MeasuredStride* s : strides) (s->events.turn_pivot ? b.turn_pivots : b.strides) += 1;
  if (strides.empty()) return b;
  b.t_start_s = strides.front()->events.t_ms_s;
  b.t_end_s = strides.back()->events.t_ic_s;
  // Which of visit_stride's fields is which parameter's column, named once.
  std::vector<int> column;
  core::visit_stride(strides.front()->events, strides.front()->parameters, [&](const char* name, double) {
    column.push_back(is_stride_parameter(name) ? int(b.parameters.size()) : -1);
    if (column.back() >= 0) b.parameters.push_back({name});
  });
  std::vector<std::vector<double>> values(b.parameters.size());
  for (const core::MeasuredStride* s : strides) {
    if (s->events.turn_pivot) continue;  // no stride
    size_t field = 0;
    core::visit_stride(s->events, s->parameters, [&](const char*, double v) {
      const int k = column[field++];
      if (k >= 0 && std::isfinite(v)) values[size_t(k)].push_back(v);
    });
  }
  for (size_t k = 0; k < values.size(); ++k) {
    ParameterStats& p = b.parameters[k];
    const std::vector<double>& v = values[k];
    p.n = uint32_t(v.size());
    if (v.empty()) {
      p.mean = p.sd = p.cv = NAN;
      continue;
    }
    double sum = 0;
    for (double x : v) sum += x;
    p.mean = sum / double(v.size());
    double ss = 0;
    for (double x : v) ss += (x - p.mean) * (x - p.mean);
    p.sd = v.size() > 1 ? std::sqrt(ss / double(v.size() - 1)) : 0.0;
    p.cv = p.mean != 0 ? p.sd / std::fabs(p.mean) : NAN;
  }
  return b;
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json bout_json(const BoutSummary& b) {
  nlohmann::json j;
  j["bout"] = b.bout;
  j["strides"] = b.strides;
  j["turn_pivots"] = b.turn_pivots;
  j["t_start_s"] = b.t_start_s;
  j["t_end_s"] = b.t_end_s;
  nlohmann::json params = nlohmann::json::object();
  for (const ParameterStats& p : b.parameters)
    params[p.name] = {{"n", p.n}, {"mean", number(p.mean)}, {"sd", number(p.sd)}, {"cv", number(p.cv)}};
  j["parameters"] = params;
  return j;
}

}  // namespace

bool is_stride_parameter(const std::string& name) {
  if (name == "stride" || name == "bout" || name == "turn_pivot") return false;
  if (name.rfind("t_", 0) == 0) return false;
  return name.size() < 7 || name.compare(name.size() - 7, 7, "_sample") != 0;
}

std::vector<BoutSummary> summarize_gait(const std::vector<core::MeasuredStride>& strides) {
  std::vector<BoutSummary> out;
  if (strides.empty()) return out;
  std::map<uint32_t, std::vector<const core::MeasuredStride*>> by_bout;
  std::vector<const core::MeasuredStride*> all;
  for (const core::MeasuredStride& s : strides) {
    by_bout[s.parameters.bout].push_back(&s);
    all.push_back(&s);
  }
  for (const auto& [bout, list] : by_bout) out.push_back(summarize(bout, list));
  out.push_back(summarize(0, all));
  return out;
}

nlohmann::json gait_json(const std::vector<core::MeasuredStride>& strides) {
  nlohmann::json doc;
  nlohmann::json rows = nlohmann::json::array();
  for (const core::MeasuredStride& s : strides) {
    nlohmann::json row = nlohmann::json::object();
    core::visit_stride(s.events, s.parameters, [&row](const char* name, double v) { row[name] = number(v); });
    rows.push_back(row);
  }
  doc["strides"] = rows;
  doc["bouts"] = nlohmann::json::array();
  doc["walk"] = nullptr;
  for (const BoutSummary& b : summarize_gait(strides)) {
    if (b.bout == 0)
      doc["walk"] = bout_json(b);
    else
      doc["bouts"].push_back(bout_json(b));
  }
  return doc;
}

}  // namespace footnav::pipeline
