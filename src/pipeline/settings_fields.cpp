// `--set NAME=VALUE` on the command line: the field of settings_fields.hpp's list, parsed by type.
#include "footnav/pipeline/settings_fields.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace footnav::pipeline {

namespace {

template <class E>
std::string enum_choices(const std::vector<std::pair<const char*, E>>& table) {
  std::string names;
  for (const auto& p : table) names += std::string(names.empty() ? "" : ", ") + p.first;
  return names;
}

struct TextSetter {
  const std::string& name;
  const std::string& value;
  bool found = false;
  std::string error;

  bool mine(const std::string& field) {
    if (field != name) return false;
    found = true;
    return true;
  }
  void operator()(const std::string& field, core::real& f) {
    if (!mine(field)) return;
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(v))
      error = "--set " + name + ": expected a finite number, got \"" + value + "\"";
    else
      f = core::real(v);
  }
  void operator()(const std::string& field, bool& f) {
    if (!mine(field)) return;
    if (value == "true") f = true;
    else if (value == "false") f = false;
    else error = "--set " + name + ": expected true or false, got \"" + value + "\"";
  }
  template <class E>
  void set_enum(const std::string& field, E& f, const std::vector<std::pair<const char*, E>>& table) {
    if (!mine(field)) return;
    for (const auto& [n, e] : table)
      if (value == n) {
        f = e;
        return;
      }
    error = "--set " + name + ": expected one of " + enum_choices(table) + ", got \"" + value + "\"";
  }
  void operator()(const std::string& field, core::CompassOutlierPolicy& f) { set_enum(field, f, kPolicies); }
  void operator()(const std::string& field, core::ZeroVelocityStatistic& f) { set_enum(field, f, kStatistics); }
};

struct TextGetter {
  std::vector<std::pair<std::string, std::string>>* out;
  void operator()(const std::string& field, core::real& f) const {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", double(f));
    out->emplace_back(field, buf);
  }
  void operator()(const std::string& field, bool& f) const { out->emplace_back(field, f ? "true" : "false"); }
  template <class E>
  void name_of(const std::string& field, E f, const std::vector<std::pair<const char*, E>>& table) const {
    for (const auto& [n, e] : table)
      if (e == f) out->emplace_back(field, n);
  }
  void operator()(const std::string& field, core::CompassOutlierPolicy& f) const { name_of(field, f, kPolicies); }
  void operator()(const std::string& field, core::ZeroVelocityStatistic& f) const { name_of(field, f, kStatistics); }
};

}  // namespace

std::vector<std::pair<std::string, std::string>> settings_text(TrackOptions options) {
  std::vector<std::pair<std::string, std::string>> out;
  const MethodInfo* m = find_method(options.method);
  if (m == nullptr) return out;
  TextGetter getter{&out};
  if (m->settings == SettingsKind::kEskf)
    visit(options.eskf, getter);
  else
    visit(options.paper, getter);
  return out;
}

std::string set_assignment(const std::string& name_value, TrackOptions* options) {
  const size_t eq = name_value.find('=');
  if (eq == std::string::npos || eq == 0) return "--set " + name_value + ": expected NAME=VALUE";
  return set_field(name_value.substr(0, eq), name_value.substr(eq + 1), options);
}

std::string set_field(const std::string& name, const std::string& value, TrackOptions* options) {
  const MethodInfo* m = find_method(options->method);
  if (m == nullptr) return "unknown method \"" + options->method + "\"";
  if (name == "stance") {
    if (value == "detector") options->stance = StanceSource::kDetector;
    else if (value == "labels") options->stance = StanceSource::kLabels;
    else return "--set stance=" + value + ": expected detector or labels";
    return "";
  }
  TextSetter setter{name, value, false, {}};
  if (m->settings == SettingsKind::kEskf)
    visit(options->eskf, setter);
  else
    visit(options->paper, setter);
  if (!setter.found)
    return "--set " + name + ": not a setting of method " + options->method +
           " (footnav track --list-settings lists them)";
  return setter.error;
}

}  // namespace footnav::pipeline
