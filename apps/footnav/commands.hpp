// One function per subcommand, each in its own file: it adds its options to the parser and
// returns the exit status through the callback it installs.
#pragma once

#include <CLI/CLI.hpp>

namespace footnav::app {

/// Each add_* registers a subcommand; when it runs it stores its exit status in *status.
void add_simulate(CLI::App& app, int* status);
void add_track(CLI::App& app, int* status);
void add_calibrate_mag(CLI::App& app, int* status);
void add_eval(CLI::App& app, int* status);
void add_reproduce(CLI::App& app, int* status);
void add_report(CLI::App& app, int* status);
void add_bench(CLI::App& app, int* status);
void add_stream(CLI::App& app, int* status);
void add_gait(CLI::App& app, int* status);

}  // namespace footnav::app
