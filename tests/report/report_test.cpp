// footnav::report without a browser: numbers and ticks, decimation, floors, the SVG's
// well-formedness, unwrapped headings, the plots and summary of each kind of method, the
// report's size for an hour of walking, and the progress bar.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <regex>
#include <string>

#include "footnav/report/decimate.hpp"
#include "footnav/io/read_recording.hpp"
#include "footnav/report/floors.hpp"
#include "footnav/report/gait_plots.hpp"
#include "footnav/report/gait_section.hpp"
#include "footnav/report/html_report.hpp"
#include "footnav/report/plots.hpp"
#include "footnav/report/progress_bar.hpp"
#include "footnav/report/svg.hpp"
#include "footnav/report/unwrap.hpp"
#include "synthetic_walk.hpp"
#include "test_paths.hpp"
#include "xml_check.hpp"

namespace fr = footnav::report;
using footnav::test::add_synthetic_strides;
using footnav::test::synthetic_walk;
using footnav::test::xml_fault;

namespace {

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

}  // namespace

TEST(Svg, NumbersAndTicks) {
  EXPECT_EQ(fr::num(12.50), "12.5");
  EXPECT_EQ(fr::num(-0.04), "0");
  EXPECT_EQ(fr::num(3.0), "3");
  EXPECT_EQ(fr::num(NAN), "0");
  const auto t = fr::nice_ticks(-3.2, 17.9, 5);
  ASSERT_GE(t.size(), 3u);
  EXPECT_GE(t.front(), -3.2);
  EXPECT_LE(t.back(), 17.9);
  const double step = t[1] - t[0];
  for (size_t i = 1; i < t.size(); ++i) EXPECT_NEAR(t[i] - t[i - 1], step, 1e-9);
  const double m = step / std::pow(10.0, std::floor(std::log10(step)));
  EXPECT_TRUE(std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 5) < 1e-9) << step;
  EXPECT_DOUBLE_EQ(fr::nice_length(7.3), 5);
  EXPECT_DOUBLE_EQ(fr::nice_length(0.031), 0.02);
  EXPECT_EQ(fr::xml_escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
}

TEST(Decimate, StraightLineKeepsEndsAndCornerSurvives) {
  std::vector<fr::Point2> line;
  for (int i = 0; i <= 1000; ++i) line.push_back({double(i), 0});
  for (int i = 1; i <= 1000; ++i) line.push_back({1000, double(i)});
  const auto keep = fr::decimate_polyline(line, 0.5);
  ASSERT_EQ(keep.size(), 3u);
  EXPECT_EQ(keep.front(), 0u);
  EXPECT_EQ(keep[1], 1000u);
  EXPECT_EQ(keep.back(), line.size() - 1);
  // A circle of radius 100 at 0.5 tolerance needs far fewer than its 10000 points, yet no
  // chord may stray more than the tolerance: sagitta r(1 - cos(a/2)) <= 0.5.
  std::vector<fr::Point2> circle;
  for (int i = 0; i <= 10000; ++i) {
    const double a = 2 * 3.14159265358979 * i / 10000;
    circle.push_back({100 * std::cos(a), 100 * std::sin(a)});
  }
  const auto kc = fr::decimate_polyline(circle, 0.5);
  EXPECT_LT(kc.size(), 200u);
  EXPECT_GT(kc.size(), 20u);
}

TEST(Decimate, MinMaxBucketsKeepPeaks) {
  std::vector<double> t, v;
  for (int i = 0; i < 100000; ++i) {
    t.push_back(i * 0.01);
    v.push_back(i == 54321 ? 1e3 : std::sin(i * 0.001));
  }
  const auto idx = fr::min_max_buckets(t, v, 500);
  EXPECT_LE(idx.size(), 1000u);
  bool peak = false;
  for (size_t k = 0; k < idx.size(); ++k) {
    if (idx[k] == 54321) peak = true;
    if (k > 0) EXPECT_LT(idx[k - 1], idx[k]);
  }
  EXPECT_TRUE(peak);
}

