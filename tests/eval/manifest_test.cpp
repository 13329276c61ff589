#include <gtest/gtest.h>

#include "data_dir.hpp"
#include "footnav/eval/manifest.hpp"

namespace footnav::eval {
namespace {

Result<Manifest> parse(const std::string& text) { return parse_manifest(text, "m.json", "/base"); }

TEST(Manifest, ParsesEveryTruthKind) {
  const auto m = parse(R"({"schema": "footnav-manifest/1", "recordings": [
    {"id": "a", "path": "x/a.csv", "format": "xio-ngimu-csv", "truth": [{"kind": "closed_loop"}]},
    {"id": "b", "path": "b.csv", "format": "gaitmap-csv", "sensor": "left_sensor", "truth": [
      {"kind": "mocap", "source": "gaitmap-mocap-csv", "path": "mo.csv", "marker": "L_FCC",
       "unit": "mm", "rate_hz": 100},
      {"kind": "height_direction", "sign": -1}]},
    {"id": "c", "path": "c.csv", "format": "microstrain-csv", "truth": [
      {"kind": "footprints", "path": "c.mat"}, {"kind": "strides", "count": 24},
      {"kind": "mocap", "source": "pyshoe-mat"}]}]})");
  ASSERT_TRUE(m.ok()) << m.error;
  ASSERT_EQ(m.value.recordings.size(), 3u);
  const RecordingEntry& b = m.value.recordings[1];
  EXPECT_EQ(m.value.recordings[0].path, std::filesystem::path("/base/x/a.csv"));
  EXPECT_EQ(b.sensor, "left_sensor");
  ASSERT_EQ(b.truth.size(), 2u);
  EXPECT_EQ(b.truth[0].marker, "L_FCC");
  EXPECT_EQ(b.truth[0].unit, "mm");
  EXPECT_EQ(b.truth[0].rate_hz, 100.0);
  EXPECT_EQ(b.truth[0].path, std::filesystem::path("/base/mo.csv"));
  EXPECT_EQ(b.truth[1].sign, -1);
  EXPECT_EQ(m.value.recordings[2].truth[1].count, 24u);
  EXPECT_EQ(m.value.recordings[2].truth[2].source, "pyshoe-mat");
}

TEST(Manifest, ErrorsNameTheFileAndThePlace) {
  auto bad_json = parse("{\n  \"schema\": \"footnav-manifest/1\",\n  \"recordings\": [,]\n}");
  ASSERT_FALSE(bad_json.ok());
  EXPECT_NE(bad_json.error.find("m.json:3:"), std::string::npos) << bad_json.error;

  auto schema = parse(R"({"schema": "other/2", "recordings": []})");
  ASSERT_FALSE(schema.ok());
  EXPECT_NE(schema.error.find("schema"), std::string::npos);

  auto no_path = parse(R"({"schema": "footnav-manifest/1", "recordings": [{"id": "a", "format": "f"}]})");
  ASSERT_FALSE(no_path.ok());
  EXPECT_NE(no_path.error.find("recordings[0]"), std::string::npos) << no_path.error;
  EXPECT_NE(no_path.error.find("`path`"), std::string::npos) << no_path.error;

  auto kind = parse(R"({"schema": "footnav-manifest/1", "recordings": [
    {"id": "a", "path": "a", "format": "f", "truth": [{"kind": "closed_loop"}, {"kind": "psychic"}]}]})");
  ASSERT_FALSE(kind.ok());
  EXPECT_NE(kind.error.find("recordings[0].truth[1]"), std::string::npos) << kind.error;

  auto sign = parse(R"({"schema": "footnav-manifest/1", "recordings": [
    {"id": "a", "path": "a", "format": "f", "truth": [{"kind": "height_direction", "sign": 2}]}]})");
  EXPECT_FALSE(sign.ok());

  auto dup = parse(R"({"schema": "footnav-manifest/1", "recordings": [
    {"id": "a", "path": "a", "format": "f"}, {"id": "a", "path": "b", "format": "f"}]})");
  ASSERT_FALSE(dup.ok());
  EXPECT_NE(dup.error.find("duplicate"), std::string::npos);

  auto missing = read_manifest("/nonexistent/manifest.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error.find("/nonexistent/manifest.json"), std::string::npos);
}

TEST(Manifest, TheRealManifestReads) {
  if (!testing::have_data()) GTEST_SKIP() << "FOOTNAV_DATA has no manifest.json: set FOOTNAV_DATA";
  const auto m = read_manifest(testing::data_dir() / "manifest.json");
  ASSERT_TRUE(m.ok()) << m.error;
  EXPECT_GE(m.value.recordings.size(), 10u);
  for (const RecordingEntry& r : m.value.recordings) {
    EXPECT_TRUE(std::filesystem::exists(r.path)) << r.path;
    EXPECT_FALSE(r.truth.empty()) << r.id;
    for (const TruthEntry& t : r.truth) {
      if (!t.path.empty()) EXPECT_TRUE(std::filesystem::exists(t.path)) << t.path;
    }
  }
}

}  // namespace
}  // namespace footnav::eval
