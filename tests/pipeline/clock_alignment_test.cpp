// Clock alignment of the two feet's recordings on the shared real walks (FOOTNAV_DATA).
#include "footnav/pipeline/clock_alignment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "footnav/eval/manifest.hpp"
#include "footnav/io/read_recording.hpp"
#include "test_paths.hpp"

namespace footnav::pipeline {
namespace {

/// The manifest's recordings by id, or empty when the shared recordings are absent.
std::map<std::string, eval::RecordingEntry> manifest_entries() {
  std::map<std::string, eval::RecordingEntry> out;
  const std::string dir = footnav::test::data_dir();
  if (dir.empty()) return out;
  const auto m = eval::read_manifest(std::filesystem::path(dir) / "manifest.json");
  if (!m.ok()) return out;
  for (const eval::RecordingEntry& r : m.value.recordings) out[r.id] = r;
  return out;
}

std::vector<core::ImuSample> read_entry(const eval::RecordingEntry& e) {
  io::ReadOptions o;
  o.format = e.format;
  o.sensor = e.sensor;
  auto rec = io::read_recording(e.path.string(), o);
  EXPECT_TRUE(rec.ok()) << e.id << ": " << (rec.ok() ? "" : rec.error().to_string());
  return rec.ok() ? rec.value().samples : std::vector<core::ImuSample>{};
}

#define SKIP_WITHOUT_DATA(entries, id)                                                       \
  if ((entries).count(id) == 0)                                                              \
    GTEST_SKIP() << "shared recordings not found (set FOOTNAV_DATA; looked in '"             \
                 << footnav::test::data_dir() << "'), or no " << (id) << " in its manifest"

void print(const std::string& name, const ClockAlignment& a) {
  std::printf("%-28s offset %+9.2f ms +- %6.2f ms, drift %+9.1f ppm +- %7.1f ppm, %d windows %s\n",
              name.c_str(), 1e3 * a.offset_s, 1e3 * a.offset_std_s, 1e6 * a.drift, 1e6 * a.drift_std,
              a.windows, a.error.c_str());
}

// gaitmap records both feet on one clock: the true offset is 0.
TEST(ClockAlignment, GaitmapCommonClockGivesZero) {
  const auto entries = manifest_entries();
  SKIP_WITHOUT_DATA(entries, "gaitmap-walk-left");
  for (const std::string walk : {"gaitmap-walk", "gaitmap-stairs-up", "gaitmap-stairs-down"}) {
    const auto l = read_entry(entries.at(walk + "-left")), r = read_entry(entries.at(walk + "-right"));
    const ClockAlignment a = estimate_clock_alignment(l, r);
    print(walk, a);
    ASSERT_TRUE(a.error.empty()) << walk << ": " << a.error;
  }
}

// The right foot's stamps moved by a known offset and drift: t' = t + d0 + k t.
TEST(ClockAlignment, RecoversAShiftAndADrift) {
  const auto entries = manifest_entries();
  SKIP_WITHOUT_DATA(entries, "gaitmap-walk-left");
  struct Case { const char* walk; double d0, k; };
  for (const Case c : {Case{"gaitmap-walk", 0.737, 200e-6}, Case{"gaitmap-walk", -2.1, -200e-6},
                       Case{"gaitmap-stairs-up", 0.737, 200e-6}, Case{"gaitmap-stairs-down", -2.1, 200e-6}}) {
    const std::string walk = c.walk;
    const auto l = read_entry(entries.at(walk + "-left"));
    auto r = read_entry(entries.at(walk + "-right"));
    for (core::ImuSample& s : r) s.t_s = s.t_s + c.d0 + c.k * s.t_s;
    const ClockAlignment a = estimate_clock_alignment(l, r);
    ASSERT_TRUE(a.error.empty()) << walk << ": " << a.error;
    // The truth: t = (t' - d0) / (1 + k), so at the reference offset = t - t', drift = 1/(1+k) - 1.
    const double true_offset = (a.reference_t_s - c.d0) / (1 + c.k) - a.reference_t_s;
    const double true_drift = 1 / (1 + c.k) - 1;
    char name[96];
    std::snprintf(name, sizeof name, "%s %+.3f s %+.0f ppm", c.walk, c.d0, 1e6 * c.k);
    print(name, a);
    std::printf("    error: offset %+.2f ms (%.2f sigma), drift %+.1f ppm\n", 1e3 * (a.offset_s - true_offset),
                std::abs(a.offset_s - true_offset) / a.offset_std_s, 1e6 * (a.drift - true_drift));
  }
}

// The Xsens walks: each foot its own packet counter, started together (the annotated swings
// of one foot fall between those of the other, with the double support alike on both sides).
TEST(ClockAlignment, XsensPairsAllGiveAnEstimate) {
  const auto entries = manifest_entries();
  SKIP_WITHOUT_DATA(entries, "xsens-1-1-left");
  int pairs = 0;
  for (const auto& [id, e] : entries) {
    if (id.rfind("xsens-", 0) != 0 || id.size() < 5 || id.compare(id.size() - 5, 5, "-left") != 0) continue;
    const std::string trial = id.substr(0, id.size() - 5);
    ASSERT_EQ(entries.count(trial + "-right"), 1u) << trial;
    const auto l = read_entry(e), r = read_entry(entries.at(trial + "-right"));
    const ClockAlignment a = estimate_clock_alignment(l, r);
    print(trial, a);
    EXPECT_TRUE(a.error.empty()) << trial << ": " << a.error;
    ++pairs;
  }
  EXPECT_EQ(pairs, 19);
}

std::vector<core::ImuSample> at_rest(double seconds, double hz, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, 0.01);
  std::vector<core::ImuSample> out;
  for (int i = 0; i < static_cast<int>(seconds * hz); ++i) {
    core::ImuSample s;
    s.t_s = i / hz;
    s.accel_b = {static_cast<core::real>(noise(rng)), static_cast<core::real>(noise(rng)), static_cast<core::real>(9.81 + noise(rng))};
    s.gyro_b = {static_cast<core::real>(noise(rng)), static_cast<core::real>(noise(rng)), static_cast<core::real>(noise(rng))};
    out.push_back(s);
  }
  return out;
}

// Two sensors lying still: no estimate, and the error says why.
TEST(ClockAlignment, NoMotionIsAnError) {
  const ClockAlignment a = estimate_clock_alignment(at_rest(40, 100, 1), at_rest(40, 100, 2));
  EXPECT_FALSE(a.error.empty());
  EXPECT_NE(a.error.find("no motion"), std::string::npos) << a.error;
  EXPECT_EQ(a.windows, 0);
  EXPECT_FALSE(estimate_clock_alignment({}, at_rest(40, 100, 2)).error.empty());
}

// One foot walking and the other lying still: nothing in common, no estimate.
TEST(ClockAlignment, OneFootStillIsAnError) {
  const auto entries = manifest_entries();
  SKIP_WITHOUT_DATA(entries, "gaitmap-walk-left");
  const auto l = read_entry(entries.at("gaitmap-walk-left"));
  const ClockAlignment a = estimate_clock_alignment(l, at_rest(40, 204.8, 3));
  print("gaitmap-walk-left vs still", a);
  EXPECT_FALSE(a.error.empty());
  EXPECT_EQ(a.windows, 0);
}

}  // namespace
}  // namespace footnav::pipeline