TEST(Floors, TwoLevelsJoinedByStairs) {
  std::vector<double> t, z;
  double h = 0;
  for (int k = 0; k < 60; ++k) {
    if (k >= 20 && k < 32) h += 0.34;  // 12 strides of stairs, 4.08 m
    if (k >= 45 && k < 57) h -= 0.34;  // and back down
    t.push_back(k);
    z.push_back(h + 0.01 * std::sin(k));
  }
  const auto floors = fr::detect_floors(t, z);
  ASSERT_EQ(floors.size(), 2u);
  EXPECT_NEAR(floors[0].height_m, 0, 0.05);
  EXPECT_NEAR(floors[1].height_m, 4.08, 0.05);
  EXPECT_EQ(floors[0].visits.size(), 2u);  // before and after the upper floor
  EXPECT_EQ(floors[1].visits.size(), 1u);
  EXPECT_TRUE(fr::changes_height(z));
  EXPECT_FALSE(fr::changes_height(std::vector<double>(10, 0.2)));
}

TEST(Plots, TrackPlotIsWellFormedXmlWithOneMarkerPerStep) {
  const auto walk = synthetic_walk(120, 100, 12);
  const std::string svg = fr::track_plot_document(walk, "walk <with> stairs & more");
  EXPECT_EQ(xml_fault(svg), "");
  EXPECT_EQ(count(svg, "class=\"step-marker\""), walk.steps.size());
  EXPECT_EQ(count(svg, "class=\"start-marker\""), 1u);
  EXPECT_EQ(count(svg, "class=\"end-marker\""), 1u);
  EXPECT_EQ(count(svg, "class=\"scale-bar\""), 1u);
  // It climbs 12 x 0.35 m: the height profile and two floors are drawn.
  EXPECT_EQ(count(svg, "class=\"plot height\""), 1u);
  EXPECT_EQ(count(svg, "class=\"floor\""), 2u);
  // A walk on one level has no height profile.
  const std::string flat = fr::track_plot_document(synthetic_walk(60, 100, 0), "flat");
  EXPECT_EQ(xml_fault(flat), "");
  EXPECT_EQ(count(flat, "class=\"plot height\""), 0u);
}

TEST(Plots, TopViewUsesOneScaleForBothAxes) {
  // The square's sides are equal in metres, so they must be equal in pixels.
  const auto walk = synthetic_walk(80, 100, 0);
  const std::string svg = fr::top_view_svg(walk, nullptr, fr::TopViewOptions{});
  std::regex re("class=\"step-marker\" cx=\"([-0-9.]+)\" cy=\"([-0-9.]+)\"");
  double x_lo = 1e9, x_hi = -1e9, y_lo = 1e9, y_hi = -1e9;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it) {
    const double x = std::stod((*it)[1]), y = std::stod((*it)[2]);
    x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x), y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
  }
  ASSERT_GT(x_hi - x_lo, 100);
  EXPECT_NEAR((x_hi - x_lo) / (y_hi - y_lo), 1.0, 0.02);
}

TEST(Unwrap, AddsTurnsAcrossTheWrapAndSkipsGaps) {
  const std::vector<double> u = fr::unwrap_degrees({170, 179, -179, -170, NAN, 175, -10, 20});
  ASSERT_EQ(u.size(), 8u);
  EXPECT_DOUBLE_EQ(u[2], 181);
  EXPECT_DOUBLE_EQ(u[3], 190);
  EXPECT_TRUE(std::isnan(u[4]));
  EXPECT_DOUBLE_EQ(u[5], 175);  // nearest to 190, across the gap
  EXPECT_DOUBLE_EQ(u[6], 350);  // 175 deg on, not 185 back
  EXPECT_DOUBLE_EQ(u[7], 380);
  // A second series joins the first one's branch at their first common sample.
  const std::vector<double> b = fr::on_branch_of({NAN, -178, -170}, {NAN, 181, 190});
  EXPECT_DOUBLE_EQ(b[1], 182);
  EXPECT_DOUBLE_EQ(b[2], 190);
}

namespace {

/// The number of strokes ("M") of the path with class `cls` in `svg`, and its largest
/// vertical step between consecutive points.
std::pair<int, double> strokes_and_jump(const std::string& svg, const std::string& cls) {
  const size_t c = svg.find("class=\"" + cls + "\"");
  if (c == std::string::npos) return {0, 0};
  const size_t d0 = svg.rfind("d=\"", c) + 3, d1 = svg.find('"', d0);
  const std::string d = svg.substr(d0, d1 - d0);
  std::regex re("([ML])([-0-9.]+),([-0-9.]+)");
  int strokes = 0;
  double jump = 0, last = NAN;
  for (auto it = std::sregex_iterator(d.begin(), d.end(), re); it != std::sregex_iterator(); ++it) {
    const double y = std::stod((*it)[3]);
    if ((*it)[1] == "M") ++strokes, last = NAN;
    if (std::isfinite(last)) jump = std::max(jump, std::abs(y - last));
    last = y;
  }
  return {strokes, jump};
}

}  // namespace

