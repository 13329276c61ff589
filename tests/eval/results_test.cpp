// Results presentation and the parallel runner, with a stand-in for reading and tracking.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <thread>

#include "footnav/eval/results.hpp"
#include "footnav/eval/run_manifest.hpp"

namespace footnav::eval {
namespace {

ManifestResults sample_results() {
  ManifestResults r;
  r.method = "paper";
  r.recordings.push_back({"a", {{"samples", 100}, {"return_error_2d_m", 0.5}}, ""});
  r.recordings.push_back({"b", {{"samples", 300}, {"return_error_2d_m", 1.5}, {"armse_2d_m", NAN}}, ""});
  r.recordings.push_back({"c", {}, "c.csv:3: expected a number"});
  r.recordings.push_back({"d", {{"samples", 200}, {"return_error_2d_m", 2.5}}, ""});
  r.recordings[3].faults.gaps = 2;
  r.recordings[3].faults.rejected_updates = 1;
  return r;
}

TEST(Results, JsonShape) {
  const auto doc = nlohmann::json::parse(to_json_text(sample_results()));
  EXPECT_EQ(doc["method"], "paper");
  ASSERT_EQ(doc["recordings"].size(), 4u);
  EXPECT_EQ(doc["recordings"][0]["id"], "a");
  EXPECT_TRUE(doc["recordings"][0]["error"].is_null());
  EXPECT_TRUE(doc["recordings"][0]["metrics"]["samples"].is_number_integer());
  EXPECT_DOUBLE_EQ(doc["recordings"][0]["metrics"]["return_error_2d_m"].get<double>(), 0.5);
  EXPECT_TRUE(doc["recordings"][1]["metrics"]["armse_2d_m"].is_null());  // NaN -> null
  EXPECT_EQ(doc["recordings"][2]["error"], "c.csv:3: expected a number");
  EXPECT_TRUE(doc["recordings"][2]["metrics"].is_object());
  // Every fault counter, for every recording and method alike.
  for (const auto& rec : doc["recordings"]) {
    EXPECT_EQ(rec["faults"].size(), 11u);
    for (const char* k : {"nonfinite_samples", "gaps", "attitude_resets", "rejected_updates", "disturbed_mag"})
      EXPECT_TRUE(rec["faults"].contains(k)) << k;
  }
  EXPECT_EQ(doc["recordings"][3]["faults"]["gaps"], 2);
  EXPECT_EQ(doc["recordings"][3]["faults"]["rejected_updates"], 1);
  EXPECT_FALSE(sample_results().all_ok());
}

TEST(Results, MediansSkipMissingAndNan) {
  const ManifestResults r = sample_results();
  const auto names = metric_names(r);
  ASSERT_EQ(names.size(), 3u);
  EXPECT_EQ(names[2], "armse_2d_m");
  const auto med = metric_medians(r, names);
  EXPECT_DOUBLE_EQ(med[0], 200.0);
  EXPECT_DOUBLE_EQ(med[1], 1.5);
  EXPECT_TRUE(std::isnan(med[2]));
  const std::string table = format_table(r);
  EXPECT_NE(table.find("median"), std::string::npos);
  EXPECT_NE(table.find("error: c:"), std::string::npos);
  EXPECT_NE(table.find("1.500"), std::string::npos);
}

TEST(RunManifest, OrderAndContentDoNotDependOnJobs) {
  Manifest m;
  for (int i = 0; i < 9; ++i) m.recordings.push_back({.id = "r" + std::to_string(i)});
  // Later recordings finish first, and one fails: results still land in manifest order.
  auto evaluate = [](const RecordingEntry& e) {
    const int i = std::stoi(e.id.substr(1));
    std::this_thread::sleep_for(std::chrono::milliseconds(2 * (9 - i)));
    if (i == 4) return RecordingResult{e.id, {}, "cannot read"};
    return RecordingResult{e.id, {{"samples", double(i * 10)}}, ""};
  };
  const std::string one = to_json_text(run_manifest_with(m, "paper", 1, evaluate));
  for (unsigned jobs : {2u, 4u, 16u, 0u}) {
    const ManifestResults r = run_manifest_with(m, "paper", jobs, evaluate);
    EXPECT_EQ(to_json_text(r), one) << jobs << " jobs";
    EXPECT_FALSE(r.all_ok());
    EXPECT_EQ(r.recordings[4].error, "cannot read");
    EXPECT_EQ(r.recordings[8].id, "r8");
  }
}

TEST(RunManifest, AThrowingRecordingDoesNotStopTheRun) {
  Manifest m;
  m.recordings.push_back({.id = "x"});
  m.recordings.push_back({.id = "y"});
  const ManifestResults r = run_manifest_with(m, "paper", 2, [](const RecordingEntry& e) {
    if (e.id == "x") throw std::runtime_error("boom");
    return RecordingResult{e.id, {{"samples", 1}}, ""};
  });
  EXPECT_FALSE(r.recordings[0].ok());
  EXPECT_NE(r.recordings[0].error.find("boom"), std::string::npos);
  EXPECT_TRUE(r.recordings[1].ok());
}

}  // namespace
}  // namespace footnav::eval
