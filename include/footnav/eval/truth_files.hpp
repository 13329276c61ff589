// Readers of the truth files that come with real recordings (the recordings themselves are
// read by footnav::io). Errors as values: the message names the file and what was expected.
#pragma once

#include <filesystem>
#include <cstdint>
#include <string>
#include <vector>

#include "footnav/eval/metrics.hpp"
#include "footnav/eval/result.hpp"
#include "footnav/eval/trajectory.hpp"

namespace footnav::eval {

/// pyshoe's Vicon trials (MATLAB v5): `ts` (1 x N, s) and `gt` (N x 3, m, z up), the
/// positions sample-synchronous with the recording's `imu`. Returned with y negated: pyshoe
/// compares the x-y of its z-down navigation frame with `gt` directly, so `gt`'s x-y is mirrored
/// with respect to ENU. Evidence: on the three walking trials the ARMSE of footnav's estimate is
/// 0.05, 0.42, 0.50 m against the negated and 0.91, 1.04, 0.99 m against the stored y (pyshoe's
/// own `trial_error` is 0.03 m), and the tracker's handedness is confirmed on gaitmap's capture.
Result<Trajectory> read_pyshoe_truth(const std::filesystem::path& mat_path);

/// pyshoe's best ARMSE of the trial with a detector tuned on it: the smallest of the first four
/// `trial_error` values (SHOE, ARED, AMVD, MBGTD at their per-trial optimal thresholds; the fifth
/// uses the motion capture's own labels), in metres. NaN when the file carries no `trial_error`.
Result<double> read_pyshoe_best_tuned_armse(const std::filesystem::path& mat_path);

/// pyshoe's zero-velocity labels (one per `imu` row, 1 = the foot still) of the detector that
/// gives the trial's best ARMSE at its threshold tuned on the motion capture (`zv_shoe_opt`,
/// `zv_ared_opt`, `zv_amvd_opt` or `zv_mbgtd_opt`, the smallest of the first four `trial_error`
/// values): the stance a learned detector is trained to find. (`zv_vicon_opt`, thresholded on the
/// capture's own speed, gives ARMSE up to 1.1 m: not a target.)
Result<std::vector<uint8_t>> read_pyshoe_stance_labels(const std::filesystem::path& mat_path);

/// gaitmap's motion capture CSV: two header rows (`marker` names repeated over x, y, z, then the
/// axes), an index column, then marker triples. Row i is at t = i / rate_hz (the capture starts
/// with the IMU recording); `unit` is "mm" or "m". Empty or NaN fields become NaN positions.
Result<Trajectory> read_mocap_csv(const std::filesystem::path& csv_path, const std::string& marker,
                                  const std::string& unit, double rate_hz);

/// The footprints sidecar .mat: `GCP_meters` (K x 2), `GCP_stride_numbers` (K values),
/// `numberOfStrides`.
Result<Footprints> read_footprints_mat(const std::filesystem::path& mat_path);

}  // namespace footnav::eval
