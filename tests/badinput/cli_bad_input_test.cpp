// `footnav track` on bad input: each case gives one line on stderr that names the file (and
// the line where there is one), a non-zero exit status, and leaves no output file behind,
// complete or partial. A log cut off mid-line is tracked, with one warning.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;

const char* kHeader =
    "t_s,accel_x_mps2,accel_y_mps2,accel_z_mps2,gyro_x_radps,gyro_y_radps,gyro_z_radps\n";

/// n rows at 100 Hz of a foot at rest, then a few swings (enough for a trajectory).
std::string rows(int n, double t0 = 0) {
  std::string s;
  char b[160];
  for (int i = 0; i < n; ++i) {
    const bool swing = i > 150 && (i / 40) % 2 == 1;
    std::snprintf(b, sizeof b, "%.2f,%s,0,%s,0,%s,0\n", t0 + i * 0.01, swing ? "4" : "0",
                  swing ? "12" : "9.80665", swing ? "3" : "0");
    s += b;
  }
  return s;
}

struct CliRun {
  int status = -1;
  std::vector<std::string> err_lines;
  std::string err;
};

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "footnav_badinput_XXXXXX").string();
    ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
    fs::create_directories(dir_ / "out");
    if (!fs::exists(footnav::test::footnav_binary())) GTEST_SKIP() << "no footnav binary";
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& content) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << content;
    return p.string();
  }
  std::string out(const std::string& name) const { return (dir_ / "out" / name).string(); }

  /// footnav track <args>, run through sh (prefix: shell commands before it, e.g. ulimit).
  CliRun track(const std::string& args, const std::string& prefix = "") {
    const std::string err_path = (dir_ / "stderr.txt").string();
    const std::string cmd = prefix + "exec " + footnav::test::footnav_binary() + " track " + args +
                            " -q > /dev/null 2> " + err_path;
    const int rc = std::system(("sh -c '" + cmd + "'").c_str());
    CliRun r;
    r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + (WIFSIGNALED(rc) ? WTERMSIG(rc) : 0);
    std::ifstream in(err_path);
    std::string line;
    while (std::getline(in, line)) {
      r.err_lines.push_back(line);
      r.err += line + "\n";
    }
    return r;
  }
  /// The standard outputs of a run: trajectory, steps and summary into out/.
  std::string outputs() const {
    return "-o " + out("traj.csv") + " --steps " + out("steps.csv") + " --summary " + out("summary.json");
  }
  size_t files_in_out() const {
    size_t n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_ / "out")) ++n;
    return n;
  }

  /// One error line naming `file` (and ":line" when line > 0), exit status not 0, no output.
  void expect_refused(const CliRun& r, const std::string& file, size_t line, const std::string& words) {
    EXPECT_NE(r.status, 0) << r.err;
    EXPECT_LT(r.status, 128) << "killed by a signal: " << r.err;
    ASSERT_EQ(r.err_lines.size(), 1u) << r.err;
    const std::string& e = r.err_lines[0];
    const std::string place = line > 0 ? file + ":" + std::to_string(line) : file;
    EXPECT_NE(e.find(place), std::string::npos) << "expected '" << place << "' in: " << e;
    EXPECT_NE(e.find(words), std::string::npos) << "expected '" << words << "' in: " << e;
    EXPECT_EQ(files_in_out(), 0u) << "an output (or its temporary) was left behind";
  }

  fs::path dir_;
};

TEST_F(BadInput, HeaderOnly) {
  const auto p = write("header_only.csv", kHeader);
  expect_refused(track(p + " " + outputs()), p, 1, "header only");
}

TEST_F(BadInput, MissingColumn) {
  const auto p = write("missing.csv",
                       "t_s,accel_x_mps2,accel_y_mps2,gyro_x_radps,gyro_y_radps,gyro_z_radps\n0,0,0,0,0,0\n");
  expect_refused(track(p + " " + outputs()), p, 1, "missing column 'accel_z_mps2'");
}

TEST_F(BadInput, MissingFieldInARow) {
  const auto p = write("short_row.csv", std::string(kHeader) + rows(3) + "0.03,0,0,9.8,0\n" + rows(3, 0.04));
  expect_refused(track(p + " " + outputs()), p, 5, "missing field");
}

TEST_F(BadInput, WrongUnitDeclared) {
  const auto p = write("ngimu_units.csv",
                       "Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),"
                       "Accelerometer X (furlong/fortnight^2),Accelerometer Y (g),Accelerometer Z (g)\n"
                       "0,0,0,0,0,0,1\n");
  expect_refused(track(p + " " + outputs()), p, 1, "unknown unit 'furlong/fortnight^2'");
}

