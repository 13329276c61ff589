// Clock alignment of the two feet's recordings on the shared real walks (FOOTNAV_DATA).
#include "footnav/pipeline/clock_alignment.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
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
    // Measured: walk +1.5 +- 4.1 ms, stairs up +0.0 +- 8.6 ms, stairs down -0.2 +- 6.2 ms.
    EXPECT_LT(std::abs(a.offset_s), 0.010) << walk;
    EXPECT_LT(std::abs(a.offset_s), 3 * a.offset_std_s) << walk;
    EXPECT_GT(a.offset_std_s, 0) << walk;
    EXPECT_LT(a.offset_std_s, 0.020) << walk;
    EXPECT_GE(a.windows, 1) << walk;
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
    // Measured: errors of +1.7, +1.4, -0.2 and -0.4 ms, all below 0.5 sigma. Under 40 s the
    // drift is not resolved (the walk: +-590 ppm; the stairs give one window, drift 0).
    EXPECT_LT(std::abs(a.offset_s - true_offset), 0.010) << name;
    EXPECT_LT(std::abs(a.offset_s - true_offset), 3 * a.offset_std_s) << name;
    if (a.windows >= 2) EXPECT_LT(std::abs(a.drift - true_drift), 3 * a.drift_std) << name;
    for (double t : {r.front().t_s, r.back().t_s})
      EXPECT_NEAR(a.to_left(t), (t - c.d0) / (1 + c.k), 0.010 + 3 * a.offset_std_s) << name << " at " << t;
  }
}

/// The walk played n times one after the other (with a pause of 3 s between), the same for
/// both feet: still one clock, long enough for a drift to show.
std::vector<core::ImuSample> tiled(const std::vector<core::ImuSample>& walk, int n) {
  std::vector<core::ImuSample> out;
  if (walk.empty()) return out;
  const double period = walk.back().t_s - walk.front().t_s + 3;
  for (int i = 0; i < n; ++i)
    for (core::ImuSample s : walk) {
      s.t_s += i * period;
      out.push_back(s);
    }
  return out;
}

// A drift needs a long walk: the gaitmap walk ten times (6.5 min), the right foot's clock
// 200 ppm fast or slow and offset.
TEST(ClockAlignment, RecoversADriftOnALongWalk) {
  const auto entries = manifest_entries();
  SKIP_WITHOUT_DATA(entries, "gaitmap-walk-left");
  const auto l = tiled(read_entry(entries.at("gaitmap-walk-left")), 10);
  const auto r0 = tiled(read_entry(entries.at("gaitmap-walk-right")), 10);
  struct Case { double d0, k; };
  for (const Case c : {Case{0.737, 200e-6}, Case{-2.1, -200e-6}, Case{1.3, 0}}) {
    auto r = r0;
    for (core::ImuSample& s : r) s.t_s = s.t_s + c.d0 + c.k * s.t_s;
    const ClockAlignment a = estimate_clock_alignment(l, r);
    ASSERT_TRUE(a.error.empty()) << a.error;
    const double true_offset = (a.reference_t_s - c.d0) / (1 + c.k) - a.reference_t_s;
    const double true_drift = 1 / (1 + c.k) - 1;
    char name[96];
    std::snprintf(name, sizeof name, "walk x10 %+.3f s %+.0f ppm", c.d0, 1e6 * c.k);
    print(name, a);
    std::printf("    error: offset %+.2f ms (%.2f sigma), drift %+.1f ppm (%.2f sigma)\n",
                1e3 * (a.offset_s - true_offset), std::abs(a.offset_s - true_offset) / a.offset_std_s,
                1e6 * (a.drift - true_drift), std::abs(a.drift - true_drift) / a.drift_std);
    // Measured: offset errors +1.35 .. +1.40 ms (1.1 .. 1.2 sigma, sigma 1.2 ms), drift errors
    // +0.4 .. +0.6 ppm (sigma 10 ppm), 41 windows.
    EXPECT_LT(std::abs(a.offset_s - true_offset), 0.005);
    EXPECT_LT(std::abs(a.offset_s - true_offset), 3 * a.offset_std_s);
    EXPECT_LT(std::abs(a.drift - true_drift), 5e-6);
    EXPECT_LT(std::abs(a.drift - true_drift), 3 * a.drift_std);
    EXPECT_LT(a.drift_std, 30e-6);
    EXPECT_GE(a.windows, 30);
  }
}

