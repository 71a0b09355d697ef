// placeholder: the gain search is being written (helper G)
#include "cli/commands.hpp"
namespace stickslip::cli {
void add_tune_command(CLI::App&, std::function<int()>&) {}
}  // namespace stickslip::cli
