// End to end over the real manifest: every recording is read, tracked and evaluated. No accuracy
// bounds yet (the tracker is being tuned): only that each ran and its metrics are finite where
// they are defined.
#include <gtest/gtest.h>

#include <cmath>

#include "data_dir.hpp"
#include "footnav/eval/run_manifest.hpp"
#include "footnav/pipeline/settings_fields.hpp"
#include "footnav/pipeline/track.hpp"

namespace footnav::eval {
namespace {

TEST(ManifestRun, EveryRealRecordingRuns) {
  if (!testing::have_data()) GTEST_SKIP() << "FOOTNAV_DATA has no manifest.json: set FOOTNAV_DATA";
  const auto m = read_manifest(testing::data_dir() / "manifest.json");
  ASSERT_TRUE(m.ok()) << m.error;
  const ManifestResults r = run_manifest(m.value, "paper", 2);
  ASSERT_EQ(r.recordings.size(), m.value.recordings.size());
  for (std::size_t i = 0; i < r.recordings.size(); ++i) {
    const RecordingResult& rec = r.recordings[i];
    EXPECT_EQ(rec.id, m.value.recordings[i].id);
    EXPECT_TRUE(rec.ok()) << rec.id << ": " << rec.error;
    EXPECT_FALSE(rec.metrics.empty()) << rec.id;
    for (const auto& [name, v] : rec.metrics) {
      // footprint_rmse_m is defined only when the stride count matches; stride_length_ratio also
      // needs a true stride over 0.2 m (none in a crawl).
      if ((name == "footprint_rmse_m" || name == "stride_length_ratio") && std::isnan(v)) continue;
      // The stride-length errors need a matched stride: footprints need footprints of
      // consecutive strides (not only corners) and the exact stride count.
      const bool stride_length = name == "stride_length_mae_m" || name == "stride_length_mae_pct";
      if (stride_length && std::isnan(v) && *find_metric(rec.metrics, "stride_length_matched") == 0) continue;
      // The gait event timings need a matched event, precision an estimated one in scope.
      const bool gait = name.rfind("gait_events_", 0) == 0 || name.find("_timing_") != std::string::npos ||
                        name == "stride_time_mae_s";
      if (gait && std::isnan(v)) continue;
      EXPECT_TRUE(std::isfinite(v)) << rec.id << " " << name;
    }
  }
}


// The ceiling of a detector: a run's stored stance labels through the ESKF. The labels ZUPTed on
// every stance sample beat the plain threshold on this run, which misses its short stances (the
// labels' own figure with pyshoe's filter is 0.136 m; the gait's rhythm finds them).
TEST(ManifestRun, StoredStanceLabelsTakeTheDetectorsPlace) {
  if (!testing::have_data()) GTEST_SKIP() << "FOOTNAV_DATA has no manifest.json: set FOOTNAV_DATA";
  const auto m = read_manifest(testing::data_dir() / "manifest.json");
  ASSERT_TRUE(m.ok()) << m.error;
  const RecordingEntry* run = find_recording(m.value, "vicon-2017-11-27-11-18-11");
  ASSERT_NE(run, nullptr);
  pipeline::TrackOptions detector;
  ASSERT_EQ(pipeline::set_assignment("detector_rhythm_gain=1", &detector), "");
  pipeline::TrackOptions labels;
  ASSERT_EQ(pipeline::set_assignment("stance=labels", &labels), "");
  ASSERT_EQ(pipeline::set_assignment("zupt_threshold_ratio=1e9", &labels), "");
  const RecordingResult a = evaluate_recording(*run, detector);
  const RecordingResult b = evaluate_recording(*run, labels);
  ASSERT_TRUE(a.ok()) << a.error;
  ASSERT_TRUE(b.ok()) << b.error;
  const double armse_detector = *find_metric(a.metrics, "armse_2d_m");
  const double armse_labels = *find_metric(b.metrics, "armse_2d_m");
  EXPECT_LT(armse_labels, 0.7 * armse_detector);
  EXPECT_LT(armse_labels, *find_metric(b.metrics, "pyshoe_best_armse_m"));

  // A recording without stored labels fails with a message, it is not tracked by the detector.
  const RecordingEntry* loop = find_recording(m.value, "openshoe-34");
  ASSERT_NE(loop, nullptr);
  const RecordingResult c = evaluate_recording(*loop, labels);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error.find("stance=labels"), std::string::npos) << c.error;
  EXPECT_EQ(pipeline::set_assignment("stance=oracle", &labels), "--set stance=oracle: expected detector or labels");
}

}  // namespace
}  // namespace footnav::eval
