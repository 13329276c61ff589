// footnav simulate | calibrate-mag | track | eval, end to end on a simulated walk.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using footnav::test::run_footnav;
using footnav::test::scratch_dir;

std::string first_line(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return line;
}

TEST(TrackCli, TrajectoryStepsAndSummaryOfASimulatedRectangle) {
  const fs::path d = scratch_dir("track");
  const std::string rec = (d / "rec.csv").string(), truth = (d / "truth.csv").string();
  ASSERT_EQ(run_footnav("simulate --scenario rectangle --seed 3 -o " + rec + " --truth " + truth + " -q", d).status, 0);
  ASSERT_EQ(run_footnav("simulate --scenario mag-calibration --seed 3 -o " + (d / "cal.csv").string() + " -q", d).status, 0);
  const auto cal = run_footnav("calibrate-mag " + (d / "cal.csv").string() + " -o " + (d / "cal.json").string(), d);
  ASSERT_EQ(cal.status, 0) << cal.output;
  const auto r = run_footnav("track " + rec + " --method paper --mag-cal " + (d / "cal.json").string() + " -o " +
                                 (d / "traj.csv").string() + " --steps " + (d / "steps.csv").string() +
                                 " --summary " + (d / "summary.json").string(),
                             d);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(first_line(d / "traj.csv").rfind(
                "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,roll_rad,pitch_rad,yaw_rad,stance,step", 0),
            0u);
  std::ifstream in(d / "summary.json");
  const auto s = nlohmann::json::parse(in);
  for (const char* k : {"samples", "duration_s", "steps", "distance_2d_m", "final_position_m",
                        "return_error_2d_m", "return_error_3d_m"})
    EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_EQ(s["final_position_m"].size(), 3u);
  EXPECT_GT(s["steps"].get<int>(), 10);
  EXPECT_LT(s["return_error_2d_m"].get<double>(), 0.5);  // a rectangle walk returns to its start

  const auto e = run_footnav("eval " + (d / "traj.csv").string() + " --truth " + truth, d);
  EXPECT_EQ(e.status, 0) << e.output;
  EXPECT_NE(e.output.find("return_2d_m"), std::string::npos) << e.output;
}

TEST(TrackCli, BadInputIsOneLineNamingFileAndLineAndLeavesNoOutput) {
  const fs::path d = scratch_dir("bad");
  const fs::path rec = d / "bad.csv";
  {
    std::ofstream out(rec);
    out << "t_s,accel_x_mps2,accel_y_mps2,accel_z_mps2,gyro_x_radps,gyro_y_radps,gyro_z_radps\n"
        << "0.00,0,0,9.8,0,0,0\n0.01,0,0,9.8,0,zero,0\n";
  }
  const fs::path traj = d / "traj.csv";
  const auto r = run_footnav("track " + rec.string() + " -o " + traj.string(), d);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("bad.csv:3"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(traj));
}

TEST(TrackCli, TimeGoingBackwardsIsRefused) {
  const fs::path d = scratch_dir("backwards");
  const fs::path rec = d / "back.csv";
  {
    std::ofstream out(rec);
    out << "t_s,accel_x_mps2,accel_y_mps2,accel_z_mps2,gyro_x_radps,gyro_y_radps,gyro_z_radps\n"
        << "0.00,0,0,9.8,0,0,0\n0.01,0,0,9.8,0,0,0\n0.005,0,0,9.8,0,0,0\n";
  }
  const auto r = run_footnav("track " + rec.string(), d);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("back.csv:4"), std::string::npos) << r.output;
}

TEST(TrackCli, HelpListsTheSubcommands) {
  const fs::path d = scratch_dir("help");
  const auto r = run_footnav("--help", d);
  EXPECT_EQ(r.status, 0);
  for (const char* c : {"simulate", "track", "gait", "calibrate-mag", "eval", "reproduce"})
    EXPECT_NE(r.output.find(c), std::string::npos) << c;
}

}  // namespace

namespace {

/// The names of `--method TEXT:{a,b,c}=default` in a subcommand's help, and the default.
std::pair<std::vector<std::string>, std::string> method_option(const std::string& help) {
  const std::string key = "--method TEXT:{";
  const size_t at = help.find(key);
  if (at == std::string::npos) return {};
  const size_t close = help.find('}', at);
  std::vector<std::string> names;
  std::stringstream list(help.substr(at + key.size(), close - at - key.size()));
  for (std::string n; std::getline(list, n, ',');) names.push_back(n);
  const size_t end = help.find_first_of(" \n", close);
  const std::string def = help.compare(close + 1, 1, "=") == 0 ? help.substr(close + 2, end - close - 2) : "";
  return {names, def};
}

}  // namespace

