// placeholder: replaced by the real subcommand
#include "commands.hpp"
namespace footnav::app {
void add_reproduce(CLI::App& app, int* status) { (void)app; (void)status; }
}  // namespace footnav::app
