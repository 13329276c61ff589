// footnav stream: live tracking of a device's raw counts (docs/stream.md).
//
// Reads lines of the raw counts format or footnav's own CSV (docs/formats.md; which one is
// decided from the first lines or given) from a serial port or standard input as they come,
// pushes each sample through a causal core tracker and writes JSON lines on standard output: a step as soon as it is final (the tracker's one-step latency),
// the current position once per second of the device's clock, a timeout when the device
// falls silent, and a summary at end of input or SIGINT. Memory is fixed: one line buffer,
// one tracker.
#include <poll.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "footnav/io/raw_counts_csv.hpp"
#include "stream_decoder.hpp"
#include "footnav/pipeline/methods.hpp"
#include "footnav/pipeline/summary_json.hpp"
#include "footnav/pipeline/track.hpp"
#include "json_output.hpp"
#include "reader_options.hpp"
#include "stream_input.hpp"

namespace footnav::app {

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

struct StreamArgs {
  std::string input;   // "-" for standard input
  std::string device;  // serial port
  std::string input_format = "auto";
  int baud = 115200;
  std::string method;
  double timeout_s = 2.0;
  double position_interval_s = 1.0;
  double max_jump_s = 1.0;
  int accel_fs_g = 0, gyro_fs_dps = 0, mag_lsb_per_gauss = 0;  // 0: the format's defaults
  std::string mag_cal_path;
  bool no_mag = false;
};

using Clock = std::chrono::steady_clock;

/// Lines at the start that do not parse, with none that does, before the stream gives up:
/// the input is not of the format (a wrong baud rate, another program's output).
constexpr uint64_t kMaxUnparsedAtStart = 20;

nlohmann::json vec_json(const core::Vec3& v) {
  return nlohmann::json::array({double(v.x), double(v.y), double(v.z)});
}

void emit(const nlohmann::json& j) {
  const std::string s = j.dump() + "\n";
  std::fwrite(s.data(), 1, s.size(), stdout);
  std::fflush(stdout);  // live: a step must not wait in a buffer
}

/// Samples whose clock jumps (garbage that parsed, or a device that restarted): one jump is
/// held back; if the next sample continues from it the clock really restarted, else it was
/// garbage and is dropped.
class ClockGate {
 public:
  explicit ClockGate(double max_jump_s) : max_jump_s_(max_jump_s) {}

  /// Calls accept(sample) for every sample let through, in order.
  template <class Accept>
  void push(const core::ImuSample& s, Accept&& accept) {
    if (!have_last_ || follows(last_t_s_, s.t_s)) {
      if (held_) {
        ++dropped_;
        held_ = false;
      }
      take(s, accept);
      return;
    }
    if (held_ && follows(held_sample_.t_s, s.t_s)) {
      ++clock_restarts_;
      held_ = false;
      take(held_sample_, accept);
      take(s, accept);
      return;
    }
    if (held_) ++dropped_;
    held_sample_ = s;
    held_ = true;
  }

  uint64_t dropped() const { return dropped_ + (held_ ? 1 : 0); }
  uint64_t clock_restarts() const { return clock_restarts_; }

 private:
  bool follows(double before, double after) const {
    const double dt = after - before;
    return dt >= 0 && dt <= max_jump_s_;
  }
  template <class Accept>
  void take(const core::ImuSample& s, Accept& accept) {
    have_last_ = true;
    last_t_s_ = s.t_s;
    accept(s);
  }

