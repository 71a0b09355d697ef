// stickslip report [REPORT.json] --out DIR
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "report/report.hpp"

namespace stickslip::cli {

void add_report_command(CLI::App& app, std::function<int()>& action) {
    CLI::App* cmd = app.add_subcommand("report", "Build the controller comparison report (pages, videos, data)");
    cmd->callback([&action] { action = [] { return kExitFailure; }; });
}

}  // namespace stickslip::cli