TEST(Plots, HeadingIsUnwrappedAtTheWrap) {
  // Around the square twice: the wrapped heading crosses +-180 deg four times.
  auto walk = synthetic_walk(140, 100, 0);
  for (auto& d : walk.diagnostics) {
    d.fused_heading_rad = float(std::remainder(double(d.fused_heading_rad), 2 * 3.14159265358979));
    d.gyro_heading_rad = float(std::remainder(double(d.gyro_heading_rad), 2 * 3.14159265358979));
  }
  const std::string svg = fr::heading_svg(walk, 900, 260);
  EXPECT_EQ(xml_fault(svg), "");
  for (const char* cls : {"fused", "gyro"}) {
    const auto [strokes, jump] = strokes_and_jump(svg, cls);
    EXPECT_EQ(strokes, 1) << cls;
    // A 90 deg turn within a pixel column steps about 1/8 of the plot (194 px over ~700 deg).
    EXPECT_LT(jump, 40) << cls;
  }
}

/// The synthetic walk as an ESKF method records it: the filter's yaw and the detector.
footnav::pipeline::TrackResult eskf_walk() {
  auto walk = synthetic_walk(50, 100, 0);
  walk.summary.method = "eskf";
  for (size_t i = 0; i < walk.diagnostics.size(); ++i) {
    auto& d = walk.diagnostics[i];
    d.gyro_heading_rad = d.compass_heading_rad = NAN;
    d.accel_sq_filtered = d.gyro_sq_filtered = NAN;
    d.has_compass = false;
    d.stance_statistic = walk.poses[i].stance ? 3.f : 2000.f;
    d.stance_threshold = 60.f;
    d.kind = footnav::pipeline::DiagnosticsKind::kEskf;
  }
  return walk;
}

TEST(Plots, EskfGaitPlotShowsItsStatisticAndThreshold) {
  const auto walk = eskf_walk();
  const std::string gait = fr::gait_svg(walk, {}, 0, 0, 900, 340, "gait");
  EXPECT_EQ(xml_fault(gait), "");
  EXPECT_EQ(count(gait, "no diagnostics"), 0u);
  EXPECT_EQ(count(gait, "ESKF zero-velocity detector (eskf)"), 1u);
  EXPECT_EQ(count(gait, "class=\"statistic\""), 1u);
  EXPECT_EQ(count(gait, "class=\"threshold\""), 1u);
  EXPECT_EQ(count(gait, "class=\"accel\""), 0u);
  const std::string heading = fr::heading_svg(walk, 900, 260);
  EXPECT_EQ(strokes_and_jump(heading, "fused").first, 1);
  EXPECT_EQ(count(heading, "class=\"compass\""), 0u);
  EXPECT_EQ(count(heading, "class=\"compass-note\""), 1u);
  // The paper's plot names its own statistics.
  const std::string paper = fr::gait_svg(synthetic_walk(60, 100, 0), {}, 0, 0, 900, 340, "gait");
  EXPECT_EQ(count(paper, "paper's C1 / C2"), 1u);
  EXPECT_EQ(count(paper, "class=\"accel\""), 1u);
}

TEST(Plots, EskfGaitPlotDrawsTheAnnotatedContactsInsideItsSvg) {
  const auto walk = eskf_walk();
  footnav::eval::GaitEventTimes events;
  events.ic_s = {10.4, 11.4, 12.4};
  events.tc_s = {10.0, 11.0};
  const std::string gait = fr::gait_svg(walk, {}, 0, 0, 900, 340, "gait", &events);
  EXPECT_EQ(xml_fault(gait), "");
  EXPECT_EQ(count(gait, "class=\"truth-ic\""), 3u);
  EXPECT_EQ(count(gait, "class=\"truth-tc\""), 2u);
  // The marks are over the panel: after its last series, before the one closing tag.
  EXPECT_GT(gait.find("class=\"truth-ic\""), gait.find("class=\"threshold\""));
  EXPECT_EQ(count(gait, "</svg>"), 1u);
  EXPECT_EQ(gait.substr(gait.size() - 6), "</svg>");
}