  double max_jump_s_;
  bool have_last_ = false;
  double last_t_s_ = 0;
  bool held_ = false;
  core::ImuSample held_sample_;
  uint64_t dropped_ = 0, clock_restarts_ = 0;
};

long max_rss_kb() {
  rusage u{};
  return ::getrusage(RUSAGE_SELF, &u) == 0 ? u.ru_maxrss : 0;
}

int run_stream(const StreamArgs& a) {
  if (a.device.empty() == a.input.empty()) {
    std::fprintf(stderr, "footnav stream: give either --device PATH or - (standard input)\n");
    return 2;
  }
  if (!a.input.empty() && a.input != "-") {
    std::fprintf(stderr, "footnav stream: the input is '-' (standard input) or --device PATH\n");
    return 2;
  }
  StreamFormat format = StreamFormat::automatic;
  if (!parse_stream_format(a.input_format, &format)) {
    std::fprintf(stderr, "footnav stream: --input-format must be auto, footnav-csv or raw-counts-csv\n");
    return 2;
  }
  io::RawCountsConfig config;
  if (a.accel_fs_g != 0 && !core::mpu6050::accel_range_from_g(a.accel_fs_g, &config.accel)) {
    std::fprintf(stderr, "footnav stream: --accel-fs-g must be 2, 4, 8 or 16\n");
    return 2;
  }
  if (a.gyro_fs_dps != 0 && !core::mpu6050::gyro_range_from_dps(a.gyro_fs_dps, &config.gyro)) {
    std::fprintf(stderr, "footnav stream: --gyro-fs-dps must be 250, 500, 1000 or 2000\n");
    return 2;
  }
  if (a.mag_lsb_per_gauss != 0 &&
      !core::hmc5883l::gain_from_lsb_per_gauss(a.mag_lsb_per_gauss, &config.mag_gain)) {
    std::fprintf(stderr,
                 "footnav stream: --mag-lsb-per-gauss must be 1370, 1090, 820, 660, 440, 390, 330 or 230\n");
    return 2;
  }
  pipeline::TrackOptions options;
  options.method = a.method;
  options.use_magnetometer = !a.no_mag;
  if (!a.mag_cal_path.empty()) {
    auto cal = read_mag_calibration(a.mag_cal_path);
    if (!cal) {
      std::fprintf(stderr, "footnav stream: %s\n", cal.error().to_string().c_str());
      return 1;
    }
    options.mag_calibration = cal.value();
  }
  const pipeline::MethodInfo* method = pipeline::find_method(a.method);
  if (method == nullptr || method->offline) {
    std::fprintf(stderr, "footnav stream: %s\n", pipeline::method_error(a.method, true).c_str());
    return 2;
  }

  int fd = STDIN_FILENO;
  if (!a.device.empty()) {
    std::string error;
    fd = open_serial(a.device, a.baud, &error);
    if (fd < 0) {
      std::fprintf(stderr, "footnav stream: %s\n", error.c_str());
      return 1;
    }
  }

  // SIGINT / SIGTERM end the loop (poll returns EINTR); the summary is still written.
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: poll must return
  struct sigaction old_int {}, old_term {};
  g_stop_signal = 0;
  ::sigaction(SIGINT, &sa, &old_int);
  ::sigaction(SIGTERM, &sa, &old_term);

  StreamDecoder decoder(format, config);
  // Made at the first sample: by then the format is known, and the gyro's range that its
  // clipped readings are found at (raw counts: --gyro-fs-dps or the board's metadata;
  // footnav-csv: its "# gyro_range_rad_s=" metadata).
  std::unique_ptr<pipeline::MethodTracker> tracker;
  auto make_tracker = [&] {
    pipeline::TrackOptions stated = options;
    if (decoder.format() == StreamFormat::raw_counts && (a.gyro_fs_dps != 0 || decoder.raw().gyro_named()))
      pipeline::take_stated_gyro_range(double(core::mpu6050::gyro_full_scale_rad_s(decoder.raw().config().gyro)),
                                       &stated);
    if (decoder.format() == StreamFormat::footnav_csv && decoder.csv().gyro_range_rad_s() > 0)
      pipeline::take_stated_gyro_range(decoder.csv().gyro_range_rad_s(), &stated);
    tracker = method->make(stated);
  };
  const std::string source = a.device.empty() ? std::string("standard input") : a.device;
  LineAssembler lines;
  ClockGate gate(a.max_jump_s);
  uint64_t samples = 0, bad_lines = 0, timeouts = 0, steps = 0, cut_off_lines = 0;
  uint64_t unparsed_at_start = 0, given_up_line = 0;
  bool any_good = false;  // a header or a sample: the input is of the format
  double first_t_s = 0, last_t_s = 0, next_position_t_s = 0, distance_2d_m = 0;
  core::Pose last_pose;
  bool last_final = true;

  emit({{"type", "start"},
        {"source", a.device.empty() ? std::string("-") : a.device},
        {"method", a.method},
        {"timeout_s", a.timeout_s}});

  auto on_step = [&](const core::TrackerOutput& o) {
    if (o.step_ended) {
      ++steps;
      const core::Vec3 d = o.step.p_end_w - o.step.p_start_w;
      distance_2d_m += std::hypot(double(d.x), double(d.y));
      emit({{"type", "step"},
            {"step", o.step.index},
            {"t_s", o.step.t_end_s},
            {"t_start_s", o.step.t_start_s},
            {"p_w", vec_json(o.step.p_end_w)},
            {"heading_rad", double(o.step.heading_rad)},
            {"height_class", o.step.height_class},
            {"length_m", std::sqrt(double(d.squared_norm()))}});
    }
  };
  auto on_sample = [&](const core::ImuSample& s) {
    if (!tracker) make_tracker();
    const core::TrackerOutput o = tracker->push(s);
    if (samples == 0) {
      first_t_s = s.t_s;
      next_position_t_s = std::floor(s.t_s / a.position_interval_s + 1) * a.position_interval_s;
    }
    ++samples;
    last_t_s = s.t_s;
    last_pose = o.pose;
    last_final = o.pose_final;
    on_step(o);
    if (s.t_s >= next_position_t_s) {
      emit({{"type", "position"},
            {"t_s", o.pose.t_s},
            {"p_w", vec_json(o.pose.p_w)},
            {"final", o.pose_final},
            {"steps", steps}});
      next_position_t_s =
          std::floor(s.t_s / a.position_interval_s + 1) * a.position_interval_s;
    }
  };
  auto on_unparsed = [&] {
    if (!any_good && given_up_line == 0 && ++unparsed_at_start >= kMaxUnparsedAtStart)
      given_up_line = lines.lines();
  };
  auto on_line = [&](std::string_view line) {
    if (given_up_line != 0) return;
    core::ImuSample s;
    switch (decoder.parse(line, &s)) {
      case StreamDecoder::Kind::sample:
        any_good = true;
        gate.push(s, on_sample);
        break;
      case StreamDecoder::Kind::header:
        any_good = true;
        break;
      case StreamDecoder::Kind::bad:
        ++bad_lines;
        on_unparsed();
        break;
      case StreamDecoder::Kind::other:
        break;
    }
  };

  const char* end = "eof";
  char buf[4096];
  Clock::time_point last_byte = Clock::now();
  bool silent = false;
  const int tick_ms = 100;
  while (true) {
    if (g_stop_signal != 0) {
      end = g_stop_signal == SIGINT ? "sigint" : "sigterm";
      break;
    }
    pollfd p{fd, POLLIN, 0};
    const int r = ::poll(&p, 1, tick_ms);
    if (r < 0) {
      if (errno == EINTR) continue;
      std::fprintf(stderr, "footnav stream: poll failed (%s)\n", std::strerror(errno));
      end = "error";
      break;
    }
    if (r == 0) {
      const double quiet_s = std::chrono::duration<double>(Clock::now() - last_byte).count();
      if (!silent && a.timeout_s > 0 && quiet_s >= a.timeout_s) {
        silent = true;
        ++timeouts;
        emit({{"type", "timeout"}, {"silent_s", quiet_s}, {"t_s", last_t_s}, {"samples", samples}});
        std::fprintf(stderr, "footnav stream: no data for %.1f s (device stopped?)\n", quiet_s);
      }
      continue;
    }
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK) continue;
      end = errno == EIO ? "hangup" : "error";  // EIO: the terminal went away
      if (errno != EIO) std::fprintf(stderr, "footnav stream: read failed (%s)\n", std::strerror(errno));
      break;
    }
    if (n == 0) break;  // end of input
    const Clock::time_point now = Clock::now();
    if (silent) {
      emit({{"type", "resumed"},
            {"silent_s", std::chrono::duration<double>(now - last_byte).count()}});
      silent = false;
    }
    last_byte = now;
    lines.feed(buf, size_t(n), on_line, on_unparsed);
    if (given_up_line != 0) {
      end = "bad_input";
      break;
    }
  }
  if (given_up_line != 0) {
    std::string message = source + ":" + std::to_string(given_up_line) + ": " +
                          std::to_string(unparsed_at_start) +
                          " lines at the start that do not parse and none that does, expected " +
                          decoder.expected();
    if (*decoder.reason() != '\0') message += std::string(" (the last: ") + decoder.reason() + ")";
    std::fprintf(stderr, "footnav stream: %s\n", message.c_str());
  } else if (lines.pending_is_data()) {
    // The input ended inside a line: it may be cut inside a number that still parses.
    ++cut_off_lines;
    std::fprintf(stderr,
                 "footnav stream: warning: %s:%llu: no line end after the last line (cut off?): its "
                 "sample is not tracked\n",
                 source.c_str(), static_cast<unsigned long long>(lines.lines() + 1));
  } else {
    lines.finish(on_line, on_unparsed);
  }
  if (!tracker) make_tracker();
  on_step(tracker->finish());  // the last step, if it waited for its stance to end
  ::sigaction(SIGINT, &old_int, nullptr);
  ::sigaction(SIGTERM, &old_term, nullptr);
  if (fd != STDIN_FILENO) ::close(fd);

  const LineDrops& d = lines.drops();
  emit({{"type", "summary"},
        {"end", end},
        {"format", stream_format_name(decoder.format())},
        {"samples", samples},
        {"steps", steps},
        {"duration_s", samples > 0 ? last_t_s - first_t_s : 0.0},
        {"p_w", vec_json(last_pose.p_w)},
        {"final", last_final},
        {"distance_2d_m", distance_2d_m},
        {"dropped",
         {{"lines", d.binary_lines + d.overlong_lines + bad_lines + cut_off_lines},
          {"binary_lines", d.binary_lines},
          {"overlong_lines", d.overlong_lines},
          {"bad_lines", bad_lines},
          {"cut_off_lines", cut_off_lines},
          {"bytes", d.bytes},
          {"out_of_order_samples", gate.dropped()}}},
        {"clock_restarts", gate.clock_restarts()},
        {"saturated_samples", decoder.raw().saturated_samples()},
        {"mag_overflows", decoder.raw().mag_overflows()},
        {"timeouts", timeouts},
        {"faults", pipeline::faults_json(tracker->faults())},
        {"max_rss_kb", max_rss_kb()}});
  return std::strcmp(end, "error") == 0 || std::strcmp(end, "bad_input") == 0 ? 1 : 0;
}

}  // namespace

