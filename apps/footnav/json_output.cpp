#include "json_output.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "footnav/io/atomic_file.hpp"
#include "footnav/pipeline/summary_json.hpp"

namespace footnav::app {

io::Status write_json_file(const std::string& path, const nlohmann::json& doc) {
  auto writer = io::AtomicFileWriter::open(path);
  if (!writer.ok()) return writer.error();
  writer.value().write(doc.dump(2));
  writer.value().put('\n');
  return writer.value().commit();
}

nlohmann::json summary_json(const pipeline::Summary& s, const io::ReadStats* stats) {
  nlohmann::json j = pipeline::summary_json(s);
  if (stats) {
    j["input"] = {{"repeated_timestamps", stats->repeated_timestamps},
                  {"gaps", stats->gaps},
                  {"max_dt_s", stats->max_dt_s},
                  {"nan_fields", stats->nan_fields},
                  {"saturated_samples", stats->saturated_samples},
                  {"dropped_lines", stats->dropped_lines}};
  }
  return j;
}

nlohmann::json mag_calibration_json(const core::MagCalibration& c) {
  nlohmann::json soft = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) soft.push_back({c.soft_iron.m[i][0], c.soft_iron.m[i][1], c.soft_iron.m[i][2]});
  return {{"offset_uT", {c.offset_uT.x, c.offset_uT.y, c.offset_uT.z}},
          {"scale", {c.scale.x, c.scale.y, c.scale.z}},
          {"soft_iron", soft},
          {"formula", "mag_calibrated = soft_iron * ((mag_raw + offset_uT) * scale)"}};
}

io::Result<core::MagCalibration> read_mag_calibration(const std::string& path) {
  std::ifstream in(path);
  if (!in) return io::IoError{path, 0, 0, "cannot open the magnetometer calibration file"};
  std::stringstream buf;
  buf << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(buf.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object())
    return io::IoError{path, 0, 0, "expected a JSON object with offset_uT and scale"};
  core::MagCalibration cal;
  const char* keys[2] = {"offset_uT", "scale"};
  core::Vec3* dst[2] = {&cal.offset_uT, &cal.scale};
  for (int k = 0; k < 2; ++k) {
    const auto it = j.find(keys[k]);
    if (it == j.end() || !it->is_array() || it->size() != 3)
      return io::IoError{path, 0, 0, std::string("expected \"") + keys[k] + "\": [x, y, z]"};
    for (int i = 0; i < 3; ++i) {
      if (!(*it)[i].is_number() || !std::isfinite((*it)[i].get<double>()))
        return io::IoError{path, 0, 0, std::string("\"") + keys[k] + "\" must hold three finite numbers"};
      (*dst[k])[i] = (*it)[i].get<double>();
    }
  }
  if (const auto it = j.find("soft_iron"); it != j.end()) {
    const bool shape = it->is_array() && it->size() == 3;
    for (int i = 0; shape && i < 3; ++i) {
      const auto& row = (*it)[i];
      if (!row.is_array() || row.size() != 3)
        return io::IoError{path, 0, 0, "\"soft_iron\" must be a 3 x 3 array of numbers"};
      for (int k = 0; k < 3; ++k) {
        if (!row[k].is_number() || !std::isfinite(row[k].get<double>()))
          return io::IoError{path, 0, 0, "\"soft_iron\" must hold finite numbers"};
        cal.soft_iron.m[i][k] = row[k].get<double>();
      }
    }
    if (!shape) return io::IoError{path, 0, 0, "\"soft_iron\" must be a 3 x 3 array of numbers"};
  }
  return cal;
}

}  // namespace footnav::app
