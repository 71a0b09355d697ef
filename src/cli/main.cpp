// stickslip: drill-string stick-slip simulator, renderer and controller comparison.
// Exit codes: 0 success, 1 runtime failure, 2 bad input, 130 interrupted.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "cli/commands.hpp"
#include "io/input_error.hpp"

int main(int argc, char** argv) {
    CLI::App app{"stickslip - drill-string stick-slip simulation, video and controller comparison"};
    app.set_version_flag("--version", std::string("stickslip ") + STICKSLIP_VERSION);
    app.require_subcommand(1);
    std::function<int()> action;
    for (const auto& add : stickslip::cli::all_commands()) add(app, action);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return stickslip::cli::kExitBadInput;
    }
    try {
        return action ? action() : stickslip::cli::kExitBadInput;
    } catch (const stickslip::InputError& e) {
        std::fprintf(stderr, "stickslip: error: %s\n", e.what());
        return stickslip::cli::kExitBadInput;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "stickslip: failed: %s\n", e.what());
        return stickslip::cli::kExitFailure;
    }
}
