// placeholder: replaced by the real subcommand
#include "commands.hpp"
namespace footnav::app {
void add_track(CLI::App& app, int* status) { (void)app; (void)status; }
}  // namespace footnav::app
