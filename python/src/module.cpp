// The Python module footnav._core (docs/python.md): numpy in, numpy out. The batch calls run
// the C++ pipeline on the whole arrays with the GIL released; nothing calls back into Python
// per sample.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "arrays.hpp"
#include "gait.hpp"
#include "footnav/eval/manifest.hpp"
#include "footnav/eval/results.hpp"
#include "footnav/eval/run_manifest.hpp"
#include "footnav/io/read_recording.hpp"
#include "footnav/pipeline/track.hpp"
#include "footnav/report/map_collector.hpp"
#include "footnav/io/geo.hpp"
#include "manifest.hpp"
#include "pair.hpp"
#include "results.hpp"
#include "settings.hpp"
#include "stream.hpp"

namespace py = pybind11;
using namespace footnav;
using namespace footnav::python;

namespace {

pipeline::TrackOptions options_of(const std::string& method, const py::kwargs& settings) {
  pipeline::TrackOptions options;
  options.method = method;
  apply_settings(settings, &options);
  return options;
}

pipeline::TrackResult run_track(const std::vector<core::ImuSample>& samples,
                                const pipeline::TrackOptions& options) {
  pipeline::TrackResult r;
  {
    py::gil_scoped_release release;
    r = pipeline::track(samples, options);
  }
  if (!r.error.empty()) throw py::value_error(r.error);
  return r;
}

/// The map files of a track, as `footnav track --geojson/--gpx --origin` writes them. origin:
/// "LAT,LON[,NORTH_DEG]" or a tuple of those numbers.
struct MapRequest {
  std::string geojson, gpx;
  io::MapOrigin origin;
  double start_utc_s = 0;
  std::string name;
  bool wanted() const { return !geojson.empty() || !gpx.empty(); }
};

MapRequest map_request(py::handle geojson, py::handle gpx, py::handle origin, double start_utc_s,
                       const std::string& name) {
  MapRequest m;
  if (!geojson.is_none()) m.geojson = py::cast<std::string>(py::str(geojson));
  if (!gpx.is_none()) m.gpx = py::cast<std::string>(py::str(gpx));
  m.start_utc_s = start_utc_s;
  m.name = name;
  if (!m.wanted()) return m;
  if (origin.is_none()) throw py::value_error("geojson and gpx need origin=(lat_deg, lon_deg[, north_deg])");
  std::string text;
  if (py::isinstance<py::str>(origin)) {
    text = py::cast<std::string>(origin);
  } else {
    for (py::handle v : origin) {
      char number[32];
      std::snprintf(number, sizeof number, "%.17g", py::cast<double>(v));
      text += (text.empty() ? "" : ",") + std::string(number);
    }
  }
  std::string error;
  if (!io::parse_map_origin(text, &m.origin, &error)) throw py::value_error("origin: " + error);
  return m;
}

void write_maps_of(const pipeline::TrackResult& r, const MapRequest& m) {
  if (!m.wanted()) return;
  report::MapCollector maps;
  for (const core::Pose& p : r.poses) maps.pose(p);
  for (const core::StepEvent& s : r.steps) maps.step(s);
  if (io::Status st = report::write_maps(maps.finish(m.name, m.start_utc_s), m.origin, m.geojson, m.gpx); !st.ok())
    throw py::value_error(st.error().to_string());
}

PyTrackResult track(py::handle t, py::handle accel, py::handle gyro, py::handle mag,
                    const std::string& method, bool check_finite, py::handle geojson, py::handle gpx,
                    py::handle origin, double start_utc_s, const std::string& map_name,
                    const py::kwargs& settings) {
  const pipeline::TrackOptions options = options_of(method, settings);
  const MapRequest maps = map_request(geojson, gpx, origin, start_utc_s, map_name);
  // The tracker reads the arrays in place: no vector of samples is built.
  const SampleArrays arrays(t, accel, gyro, mag, check_finite);
  pipeline::TrackResult r;
  {
    py::gil_scoped_release release;
    r = pipeline::track(arrays.size(), [&arrays](size_t i, core::ImuSample* s) { arrays.at(i, s); }, options);
  }
  if (!r.error.empty()) throw py::value_error(r.error);
  write_maps_of(r, maps);
  return make_result(method, std::move(r.poses), r.steps, r.summary);
}

/// footnav.gait on arrays: the strides of pipeline::track with gait analysis on, and the bout
/// and walk summaries, as `footnav gait` computes them.
py::dict gait(py::handle t, py::handle accel, py::handle gyro, py::handle mag, const std::string& method,
              bool check_finite, const py::kwargs& settings) {
  pipeline::TrackOptions options = options_of(method, settings);
  options.gait = true;
  const SampleArrays arrays(t, accel, gyro, mag, check_finite);
  pipeline::TrackResult r;
  {
    py::gil_scoped_release release;
    r = pipeline::track(arrays.size(), [&arrays](size_t i, core::ImuSample* s) { arrays.at(i, s); }, options);
  }
  if (!r.error.empty()) throw py::value_error(r.error);
  return gait_dict(r.strides);
}

/// For bench_overhead.py: seconds of pipeline::track alone on these samples (converted first,
/// untimed), to set against the whole footnav.track call.
double core_seconds(py::handle t, py::handle accel, py::handle gyro, py::handle mag,
                    const std::string& method, const py::kwargs& settings) {
  const pipeline::TrackOptions options = options_of(method, settings);
  const std::vector<core::ImuSample> samples = samples_from_arrays(t, accel, gyro, mag, false);
  const auto start = std::chrono::steady_clock::now();
  const pipeline::TrackResult r = run_track(samples, options);
  const auto stop = std::chrono::steady_clock::now();
  (void)r;
  return std::chrono::duration<double>(stop - start).count();
}

PyRecording read_file(const std::string& path, const std::string& format, const std::optional<std::string>& sensor,
                 const std::string& columns, const std::string& accel_unit, const std::string& gyro_unit,
                 const std::string& mag_unit, double rate_hz, double time_scale) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw py::value_error(path + ": no such file");
  io::ReadOptions o;
  o.format = format;
  o.sensor = sensor.value_or("");
  o.columns = columns;
  o.accel_unit = accel_unit;
  o.gyro_unit = gyro_unit;
  o.mag_unit = mag_unit;
  o.rate_hz = rate_hz;
  o.time_scale = time_scale;
  io::Result<io::Recording> rec = [&] {
    py::gil_scoped_release release;
    return io::read_recording(path, o);
  }();
  if (!rec.ok()) throw py::value_error(rec.error().to_string());
  return make_recording(path, rec.value());
}