TEST(TrackCli, EverySubcommandOffersTheRegisteredMethodsWithOneDefault) {
  const fs::path d = scratch_dir("methods");
  const auto list = run_footnav("track --list-methods", d);
  ASSERT_EQ(list.status, 0) << list.output;
  std::vector<std::string> names;
  std::stringstream lines(list.output);
  for (std::string line; std::getline(lines, line);) {
    const size_t tab = line.find('\t');
    ASSERT_NE(tab, std::string::npos) << "expected name<TAB>description: " << line;
    EXPECT_GT(line.size(), tab + 10) << "a one-line description: " << line;
    names.push_back(line.substr(0, tab));
  }
  ASSERT_GE(names.size(), 4u);
  for (const char* sub : {"track", "gait", "eval", "report", "bench"}) {
    const auto help = run_footnav(std::string(sub) + " --help", d);
    const auto [offered, def] = method_option(help.output);
    EXPECT_EQ(offered, names) << sub;
    EXPECT_EQ(def, names.front()) << sub << ": the default is the registry's first method";
  }
  // A stream runs the causal methods: the same list less the offline ones, the same default.
  const auto [streamed, def] = method_option(run_footnav("stream --help", d).output);
  EXPECT_EQ(def, names.front());
  ASSERT_FALSE(streamed.empty());
  EXPECT_LT(streamed.size(), names.size());
  size_t k = 0;
  for (const std::string& n : names)
    if (k < streamed.size() && streamed[k] == n) ++k;
  EXPECT_EQ(k, streamed.size()) << "stream's methods are the registry's, in its order";
}

TEST(TrackCli, EverySummaryCarriesEveryFaultCounterForEveryMethod) {
  const fs::path d = scratch_dir("faults");
  const std::string rec = (d / "rec.csv").string();
  ASSERT_EQ(run_footnav("simulate --scenario paper-1 --seed 2 -o " + rec + " -q", d).status, 0);
  const auto list = run_footnav("track --list-methods", d);
  std::stringstream lines(list.output);
  std::vector<std::string> keys;
  int methods = 0;
  for (std::string line; std::getline(lines, line); ++methods) {
    const std::string method = line.substr(0, line.find('\t'));
    const fs::path summary = d / (method + ".json");
    const auto r = run_footnav("track " + rec + " --method " + method + " --summary " + summary.string() + " -q", d);
    ASSERT_EQ(r.status, 0) << method << ": " << r.output;
    std::ifstream in(summary);
    const auto s = nlohmann::json::parse(in);
    EXPECT_EQ(s["method"], method);
    std::vector<std::string> these;
    for (const auto& [k, v] : s["faults"].items()) these.push_back(k);
    EXPECT_GE(these.size(), 10u) << method;
    if (keys.empty()) keys = these;
    EXPECT_EQ(these, keys) << method << ": the same fault keys as " << list.output.substr(0, list.output.find('\t'));
  }
  EXPECT_GE(methods, 4);
}

