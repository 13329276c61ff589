// A progress bar on a terminal, for work that takes more than a second or two (a manifest's
// recordings, a long recording). Silent unless its stream is a terminal, so logs and pipes
// stay clean; it redraws at most every 0.1 s and can be advanced from several threads.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>

namespace footnav::report {

class ProgressBar {
 public:
  /// Draws on `out` only when `enabled` (see is_terminal); `total` units of work.
  ProgressBar(std::FILE* out, std::string label, uint64_t total, bool enabled);
  /// On stderr, enabled when stderr is a terminal.
  static ProgressBar on_stderr(std::string label, uint64_t total);
  ~ProgressBar();  ///< finish()

  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// `done` units so far (monotonic: a smaller value than before is ignored).
  void update(uint64_t done);
  /// One more unit.
  void advance() { update(done_.load() + 1); }
  /// Final redraw at 100 % and a newline; afterwards silent. Called once at most.
  void finish();

  bool enabled() const { return enabled_; }
  static bool is_terminal(std::FILE* f);

  /// The line drawn, without carriage return: "label [#####.....]  50 %  3/6  1.2 s".
  static std::string render(const std::string& label, uint64_t done, uint64_t total,
                            double elapsed_s, int bar_width = 30);

 private:
  void draw(uint64_t done);

  std::FILE* out_;
  std::string label_;
  uint64_t total_;
  bool enabled_;
  std::atomic<uint64_t> done_{0};
  std::mutex mutex_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace footnav::report
