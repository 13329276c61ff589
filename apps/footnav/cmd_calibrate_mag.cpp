// footnav calibrate-mag: magnetometer offsets and scales (paper Eq. 1, 2) from a recording in
// which the sensor was turned through many orientations.
#include <fmt/core.h>

#include <memory>

#include "commands.hpp"
#include "footnav/core/sensors/mag_calibration.hpp"
#include "json_output.hpp"
#include "reader_options.hpp"

namespace footnav::app {

namespace {

struct CalibrateArgs {
  std::string input;
  std::string output;
  double min_half_range_uT = 10;
  std::string model = "ellipsoid";
  io::ReadOptions read;
};

int run_calibrate(const CalibrateArgs& a) {
  auto rec = io::read_recording(a.input, a.read);
  if (!rec.ok()) {
    print_error(rec.error().to_string());
    return 1;
  }
  if (!rec.value().has_mag) {
    print_error(a.input + ": the recording has no magnetometer columns");
    return 1;
  }
  core::MagCalibrator calibrator({core::real(a.min_half_range_uT)});
  for (const core::ImuSample& s : rec.value().samples)
    if (s.has_mag) calibrator.update(s.mag_b);
  if (!calibrator.ready()) {
    const core::Vec3 lo = calibrator.minimum_uT(), hi = calibrator.maximum_uT();
    print_error(fmt::format(
        "{}: the sensor was not turned enough: half ranges {:.1f}, {:.1f}, {:.1f} uT, each must reach {:.1f} uT",
        a.input, (hi.x - lo.x) / 2, (hi.y - lo.y) / 2, (hi.z - lo.z) / 2, a.min_half_range_uT));
    return 1;
  }
  const bool ellipsoid = a.model == "ellipsoid";
  const core::MagCalibration cal = calibrator.calibration(
      ellipsoid ? core::MagCalibrationModel::kEllipsoid : core::MagCalibrationModel::kMinMax);
  if (ellipsoid && cal.soft_iron.m[0][0] == 1 && cal.soft_iron.m[0][1] == 0 && cal.offset_uT.x == 0) {
    print_error(a.input + ": the readings do not describe an ellipsoid (turn the sensor through more orientations)");
    return 1;
  }
  nlohmann::json doc = mag_calibration_json(cal);
  doc["samples"] = calibrator.samples();
  doc["model"] = a.model;
  doc["source"] = a.input;
  if (auto st = write_json_file(a.output, doc); !st.ok()) {
    print_error(st.error().to_string());
    return 1;
  }
  fmt::print("offset [{:.2f}, {:.2f}, {:.2f}] uT  scale [{:.4f}, {:.4f}, {:.4f}]  from {} samples -> {}\n",
             cal.offset_uT.x, cal.offset_uT.y, cal.offset_uT.z, cal.scale.x, cal.scale.y, cal.scale.z,
             calibrator.samples(), a.output);
  return 0;
}

}  // namespace

void add_calibrate_mag(CLI::App& app, int* status) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = app.add_subcommand("calibrate-mag", "Magnetometer offset and scale (paper Eq. 1, 2)");
  cmd->add_option("recording", args->input, "Recording of the sensor turned through many orientations")->required();
  cmd->add_option("-o,--output", args->output, "Calibration JSON")->required();
  cmd->add_option("--min-half-range", args->min_half_range_uT, "uT each axis must swing either side")
      ->capture_default_str();
  cmd->add_option("--model", args->model,
                  "minmax: paper Eq. (1, 2), per-axis offset and scale; ellipsoid: full soft-iron fit")
      ->check(CLI::IsMember({"minmax", "ellipsoid"}))
      ->capture_default_str();
  add_reader_options(cmd, &args->read);
  cmd->callback([args, status] { *status = run_calibrate(*args); });
}

}  // namespace footnav::app
