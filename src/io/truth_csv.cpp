#include "footnav/io/truth_csv.hpp"

#include "footnav/io/atomic_file.hpp"
#include "named_table.hpp"

namespace footnav::io {

Result<std::vector<TruthRow>> read_truth_csv(const std::string& path) {
  auto t = detail::read_named_csv(path, {"t_s", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps",
                                         "qw", "qx", "qy", "qz", "stance", "stride"});
  if (!t) return t.error();
  const auto& table = t.value();
  std::vector<TruthRow> rows(table.rows());
  for (size_t i = 0; i < rows.size(); ++i) {
    const double* r = table.row(i);
    TruthRow& o = rows[i];
    o.t_s = r[0];
    o.p_w = {core::real(r[1]), core::real(r[2]), core::real(r[3])};
    o.v_w = {core::real(r[4]), core::real(r[5]), core::real(r[6])};
    o.q_b_to_w = {core::real(r[7]), core::real(r[8]), core::real(r[9]), core::real(r[10])};
    o.stance = r[11] != 0;
    o.stride = r[12] > 0 ? uint32_t(r[12]) : 0;
  }
  return rows;
}

Status write_truth_csv(const std::string& path, const std::vector<TruthRow>& rows) {
  auto opened = AtomicFileWriter::open(path);
  if (!opened) return opened.error();
  AtomicFileWriter& w = opened.value();
  w.write("t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,qw,qx,qy,qz,stance,stride\n");
  for (const auto& r : rows) {
    const double v[] = {r.t_s,        r.p_w.x,      r.p_w.y,      r.p_w.z,     r.v_w.x,
                        r.v_w.y,      r.v_w.z,      r.q_b_to_w.w, r.q_b_to_w.x, r.q_b_to_w.y,
                        r.q_b_to_w.z};
    for (const double x : v) {
      w.write_double(x);
      w.put(',');
    }
    w.put(r.stance ? '1' : '0');
    w.put(',');
    w.write_uint(r.stride);
    w.put('\n');
  }
  return w.commit();
}

}  // namespace footnav::io