TEST(HtmlReport, SummaryShowsWhatApplies) {
  footnav::pipeline::Summary s;
  s.distance_2d_m = 100;
  s.return_error_2d_m = 5;
  EXPECT_TRUE(fr::reads_as_loop(s, false));  // 5 % apart: a loop
  s.return_error_2d_m = 5.5;
  EXPECT_FALSE(fr::reads_as_loop(s, false));
  EXPECT_TRUE(fr::reads_as_loop(s, true));   // the truth says so
  s.distance_2d_m = 0;
  s.return_error_2d_m = 0;
  EXPECT_FALSE(fr::reads_as_loop(s, false));  // no steps: no loop to close

  // The square walk ends away from its start (50 s: three sides).
  const auto walk = eskf_walk();
  fr::ReportData d;
  d.result = &walk;
  std::string html = fr::html_report(d);
  EXPECT_EQ(count(html, "start-to-end distance"), 1u);
  EXPECT_EQ(count(html, "return error"), 0u);
  EXPECT_EQ(count(html, "C1 / C2 (Eq. 9, 10)"), 0u);
  d.closed_loop_truth = true;
  html = fr::html_report(d);
  EXPECT_EQ(count(html, "start-to-end distance"), 0u);
  EXPECT_EQ(count(html, "return error 2D / 3D"), 1u);
  auto paper = synthetic_walk(60, 100, 0);
  paper.summary.method = "paper";
  d.result = &paper;
  EXPECT_EQ(count(fr::html_report(d), "motion segments by C1 / C2 (Eq. 9, 10)"), 1u);
}

TEST(HtmlReport, FootprintsAreDrawnInTheTopView) {
  const auto walk = synthetic_walk(30, 100, 0);
  const std::vector<footnav::core::Vec3> fp{{0, 0, 0}, {1.2, 0.1, 0}, {2.4, -0.1, 0}};
  fr::ReportData d;
  d.result = &walk;
  d.footprints = &fp;
  d.footprints_label = "footprints (3)";
  const std::string html = fr::html_report(d);
  EXPECT_EQ(count(html, "class=\"footprint\""), 3u);
  EXPECT_EQ(count(html, "\"footprints\":["), 1u);  // and in the 3D view's data
}

TEST(HtmlReport, OneHourStaysUnderAFewMegabytes) {
  const auto walk = synthetic_walk(3600, 200, 12);  // 720000 samples, ~3600 steps
  fr::ReportData d;
  d.title = "one hour";
  d.result = &walk;
  const std::string html = fr::html_report(d);
  EXPECT_LT(html.size(), 3u << 20) << html.size();
  std::printf("one hour, %zu samples, %zu steps: report %zu bytes\n", walk.poses.size(),
              walk.steps.size(), html.size());
  EXPECT_EQ(count(html, "class=\"step-marker\""), walk.steps.size());
  const size_t t0 = html.find("<table id=\"steps\""), t1 = html.find("</table>", t0);
  ASSERT_NE(t0, std::string::npos);
  EXPECT_EQ(count(html.substr(t0, t1 - t0), "<tr><td>"), walk.steps.size());
  // Self-contained: nothing to fetch.
  EXPECT_EQ(count(html, "src=\"http"), 0u);
  EXPECT_EQ(count(html, "href=\"http"), 0u);
  EXPECT_EQ(count(html, "<link"), 0u);
  // Every SVG in it is well-formed XML.
  size_t svgs = 0;
  for (size_t p = html.find("<svg"); p != std::string::npos; p = html.find("<svg", p + 1)) {
    const size_t e = html.find("</svg>", p);
    ASSERT_NE(e, std::string::npos);
    EXPECT_EQ(xml_fault(std::string_view(html).substr(p, e + 6 - p)), "") << "svg " << svgs;
    ++svgs;
  }
  EXPECT_GE(svgs, 5u);
}

