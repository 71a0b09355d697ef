#include "cli/common.hpp"

#include <unistd.h>

#include <exception>
#include <thread>

#include "cli/flag_values.hpp"
#include "io/input_error.hpp"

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
    std::vector<RunResult> runs(specs.size());
    std::vector<std::exception_ptr> errors(specs.size());
    std::vector<std::thread> workers;
    // Each run is independent and deterministic, so threads change only the wall time.
    for (std::size_t i = 0; i < specs.size(); ++i)
        workers.emplace_back([&, i] {
            try {
                runs[i] = simulate(scenario, specs[i], options);
            } catch (...) {
                errors[i] = std::current_exception();
            }
        });
    for (auto& w : workers) w.join();
    for (auto& e : errors)
        if (e) std::rethrow_exception(e);
    return runs;
}

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

}  // namespace stickslip::cli
