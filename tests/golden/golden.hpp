// Change-indication files: every step and a decimated trajectory of every method on fixed
// inputs, as text with fixed precision, so that any numeric change of an estimator shows up
// as a diff of tests/golden/<case>.txt. `make golden` rewrites them (write_golden.cpp);
// golden_test.cpp regenerates them in memory and compares.
#pragma once

#include <string>
#include <vector>

namespace footnav::golden {

struct Case {
  std::string name;       ///< file stem: tests/golden/<name>.txt
  std::string scenario;   ///< a simulated paper experiment, or empty
  std::string recording;  ///< a manifest id of the shared recordings, or empty
};

/// The paper's five simulated experiments, then one short real recording per reader format.
const std::vector<Case>& cases();

struct Text {
  std::string text;
  std::string error;  ///< empty on success
};

/// The file's text for one case. data_dir (the shared recordings) is read by real cases only.
Text generate(const Case& c, const std::string& data_dir);

/// Formats of the manifest that no real case covers (the case list should cover every one),
/// or an error in *error.
std::vector<std::string> uncovered_formats(const std::string& data_dir, std::string* error);

}  // namespace footnav::golden