namespace {

/// The part of `html` from `open` to the next `close`, or "" without `open`.
std::string between(const std::string& html, const std::string& open, const std::string& close) {
  const size_t a = html.find(open);
  if (a == std::string::npos) return "";
  return html.substr(a, html.find(close, a) - a);
}

/// The sum of the data-count of a histogram's bins.
size_t binned(const std::string& svg) {
  std::regex re("class=\"bin\" data-count=\"([0-9]+)\"");
  size_t n = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
    n += std::stoul((*it)[1]);
  return n;
}

void expect_well_formed_svgs(const std::string& html) {
  for (size_t p = html.find("<svg"); p != std::string::npos; p = html.find("<svg", p + 1)) {
    const size_t e = html.find("</svg>", p);
    ASSERT_NE(e, std::string::npos);
    EXPECT_EQ(xml_fault(std::string_view(html).substr(p, e + 6 - p)), "") << html.substr(p, 80);
  }
}

}  // namespace

TEST(GaitSection, SyntheticWalkHasARowAndABarPerStrideAndItsBouts) {
  auto walk = synthetic_walk(60, 100, 0);
  add_synthetic_strides(&walk, 2);
  const size_t n = walk.strides.size();
  ASSERT_GT(n, 40u);
  fr::ReportData d;
  d.result = &walk;
  const std::string html = fr::html_report(d);
  const std::string section = between(html, "<section id=\"gait-section\"", "</section>");
  ASSERT_FALSE(section.empty());
  EXPECT_NE(section.find("data-strides=\"" + std::to_string(n) + "\""), std::string::npos);
  expect_well_formed_svgs(section);
  // One row per stride, one bar of swing per stride, stance for all but the first of a bout.
  EXPECT_EQ(count(between(section, "<table id=\"strides\"", "</table>"), "<tr><td>"), n);
  EXPECT_EQ(count(section, "class=\"swing-bar\""), n);
  EXPECT_EQ(count(section, "class=\"stance-bar\""), n - 2);
  // The histograms count every stride with the figure once.
  EXPECT_EQ(binned(between(section, "id=\"hist-stride-length\"", "</svg>")), n);
  EXPECT_EQ(binned(between(section, "id=\"hist-stride-time\"", "</svg>")), n - 2);
  EXPECT_EQ(count(section, "class=\"plot stride-parameter\""), 6u);
  EXPECT_EQ(count(section, "class=\"stride-points\""), 6u);
  // Two bouts and the walk, every parameter of each: its mean, SD and CV.
  const std::string summary = between(section, "<table id=\"gait-summary\"", "</table>");
  const size_t params = count(summary, "<tr data-bout=\"0\">");
  EXPECT_EQ(params, 14u);
  EXPECT_EQ(count(summary, "<tr data-bout=\"1\">"), params);
  EXPECT_EQ(count(summary, "<tr data-bout=\"2\">"), params);
  // Shown in cm, deg and %, the data SI: 0.12 m lift, 0.35 rad, 60 % stance.
  EXPECT_NE(section.find("<th>max lift (cm)</th>"), std::string::npos);
  EXPECT_NE(summary.find("<td>max lift (cm)</td><td>" + std::to_string(n) + "</td><td>12</td><td>0</td><td>0</td>"),
            std::string::npos);
  EXPECT_NE(summary.find("<td>pitch at initial contact (deg)</td><td>" + std::to_string(n) + "</td><td>20.1</td>"),
            std::string::npos);
  EXPECT_NE(summary.find("<td>stance (%)</td><td>" + std::to_string(n - 2) + "</td><td>60</td>"), std::string::npos);
}

TEST(GaitSection, WalkWithoutStridesSaysSo) {
  const auto walk = synthetic_walk(30, 100, 0);
  const std::string section = fr::gait_section_html(walk);
  EXPECT_NE(section.find("data-strides=\"0\""), std::string::npos);
  EXPECT_NE(section.find("no strides found"), std::string::npos);
  EXPECT_EQ(count(section, "<svg"), 0u);
}

TEST(GaitSection, HistogramBinsAreRoundAndHoldEveryValue) {
  auto walk = synthetic_walk(200, 50, 0);
  add_synthetic_strides(&walk);
  const std::string svg = fr::stride_histogram_svg(walk.strides, "stride_length_m", 440, 220, "h");
  EXPECT_EQ(xml_fault(svg), "");
  EXPECT_EQ(binned(svg), walk.strides.size());
  const size_t bins = count(svg, "class=\"bin\"");
  EXPECT_GE(bins, 4u);
  EXPECT_LE(bins, 31u);
}

