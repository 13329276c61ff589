// Runs the footnav binary as a child with its standard output on a pipe, and reads that
// output line by line with the arrival time of each line (for the live latency checks).
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

#include "test_paths.hpp"

namespace footnav::test {

using Clock = std::chrono::steady_clock;

struct TimedLine {
  std::string text;
  Clock::time_point arrived;
};

class Child {
 public:
  /// Starts footnav with `args`; stdin_fd (if >= 0) becomes its standard input.
  bool start(const std::vector<std::string>& args, int stdin_fd = -1) {
    int out[2];
    if (::pipe(out) != 0) return false;
    pid_ = ::fork();
    if (pid_ < 0) return false;
    if (pid_ == 0) {
      if (stdin_fd >= 0) ::dup2(stdin_fd, STDIN_FILENO);
      ::dup2(out[1], STDOUT_FILENO);
      ::close(out[0]);
      ::close(out[1]);
      const std::string bin = footnav_binary();
      std::vector<char*> argv;
      argv.push_back(const_cast<char*>(bin.c_str()));
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(bin.c_str(), argv.data());
      ::_exit(127);
    }
    ::close(out[1]);
    out_ = out[0];
    ::fcntl(out_, F_SETFL, ::fcntl(out_, F_GETFL) | O_NONBLOCK);
    return true;
  }

  /// Reads what is there (waiting up to wait_ms), appending complete lines; false at EOF.
  bool pump(int wait_ms) {
    if (out_ < 0) return false;
    pollfd p{out_, POLLIN, 0};
    if (::poll(&p, 1, wait_ms) <= 0) return true;
    char buf[4096];
    const ssize_t n = ::read(out_, buf, sizeof buf);
    if (n <= 0) {
      if (n < 0 && errno == EAGAIN) return true;
      ::close(out_);
      out_ = -1;
      return false;
    }
    const auto now = Clock::now();
    for (ssize_t i = 0; i < n; ++i) {
      if (buf[i] == '\n') {
        lines.push_back({partial_, now});
        partial_.clear();
      } else {
        partial_ += buf[i];
      }
    }
    return true;
  }

  /// Pumps until a line containing `needle` arrives or timeout; its index or -1.
  int wait_for(const std::string& needle, double timeout_s, size_t from = 0) {
    const auto until = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (true) {
      for (size_t i = from; i < lines.size(); ++i)
        if (lines[i].text.find(needle) != std::string::npos) return int(i);
      if (Clock::now() > until || !pump(20)) break;
    }
    for (size_t i = from; i < lines.size(); ++i)
      if (lines[i].text.find(needle) != std::string::npos) return int(i);
    return -1;
  }

  /// Reads to EOF and reaps the child; its exit status (-1 if killed by a signal).
  int finish(double timeout_s = 20) {
    const auto until = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (pump(50) && Clock::now() < until) {
    }
    if (out_ >= 0) ::kill(pid_, SIGKILL);
    int st = 0;
    ::waitpid(pid_, &st, 0);
    pid_ = -1;
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  }

  void signal(int sig) { ::kill(pid_, sig); }

  ~Child() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (out_ >= 0) ::close(out_);
  }

  std::vector<TimedLine> lines;

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  std::string partial_;
};

}  // namespace footnav::test
