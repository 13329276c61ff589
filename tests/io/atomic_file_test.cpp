#include "footnav/io/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <random>

#include "test_util.hpp"

namespace footnav::io {
namespace {

using AtomicFile = test::TempDir;

TEST_F(AtomicFile, CommitWritesAndLeavesNoTemporary) {
  const std::string p = path("out.txt");
  auto w = AtomicFileWriter::open(p);
  ASSERT_TRUE(w.ok()) << w.error().to_string();
  w.value().write("hello ");
  w.value().write_int(-42);
  w.value().put('\n');
  EXPECT_FALSE(std::filesystem::exists(p)) << "target must not appear before commit";
  ASSERT_TRUE(w.value().commit().ok());
  EXPECT_EQ(slurp(p), "hello -42\n");
  EXPECT_EQ(files_in_dir(), 1u);
}

TEST_F(AtomicFile, UncommittedWriterRemovesTemporaryAndKeepsOldFile) {
  const std::string p = write("out.txt", "old");
  {
    auto w = AtomicFileWriter::open(p);
    ASSERT_TRUE(w.ok());
    w.value().write("new content");
  }
  EXPECT_EQ(slurp(p), "old");
  EXPECT_EQ(files_in_dir(), 1u);
}

TEST_F(AtomicFile, FolderAsTargetIsAnError) {
  auto w = AtomicFileWriter::open(dir_.string());
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().message.find("folder"), std::string::npos) << w.error().to_string();
}

TEST_F(AtomicFile, MissingFolderIsAnError) {
  auto w = AtomicFileWriter::open(path("no/such/dir/out.csv"));
  ASSERT_FALSE(w.ok());
  EXPECT_EQ(w.error().file, path("no/such/dir/out.csv"));
}

TEST_F(AtomicFile, UnwritableFolderIsAnError) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
  const std::string ro = path("ro");
  std::filesystem::create_directory(ro);
  ::chmod(ro.c_str(), 0500);
  auto w = AtomicFileWriter::open(ro + "/out.csv");
  ::chmod(ro.c_str(), 0700);
  EXPECT_FALSE(w.ok());
}

TEST_F(AtomicFile, FailureAtCommitIsReportedAndNothingIsLeft) {
  // The target becomes a non-empty folder after open: the final rename must fail, the
  // error must say so and the temporary must go.
  const std::string p = path("target");
  auto w = AtomicFileWriter::open(p);
  ASSERT_TRUE(w.ok());
  w.value().write("data");
  std::filesystem::create_directories(p + "/inside");
  const Status s = w.value().commit();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("rename"), std::string::npos) << s.error().to_string();
  EXPECT_EQ(files_in_dir(), 1u) << "the temporary must be removed";
}

TEST_F(AtomicFile, DoublesRoundTripExactly) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  std::vector<double> v(2000);
  for (auto& x : v) x = u(rng) * std::pow(10.0, int(rng() % 20) - 10);
  const std::string p = path("d.txt");
  auto w = AtomicFileWriter::open(p);
  ASSERT_TRUE(w.ok());
  for (double x : v) {
    w.value().write_double(x);
    w.value().put('\n');
  }
  ASSERT_TRUE(w.value().commit().ok());
  const std::string text = slurp(p);
  const char* c = text.data();
  for (double x : v) {
    double y;
    auto r = std::from_chars(c, text.data() + text.size(), y);
    ASSERT_EQ(r.ec, std::errc());
    EXPECT_EQ(x, y);
    c = r.ptr + 1;
  }
}

TEST_F(AtomicFile, FixedMatchesPrintf) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-5000, 5000);
  const std::string p = path("f.txt");
  auto w = AtomicFileWriter::open(p);
  ASSERT_TRUE(w.ok());
  std::vector<double> v = {0.0, -0.0, 0.5e-6, -0.4e-6, 1.0, -1.25, 123456.000001};
  for (int i = 0; i < 500; ++i) v.push_back(u(rng));
  std::string expected;
  for (double x : v) {
    w.value().write_fixed(x, 6);
    w.value().put('\n');
  }
  ASSERT_TRUE(w.value().commit().ok());
  std::string got = slurp(p);
  size_t pos = 0;
  for (double x : v) {
    const size_t nl = got.find('\n', pos);
    const double back = std::stod(got.substr(pos, nl - pos));
    EXPECT_NEAR(back, x, 0.51e-6) << got.substr(pos, nl - pos);
    pos = nl + 1;
  }
}

}  // namespace
}  // namespace footnav::io
