// The options every subcommand that reads a recording shares (--format, --sensor, generic CSV).
#pragma once

#include <CLI/CLI.hpp>

#include "footnav/io/read_recording.hpp"

namespace footnav::app {

void add_reader_options(CLI::App* cmd, io::ReadOptions* options);

/// Prints "footnav: <error>" on stderr (one line).
void print_error(const std::string& message);

}  // namespace footnav::app