py::object evaluate(const std::string& manifest_path, const std::string& method, unsigned jobs) {
  check_method(method);
  const eval::Result<eval::Manifest> m = eval::read_manifest(manifest_path);
  if (!m) throw py::value_error(m.error);
  std::string text;
  {
    py::gil_scoped_release release;
    text = eval::to_json_text(eval::run_manifest(m.value, method, jobs));
  }
  // The very document `footnav eval --json` writes, parsed.
  return py::module_::import("json").attr("loads")(text);
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "footnav: foot-mounted IMU tracking (Zheng & Peng 2016 and a ZUPT-aided ESKF), C++ core.";
  register_step_dtype();
  m.attr("STEP_DTYPE") = py::dtype::of<StepRecord>();
  m.attr("METHODS") = py::cast(pipeline::method_names());
  m.attr("DEFAULT_METHOD") = pipeline::default_method();
  m.def("methods", [] { return pipeline::method_names(); },
        "The tracking methods, the default (the most accurate causal method) first: the list of "
        "`footnav track --list-methods`.");
  m.def("method_descriptions", [] {
        py::dict d;
        for (const pipeline::MethodInfo& mi : pipeline::methods())
          d[py::str(std::string(mi.name))] = std::string(mi.description);
        return d;
      }, "{name: one-line description} of every method, in the order of methods().");
  m.attr("FORMATS") = py::cast(io::format_names());

  py::class_<PyTrackResult>(m, "TrackResult", R"doc(
A tracked recording, one row per input sample:
  t (N,) s; position (N, 3) m, ENU, origin at the first sample; velocity (N, 3) m/s, ENU;
  quaternion (N, 4) q_b_to_w (body to world, Hamilton, w x y z); stance (N,) bool;
  step (N,) uint32, steps ended at or before the sample; poses, the (N,) records these arrays
  are views of (fields t_s, p_w, v_w, q_b_to_w, stance, step; no copy); steps, one record per step
  (footnav.STEP_DTYPE); summary, the dict of `footnav track --summary`; method; strides, the
  stride columns with "bouts" and "walk" as footnav.gait returns them where the gait was
  analysed (footnav.track_pair), else None.
)doc")
      .def_readonly("method", &PyTrackResult::method)
      .def_readonly("poses", &PyTrackResult::poses)
      .def_readonly("t", &PyTrackResult::t)
      .def_readonly("position", &PyTrackResult::position)
      .def_readonly("velocity", &PyTrackResult::velocity)
      .def_readonly("quaternion", &PyTrackResult::quaternion)
      .def_readonly("stance", &PyTrackResult::stance)
      .def_readonly("step", &PyTrackResult::step)
      .def_readonly("steps", &PyTrackResult::steps)
      .def_readonly("summary", &PyTrackResult::summary)
      .def_readonly("strides", &PyTrackResult::strides)
      .def("__len__", [](const PyTrackResult& r) { return r.t.shape(0); })
      .def("__repr__", [](const PyTrackResult& r) {
        return "<footnav.TrackResult method=" + r.method + " samples=" + std::to_string(r.t.shape(0)) +
               " steps=" + std::to_string(r.steps.shape(0)) + ">";
      });

  py::class_<PyRecording>(m, "Recording", R"doc(
A recording as footnav reads it, in SI units and the sensor's body frame:
  t (N,) s, the file's own clock; accel (N, 3) m/s^2, specific force (+g up at rest);
  gyro (N, 3) rad/s; mag (N, 3) uT, or None without a magnetometer (NaN where a reading is
  missing); format; nominal_rate_hz; gyro_range_rad_s, the gyro's full scale where the file
  states it (0 where not: footnav.gait and the cohort pass it to the tracker unless the
  setting gyro_range_rad_s is given); stats (what the reader counted, with its warnings); path.
)doc")
      .def_readonly("path", &PyRecording::path)
      .def_readonly("gyro_range_rad_s", &PyRecording::gyro_range_rad_s)
      .def_readonly("format", &PyRecording::format)
      .def_readonly("nominal_rate_hz", &PyRecording::nominal_rate_hz)
      .def_readonly("t", &PyRecording::t)
      .def_readonly("accel", &PyRecording::accel)
      .def_readonly("gyro", &PyRecording::gyro)
      .def_readonly("mag", &PyRecording::mag)
      .def_readonly("stats", &PyRecording::stats)
      .def("__len__", [](const PyRecording& r) { return r.t.shape(0); })
      .def("__repr__", [](const PyRecording& r) {
        return "<footnav.Recording " + r.path + " format=" + r.format + " samples=" +
               std::to_string(r.t.shape(0)) + (r.mag.is_none() ? " no mag" : " with mag") + ">";
      });

  m.def("track", &track, py::arg("t"), py::arg("accel"), py::arg("gyro"), py::arg("mag") = py::none(),
        py::arg("method") = pipeline::default_method(), py::kw_only(), py::arg("check_finite") = true,
        py::arg("geojson") = py::none(), py::arg("gpx") = py::none(), py::arg("origin") = py::none(),
        py::arg("start_utc_s") = 0.0, py::arg("map_name") = "footnav track", R"doc(
Tracks a whole recording in C++ and returns a footnav.TrackResult.

t (N,) s; accel (N, 3) m/s^2, specific force in the body frame (+g up at rest); gyro (N, 3)
rad/s, body frame; mag (N, 3) uT, body frame, or None.
method: one of footnav.methods(), the default first (footnav.method_descriptions() says what
each is).
check_finite: raise ValueError on NaN/Inf in t, accel or gyro (False: the tracker skips such
samples and counts them in summary["faults"]). A NaN magnetometer row is always allowed.
settings: keyword arguments named as the C++ settings fields, nested ones joined by "_"
(gait_accel_threshold_mps2_sq, heading_kp, ...); footnav.default_settings(method) lists them
with their defaults. Also use_magnetometer, smooth and mag_calibration (the dict written by
`footnav calibrate-mag`). Unknown names, wrong shapes and bad values raise ValueError.
geojson, gpx: paths of map files to write, as `footnav track --geojson/--gpx` does (docs/maps.md);
they need origin, (lat_deg, lon_deg[, north_deg]) or "LAT,LON[,NORTH_DEG]": where the walk
started. start_utc_s: the UTC time of t = 0 (s since 1970) for the GPX times; map_name: the
track's name in the files.
)doc");
  m.def("_gait", &gait, py::arg("t"), py::arg("accel"), py::arg("gyro"), py::arg("mag") = py::none(),
        py::arg("method") = pipeline::default_method(), py::kw_only(), py::arg("check_finite") = true, R"doc(
The gait analysis of a whole recording (footnav.gait on arrays): arguments as for track. Returns
{column: (K,) array} for every column of `footnav gait --csv`, with "bouts", "walk" (the
summaries of `footnav gait --json`).
)doc");
  m.def("_core_seconds", &core_seconds, py::arg("t"), py::arg("accel"), py::arg("gyro"),
        py::arg("mag") = py::none(), py::arg("method") = pipeline::default_method(),
        "Seconds of the C++ pipeline alone on these samples (for bench_overhead.py).");
  m.def("read", &read_file, py::arg("path"), py::arg("format") = "auto", py::arg("sensor") = py::none(),
        py::kw_only(), py::arg("columns") = "", py::arg("accel_unit") = "m/s2", py::arg("gyro_unit") = "rad/s",
        py::arg("mag_unit") = "uT", py::arg("rate_hz") = 0.0, py::arg("time_scale") = 1.0, R"doc(
Reads a recording as `footnav track` does and returns a footnav.Recording.

format: "auto" (by content, header and extension) or one of footnav.FORMATS; sensor: which
sensor of a multi-sensor file (gaitmap-csv: "left_sensor" (default) or "right_sensor").
generic-csv only: columns ("t=0,ax=1,ay=2,az=3,gx=4,gy=5,gz=6[,mx=7,my=8,mz=9]"), accel_unit
("g" or "m/s2"), gyro_unit ("deg/s" or "rad/s"), mag_unit ("gauss", "uT" or "mG"), rate_hz
(Hz, without a time column), time_scale (s per unit of the time column).
Raises ValueError "file:line:column: what was expected" when the file cannot be read.
)doc");
  m.def("evaluate", &evaluate, py::arg("manifest_path"), py::arg("method") = pipeline::default_method(), py::kw_only(),
        py::arg("jobs") = 0u, R"doc(
Evaluates every recording of a manifest (schema footnav-manifest/1) against its truth and
returns the document of `footnav eval --manifest PATH --json`: {"method", "recordings":
[{"id", "metrics": {name: value}, "error": None or str}]}. jobs: threads (0: all cores).
)doc");
  m.def("default_settings", &default_settings, py::arg("method") = pipeline::default_method(),
        "Every setting keyword `method` accepts, with its default (units in the names).");
  register_tracker(m);
  register_manifest(m);
  register_pair(m);
}