TEST_F(BadInput, WrongUnitOption) {
  const auto p = write("generic.csv", "0,0,0,1,0,0,0\n0.01,0,0,1,0,0,0\n");
  const CliRun r = track(p + " --columns t=0,ax=1,ay=2,az=3,gx=4,gy=5,gz=6 --accel-unit furlong " + outputs());
  expect_refused(r, p, 0, "furlong");
}

TEST_F(BadInput, NonNumericField) {
  const auto p = write("text.csv", std::string(kHeader) + rows(5) + "0.05,0,zero,9.8,0,0,0\n" + rows(5, 0.06));
  const CliRun r = track(p + " " + outputs());
  expect_refused(r, p, 7, "non-numeric");
  if (!r.err_lines.empty()) EXPECT_NE(r.err_lines[0].find("'zero'"), std::string::npos) << r.err;
}

TEST_F(BadInput, BinaryFile) {
  std::string bytes(4096, '\0');
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = char((i * 7919) & 0xff);
  const auto p = write("noise.bin", bytes);
  expect_refused(track(p + " " + outputs()), p, 0, "binary");
  // The same bytes declared as a text format.
  expect_refused(track(p + " --format footnav-csv " + outputs()), p, 0, "binary");
}

TEST_F(BadInput, ZeroBytes) {
  const auto p = write("empty.csv", "");
  expect_refused(track(p + " " + outputs()), p, 0, "empty file");
  expect_refused(track(p + " --format xio-ngimu-csv " + outputs()), p, 0, "empty file");
}

TEST_F(BadInput, TimeGoesBackwards) {
  const auto p = write("backwards.csv", std::string(kHeader) + rows(10) + rows(3, 0.05));
  expect_refused(track(p + " " + outputs()), p, 12, "time goes backwards");
}

