// Batch tracking on the host: runs a recording's samples through a core tracker and gathers
// the final (corrected) poses and the steps. This is the one place that turns the streaming
// core into whole trajectories; the CLI, eval and the bindings all call it.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "footnav/core/eskf/eskf_tracker.hpp"
#include "footnav/core/gait/gait_analyzer.hpp"
#include "footnav/core/sensors/mag_calibration.hpp"
#include "footnav/core/paper/paper_tracker.hpp"
#include "footnav/core/tracker/sample.hpp"
#include "footnav/pipeline/methods.hpp"

namespace footnav::pipeline {

/// Where an ESKF method's stance comes from.
enum class StanceSource : uint8_t {
  kDetector,  ///< its zero-velocity detector (the only source when tracking)
  kLabels,    ///< a trial's stored labels, one per sample (eval: the ceiling of any detector)
};

/// How to track: a method of methods.hpp by name, and the settings of every kind.
struct TrackOptions {
  std::string method = default_method();   ///< one of method_names()
  bool smooth = false;                     ///< RTS-smooth an ESKF method (offline)
  core::PaperTrackerSettings paper;        ///< settings of the paper's method
  core::EskfTrackerSettings eskf;          ///< settings of the ESKF methods
  std::optional<core::MagCalibration> mag_calibration;  ///< Eq. (1, 2) offsets and scales
  bool use_magnetometer = true;            ///< false: heading from the gyro alone
  bool record_diagnostics = false;         ///< fill TrackResult::diagnostics (plots, reports)
  bool gait = false;                       ///< analyse every stride (core::GaitAnalyzer) on the final poses
  core::GaitSettings gait_settings;
  StanceSource stance = StanceSource::kDetector;  ///< `--set stance=detector|labels`
  /// With StanceSource::kLabels: 1 where the foot stands, one per sample (eval fills it).
  std::shared_ptr<const std::vector<uint8_t>> stance_labels;
  /// Called now and then with (samples done, samples in all), e.g. for a progress bar.
  std::function<void(uint64_t, uint64_t)> progress;
};

/// Which detector's figures a SampleDiagnostics carries (one per method, see methods.cpp).
enum class DiagnosticsKind : uint8_t {
  kPaper,  ///< the paper's chain: y, c, h of Eq. (7) and a_f^2, w_f^2 of Eq. (9, 10)
  kEskf,   ///< an ESKF method: the filter's yaw and the zero-velocity detector's T and threshold
};

/// What the tracker saw at one sample, after its push; float since these only feed plots and
/// an hour at 1 kHz should stay small. A figure a method does not have is NaN.
struct SampleDiagnostics {
  float gyro_heading_rad = 0;     ///< paper: y of Eq. (7)
  float compass_heading_rad = 0;  ///< paper: c of Eq. (7)
  float fused_heading_rad = 0;    ///< paper: h of Eq. (7); ESKF: the filter's heading (yaw, as a turn since the start)
  float accel_sq_filtered = 0;    ///< paper: a_f^2 of Eq. (9), (m/s^2)^2
  float gyro_sq_filtered = 0;     ///< paper: w_f^2 of Eq. (10), (rad/s)^2
  float stance_statistic = 0;     ///< ESKF: the detector's normalised statistic T
  float stance_threshold = 0;     ///< ESKF: the detector's threshold in force, T units
  bool has_compass = false;       ///< compass_heading_rad is this sample's
  DiagnosticsKind kind = DiagnosticsKind::kPaper;
};

struct Summary {
  std::string method;                      ///< the method that tracked
  bool smooth = false;                     ///< RTS-smoothed
  uint64_t samples = 0;
  double duration_s = 0;
  uint32_t steps = 0;
  double distance_2d_m = 0;                ///< horizontal path length summed over steps
  std::array<double, 3> final_position_m{};  ///< last pose, ENU
  double return_error_2d_m = 0;            ///< |last pose - first pose|: where the foot ended
  double return_error_3d_m = 0;
  core::TrackerFaults faults;              ///< samples skipped or bridged, by cause (every method)
  uint32_t short_swings = 0;               ///< swings that moved the foot but were no steps
  uint32_t in_place_swings = 0;            ///< swings in place: the foot held, no step
  uint32_t clipped_rates = 0;              ///< ESKF: gyro axis readings taken as clipped (a known range)
  uint32_t c1_segments = 0;                ///< motion segments by Eq. (9) alone (paper Table 1)
  uint32_t c2_segments = 0;                ///< motion segments by Eq. (10) alone
};

struct TrackResult {
  std::vector<core::Pose> poses;       ///< one per input sample, final
  std::vector<core::StepEvent> steps;  ///< one per detected step
  std::vector<core::MeasuredStride> strides;  ///< one per final stride, when TrackOptions::gait
  Summary summary;
  std::string error;                   ///< empty on success (e.g. an unknown method otherwise)
  std::vector<SampleDiagnostics> diagnostics;  ///< one per sample when record_diagnostics
};

/// The gyro's full scale the input states (rad/s, e.g. io::Recording::gyro_range_rad_s; 0 when
/// it states none) into options, unless a range was set (gate.gyro_full_scale_rad_s >= 0: a
/// `--set gyro_range_rad_s=X`, 0 turning it off). Every host path that tracks a recording calls it.
void take_stated_gyro_range(double stated_rad_s, TrackOptions* options);

TrackResult track(const std::vector<core::ImuSample>& samples, const TrackOptions& options);

/// Fills sample i (0 <= i < count) for track() below.
using SampleAt = std::function<void(size_t i, core::ImuSample* sample)>;

/// track() over `count` samples made on demand, in order (e.g. read from strided arrays
/// without building a vector of samples first).
TrackResult track(size_t count, const SampleAt& sample_at, const TrackOptions& options);

}  // namespace footnav::pipeline
