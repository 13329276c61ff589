// A walk's strides summarised: per walking bout and over the whole walk, the mean, standard
// deviation and coefficient of variation of every stride parameter; and the JSON document of
// `footnav gait` (docs/gait.md) and of Python's footnav.gait, from one writer.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "footnav/core/gait/gait_analyzer.hpp"

namespace footnav::pipeline {

struct ParameterStats {
  std::string name;  ///< as core::visit_stride names it
  uint32_t n = 0;    ///< strides with a value (the first of a bout has no stride time)
  double mean = 0;
  double sd = 0;     ///< sample standard deviation (n - 1); 0 for one value
  double cv = 0;     ///< sd / |mean|
};

struct BoutSummary {
  uint32_t bout = 0;  ///< 1-based; 0: the whole walk
  uint32_t strides = 0;      ///< not counting the turn pivots
  uint32_t turn_pivots = 0;  ///< rows that are a turn's pivot, no stride (not in the parameters)
  double t_start_s = 0;  ///< s, mid-stance before its first stride
  double t_end_s = 0;    ///< s, initial contact of its last stride
  std::vector<ParameterStats> parameters;
};

/// True for the names of visit_stride that are parameters (not the stride's number, bout,
/// event times or sample indices).
bool is_stride_parameter(const std::string& name);

/// One summary per bout, in order, then the whole walk's (bout 0) last. Empty without strides.
std::vector<BoutSummary> summarize_gait(const std::vector<core::MeasuredStride>& strides);

/// {"strides": [{name: value}], "bouts": [...], "walk": {...}}: NaN as null.
nlohmann::json gait_json(const std::vector<core::MeasuredStride>& strides);

}  // namespace footnav::pipeline
