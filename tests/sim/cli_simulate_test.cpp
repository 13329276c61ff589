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

TEST_F(CliSimulate, UnknownScenarioExitsTwoAndWritesNothing) {
  const fs::path rec = dir_ / "rec.csv";
  EXPECT_EQ(run("simulate --scenario paper-9 -o " + rec.string()), 2);
  EXPECT_FALSE(fs::exists(rec));
  EXPECT_EQ(run("simulate --scenario straight --rate 20 -o " + rec.string()), 2);
  EXPECT_FALSE(fs::exists(rec));
}

}  // namespace
