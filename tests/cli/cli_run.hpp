// Runs the footnav binary in a shell and captures what it printed.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "test_paths.hpp"

namespace footnav::test {

struct CliResult {
  int status = -1;
  std::string output;  ///< stdout and stderr together
};

inline CliResult run_footnav(const std::string& args, const std::filesystem::path& scratch) {
  const std::filesystem::path log = scratch / "cli_output.txt";
  const std::string cmd = footnav_binary() + " " + args + " > " + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  CliResult r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  r.output = s.str();
  return r;
}

/// A fresh folder under the system's temporary folder, per test.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("footnav_cli_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace footnav::test
