// pyshoe / University of Toronto foot-mounted data set (pyshoe-mat): MATLAB v5 files read
// with libmatio. `imu` is N x 6 (accel m/s^2, gyro rad/s, body frame), `ts` 1 x N (s).
#include <matio.h>

#include <cmath>
#include <memory>

#include "mat_precheck.hpp"
#include "readers.hpp"
#include "table_reader.hpp"
#include "text_scan.hpp"

namespace footnav::io::detail {

namespace {

struct MatCloser {
  void operator()(mat_t* m) const { Mat_Close(m); }
};
struct VarFree {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};

/// A real double 2-D matrix variable, or an error naming what it is instead.
Result<std::unique_ptr<matvar_t, VarFree>> read_double_matrix(const std::string& path, mat_t* mat,
                                                              const char* name) {
  std::unique_ptr<matvar_t, VarFree> v(Mat_VarRead(mat, name));
  if (!v) return IoError{path, 0, 0, std::string("missing variable '") + name + "'"};
  if (v->rank != 2 || v->class_type != MAT_C_DOUBLE || v->isComplex || v->data == nullptr)
    return IoError{path, 0, 0, std::string("variable '") + name +
                                   "' is not a real double matrix"};
  return v;
}

}  // namespace

Result<Recording> read_pyshoe_mat(const std::string& path, const SampleStream* stream) {
  // libmatio gives no reason on failure: check the plain cases first for a useful message.
  auto file = read_whole_file(path, detail::access_for(stream));
  if (!file) return file.error();
  const std::string_view head = file.value().view().substr(0, 128);
  if (head.empty()) return IoError{path, 0, 0, "empty file, expected a MATLAB v5 .mat file"};
  if (head.substr(0, 6) != "MATLAB")
    return IoError{path, 0, 0, "not a MATLAB .mat file (no 'MATLAB' header text)"};
  if (auto e = check_mat_structure(path, file.value().view())) return *e;
  std::unique_ptr<mat_t, MatCloser> mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY));
  if (!mat) return IoError{path, 0, 0, "libmatio cannot open it as a MATLAB v5/v7.3 file"};

  auto imu = read_double_matrix(path, mat.get(), "imu");
  if (!imu) return imu.error();
  auto ts = read_double_matrix(path, mat.get(), "ts");
  if (!ts) return ts.error();
  const matvar_t* I = imu.value().get();
  const matvar_t* T = ts.value().get();
  const size_t n = I->dims[0];
  if (I->dims[1] != 6)
    return IoError{path, 0, 0, "variable 'imu' is " + std::to_string(I->dims[0]) + " x " +
                                   std::to_string(I->dims[1]) + ", expected N x 6"};
  const size_t nt = T->dims[0] * T->dims[1];
  if (nt != n)
    return IoError{path, 0, 0, "variable 'ts' has " + std::to_string(nt) +
                                   " values, expected one per imu row (" + std::to_string(n) + ")"};
  const double* d = static_cast<const double*>(I->data);  // column-major
  const double* t = static_cast<const double*>(T->data);
  RecordingBuilder b(path, "pyshoe-mat", stream, &file.value());
  b.reserve(n);
  size_t nan = 0;
  for (size_t i = 0; i < n; ++i) {
    core::ImuSample s;
    s.t_s = t[i];
    s.accel_b = {d[i], d[n + i], d[2 * n + i]};
    s.gyro_b = {d[3 * n + i], d[4 * n + i], d[5 * n + i]};
    for (int k = 0; k < 6; ++k) nan += std::isnan(d[size_t(k) * n + i]);
    if (!std::isfinite(s.t_s)) {
      b.drop_line(i + 1, "ts is not finite (row " + std::to_string(i + 1) + " of imu)");
      continue;
    }
    // "line" is the row of imu here; column 0: the error is about ts.
    if (auto e = b.add(s, i + 1, 0)) return *e;
    b.maybe_flush(nullptr);
  }
  b.count_nan(nan);
  return b.finish();
}

}  // namespace footnav::io::detail
