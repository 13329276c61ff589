#include "footnav/eval/truth_files.hpp"

#include <matio.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <vector>

namespace footnav::eval {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

struct MatCloser {
  void operator()(mat_t* m) const { Mat_Close(m); }
};
struct VarFreer {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using MatFile = std::unique_ptr<mat_t, MatCloser>;
using MatVar = std::unique_ptr<matvar_t, VarFreer>;

/// A numeric MATLAB array as doubles, column-major, with its dimensions.
struct Array {
  std::vector<double> data;
  std::size_t rows = 0, cols = 0;
  double at(std::size_t r, std::size_t c) const { return data[r + c * rows]; }
};

template <class T>
void copy_as_double(const matvar_t* v, std::size_t n, std::vector<double>* out) {
  const T* p = static_cast<const T*>(v->data);
  for (std::size_t i = 0; i < n; ++i) out->push_back(static_cast<double>(p[i]));
}

Result<Array> read_array(mat_t* mat, const std::string& file, const char* name) {
  MatVar v(Mat_VarRead(mat, name));
  if (!v) return Result<Array>::failure(file + ": no variable `" + name + "` (expected a numeric array)");
  if (v->rank != 2 || v->isComplex || v->data == nullptr) {
    return Result<Array>::failure(file + ": variable `" + name + "` is not a real 2D numeric array");
  }
  Array a;
  a.rows = v->dims[0];
  a.cols = v->dims[1];
  const std::size_t n = a.rows * a.cols;
  a.data.reserve(n);
  switch (v->class_type) {
    case MAT_C_DOUBLE: copy_as_double<double>(v.get(), n, &a.data); break;
    case MAT_C_SINGLE: copy_as_double<float>(v.get(), n, &a.data); break;
    case MAT_C_INT64: copy_as_double<int64_t>(v.get(), n, &a.data); break;
    case MAT_C_UINT64: copy_as_double<uint64_t>(v.get(), n, &a.data); break;
    case MAT_C_INT32: copy_as_double<int32_t>(v.get(), n, &a.data); break;
    case MAT_C_UINT32: copy_as_double<uint32_t>(v.get(), n, &a.data); break;
    case MAT_C_INT16: copy_as_double<int16_t>(v.get(), n, &a.data); break;
    case MAT_C_UINT16: copy_as_double<uint16_t>(v.get(), n, &a.data); break;
    case MAT_C_INT8: copy_as_double<int8_t>(v.get(), n, &a.data); break;
    case MAT_C_UINT8: copy_as_double<uint8_t>(v.get(), n, &a.data); break;
    default:
      return Result<Array>::failure(file + ": variable `" + name +
                                    "` has a non-numeric class (expected double)");
  }
  return Result<Array>::success(std::move(a));
}

Result<MatFile> open_mat(const std::filesystem::path& path) {
  MatFile m(Mat_Open(path.string().c_str(), MAT_ACC_RDONLY));
  if (!m) return Result<MatFile>::failure(path.string() + ": cannot open as a MATLAB .mat file");
  return Result<MatFile>::success(std::move(m));
}

/// Splits one CSV line on commas (the mocap files have no quoted fields).
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) {
    if (!field.empty() && field.back() == '\r') field.pop_back();
    out.push_back(field);
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

double parse_field(const std::string& s) {
  if (s.empty()) return kNan;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end == s.c_str() ? kNan : v;
}

/// `trial_error`'s index (0..3) of pyshoe's best tuned detector: SHOE, ARED, AMVD, MBGTD.
Result<std::size_t> best_tuned_detector(mat_t* mat, const std::string& file, std::vector<double>* errors) {
  auto e = read_array(mat, file, "trial_error");
  if (!e) return Result<std::size_t>::failure(e.error);
  if (e.value.data.size() < 4) {
    return Result<std::size_t>::failure(file + ": `trial_error` has " + std::to_string(e.value.data.size()) +
                                        " values, expected 5 (shoe, ared, amvd, mbgtd, vicon)");
  }
  *errors = std::move(e.value.data);
  return Result<std::size_t>::success(
      std::size_t(std::min_element(errors->begin(), errors->begin() + 4) - errors->begin()));
}

}  // namespace

Result<Trajectory> read_pyshoe_truth(const std::filesystem::path& mat_path) {
  using R = Result<Trajectory>;
  const std::string file = mat_path.string();
  auto mat = open_mat(mat_path);
  if (!mat) return R::failure(mat.error);
  auto ts = read_array(mat.value.get(), file, "ts");
  if (!ts) return R::failure(ts.error);
  auto gt = read_array(mat.value.get(), file, "gt");
  if (!gt) return R::failure(gt.error);
  if (gt.value.cols != 3) {
    return R::failure(file + ": `gt` is " + std::to_string(gt.value.rows) + " x " +
                      std::to_string(gt.value.cols) + ", expected N x 3 positions");
  }
  if (ts.value.data.size() != gt.value.rows) {
    return R::failure(file + ": `ts` has " + std::to_string(ts.value.data.size()) +
                      " times but `gt` has " + std::to_string(gt.value.rows) +
                      " rows, expected one time per position");
  }
  Trajectory t;
  t.t_s = ts.value.data;
  t.p_w.reserve(gt.value.rows);
  for (std::size_t i = 0; i < gt.value.rows; ++i) {
    t.p_w.push_back({gt.value.at(i, 0), -gt.value.at(i, 1), gt.value.at(i, 2)});  // mirror, see header
  }
  return R::success(std::move(t));
}

Result<double> read_pyshoe_best_tuned_armse(const std::filesystem::path& mat_path) {
  using R = Result<double>;
  const std::string file = mat_path.string();
  auto mat = open_mat(mat_path);
  if (!mat) return R::failure(mat.error);
  if (!MatVar(Mat_VarReadInfo(mat.value.get(), "trial_error"))) return R::success(kNan);
  std::vector<double> errors;
  auto best = best_tuned_detector(mat.value.get(), file, &errors);
  if (!best) return R::failure(best.error);
  return R::success(errors[best.value]);
}

Result<std::vector<uint8_t>> read_pyshoe_stance_labels(const std::filesystem::path& mat_path) {
  using R = Result<std::vector<uint8_t>>;
  const std::string file = mat_path.string();
  auto mat = open_mat(mat_path);
  if (!mat) return R::failure(mat.error);
  std::vector<double> errors;
  auto best = best_tuned_detector(mat.value.get(), file, &errors);
  if (!best) return R::failure(best.error);
  const char* names[4] = {"zv_shoe_opt", "zv_ared_opt", "zv_amvd_opt", "zv_mbgtd_opt"};
  const char* name = names[best.value];
  auto zv = read_array(mat.value.get(), file, name);
  if (!zv) return R::failure(zv.error);
  std::vector<uint8_t> labels;
  labels.reserve(zv.value.data.size());
  for (double v : zv.value.data) {
    if (v != 0 && v != 1)
      return R::failure(file + ": `" + name + "` holds " + std::to_string(v) + ", expected 0 or 1");
    labels.push_back(uint8_t(v));
  }
  return R::success(std::move(labels));
}

Result<Trajectory> read_mocap_csv(const std::filesystem::path& csv_path, const std::string& marker,
                                  const std::string& unit, double rate_hz) {
  using R = Result<Trajectory>;
  const std::string file = csv_path.string();
  double scale = 0;
  if (unit == "mm") scale = 1e-3;
  else if (unit == "m") scale = 1.0;
  else return R::failure(file + ": unit `" + unit + "`, expected `mm` or `m`");
  if (!(rate_hz > 0)) return R::failure(file + ": rate_hz must be positive");
  std::ifstream in(csv_path);
  if (!in) return R::failure(file + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) return R::failure(file + ":1: empty file, expected the marker header");
  const std::vector<std::string> markers = split_csv(line);
  if (!std::getline(in, line)) return R::failure(file + ":2: expected the axis header (x, y, z)");
  const std::vector<std::string> axes = split_csv(line);
  int col[3] = {-1, -1, -1};
  for (std::size_t c = 0; c < markers.size() && c < axes.size(); ++c) {
    if (markers[c] != marker) continue;
    if (axes[c] == "x") col[0] = int(c);
    else if (axes[c] == "y") col[1] = int(c);
    else if (axes[c] == "z") col[2] = int(c);
  }
  if (col[0] < 0 || col[1] < 0 || col[2] < 0) {
    return R::failure(file + ":1: no x, y, z columns for marker `" + marker + "`");
  }
  Trajectory t;
  std::size_t row = 0;
  for (std::size_t line_no = 3; std::getline(in, line); ++line_no) {
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> f = split_csv(line);
    core::Vec3 p;
    for (int a = 0; a < 3; ++a) {
      p[a] = std::size_t(col[a]) < f.size() ? parse_field(f[std::size_t(col[a])]) * scale : kNan;
    }
    t.t_s.push_back(double(row) / rate_hz);
    t.p_w.push_back(p);
    ++row;
  }
  if (t.empty()) return R::failure(file + ":3: no data rows after the two header rows");
  return R::success(std::move(t));
}

Result<Footprints> read_footprints_mat(const std::filesystem::path& mat_path) {
  using R = Result<Footprints>;
  const std::string file = mat_path.string();
  auto mat = open_mat(mat_path);
  if (!mat) return R::failure(mat.error);
  auto gcp = read_array(mat.value.get(), file, "GCP_meters");
  if (!gcp) return R::failure(gcp.error);
  auto strides = read_array(mat.value.get(), file, "GCP_stride_numbers");
  if (!strides) return R::failure(strides.error);
  auto count = read_array(mat.value.get(), file, "numberOfStrides");
  if (!count) return R::failure(count.error);
  if (gcp.value.cols != 2) return R::failure(file + ": `GCP_meters` is not K x 2");
  if (strides.value.data.size() != gcp.value.rows) {
    return R::failure(file + ": `GCP_stride_numbers` has " +
                      std::to_string(strides.value.data.size()) + " values, expected " +
                      std::to_string(gcp.value.rows) + " (one per row of `GCP_meters`)");
  }
  if (count.value.data.size() != 1 || !(count.value.data[0] >= 0)) {
    return R::failure(file + ": `numberOfStrides` is not one non-negative number");
  }
  Footprints fp;
  for (std::size_t i = 0; i < gcp.value.rows; ++i) {
    const double k = strides.value.data[i];
    if (!(k >= 0) || k != std::floor(k)) {
      return R::failure(file + ": `GCP_stride_numbers`(" + std::to_string(i + 1) +
                        ") is not a non-negative integer");
    }
    fp.x_m.push_back(gcp.value.at(i, 0));
    fp.y_m.push_back(gcp.value.at(i, 1));
    fp.stride_numbers.push_back(uint32_t(k));
  }
  fp.strides_true = uint32_t(count.value.data[0]);
  return R::success(std::move(fp));
}

}  // namespace footnav::eval