TEST(GaitSection, OneHourOfStridesKeepsTheReportUnderAFewMegabytes) {
  auto walk = synthetic_walk(3600, 200, 12);
  add_synthetic_strides(&walk, 3);
  fr::ReportData d;
  d.result = &walk;
  const std::string html = fr::html_report(d);
  EXPECT_LT(html.size(), 3u << 20) << html.size();
  std::printf("one hour with %zu strides: report %zu bytes\n", walk.strides.size(), html.size());
  EXPECT_EQ(count(between(html, "<table id=\"strides\"", "</table>"), "<tr><td>"), walk.strides.size());
  EXPECT_EQ(count(html, "class=\"swing-bar\""), walk.strides.size());
  // Dots are thinned to at most 2 per pixel column of the 370 px wide plots.
  EXPECT_LE(count(between(html, "id=\"gait-stride_length_m\"", "</svg>"), "h0"), 2u * 370);
}

TEST(GaitSection, RealRecordingHasARowPerStrideOfTheTracker) {
  const std::string data = footnav::test::data_dir();
  if (data.empty()) GTEST_SKIP() << "shared datasets absent (FOOTNAV_DATA)";
  // gaitmap's sample: 2 x 20 m, walk, turn, walk back, its left foot.
  footnav::io::ReadOptions read;
  read.format = "gaitmap-csv";
  read.sensor = "left_sensor";
  auto rec = footnav::io::read_recording(data + "/gaitmap/imu_sample.csv", read);
  ASSERT_TRUE(rec.ok()) << rec.error().to_string();
  footnav::pipeline::TrackOptions options;
  options.record_diagnostics = true;
  options.gait = true;
  const auto tracked = footnav::pipeline::track(rec.value().samples, options);
  ASSERT_TRUE(tracked.error.empty()) << tracked.error;
  const size_t n = tracked.strides.size();
  ASSERT_GT(n, 15u);  // some 2 x 14 strides of 1.4 m, less those of the turn and the ends
  fr::ReportData d;
  d.result = &tracked;
  const std::string html = fr::html_report(d);
  const std::string section = between(html, "<section id=\"gait-section\"", "</section>");
  expect_well_formed_svgs(section);
  EXPECT_EQ(count(between(section, "<table id=\"strides\"", "</table>"), "<tr><td>"), n);
  EXPECT_EQ(count(section, "class=\"swing-bar\""), n);
  size_t with_stride_time = 0;
  for (double v : fr::stride_values(tracked.strides, "stride_time_s")) with_stride_time += std::isfinite(v);
  EXPECT_EQ(count(section, "class=\"stance-bar\""), with_stride_time);
  EXPECT_EQ(binned(between(section, "id=\"hist-stride-length\"", "</svg>")), n);
  EXPECT_EQ(binned(between(section, "id=\"hist-stride-time\"", "</svg>")), with_stride_time);
  // The existing pieces stay: one step row per step.
  EXPECT_EQ(count(between(html, "<table id=\"steps\"", "</table>"), "<tr><td>"), tracked.steps.size());
}

TEST(ProgressBar, RendersAndStaysSilentWhenDisabled) {
  EXPECT_EQ(fr::ProgressBar::render("eval", 3, 6, 1.23, 10), "eval [#####.....]  50 %  3/6  1.2 s");
  EXPECT_EQ(fr::ProgressBar::render("x", 9, 0, 0, 4), "x [####] 100 %  0/0  0.0 s");
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  EXPECT_FALSE(fr::ProgressBar::is_terminal(f));
  {
    fr::ProgressBar off(f, "off", 10, false);
    for (int i = 0; i < 10; ++i) off.advance();
  }
  EXPECT_EQ(std::ftell(f), 0L);
  {
    fr::ProgressBar on(f, "on", 4, true);
    on.update(2);
    on.update(1);  // ignored: not monotonic
  }
  std::rewind(f);
  char buf[512] = {};
  const size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  const std::string out(buf, n);
  EXPECT_NE(out.find("on [#"), std::string::npos);
  EXPECT_NE(out.find("100 %  4/4"), std::string::npos);
  EXPECT_EQ(out.back(), '\n');
}
