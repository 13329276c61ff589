// The simulator's truth CSV (docs/formats.md, "truth-csv"):
//   t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,qw,qx,qy,qz,stance,stride
// Plain rows so that io needs no simulator and the simulator no file code.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "footnav/core/math/quat.hpp"
#include "footnav/core/math/vec3.hpp"
#include "footnav/io/error.hpp"

namespace footnav::io {

struct TruthRow {
  double t_s = 0;         ///< s
  core::Vec3 p_w;         ///< m, ENU, foot position
  core::Vec3 v_w;         ///< m/s, ENU
  core::Quat q_b_to_w;    ///< attitude of the sensor
  bool stance = false;    ///< the foot is still
  uint32_t stride = 0;    ///< strides completed
};

Result<std::vector<TruthRow>> read_truth_csv(const std::string& path);
/// All or nothing (through a temporary file); full double precision.
Status write_truth_csv(const std::string& path, const std::vector<TruthRow>& rows);

}  // namespace footnav::io
