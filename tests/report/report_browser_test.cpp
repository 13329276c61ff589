// A generated report opened in headless Chromium: the page's own self-check (written by its
// script into <pre id="selfcheck">) must say that the top view has one marker per step of the
// summary, the step table one row per step, and that the 3D canvas is inked; then a
// screenshot is saved under the build tree. Skips when Chromium is not installed
// (scripts/install-deps.sh --browser installs it; CI does).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;

std::string find_chromium() {
  if (const char* env = std::getenv("FOOTNAV_CHROMIUM"); env != nullptr && *env) return env;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin");
  for (std::string d; std::getline(dirs, d, ':');)
    for (const char* name : {"chromium", "chromium-browser"})
      if (fs::exists(fs::path(d) / name)) return (fs::path(d) / name).string();
  return "";
}

int sh(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ReportBrowser, PageDrawsItsPlotsInHeadlessChromium) {
  const std::string chromium = find_chromium();
  if (chromium.empty())
    GTEST_SKIP() << "chromium not installed (scripts/install-deps.sh --browser installs it)";
  const std::string bin = footnav::test::footnav_binary();
  ASSERT_TRUE(fs::exists(bin)) << bin;
  const fs::path dir = fs::temp_directory_path() / ("footnav_browser_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "profile");
  const fs::path rec = dir / "walk.csv", truth = dir / "truth.csv", html = dir / "walk.html";
  ASSERT_EQ(sh(bin + " simulate --scenario paper-4 --seed 2 --rate 100 -q -o " + rec.string() +
               " --truth " + truth.string()),
            0);
  ASSERT_EQ(sh(bin + " report " + rec.string() + " --truth " + truth.string() + " -q -o " +
               html.string()),
            0);

  // The flags of the specification: no network, no first-run work, an empty profile.
  const std::string flags =
      " --headless --no-sandbox --disable-gpu --disable-background-networking"
      " --disable-component-update --disable-sync --no-first-run --user-data-dir=" +
      (dir / "profile").string();
  const fs::path dom = dir / "dom.html";
  ASSERT_EQ(sh("timeout 60 " + chromium + flags + " --virtual-time-budget=5000 --dump-dom file://" +
               html.string() + " > " + dom.string() + " 2> " + (dir / "chromium.log").string()),
            0)
      << slurp(dir / "chromium.log");
  const std::string page = slurp(dom);
  const std::string open = "<pre id=\"selfcheck\">";
  const size_t a = page.find(open);
  ASSERT_NE(a, std::string::npos) << "no self-check element in the rendered page";
  const size_t b = page.find("</pre>", a);
  const std::string text = page.substr(a + open.size(), b - a - open.size());
  const nlohmann::json check = nlohmann::json::parse(text, nullptr, false);
  ASSERT_FALSE(check.is_discarded()) << "the page's script did not run: " << text;
  EXPECT_GT(check["summary_steps"].get<int>(), 50);  // paper-4 has 110 strides
  EXPECT_EQ(check["step_markers"], check["summary_steps"]);
  EXPECT_EQ(check["step_rows"], check["summary_steps"]);
  EXPECT_EQ(check["start_markers"], 1);
  EXPECT_EQ(check["end_markers"], 1);
  EXPECT_GE(check["svg_plots"].get<int>(), 5);
  EXPECT_GT(check["canvas_inked_pixels"].get<int>(), 2000) << "3D canvas blank";
  EXPECT_TRUE(check["ok"].get<bool>());

  const fs::path shot = fs::path(FOOTNAV_TEST_OUTPUT_DIR) / "report_screenshot.png";
  fs::remove(shot);
  ASSERT_EQ(sh("timeout 60 " + chromium + flags + " --hide-scrollbars --window-size=1000,1800" +
               " --screenshot=" + shot.string() + " file://" + html.string() + " > /dev/null 2>&1"),
            0);
  const std::string png = slurp(shot);
  ASSERT_GT(png.size(), 10000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  fs::remove_all(dir);
}

}  // namespace
