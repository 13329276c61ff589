#include "results.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "footnav/pipeline/summary_json.hpp"

namespace footnav::python {

namespace {

py::array_t<double> matrix(size_t rows, size_t cols) {
  return py::array_t<double>({py::ssize_t(rows), py::ssize_t(cols)});
}

void put3(double* dst, const core::Vec3& v) {
  dst[0] = double(v.x);
  dst[1] = double(v.y);
  dst[2] = double(v.z);
}

}  // namespace

void register_step_dtype() {
  PYBIND11_NUMPY_DTYPE(StepRecord, index, t_start_s, t_end_s, first_sample, samples, p_start_w,
                       p_end_w, velocity_error_w, vz_max_mps, vz_min_mps, height_class, heading_rad);
}

py::array steps_array(const std::vector<core::StepEvent>& steps) {
  py::array_t<StepRecord> out{py::ssize_t(steps.size())};
  StepRecord* r = out.mutable_data();
  for (const core::StepEvent& s : steps) {
    r->index = s.index;
    r->t_start_s = s.t_start_s;
    r->t_end_s = s.t_end_s;
    r->first_sample = s.first_sample;
    r->samples = s.samples;
    put3(r->p_start_w, s.p_start_w);
    put3(r->p_end_w, s.p_end_w);
    put3(r->velocity_error_w, s.velocity_error_w);
    r->vz_max_mps = double(s.vz_max_mps);
    r->vz_min_mps = double(s.vz_min_mps);
    r->height_class = s.height_class;
    r->heading_rad = double(s.heading_rad);
    ++r;
  }
  return std::move(out);
}

py::dict summary_dict(const pipeline::Summary& s) {
  // The very document of `footnav track --summary`, through the same writer.
  return py::module_::import("json").attr("loads")(pipeline::summary_json(s).dump());
}

namespace {

// The views below read core::Pose in place: its members must be plain doubles where numpy
// expects them (true with core::real = double, the host build).
static_assert(std::is_same_v<core::real, double>, "the Python module needs core::real = double");
static_assert(std::is_standard_layout_v<core::Pose>);
static_assert(sizeof(core::Vec3) == 3 * sizeof(double) && offsetof(core::Vec3, x) == 0);
static_assert(sizeof(core::Quat) == 4 * sizeof(double) && offsetof(core::Quat, w) == 0);
static_assert(sizeof(bool) == 1);

py::dtype pose_dtype() {
  py::dict d;
  d["names"] = py::make_tuple("t_s", "p_w", "v_w", "q_b_to_w", "stance", "step");
  d["formats"] = py::make_tuple("<f8", py::make_tuple("<f8", 3), py::make_tuple("<f8", 3),
                                py::make_tuple("<f8", 4), "?", "<u4");
  d["offsets"] = py::make_tuple(offsetof(core::Pose, t_s), offsetof(core::Pose, p_w), offsetof(core::Pose, v_w),
                                offsetof(core::Pose, q_b_to_w), offsetof(core::Pose, stance),
                                offsetof(core::Pose, step));
  d["itemsize"] = sizeof(core::Pose);
  return py::dtype::from_args(d);
}

}  // namespace

PyTrackResult make_result(const std::string& method, std::vector<core::Pose>&& poses,
                          const std::vector<core::StepEvent>& steps, const pipeline::Summary& summary) {
  // The vector moves to the heap and lives as long as the array (and every view of it).
  auto* owned = new std::vector<core::Pose>(std::move(poses));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<core::Pose>*>(p); });
  const py::array records(pose_dtype(), {py::ssize_t(owned->size())}, {py::ssize_t(sizeof(core::Pose))},
                          owned->data(), owner);
  PyTrackResult r;
  r.method = method;
  r.poses = records;
  r.t = records[py::str("t_s")];
  r.position = records[py::str("p_w")];
  r.velocity = records[py::str("v_w")];
  r.quaternion = records[py::str("q_b_to_w")];
  r.stance = records[py::str("stance")];
  r.step = records[py::str("step")];
  r.steps = steps_array(steps);
  r.summary = summary_dict(summary);
  return r;
}

PyRecording make_recording(const std::string& path, const io::Recording& rec) {
  const size_t n = rec.samples.size();
  py::array_t<double> t{py::ssize_t(n)};
  auto a = matrix(n, 3), g = matrix(n, 3);
  double* tp = t.mutable_data();
  double* ap = a.mutable_data();
  double* gp = g.mutable_data();
  py::array_t<double> m;
  double* mp = nullptr;
  if (rec.has_mag) {
    m = matrix(n, 3);
    mp = m.mutable_data();
  }
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (size_t i = 0; i < n; ++i) {
    const core::ImuSample& s = rec.samples[i];
    tp[i] = s.t_s;
    put3(ap + 3 * i, s.accel_b);
    put3(gp + 3 * i, s.gyro_b);
    if (mp) {
      // A sample without a reading in a file with a magnetometer: NaN, which the tracker
      // takes as "no compass at this sample" (as it does the reader's own has_mag = false).
      if (s.has_mag)
        put3(mp + 3 * i, s.mag_b);
      else
        mp[3 * i] = mp[3 * i + 1] = mp[3 * i + 2] = kNaN;
    }
  }
  PyRecording r;
  r.path = path;
  r.format = rec.format;
  r.nominal_rate_hz = rec.nominal_rate_hz;
  r.gyro_range_rad_s = rec.gyro_range_rad_s;
  r.t = std::move(t);
  r.accel = std::move(a);
  r.gyro = std::move(g);
  r.mag = mp ? py::object(std::move(m)) : py::object(py::none());
  py::dict st;
  st["repeated_timestamps"] = rec.stats.repeated_timestamps;
  st["gaps"] = rec.stats.gaps;
  st["max_dt_s"] = rec.stats.max_dt_s;
  st["nan_fields"] = rec.stats.nan_fields;
  st["saturated_samples"] = rec.stats.saturated_samples;
  st["dropped_lines"] = rec.stats.dropped_lines;
  py::list w;
  for (const std::string& s : rec.stats.warnings) w.append(s);
  st["warnings"] = w;
  r.stats = st;
  return r;
}

}  // namespace footnav::python