// track streams, so by line 30 002 it has written most of the trajectory into its temporary:
// the error must remove it and leave the old outputs as they were.
TEST_F(BadInput, LateErrorLeavesTheOldOutputs) {
  const auto p = write("late.csv", std::string(kHeader) + rows(30000) + rows(3, 100));
  const std::string old_traj = "an older trajectory\n";
  std::ofstream(out("traj.csv")) << old_traj;
  const CliRun r = track(p + " -o " + out("traj.csv") + " --steps " + out("steps.csv"));
  EXPECT_NE(r.status, 0);
  ASSERT_EQ(r.err_lines.size(), 1u) << r.err;
  EXPECT_NE(r.err_lines[0].find(p + ":30002"), std::string::npos) << r.err;
  EXPECT_NE(r.err_lines[0].find("time goes backwards"), std::string::npos) << r.err;
  EXPECT_EQ(files_in_out(), 1u) << "a temporary or a new output was left behind";
  std::ifstream in(out("traj.csv"));
  const std::string now((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(now, old_traj);
}

TEST_F(BadInput, HugeSingleLine) {
  // 8 MB in one line of garbage, as a corrupted log can hold: one short error, not the line.
  std::string huge = "0.01,";
  huge.reserve(8u << 20);
  while (huge.size() < (8u << 20)) huge += "x1234567";
  const auto p = write("huge.csv", std::string(kHeader) + rows(1) + huge + "\n" + rows(3, 0.02));
  const CliRun r = track(p + " " + outputs());
  EXPECT_NE(r.status, 0);
  ASSERT_EQ(r.err_lines.size(), 1u) << r.err.substr(0, 300);
  EXPECT_LT(r.err_lines[0].size(), 400u) << "the error quotes the whole line";
  EXPECT_NE(r.err_lines[0].find(p + ":3"), std::string::npos) << r.err_lines[0];
  EXPECT_EQ(files_in_out(), 0u);
}

TEST_F(BadInput, InputIsAFolder) {
  fs::create_directories(dir_ / "a_folder.csv");
  const std::string p = (dir_ / "a_folder.csv").string();
  expect_refused(track(p + " " + outputs()), p, 0, "folder");
}

TEST_F(BadInput, MissingInput) {
  const std::string p = (dir_ / "no_such_file.csv").string();
  expect_refused(track(p + " " + outputs()), p, 0, "No such file");
}

TEST_F(BadInput, OutputFolderDoesNotExist) {
  const auto p = write("good.csv", std::string(kHeader) + rows(400));
  const std::string o = (dir_ / "out" / "missing_folder" / "traj.csv").string();
  expect_refused(track(p + " -o " + o), o, 0, "does not exist");
}

TEST_F(BadInput, OutputUnderAFile) {
  const auto p = write("good.csv", std::string(kHeader) + rows(400));
  const std::string o = p + "/traj.csv";  // a "folder" that is a file
  expect_refused(track(p + " -o " + o), o, 0, "not a folder");
}

TEST_F(BadInput, OutputIsAFolder) {
  const auto p = write("good.csv", std::string(kHeader) + rows(400));
  fs::create_directories(dir_ / "out" / "traj.csv");
  const CliRun r = track(p + " -o " + out("traj.csv"));
  EXPECT_NE(r.status, 0);
  ASSERT_EQ(r.err_lines.size(), 1u) << r.err;
  EXPECT_NE(r.err_lines[0].find("folder"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(dir_ / "out" / "traj.csv"));
}

TEST_F(BadInput, DiskFullDevice) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const auto p = write("good.csv", std::string(kHeader) + rows(400));
  const CliRun r = track(p + " -o /dev/full");
  EXPECT_NE(r.status, 0);
  ASSERT_EQ(r.err_lines.size(), 1u) << r.err;
  EXPECT_NE(r.err_lines[0].find("/dev/full"), std::string::npos) << r.err;
  EXPECT_NE(r.err_lines[0].find("No space left"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_character_file("/dev/full")) << "the device was replaced";
}

TEST_F(BadInput, DiskFullFileSizeLimit) {
  // A file-size limit (ulimit -f, SIGXFSZ ignored) fails the write part-way like a full
  // disk does: the temporary is removed and the target never appears.
  const auto p = write("long.csv", std::string(kHeader) + rows(30000));
  const CliRun r = track(p + " " + outputs(), "trap \"\" XFSZ; ulimit -f 64; ");
  EXPECT_NE(r.status, 0);
  ASSERT_EQ(r.err_lines.size(), 1u) << r.err;
  EXPECT_NE(r.err_lines[0].find(out("traj.csv")), std::string::npos) << r.err;
  EXPECT_NE(r.err_lines[0].find("write failed"), std::string::npos) << r.err;
  EXPECT_EQ(files_in_out(), 0u);
}

TEST_F(BadInput, CutOffLastLineIsTrackedWithOneWarning) {
  const std::string good = std::string(kHeader) + rows(400);
  const auto p = write("cut.csv", good + "4.00,0,0,9.8");  // power lost mid-line
  const CliRun r = track(p + " " + outputs());
  EXPECT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(r.err_lines.size(), 1u) << r.err;
  EXPECT_NE(r.err_lines[0].find("warning"), std::string::npos) << r.err;
  EXPECT_NE(r.err_lines[0].find(p + ":402"), std::string::npos) << r.err;
  ASSERT_TRUE(fs::exists(out("traj.csv")));
  // Every complete row became a pose: the header plus 400 rows.
  std::ifstream in(out("traj.csv"));
  size_t lines = 0;
  std::string line;
  bool has_400 = false;
  while (std::getline(in, line)) {
    ++lines;
    if (line.rfind("3.99", 0) == 0) has_400 = true;
  }
  EXPECT_TRUE(has_400) << "the last complete row is tracked";
  EXPECT_GE(lines, 401u);
  EXPECT_EQ(files_in_out(), 3u) << "trajectory, steps and summary, no temporaries";
}

TEST_F(BadInput, LastLineCutInsideANumberIsDroppedWithOneWarning) {
  // "0.0123" cut to "0.01": the row parses, so only the missing line end tells.
  const std::string good = std::string(kHeader) + rows(400);
  const auto p = write("cut_number.csv", good + "4.00,0,0,9.80665,0,0,0.01");
  const CliRun r = track(p + " " + outputs());
  EXPECT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(r.err_lines.size(), 1u) << r.err;
  EXPECT_NE(r.err_lines[0].find("warning: " + p + ":402: "), std::string::npos) << r.err;
  EXPECT_NE(r.err_lines[0].find("no line end"), std::string::npos) << r.err;
  EXPECT_NE(r.err_lines[0].find("not tracked"), std::string::npos) << r.err;
  std::ifstream in(out("traj.csv"));
  size_t rows_read = 0;
  bool has_cut_row = false;
  for (std::string line; std::getline(in, line);) {
    ++rows_read;
    if (line.rfind("4.0", 0) == 0) has_cut_row = true;
  }
  EXPECT_FALSE(has_cut_row) << "the cut row is not tracked";
  EXPECT_EQ(rows_read, 401u) << "header and one pose per complete row";
}

}  // namespace
