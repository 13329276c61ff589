// footnav simulate from the outside: exit codes and the files it writes.
#include <gtest/gtest.h>

#include "test_paths.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string binary() { return footnav::test::footnav_binary(); }

int run(const std::string& args) {
  const int rc = std::system((binary() + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

size_t lines(const fs::path& p) {
  std::ifstream in(p);
  size_t n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty() && line[0] != '#';
  return n;
}

class CliSimulate : public ::testing::Test {
 protected:
  void SetUp() override {
    if (binary().empty() || !fs::exists(binary())) GTEST_SKIP() << "FOOTNAV_BIN not set or missing";
    dir_ = fs::temp_directory_path() / ("footnav_sim_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(CliSimulate, WritesRecordingTruthAndStrides) {
  const fs::path rec = dir_ / "rec.csv", truth = dir_ / "truth.csv", strides = dir_ / "s.csv";
  ASSERT_EQ(run("simulate --scenario paper-1 --seed 4 --rate 200 -q -o " + rec.string() +
                " --truth " + truth.string() + " --strides " + strides.string()),
            0);
  const size_t n = lines(rec);
  EXPECT_EQ(n, lines(truth));  // header + one row per sample in both
  EXPECT_GT(n, 20u * 200u);
  EXPECT_EQ(lines(strides), 12u);                     // header + 11 strides
  for (const auto& e : fs::directory_iterator(dir_))  // no temporaries left behind
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

// The first data row's field `column` (0-based) of a CSV.
double first_value(const fs::path& p, size_t column) {
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line) && (line.empty() || line[0] == '#' || line[0] == 't')) {
  }
  size_t start = 0;
  for (size_t i = 0; i < column; ++i) start = line.find(',', start) + 1;
  return std::stod(line.substr(start));
}

TEST_F(CliSimulate, PairWritesBothFeet) {
  const fs::path l = dir_ / "l.csv", r = dir_ / "r.csv", tl = dir_ / "tl.csv",
                 tr = dir_ / "tr.csv", sl = dir_ / "sl.csv", sr = dir_ / "sr.csv";
  ASSERT_EQ(run("simulate --scenario paper-1 --pair --seed 4 --rate 200 -q --right-clock-offset 2 "
                "--out-left " + l.string() + " --out-right " + r.string() + " --truth-left " +
                tl.string() + " --truth-right " + tr.string() + " --strides-left " + sl.string() +
                " --strides-right " + sr.string()),
            0);
  const size_t n = lines(l);
  EXPECT_GT(n, 20u * 200u);
  EXPECT_EQ(lines(r), n);
  EXPECT_EQ(lines(tl), n);
  EXPECT_EQ(lines(tr), n);
  EXPECT_EQ(lines(sr), 12u);  // header + the 11 strides of the plan
  EXPECT_EQ(lines(sl), 13u);  // and one more of the left
  EXPECT_EQ(first_value(l, 0), 0);
  EXPECT_EQ(first_value(r, 0), 2);       // the right clock's stamps
  EXPECT_EQ(first_value(tr, 0), 0);      // the truth's own time
  EXPECT_EQ(first_value(tr, 2), 0);      // y: the right sensor is the origin
  EXPECT_NEAR(first_value(tl, 2), 0.2, 1e-12);  // the left 0.2 m to its left (north)
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

TEST_F(CliSimulate, PairRejectsIncompleteRequests) {
  const fs::path l = dir_ / "l.csv", r = dir_ / "r.csv";
  EXPECT_EQ(run("simulate --scenario paper-1 --pair --out-left " + l.string()), 2);
  EXPECT_NE(run("simulate --scenario paper-1 --pair -o " + l.string() + " --out-left " +
                l.string() + " --out-right " + r.string()),
            0);
  EXPECT_NE(run("simulate --scenario paper-1 -o " + l.string() + " --out-right " + r.string()), 0);
  EXPECT_EQ(run("simulate --scenario mag-calibration --pair --out-left " + l.string() +
                " --out-right " + r.string()),
            2);
  EXPECT_EQ(run("simulate --scenario paper-1 --pair --stride-width 3 --out-left " + l.string() +
                " --out-right " + r.string()),
            2);
  EXPECT_EQ(run("simulate --scenario paper-1"), 2);  // one foot needs -o
  EXPECT_FALSE(fs::exists(l));
  EXPECT_FALSE(fs::exists(r));
}

TEST_F(CliSimulate, UnknownScenarioExitsTwoAndWritesNothing) {
  const fs::path rec = dir_ / "rec.csv";
  EXPECT_EQ(run("simulate --scenario paper-9 -o " + rec.string()), 2);
  EXPECT_FALSE(fs::exists(rec));
  EXPECT_EQ(run("simulate --scenario straight --rate 20 -o " + rec.string()), 2);
  EXPECT_FALSE(fs::exists(rec));
}

}  // namespace
