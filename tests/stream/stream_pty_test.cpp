// footnav stream end to end: a simulated walk played at its real rate into a pseudo-terminal,
// as a USB-UART device would, with garbage in the middle; then standard input at full speed.
#include <gtest/gtest.h>
#include <pty.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "stream_child.hpp"
#include "walk_lines.hpp"

namespace {

using footnav::test::Child;
using footnav::test::Clock;
using nlohmann::json;

std::vector<json> lines_of_type(const Child& c, const std::string& type,
                                std::vector<Clock::time_point>* arrived = nullptr) {
  std::vector<json> out;
  for (const auto& l : c.lines) {
    const json j = json::parse(l.text, nullptr, false);
    if (j.is_object() && j.value("type", "") == type) {
      out.push_back(j);
      if (arrived) arrived->push_back(l.arrived);
    }
  }
  return out;
}

void write_all(int fd, const std::string& s) {
  size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    ASSERT_GT(n, 0) << "write to the pseudo-terminal failed";
    done += size_t(n);
  }
}

TEST(StreamPty, StepsArriveWithinOneStepAndGarbageIsSurvived) {
  const auto walk = footnav::test::make_device_walk();
  ASSERT_GE(walk.steps.size(), 6u) << "the simulated walk should have about eight steps";
  ASSERT_LT(walk.t_s.back() - walk.t_s.front(), 16.0) << "keep the real-rate test short";

  int master = -1, slave = -1;
  char name[256] = {};
  ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0) << "openpty failed";

  Child child;
  // The paper method, as the offline reference (walk_lines.hpp).
  ASSERT_TRUE(child.start({"stream", "--device", name, "--baud", "115200", "--timeout", "0.5", "--method", "paper"}));
  ASSERT_GE(child.wait_for("\"start\"", 10), 0) << "footnav stream did not start";

  // Garbage goes in during a stance in the middle of the walk, before line g.
  size_t g = walk.lines.size() / 2;
  while (g + 4 < walk.lines.size() &&
         !(walk.stance[g - 1] && walk.stance[g] && walk.stance[g + 1] && walk.stance[g + 3]))
    ++g;
  ASSERT_LT(g + 4, walk.lines.size());
  std::string jumped = walk.lines[g];  // the same counts 30 s later: a clock that jumped
  {
    const auto comma = jumped.find(',');
    const long long t_us = std::stoll(jumped.substr(0, comma)) + 30000000LL;
    jumped = std::to_string(t_us) + jumped.substr(comma);
  }
  const std::string garbage = std::string("\x00\x01\xfe\xffnoise\n", 10) + std::string(600, '7') +
                              "\nhello,world\n" + jumped + "\n" +
                              walk.lines[g].substr(0, walk.lines[g].size() / 2);  // cut off

  std::atomic<bool> writing{true};
  std::thread reader([&] {
    while (writing) child.pump(5);
  });
  const auto start = Clock::now();
  const double t0 = walk.t_s.front();
  auto wall = [&](double t_s) {
    return start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t_s - t0));
  };
  write_all(master, "# footnav raw counts csv/1\n" + footnav::io::raw_counts_metadata_line(walk.config, walk.rate_hz) +
                        "\n" + std::string(footnav::io::kRawCountsHeader) + "\n");
  for (size_t i = 0; i < walk.lines.size(); ++i) {
    std::this_thread::sleep_until(wall(walk.t_s[i]));
    if (i == g) write_all(master, garbage);
    write_all(master, walk.lines[i] + "\n");
  }
  writing = false;
  reader.join();

  // The device falls silent: a timeout line, then SIGINT ends the run with a summary.
  ASSERT_GE(child.wait_for("\"timeout\"", 3), 0) << "no timeout line after the device stopped";
  child.signal(SIGINT);
  EXPECT_EQ(child.finish(), 0);
  ::close(master);
  ::close(slave);

  std::vector<Clock::time_point> arrived;
  const auto steps = lines_of_type(child, "step", &arrived);
  ASSERT_EQ(steps.size(), walk.steps.size()) << "the live run should find the offline steps";
  double worst_margin_s = 1e9, worst_latency_s = 0;
  for (size_t k = 0; k < steps.size(); ++k) {
    const auto& ref = walk.steps[k];
    EXPECT_EQ(steps[k]["step"].get<uint32_t>(), ref.index);
    EXPECT_NEAR(steps[k]["t_s"].get<double>(), ref.t_end_s, 1e-6);
    // Within one step of the step's end: before the end plus the step's own duration.
    const double step_s = ref.t_end_s - ref.t_start_s;
    const double latency_s = std::chrono::duration<double>(arrived[k] - wall(ref.t_end_s)).count();
    EXPECT_LT(latency_s, step_s) << "step " << ref.index << " arrived " << latency_s
                                 << " s after its end, its swing lasted " << step_s << " s";
    worst_latency_s = std::max(worst_latency_s, latency_s);
    worst_margin_s = std::min(worst_margin_s, step_s - latency_s);
    // Losing one stance sample to the garbage moves the steps after it by millimetres.
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(steps[k]["p_w"][i].get<double>(), double(ref.p_end_w[i]), 0.05)
          << "step " << ref.index << " axis " << i;
    EXPECT_TRUE(steps[k].contains("heading_rad"));
    EXPECT_TRUE(steps[k].contains("height_class"));
  }
  std::printf("live step latency: worst %.3f s after the step's end (margin %.3f s to one step)\n",
              worst_latency_s, worst_margin_s);

  const auto positions = lines_of_type(child, "position");
  const double duration_s = walk.t_s.back() - t0;
  EXPECT_GE(double(positions.size()), std::floor(duration_s) - 1);
  EXPECT_LE(double(positions.size()), std::ceil(duration_s) + 1);

  const auto summaries = lines_of_type(child, "summary");
  ASSERT_EQ(summaries.size(), 1u);
  const json& s = summaries[0];
  EXPECT_EQ(s["end"], "sigint");
  EXPECT_EQ(s["steps"].get<size_t>(), walk.steps.size());
  // Every clean line but the one glued to the cut-off half was tracked.
  EXPECT_EQ(s["samples"].get<size_t>(), walk.lines.size() - 1);
  EXPECT_EQ(s["dropped"]["binary_lines"].get<int>(), 1);
  EXPECT_EQ(s["dropped"]["overlong_lines"].get<int>(), 1);
  EXPECT_EQ(s["dropped"]["bad_lines"].get<int>(), 2);  // "hello,world" and the glued line
  EXPECT_EQ(s["dropped"]["out_of_order_samples"].get<int>(), 1);
  EXPECT_GE(s["dropped"]["bytes"].get<int>(), 600);
  EXPECT_EQ(s["timeouts"].get<int>(), 1);
}

