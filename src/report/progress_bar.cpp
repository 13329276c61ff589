#include "footnav/report/progress_bar.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>

namespace footnav::report {

ProgressBar::ProgressBar(std::FILE* out, std::string label, uint64_t total, bool enabled)
    : out_(out), label_(std::move(label)), total_(total), enabled_(enabled && out != nullptr),
      start_(std::chrono::steady_clock::now()), last_draw_(start_ - std::chrono::seconds(1)) {}

ProgressBar ProgressBar::on_stderr(std::string label, uint64_t total) {
  return ProgressBar(stderr, std::move(label), total, is_terminal(stderr));
}

ProgressBar::~ProgressBar() { finish(); }

bool ProgressBar::is_terminal(std::FILE* f) { return f != nullptr && isatty(fileno(f)) == 1; }

std::string ProgressBar::render(const std::string& label, uint64_t done, uint64_t total,
                                double elapsed_s, int bar_width) {
  const double frac = total == 0 ? 1.0 : std::min(1.0, double(done) / double(total));
  const int filled = int(frac * bar_width + 0.5);
  return fmt::format("{} [{}{}] {:3.0f} %  {}/{}  {:.1f} s", label, std::string(filled, '#'),
                     std::string(bar_width - filled, '.'), 100 * frac, std::min(done, total),
                     total, elapsed_s);
}

void ProgressBar::update(uint64_t done) {
  uint64_t prev = done_.load();
  while (done > prev && !done_.compare_exchange_weak(prev, done)) {
  }
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_ || now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  draw(done_.load());
}

void ProgressBar::draw(uint64_t done) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // \r and erase-to-end: the line is redrawn in place.
  fmt::print(out_, "\r{}\x1b[K", render(label_, done, total_, elapsed));
  std::fflush(out_);
}

void ProgressBar::finish() {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  draw(std::max(done_.load(), total_));
  fmt::print(out_, "\n");
  std::fflush(out_);
}

}  // namespace footnav::report