/// s, the offset the annotations imply: a symmetric gait has as long a double support from
/// a left heel strike to the right toe off as from a right heel strike to the left toe off, so
/// half their difference is the right counter's offset; NaN without annotations. Footsteps
/// near the U-turn and gaps outside -0.05 .. 0.6 s (a pause, a missed footstep) are left out.
double annotated_offset_s(const std::filesystem::path& json_path, double rate_hz) {
  std::ifstream in(json_path);
  if (!in) return std::nan("");
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("LeftFootEvents") || !j.contains("RightFootEvents")) return std::nan("");
  struct Step { double off, on; int foot; };
  std::vector<Step> steps;
  for (const auto& e : j["LeftFootEvents"]) steps.push_back({e[0].get<double>(), e[1].get<double>(), 0});
  for (const auto& e : j["RightFootEvents"]) steps.push_back({e[0].get<double>(), e[1].get<double>(), 1});
  std::sort(steps.begin(), steps.end(), [](const Step& a, const Step& b) { return a.off < b.off; });
  double u0 = -1e9, u1 = -1e9;
  if (j.contains("UTurnBoundaries")) u0 = j["UTurnBoundaries"][0].get<double>(), u1 = j["UTurnBoundaries"][1].get<double>();
  double lr = 0, rl = 0;
  int nlr = 0, nrl = 0;
  for (size_t i = 1; i < steps.size(); ++i) {
    const Step &a = steps[i - 1], &b = steps[i];
    if (a.foot == b.foot || (b.off > u0 - 30 && b.off < u1 + 30)) continue;
    const double gap = b.off - a.on;
    if (gap <= -5 || gap >= 60) continue;
    (a.foot == 0 ? lr : rl) += gap;
    (a.foot == 0 ? nlr : nrl) += 1;
  }
  if (nlr == 0 || nrl == 0) return std::nan("");
  return 0.5 * (rl / nrl - lr / nlr) / rate_hz;
}

// The Xsens walks: each foot its own packet counter, both started together: the annotated
// swings of one foot fall between those of the other, and the double supports on the two
// sides agree within 17 ms (annotated_offset_s: -17 .. +6 ms over the 19 walks).
TEST(ClockAlignment, XsensPairsAllGiveAnEstimate) {
  const auto entries = manifest_entries();
  SKIP_WITHOUT_DATA(entries, "xsens-1-1-left");
  int pairs = 0;
  double sum = 0;
  for (const auto& [id, e] : entries) {
    if (id.rfind("xsens-", 0) != 0 || id.size() < 5 || id.compare(id.size() - 5, 5, "-left") != 0) continue;
    const std::string trial = id.substr(0, id.size() - 5);
    ASSERT_EQ(entries.count(trial + "-right"), 1u) << trial;
    const auto l = read_entry(e), r = read_entry(entries.at(trial + "-right"));
    const ClockAlignment a = estimate_clock_alignment(l, r);
    print(trial, a);
    const double annotated = annotated_offset_s(e.gait_events.path, 100);
    std::printf("    annotations: %+.1f ms\n", 1e3 * annotated);
    ++pairs;
    EXPECT_TRUE(a.error.empty()) << trial << ": " << a.error;
    if (!a.error.empty()) continue;
    // Measured: -30.7 (9-1) .. +6.0 ms, 1 sigma 6.0 .. 10.5 ms; from the annotations' figure
    // within 33 ms (9-1), within 19 ms on the 18 others.
    EXPECT_LT(std::abs(a.offset_s), 0.040) << trial;
    EXPECT_LT(a.offset_std_s, 0.020) << trial;
    EXPECT_GT(a.offset_std_s, 0) << trial;
    if (std::isfinite(annotated)) EXPECT_LT(std::abs(a.offset_s - annotated), 0.040) << trial;
    sum += a.offset_s;
  }
  EXPECT_EQ(pairs, 19);
  std::printf("mean offset over %d Xsens pairs: %+.2f ms\n", pairs, 1e3 * sum / pairs);
  EXPECT_LT(std::abs(sum / pairs), 0.010);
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

// The feet standing still before the Xsens walk 1-1 starts (its first footstep is at 4.6 s):
// no motion, no estimate.
TEST(ClockAlignment, StandingStillIsAnError) {
  const auto entries = manifest_entries();
  SKIP_WITHOUT_DATA(entries, "xsens-1-1-left");
  auto l = read_entry(entries.at("xsens-1-1-left")), r = read_entry(entries.at("xsens-1-1-right"));
  const auto before = [](std::vector<core::ImuSample> v, double t) {
    v.erase(std::remove_if(v.begin(), v.end(), [t](const core::ImuSample& s) { return s.t_s >= t; }), v.end());
    return v;
  };
  l = before(l, 4.0), r = before(r, 4.0);
  ASSERT_GT(l.size(), 300u);
  ASSERT_GT(r.size(), 300u);
  const ClockAlignment a = estimate_clock_alignment(l, r);
  print("xsens-1-1 standing", a);
  EXPECT_NE(a.error.find("no motion"), std::string::npos) << a.error;
  EXPECT_EQ(a.windows, 0);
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

// The right foot's walk a minute later than the left's: beyond the search range of +-5 s,
// nothing in common.
TEST(ClockAlignment, NoOverlapWithinTheSearchRangeIsAnError) {
  const auto entries = manifest_entries();
  SKIP_WITHOUT_DATA(entries, "gaitmap-walk-left");
  const auto l = read_entry(entries.at("gaitmap-walk-left"));
  auto r = read_entry(entries.at("gaitmap-walk-right"));
  for (core::ImuSample& s : r) s.t_s += 60;
  const ClockAlignment a = estimate_clock_alignment(l, r);
  print("gaitmap-walk, right +60 s", a);
  EXPECT_NE(a.error.find("no common activity"), std::string::npos) << a.error;
  EXPECT_EQ(a.windows, 0);
  ClockAlignmentSettings wide;
  wide.search_s = 70;
  const ClockAlignment b = estimate_clock_alignment(l, r, wide);
  print("  searched within +-70 s", b);
  ASSERT_TRUE(b.error.empty()) << b.error;
  EXPECT_NEAR(b.offset_s, -60, 0.010);
}

}  // namespace
}  // namespace footnav::pipeline
