#include "footnav/io/trajectory_csv.hpp"

#include "footnav/io/atomic_file.hpp"
#include "footnav/io/strides_csv.hpp"
#include "named_table.hpp"

namespace footnav::io {

Result<TrajectoryCsvWriter> TrajectoryCsvWriter::open(const std::string& path) {
  auto opened = AtomicFileWriter::open(path);
  if (!opened) return opened.error();
  opened.value().write("t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,roll_rad,pitch_rad,yaw_rad,stance,step\n");
  return TrajectoryCsvWriter(std::move(opened.value()));
}

void TrajectoryCsvWriter::add(const core::Pose& p) {
  const core::Euler e = p.q_b_to_w.to_euler();
  w_.write_fixed(p.t_s, 9);
  const double v[] = {p.p_w.x, p.p_w.y, p.p_w.z, p.v_w.x, p.v_w.y, p.v_w.z, e.roll, e.pitch, e.yaw};
  for (const double x : v) {
    w_.put(',');
    w_.write_fixed(x, 6);
  }
  w_.put(',');
  w_.put(p.stance ? '1' : '0');
  w_.put(',');
  w_.write_uint(p.step);
  w_.put('\n');
}

Status write_trajectory_csv(const std::string& path, const std::vector<core::Pose>& poses) {
  auto w = TrajectoryCsvWriter::open(path);
  if (!w) return w.error();
  for (const auto& p : poses) w.value().add(p);
  return w.value().commit();
}

Result<std::vector<core::Pose>> read_trajectory_csv(const std::string& path) {
  auto t = detail::read_named_csv(path, {"t_s", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps",
                                         "roll_rad", "pitch_rad", "yaw_rad", "stance", "step"});
  if (!t) return t.error();
  const auto& table = t.value();
  std::vector<core::Pose> poses(table.rows());
  for (size_t i = 0; i < poses.size(); ++i) {
    const double* r = table.row(i);
    core::Pose& o = poses[i];
    o.t_s = r[0];
    o.p_w = {core::real(r[1]), core::real(r[2]), core::real(r[3])};
    o.v_w = {core::real(r[4]), core::real(r[5]), core::real(r[6])};
    o.q_b_to_w = core::Quat::from_euler({core::real(r[7]), core::real(r[8]), core::real(r[9])});
    o.stance = r[10] != 0;
    o.step = r[11] > 0 ? uint32_t(r[11]) : 0;
  }
  return poses;
}

Result<StepsCsvWriter> StepsCsvWriter::open(const std::string& path, bool with_strides) {
  auto opened = AtomicFileWriter::open(path);
  if (!opened) return opened.error();
  opened.value().write("index,t_start_s,t_end_s,dx_m,dy_m,dz_m,x_end_m,y_end_m,z_end_m,height_class,heading_rad");
  if (with_strides) opened.value().write("," + stride_csv_header());
  opened.value().put('\n');
  return StepsCsvWriter(std::move(opened.value()), with_strides);
}

void StepsCsvWriter::add(const core::StepEvent& s, const core::MeasuredStride* stride) {
  w_.write_uint(s.index);
  w_.put(',');
  w_.write_fixed(s.t_start_s, 9);
  w_.put(',');
  w_.write_fixed(s.t_end_s, 9);
  const core::Vec3 d = s.p_end_w - s.p_start_w;
  const double v[] = {d.x, d.y, d.z, s.p_end_w.x, s.p_end_w.y, s.p_end_w.z};
  for (const double x : v) {
    w_.put(',');
    w_.write_fixed(x, 6);
  }
  w_.put(',');
  w_.write_int(s.height_class);
  w_.put(',');
  w_.write_fixed(s.heading_rad, 6);
  if (with_strides_) write_stride_fields(w_, stride);
  w_.put('\n');
}

Status write_steps_csv(const std::string& path, const std::vector<core::StepEvent>& steps) {
  auto w = StepsCsvWriter::open(path);
  if (!w) return w.error();
  for (const auto& s : steps) w.value().add(s);
  return w.value().commit();
}

}  // namespace footnav::io