namespace {

/// The summary of `track REC --method eskf` with the extra arguments.
nlohmann::json eskf_summary(const fs::path& d, const std::string& rec, const std::string& extra) {
  const fs::path out = d / "s.json";
  const auto r = run_footnav("track " + rec + " --method eskf -q --summary " + out.string() + " " + extra, d);
  EXPECT_EQ(r.status, 0) << extra << ": " << r.output;
  std::ifstream in(out);
  return nlohmann::json::parse(in);
}

/// The recording on a pipe through `stream --method eskf` ends where track's summary does.
void expect_stream_ends_as_tracked(const fs::path& d, const std::string& rec, const nlohmann::json& tracked) {
  const auto streamed = run_footnav("stream --method eskf - < " + rec, d);
  ASSERT_EQ(streamed.status, 0) << streamed.output;
  const std::string last = streamed.output.substr(streamed.output.rfind("{\"clock_restarts\""));
  const auto end = nlohmann::json::parse(last.substr(0, last.find('\n')));
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(end["p_w"][k].get<double>(), tracked["final_position_m"][k].get<double>(), 1e-6) << k;
}

// A gyro set to +-250 deg/s clips the rectangle's swings. The raw counts file says so in its
// metadata; track takes the range from there and ends nearer its start (where the rectangle
// ends) than with the range turned off; the same range given by hand gives the same walk, and
// stream (the counts on a pipe) takes it from the metadata too.
TEST(TrackCli, TheGyroRangeARawCountsFileStatesReachesTheTracker) {
  const fs::path d = scratch_dir("gyro_range");
  const std::string rec = (d / "rec.csv").string();
  const auto sim = run_footnav("simulate --scenario rectangle --seed 3 --rate 200 --gyro-fs-dps 250 "
                               "--format raw-counts-csv -o " + rec, d);
  ASSERT_EQ(sim.status, 0) << sim.output;
  ASSERT_EQ(sim.output.find(" 0 gyroscope samples"), std::string::npos) << sim.output;  // it clips
  EXPECT_NE(run_footnav("simulate --scenario rectangle --gyro-fs-dps 300 -o " + rec + "x", d).status, 0);
  const auto stated = eskf_summary(d, rec, ""), off = eskf_summary(d, rec, "--set gyro_range_rad_s=0");
  const auto by_hand = eskf_summary(d, rec, "--set gyro_range_rad_s=4.365588");  // 32767 / 131 deg/s
  const double stated_m = stated["return_error_2d_m"].get<double>(), off_m = off["return_error_2d_m"].get<double>();
  EXPECT_LT(stated_m, 0.5 * off_m) << stated_m << " m with the file's range, " << off_m << " m without";
  EXPECT_NEAR(by_hand["return_error_2d_m"].get<double>(), stated_m, 1e-3);

  expect_stream_ends_as_tracked(d, rec, stated);

  // Two feet: each foot's file states its range.
  const std::string left = (d / "l.csv").string(), right = (d / "r.csv").string();
  ASSERT_EQ(run_footnav("simulate --scenario rectangle --seed 3 --rate 200 --gyro-fs-dps 250 --format raw-counts-csv "
                        "--pair --out-left " + left + " --out-right " + right + " -q", d).status, 0);
  const auto pair_end_m = [&](const std::string& extra) {
    const fs::path out = d / "p.json";
    const auto r = run_footnav("track --left " + left + " --right " + right + " --method eskf -q --summary " +
                                   out.string() + " " + extra, d);
    EXPECT_EQ(r.status, 0) << extra << ": " << r.output;
    std::ifstream in(out);
    const auto j = nlohmann::json::parse(in);
    double sum = 0;  // the two feet's distances from where they started (a rectangle returns)
    for (const char* foot : {"left", "right"}) sum += j[foot]["return_error_2d_m"].get<double>();
    return sum;
  };
  const double pair_stated = pair_end_m(""), pair_off = pair_end_m("--set gyro_range_rad_s=0");
  EXPECT_LT(pair_stated, 0.5 * pair_off) << pair_stated << " m with the files' range, " << pair_off << " without";
}

// footnav's own CSV states the range as metadata (`simulate --gyro-fs-dps` writes it): track and
// stream take it from there as from raw counts.
TEST(TrackCli, TheGyroRangeAFootnavCsvStatesReachesTheTracker) {
  const fs::path d = scratch_dir("gyro_range_csv");
  const std::string rec = (d / "rec.csv").string();
  ASSERT_EQ(run_footnav("simulate --scenario rectangle --seed 3 --rate 200 --gyro-fs-dps 250 -q -o " + rec, d).status, 0);
  std::ifstream text(rec);
  std::string first, second;
  std::getline(text, first);
  std::getline(text, second);
  std::getline(text, second);
  EXPECT_EQ(second.rfind("# gyro_range_rad_s=4.3655", 0), 0u) << second;
  const auto stated = eskf_summary(d, rec, ""), off = eskf_summary(d, rec, "--set gyro_range_rad_s=0");
  const double stated_m = stated["return_error_2d_m"].get<double>(), off_m = off["return_error_2d_m"].get<double>();
  EXPECT_LT(stated_m, 0.5 * off_m) << stated_m << " m with the file's range, " << off_m << " m without";
  // The summary counts the readings taken as clipped (within 1.5 % of the range, per axis): at
  // least those at it (saturated_samples), none without a range.
  EXPECT_GE(stated["clipped_rates"].get<int>(), stated["faults"]["saturated_samples"].get<int>());
  EXPECT_GT(stated["faults"]["saturated_samples"].get<int>(), 0);
  EXPECT_EQ(off["clipped_rates"].get<int>(), 0);
  expect_stream_ends_as_tracked(d, rec, stated);
}

TEST(TrackCli, SetChangesASettingAndRejectsWhatIsNotOne) {
  const fs::path d = scratch_dir("set");
  const std::string rec = (d / "rec.csv").string();
  ASSERT_EQ(run_footnav("simulate --scenario paper-1 --seed 2 -o " + rec + " -q", d).status, 0);
  const auto list = run_footnav("track --list-settings", d);
  ASSERT_EQ(list.status, 0) << list.output;
  EXPECT_NE(list.output.find("\ndetector_threshold=60\n"), std::string::npos) << list.output;
  EXPECT_NE(list.output.find("\ndetector_statistic=shoe\n"), std::string::npos) << list.output;
  const auto paper = run_footnav("track --method paper --list-settings", d);
  EXPECT_NE(paper.output.find("gait_accel_threshold_mps2_sq="), std::string::npos) << paper.output;

  const auto steps = [&](const std::string& extra) {
    const fs::path summary = d / "s.json";
    const auto r = run_footnav("track " + rec + " --summary " + summary.string() + " -q " + extra, d);
    EXPECT_EQ(r.status, 0) << extra << ": " << r.output;
    std::ifstream in(summary);
    return nlohmann::json::parse(in)["steps"].get<int>();
  };
  const int normal = steps("");
  EXPECT_GT(normal, 5);
  // Swings shorter than 100 s are no steps.
  EXPECT_EQ(steps("--set detector_min_swing_s=100"), 0);
  EXPECT_EQ(steps("--set detector_min_swing_s=0.3"), normal);

  for (const char* bad : {"--set nonsense=1", "--set detector_threshold=abc", "--set detector_adaptive=2",
                          "--set detector_statistic=best", "--set detector_threshold", "--set =3"}) {
    const auto r = run_footnav("track " + rec + " -q " + bad, d);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("--set"), std::string::npos) << bad << ": " << r.output;
  }
}

}  // namespace
