#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <string>

#include <unistd.h>

#include "data_dir.hpp"
#include "footnav/eval/detected_gait_events.hpp"
#include "footnav/eval/gait_event_truth.hpp"
#include "footnav/eval/manifest.hpp"
#include "footnav/eval/run_manifest.hpp"

namespace footnav::eval {
namespace {

namespace fs = std::filesystem;

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("footnav_gait_truth_" + std::to_string(::getpid()) + name);
  std::ofstream(p) << text;
  return p;
}

TEST(GaitEventTruth, IpolJsonPairsAreTerminalThenInitialContact) {
  const fs::path p = write("a.json", R"({"LeftFootEvents": [[100, 150], [210, 262]],
                                          "RightFootEvents": [[40, 90]]})");
  const auto t = read_gait_event_truth({"ipol-json", p, "left"}, 0.01);
  ASSERT_TRUE(t.ok()) << t.error;
  ASSERT_EQ(t.value.tc_s.size(), 2u);
  EXPECT_DOUBLE_EQ(t.value.tc_s[1], 2.10);
  EXPECT_DOUBLE_EQ(t.value.ic_s[1], 2.62);
  EXPECT_TRUE(t.value.scope_s.empty());  // no TrialBoundaries
  const auto r = read_gait_event_truth({"ipol-json", p, "right"}, 0.01);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value.ic_s.size(), 1u);
  fs::remove(p);
}

TEST(GaitEventTruth, IpolScopeIsTheTrialAndEveryLabelledStep) {
  const fs::path p = write("s.json", R"({"TrialBoundaries": [120, 300],
                                          "LeftFootEvents": [[100, 150], [290, 340]]})");
  const auto t = read_gait_event_truth({"ipol-json", p, "left"}, 0.01);
  ASSERT_TRUE(t.ok()) << t.error;
  ASSERT_EQ(t.value.scope_s.size(), 1u);
  EXPECT_NEAR(t.value.scope_s[0].first, 1.00 - kGaitEventToleranceS, 1e-12);
  EXPECT_NEAR(t.value.scope_s[0].second, 3.40 + kGaitEventToleranceS, 1e-12);
  EXPECT_TRUE(t.value.turn_s.empty());  // no UTurnBoundaries
  fs::remove(p);
}

TEST(GaitEventTruth, IpolTurnBoundaries) {
  const fs::path p = write("u.json", R"({"UTurnBoundaries": [1316, 1474],
                                          "LeftFootEvents": [[100, 150], [290, 340]]})");
  const auto t = read_gait_event_truth({"ipol-json", p, "left"}, 0.01);
  ASSERT_TRUE(t.ok()) << t.error;
  ASSERT_EQ(t.value.turn_s.size(), 1u);
  EXPECT_DOUBLE_EQ(t.value.turn_s[0].first, 13.16);
  EXPECT_DOUBLE_EQ(t.value.turn_s[0].second, 14.74);
  const fs::path q = write("v.json", R"({"UTurnBoundaries": [1474], "LeftFootEvents": [[100, 150]]})");
  const auto bad = read_gait_event_truth({"ipol-json", q, "left"}, 0.01);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error.find("UTurnBoundaries"), std::string::npos) << bad.error;
  fs::remove(p);
  fs::remove(q);
}

TEST(GaitEventTruth, GaitmapRowsOfTheFootWithTheirScope) {
  const fs::path p = write("b.csv",
                           "s_id,foot,start,end,ic,tc,min_vel,pre_ic\n"
                           "0,left,494.0,709.0,657.0,586.0,494.0,438.0\n"
                           "0,right,600.0,800.0,700.0,650.0,600.0,500.0\n"
                           "1,left,709.0,924.0,877.0,803.0,709.0,657.0\n");
  const auto t = read_gait_event_truth({"gaitmap-stride-events-csv", p, "left"}, 1 / 204.8);
  ASSERT_TRUE(t.ok()) << t.error;
  ASSERT_EQ(t.value.ic_s.size(), 2u);
  EXPECT_DOUBLE_EQ(t.value.ic_s[0], 657 / 204.8);
  EXPECT_DOUBLE_EQ(t.value.tc_s[1], 803 / 204.8);
  ASSERT_EQ(t.value.scope_s.size(), 2u);
  EXPECT_DOUBLE_EQ(t.value.scope_s[1].second, 924 / 204.8);
  fs::remove(p);
}