TEST(StreamStdin, EndOfInputGivesSummaryAndMemoryStaysFlat) {
  const auto walk = footnav::test::make_device_walk();
  ASSERT_FALSE(walk.lines.empty());
  const auto dir = std::filesystem::temp_directory_path() /
                   ("footnav_stream_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);

  // The walk repeated `laps` times on one continuous clock (the foot stands at each seam).
  auto run = [&](int laps) {
    const auto path = dir / ("laps" + std::to_string(laps) + ".csv");
    {
      std::ofstream f(path);
      f << footnav::io::kRawCountsHeader << "\n";
      const double lap_s = walk.t_s.back() - walk.t_s.front() + 1.0 / walk.rate_hz;
      for (int lap = 0; lap < laps; ++lap)
        for (const auto& line : walk.lines) {
          const auto comma = line.find(',');
          const long long t_us = std::stoll(line.substr(0, comma)) + std::llround(lap * lap_s * 1e6);
          f << t_us << line.substr(comma) << "\n";
        }
    }
    const int in = ::open(path.c_str(), O_RDONLY);
    Child c;
    EXPECT_TRUE(c.start({"stream", "-", "--timeout", "0"}, in));
    ::close(in);
    EXPECT_EQ(c.finish(60), 0);
    const auto s = lines_of_type(c, "summary");
    EXPECT_EQ(s.size(), 1u);
    return s.empty() ? json() : s[0];
  };
  const json one = run(1);
  const json many = run(20);
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(one.is_object() && many.is_object());
  EXPECT_EQ(one["end"], "eof");
  EXPECT_EQ(many["end"], "eof");
  EXPECT_EQ(one["samples"].get<size_t>(), walk.lines.size());
  EXPECT_EQ(many["samples"].get<size_t>(), 20 * walk.lines.size());
  EXPECT_EQ(one["steps"].get<size_t>(), walk.steps.size());
  EXPECT_GE(many["steps"].get<size_t>(), 19 * walk.steps.size());
  EXPECT_EQ(many["dropped"]["lines"].get<int>(), 0);
  // 20 times the input, the same memory: nothing grows with the stream.
  const long rss1 = one["max_rss_kb"].get<long>(), rss20 = many["max_rss_kb"].get<long>();
  std::printf("max RSS: %ld kB for %zu samples, %ld kB for %zu samples\n", rss1,
              walk.lines.size(), rss20, 20 * walk.lines.size());
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer keeps freed memory in quarantine, so its RSS says nothing about growth.
  std::printf("memory bound not checked under AddressSanitizer\n");
#else
  EXPECT_LT(rss20 - rss1, 1024) << "memory grew with the stream";
#endif
}

TEST(StreamCli, RefusesNoInputAndBadBaud) {
  Child a;
  ASSERT_TRUE(a.start({"stream"}));
  EXPECT_NE(a.finish(), 0);
  Child b;
  ASSERT_TRUE(b.start({"stream", "--device", "/nonexistent/tty", "--baud", "12345"}));
  EXPECT_NE(b.finish(), 0);
  Child c;
  ASSERT_TRUE(c.start({"stream", "--device", "/nonexistent/tty"}));
  EXPECT_EQ(c.finish(), 1);
}

}  // namespace
