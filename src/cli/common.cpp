#include "cli/common.hpp"

#include <unistd.h>

#include <cstdio>


#include "cli/flag_values.hpp"
#include "base/input_error.hpp"
#include "sim/sampled.hpp"
#include "run/runner.hpp"

namespace stickslip::cli {

std::vector<ControllerSpec> select_controllers(const Scenario& scenario, const std::vector<std::string>& names,
                                               const std::string& scenario_file) {
    if (names.empty()) return scenario.controllers;
    std::string available;
    for (const auto& c : scenario.controllers) available += std::string(available.empty() ? "" : ", ") + controller_name(c.kind);
    std::vector<ControllerSpec> chosen;
    for (const std::string& name : names) {
        const auto kind = controller_from_name(name);
        if (!kind) refuse_flag_value("--controller", "controller", name, controller_names());
        bool found = false;
        for (const auto& c : scenario.controllers)
            if (c.kind == *kind) { chosen.push_back(c); found = true; }
        if (!found)
            throw InputError("--controller " + name + ": " + scenario_file + " has no '" + name +
                             "' controller (it has: " + available + ")");
    }
    return chosen;
}

std::vector<RunResult> run_controllers(const Scenario& scenario, const std::vector<ControllerSpec>& specs,
                                       const SimulateOptions& options) {
    // One job per controller: results in the given order, identical to a serial run.
    return run::map_jobs<RunResult>(specs.size(), [&](std::size_t i) { return simulate(scenario, specs[i], options); },
                                    {.threads = runs_concurrently(specs) ? 0 : 1});
}

std::string join_names(const std::vector<std::string>& names) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    return list;
}

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

void print_frame_progress(const char* command, int done, int total, double elapsed) {
    const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
    const double left = rate > 0.0 ? (total - done) / rate : 0.0;
    std::fprintf(stderr, "\r%s: frame %d/%d  %.0f frames/s  %.0f s left   ", command, done, total, rate, left);
    if (done == total) std::fputc('\n', stderr);
}

}  // namespace stickslip::cli