TEST(GaitEventTruth, BadFilesAreErrorsNamingThem) {
  const fs::path p = write("c.json", R"({"LeftFootEvents": [[1, 2, 3]]})");
  const auto t = read_gait_event_truth({"ipol-json", p, "left"}, 0.01);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error.find(p.string()), std::string::npos);
  EXPECT_FALSE(read_gait_event_truth({"ipol-json", "/nonexistent.json", "left"}, 0.01).ok());
  fs::remove(p);
}

TEST(GaitEventTruth, ManifestField) {
  const auto m = parse_manifest(R"({"schema": "footnav-manifest/1", "recordings": [
    {"id": "a", "path": "a.txt", "format": "xsens-txt",
     "gait_events": {"source": "ipol-json", "path": "a.json", "foot": "left"}},
    {"id": "b", "path": "b.txt", "format": "xsens-txt"}]})", "m.json", "/base");
  ASSERT_TRUE(m.ok()) << m.error;
  EXPECT_EQ(m.value.recordings[0].gait_events.source, "ipol-json");
  EXPECT_EQ(m.value.recordings[0].gait_events.path, fs::path("/base/a.json"));
  EXPECT_TRUE(m.value.recordings[1].gait_events.source.empty());
  const auto bad = parse_manifest(R"({"schema": "footnav-manifest/1", "recordings": [
    {"id": "a", "path": "a.txt", "format": "xsens-txt",
     "gait_events": {"source": "ipol-json", "path": "a.json", "foot": "middle"}}]})", "m.json", "/base");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error.find("recordings[0].gait_events"), std::string::npos) << bad.error;
}

// Replay of a real Xsens walk: the detector behind the default method against its annotation.
// Bounds a little beyond today's figures on this walk (F1 0.94, recall 0.91, |timing| IC 18 ms,
// TC 20 ms, stride time 25 ms; docs/metrics.md), so that a regression fails.
TEST(GaitEventReplay, XsensWalkMatchesItsAnnotatedFootsteps) {
  if (!testing::have_data()) GTEST_SKIP() << "no shared recordings at " << testing::data_dir() << ": set FOOTNAV_DATA";
  const auto manifest = read_manifest(testing::data_dir() / "manifest.json");
  ASSERT_TRUE(manifest.ok()) << manifest.error;
  const RecordingEntry* entry = nullptr;
  for (const RecordingEntry& r : manifest.value.recordings)
    if (r.id == "xsens-1-1-left") entry = &r;
  if (entry == nullptr) GTEST_SKIP() << "the manifest has no xsens-1-1-left (set FOOTNAV_DATA)";
  const RecordingResult res = evaluate_recording(*entry, "eskf");
  ASSERT_TRUE(res.error.empty()) << res.error;
  auto metric = [&res](const char* name) {
    const double* v = find_metric(res.metrics, name);
    return v == nullptr ? -1.0 : *v;
  };
  EXPECT_GE(metric("gait_events_f1"), 0.90);
  EXPECT_GE(metric("gait_events_recall"), 0.85);
  EXPECT_LE(metric("ic_timing_median_abs_s"), 0.030);
  EXPECT_LE(metric("tc_timing_median_abs_s"), 0.030);
  EXPECT_LE(metric("stride_time_mae_s"), 0.030);
  // This slow walk's feet hover before they land: the heel strike is the crossing before the
  // impact, within a sample or two of the annotated one (+1 ms median; it was the first crossing,
  // 55 ms early). A flipped swing axis puts it a swing away.
  EXPECT_LE(std::fabs(metric("ic_timing_bias_s")), 0.030);
}