void add_stream(CLI::App& app, int* status) {
  auto args = std::make_shared<StreamArgs>();
  CLI::App* cmd = app.add_subcommand(
      "stream", "Track a device live: raw counts or footnav CSV lines from a serial port or standard input, one JSON line per step");
  cmd->add_option("input", args->input, "'-' to read standard input");
  cmd->add_option("--input-format", args->input_format,
                  "auto (from the first lines), footnav-csv or raw-counts-csv")
      ->capture_default_str();
  cmd->add_option("--device", args->device, "Serial port, e.g. /dev/ttyUSB0");
  cmd->add_option("--baud", args->baud, "Serial rate (bit/s)")
      ->capture_default_str()
      ->check([](const std::string& s) {
        try {
          return is_termios_baud(std::stoi(s)) ? std::string() : "not a termios rate";
        } catch (...) {
          return std::string("not a number");
        }
      });
  add_method_option(cmd, &args->method, true);
  cmd->add_option("--timeout", args->timeout_s, "s of silence before saying the device stopped (0: never)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--position-interval", args->position_interval_s,
                  "s of the device's clock between position lines")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-jump", args->max_jump_s,
                  "s: a sample whose clock jumps further is held until the next confirms it")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--accel-fs-g", args->accel_fs_g, "MPU-6050 accelerometer range (g), default 8");
  cmd->add_option("--gyro-fs-dps", args->gyro_fs_dps, "MPU-6050 gyroscope range (deg/s), default 2000");
  cmd->add_option("--mag-lsb-per-gauss", args->mag_lsb_per_gauss, "HMC5883L gain (LSB/gauss), default 1090");
  cmd->add_option("--mag-cal", args->mag_cal_path, "Magnetometer calibration JSON (footnav calibrate-mag)");
  cmd->add_flag("--no-mag", args->no_mag, "Ignore the magnetometer: heading from the gyro alone");
  cmd->callback([args, status] { *status = run_stream(*args); });
}

}  // namespace footnav::app