// A copy of a real Xsens walk in a scratch folder, its annotation rewritten by `edit` (the
// shared files are never changed), evaluated through a manifest written there.
class EditedXsensWalk : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!testing::have_data()) GTEST_SKIP() << "no shared recordings at " << testing::data_dir() << ": set FOOTNAV_DATA";
    src_ = testing::data_dir() / "ipol-xsens";
    if (!fs::exists(src_ / "1-1_lf.txt") || !fs::exists(src_ / "1-1.json"))
      GTEST_SKIP() << "no ipol-xsens/1-1 in " << testing::data_dir() << " (set FOOTNAV_DATA)";
    dir_ = fs::temp_directory_path() /
           ("footnav_edited_xsens_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    fs::copy_file(src_ / "1-1_lf.txt", dir_ / "1-1_lf.txt", fs::copy_options::overwrite_existing);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  std::string original_annotation() const {
    std::ifstream in(src_ / "1-1.json", std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }

  /// The recording evaluated with `annotation` as its 1-1.json; the manifest itself carries a
  /// NaN where footnav reads nothing.
  RecordingResult evaluate(const std::string& annotation) {
    std::ofstream(dir_ / "1-1.json", std::ios::binary) << annotation;
    std::ofstream(dir_ / "manifest.json") << R"({"schema": "footnav-manifest/1", "recordings": [
      {"id": "xsens-1-1-left", "path": "1-1_lf.txt", "format": "xsens-txt", "foot": "left",
       "walker_height_cm": NaN,
       "gait_events": {"source": "ipol-json", "path": "1-1.json", "foot": "left"},
       "truth": [{"kind": "strides", "count": 17}]}]})";
    const auto manifest = read_manifest(dir_ / "manifest.json");
    EXPECT_TRUE(manifest.ok()) << manifest.error;
    if (!manifest.ok() || manifest.value.recordings.size() != 1) return {};
    return evaluate_recording(manifest.value.recordings[0], "eskf");
  }

  fs::path src_, dir_;
};

/// `text` with the value of every `"key": value` of `keys` replaced by `token`.
std::string with_values(std::string text, std::initializer_list<const char*> keys, const std::string& token) {
  for (const char* key : keys) {
    const std::string k = std::string("\"") + key + "\": ";
    const std::size_t at = text.find(k);
    if (at == std::string::npos) continue;
    const std::size_t from = at + k.size();
    const std::size_t to = text.find_first_of(",}", from);
    text.replace(from, to - from, token);
  }
  return text;
}

TEST_F(EditedXsensWalk, NanInFieldsFootnavDoesNotUseKeepsTheGaitEventMetrics) {
  const std::string original = original_annotation();
  ASSERT_NE(original.find("\"Height\": "), std::string::npos);
  const RecordingResult plain = evaluate(original);
  const RecordingResult nan = evaluate(with_values(original, {"Height", "Weight"}, "NaN"));
  const RecordingResult inf = evaluate(with_values(original, {"Height", "Weight", "Age"}, "-Infinity"));
  for (const RecordingResult* r : {&plain, &nan, &inf}) {
    ASSERT_TRUE(r->error.empty()) << r->error;
    EXPECT_TRUE(r->warnings.empty()) << r->warnings.front();
    const double* f1 = find_metric(r->metrics, "gait_events_f1");
    ASSERT_NE(f1, nullptr);
    EXPECT_TRUE(std::isfinite(*f1));
    EXPECT_NE(find_metric(r->metrics, "ic_timing_median_abs_s"), nullptr);
    EXPECT_NE(find_metric(r->metrics, "stride_time_mae_s"), nullptr);
  }
  // The unused fields change nothing (NaN metrics compare equal here).
  for (const RecordingResult* r : {&nan, &inf}) {
    ASSERT_EQ(r->metrics.size(), plain.metrics.size());
    for (std::size_t i = 0; i < plain.metrics.size(); ++i) {
      EXPECT_EQ(r->metrics[i].first, plain.metrics[i].first);
      const double a = plain.metrics[i].second, b = r->metrics[i].second;
      EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << plain.metrics[i].first << ": " << a << " vs " << b;
    }
  }
}

TEST_F(EditedXsensWalk, AMalformedAnnotationCostsOnlyItsMetricsAndSaysWhere) {
  const std::string original = original_annotation();
  const RecordingResult plain = evaluate(original);
  // A member without its value on the second line.
  const std::string broken = "{\"Subject\": 1,\n \"Height\": , " + original.substr(1);
  const RecordingResult r = evaluate(broken);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.warnings.size(), 1u);
  const std::string where = (dir_ / "1-1.json").string() + ":2:12: not valid JSON: expected a value";
  EXPECT_EQ(r.warnings[0].rfind(where, 0), 0u) << r.warnings[0];
  EXPECT_EQ(find_metric(r.metrics, "gait_events_f1"), nullptr);
  EXPECT_EQ(find_metric(r.metrics, "stride_time_mae_s"), nullptr);
  // The metrics of the other truths stay as they were.
  for (const char* name : {"steps", "strides_detected", "strides_true"}) {
    const double* a = find_metric(plain.metrics, name);
    const double* b = find_metric(r.metrics, name);
    ASSERT_NE(a, nullptr) << name;
    ASSERT_NE(b, nullptr) << name;
    EXPECT_EQ(*a, *b) << name;
  }
}

}  // namespace
}  // namespace footnav::eval
